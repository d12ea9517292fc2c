#include "jawsim/plugin/integrate/backward_euler_stepper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::integrate {
namespace {

double maxAbs(const SimTK::Vector& v) {
  double m = 0;
  for (int i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]));
  return m;
}

bool allFinite(const SimTK::Vector& v) {
  for (int i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

BackwardEulerStepper::BackwardEulerStepper(const SimTK::MultibodySystem& system,
                                           const BackwardEulerSettings& settings)
    : system_(system), settings_(settings) {
  JAWSIM_ASSERT(settings.step_s > 0 && settings.min_step_s > 0 && settings.max_iterations > 0);
}

void BackwardEulerStepper::initialize(const SimTK::State& state) {
  state_ = state;
  system_.realize(state_, SimTK::Stage::Acceleration);
  trial_ = state_;
  jacobian_valid_ = false;
  stats_ = {};
}

void BackwardEulerStepper::setTrial(const SimTK::Vector& u, const SimTK::Vector& z, double h) {
  const SimTK::SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
  matter.multiplyByN(state_, false, u, qdot_per_u_);  // N(q_n)·u
  trial_.setTime(state_.getTime() + h);
  trial_.updQ() = state_.getQ() + h * qdot_per_u_;
  trial_.updU() = u;
  trial_.updZ() = z;
  system_.realize(trial_, SimTK::Stage::Time);
  matter.normalizeQuaternions(trial_);
}

void BackwardEulerStepper::evaluate(const SimTK::Vector& u, const SimTK::Vector& z, double h) {
  setTrial(u, z, h);
  system_.realize(trial_, SimTK::Stage::Acceleration);
  ++stats_.realizations;
}

void BackwardEulerStepper::updateJacobian(const SimTK::Vector& u, const SimTK::Vector& z, double h,
                                          const Eigen::VectorXd& r_u, const Eigen::VectorXd& r_z) {
  const int nu = u.size();
  const int nz = z.size();
  Eigen::VectorXd r_u_plus, r_z_plus;
  Eigen::MatrixXd jacobian(nu, nu);
  SimTK::Vector u_plus = u;
  for (int j = 0; j < nu; ++j) {
    const double du = 1e-7 * std::max(1.0, std::abs(u[j]));
    u_plus[j] = u[j] + du;
    calcResidual(u_plus, z, h, &r_u_plus, &r_z_plus);
    jacobian.col(j) = (r_u_plus - r_u) / du;
    u_plus[j] = u[j];
  }
  // ż_i depends on z_i alone for activations, so one evaluation with every z perturbed gives
  // the diagonal of ∂r_z/∂z.
  z_diagonal_.resize(nz);
  if (nz > 0) {
    SimTK::Vector z_plus = z;
    Eigen::VectorXd dz(nz);
    for (int i = 0; i < nz; ++i) {
      dz[i] = 1e-7 * std::max(1.0, std::abs(z[i]));
      z_plus[i] += dz[i];
    }
    calcResidual(u, z_plus, h, &r_u_plus, &r_z_plus);
    for (int i = 0; i < nz; ++i) {
      z_diagonal_[i] = (r_z_plus[i] - r_z[i]) / dz[i];
      if (!(std::abs(z_diagonal_[i]) > 1e-12)) z_diagonal_[i] = 1.0;
    }
  }
  trial_is_iterate_ = false;  // the trial now holds the last perturbed state
  jacobian_lu_.compute(jacobian);
  jacobian_h_ = h;
  jacobian_valid_ = true;
  ++stats_.jacobian_updates;
}

double BackwardEulerStepper::calcResidual(const SimTK::Vector& u, const SimTK::Vector& z, double h,
                                          Eigen::VectorXd* r_u, Eigen::VectorXd* r_z) {
  evaluate(u, z, h);
  const SimTK::Vector& udot = trial_.getUDot();
  const SimTK::Vector& zdot = trial_.getZDot();
  r_u->resize(u.size());
  r_z->resize(z.size());
  double norm = 0;
  for (int i = 0; i < u.size(); ++i) {
    (*r_u)[i] = u[i] - state_.getU()[i] - h * udot[i];
    norm = std::max(norm, std::abs((*r_u)[i]));
  }
  for (int i = 0; i < z.size(); ++i) (*r_z)[i] = z[i] - state_.getZ()[i] - h * zdot[i];
  trial_is_iterate_ = true;
  return std::isfinite(norm) && allFinite(zdot) ? norm : std::numeric_limits<double>::infinity();
}

bool BackwardEulerStepper::tryStep(double h) {
  // A trial state can be so far off (a huge Newton update) that Simbody refuses to realize it,
  // e.g. a non-finite inertia in G; that is a failed step to be cut, like a non-finite force.
  bool accepted = false;
  try {
    accepted = tryNewton(h);
  } catch (const std::exception&) {
    accepted = false;
  }
  if (!accepted) {
    // Wild iterates may have left discrete variables of the trial state (in a system that has
    // them, e.g. a cable path's continuation data) in a bad state: start the retry from a
    // fresh copy of the last step.
    trial_ = state_;
    jacobian_valid_ = false;
  }
  return accepted;
}

bool BackwardEulerStepper::tryNewton(double h) {
  const int nu = state_.getNU();
  const int nz = state_.getNZ();
  // Explicit predictor from the accelerations at t_n.
  SimTK::Vector u = state_.getU() + h * state_.getUDot();
  SimTK::Vector z = state_.getZ() + h * state_.getZDot();
  Eigen::VectorXd r_u, r_z, trial_r_u, trial_r_z;
  double residual = calcResidual(u, z, h, &r_u, &r_z);
  if (!std::isfinite(residual)) return false;
  bool fresh_jacobian = false;
  if (!jacobian_valid_ || jacobian_h_ != h) {
    updateJacobian(u, z, h, r_u, r_z);
    fresh_jacobian = true;
  }
  SimTK::Vector trial_u(nu), trial_z(nz);
  // Makes the trial iterate, whose residuals are in trial_r_u / trial_r_z, the current one.
  const auto takeTrial = [&](double trial_residual) {
    u = trial_u;
    z = trial_z;
    r_u.swap(trial_r_u);
    r_z.swap(trial_r_z);
    residual = trial_residual;
    fresh_jacobian = false;
  };
  for (int iteration = 1; iteration <= settings_.max_iterations; ++iteration) {
    ++stats_.newton_iterations;
    const Eigen::VectorXd du = -jacobian_lu_.solve(r_u);
    Eigen::VectorXd dz(nz);
    for (int i = 0; i < nz; ++i) dz[i] = -r_z[i] / z_diagonal_[i];
    const double max_du = du.lpNorm<Eigen::Infinity>();
    const double max_dz = nz > 0 ? dz.lpNorm<Eigen::Infinity>() : 0.0;
    if (!std::isfinite(max_du) || !std::isfinite(max_dz)) return false;
    for (int i = 0; i < nu; ++i) trial_u[i] = u[i] + du[i];
    for (int i = 0; i < nz; ++i) trial_z[i] = z[i] + dz[i];
    // Converged when the next update is below the tolerance: the current iterate, already
    // realized, is then within the tolerance of the solution and is accepted as it is.
    if (max_du <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial_u) &&
        max_dz <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial_z)) {
      if (!trial_is_iterate_) calcResidual(u, z, h, &trial_r_u, &trial_r_z);
      return acceptTrial(iteration);
    }
    // Newton with a stale Jacobian (a contact made since it was formed) can run away: when the
    // residual does not fall, form the Jacobian afresh at the current iterate and redo the
    // update; with a fresh one, halve the u-update until the residual falls (the z-update is
    // exact for activations and always taken whole). While z still moves, the u-residual also
    // answers to the z update (activations drive the muscles), which the u-Jacobian leaves out:
    // such steps are taken whole (block Gauss–Seidel; z settles in one or two of them, its
    // dynamics being independent of q and u).
    double trial_residual = calcResidual(trial_u, trial_z, h, &trial_r_u, &trial_r_z);
    const bool z_settled =
        max_dz <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial_z);
    if (!z_settled && std::isfinite(trial_residual)) {
      takeTrial(trial_residual);
      continue;
    }
    if (!(trial_residual < residual) && !fresh_jacobian) {
      updateJacobian(u, z, h, r_u, r_z);
      fresh_jacobian = true;
      continue;
    }
    for (int halving = 0; halving < 5 && !(trial_residual < residual); ++halving) {
      const double scale = std::ldexp(1.0, -(halving + 1));
      for (int i = 0; i < nu; ++i) trial_u[i] = u[i] + scale * du[i];
      trial_residual = calcResidual(trial_u, trial_z, h, &trial_r_u, &trial_r_z);
    }
    if (!std::isfinite(trial_residual)) return false;
    takeTrial(trial_residual);
  }
  jacobian_valid_ = false;
  return false;
}

bool BackwardEulerStepper::acceptTrial(int iterations) {
  if (!allFinite(trial_.getUDot()) || !allFinite(trial_.getZDot())) return false;
  // Discrete variables that Simbody updates once per step (a cable path's continuation data)
  // are advanced now; only when there are such variables is the state realized again.
  trial_.autoUpdateDiscreteVariables();
  if (trial_.getSystemStage() < SimTK::Stage::Acceleration) {
    system_.realize(trial_, SimTK::Stage::Acceleration);
    ++stats_.realizations;
    if (!allFinite(trial_.getUDot()) || !allFinite(trial_.getZDot())) return false;
  }
  // A move keeps the realized cache (a copy would drop it). The old state becomes the next
  // trial, whose q, u, z and t are all overwritten before use; its discrete variables are one
  // step old, which only matters for hints such as a cable's continuation data.
  std::swap(state_, trial_);
  // Slow convergence means the Jacobian has gone stale: form a new one next step.
  if (iterations > 4) jacobian_valid_ = false;
  ++stats_.steps;
  return true;
}

void BackwardEulerStepper::advance(double h) {
  if (tryStep(h)) return;
  ++stats_.step_cuts;
  if (0.5 * h < settings_.min_step_s) {
    throw std::runtime_error("backward Euler failed at t = " + std::to_string(state_.getTime()) +
                             " s with a step of " + std::to_string(h) +
                             " s, the smallest allowed (Newton did not converge or the state "
                             "became non-finite)");
  }
  advance(0.5 * h);  // the step is cut in halves until each part succeeds
  advance(0.5 * h);
}

void BackwardEulerStepper::stepTo(double time_s) {
  const double h_nominal = settings_.step_s;
  while (state_.getTime() < time_s - 1e-9 * h_nominal) {
    advance(std::min(h_nominal, time_s - state_.getTime()));
  }
}

}  // namespace jawsim::plugin::integrate
