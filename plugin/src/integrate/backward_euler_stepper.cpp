#include "jawsim/plugin/integrate/backward_euler_stepper.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "jawsim/plugin/integrate/disk_block.h"
#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::integrate {
namespace {

constexpr double kSlowConvergenceRatio = 0.5;
constexpr double kRunawayRatio = 10;
// The most Newton corrections a linearised step of a rigid model takes (see correctRigid).
constexpr int kMaxRigidCorrections = 4;
// The rigid residual ‖r_u‖∞ [m/s or rad/s] above which a disk model's linearised update is
// corrected: a velocity error of this size is a missed contact (the jaw moves at tenths of m/s;
// smooth steps leave r_u below 0.2, a step onto the teeth 10 to 1000).
constexpr double kDiskModelCorrectionResidual = 1.0;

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
                                           const BackwardEulerSettings& settings, const disk::DiskForces* disks)
    : system_(system), settings_(settings) {
  JAWSIM_ASSERT(settings.step_s > 0 && settings.min_step_s > 0 && settings.max_iterations > 0);
  if (disks != nullptr && disks->getDiskSet().numDisks() > 0) {
    disk_block_ = std::make_unique<internal::DiskBlock>(system, *disks, settings.reuse_factorization,
                                                      settings.lag_disk_tangent);
  }
}

BackwardEulerStepper::~BackwardEulerStepper() = default;

void BackwardEulerStepper::initialize(const SimTK::State& state) {
  state_ = state;
  system_.realize(state_, SimTK::Stage::Acceleration);
  trial_ = state_;
  jacobian_valid_ = false;
  stats_ = {};
  records_.clear();
}

void BackwardEulerStepper::setRigidFrozen(bool frozen) {
  if (frozen == rigid_frozen_) return;
  rigid_frozen_ = frozen;
  jacobian_valid_ = false;
}

std::vector<BackwardEulerStepRecord> BackwardEulerStepper::takeStepRecords() {
  std::vector<BackwardEulerStepRecord> records;
  records.swap(records_);
  return records;
}

void BackwardEulerStepper::setTrial(const Iterate& it, double h) {
  const SimTK::SimbodyMatterSubsystem& matter = system_.getMatterSubsystem();
  matter.multiplyByN(state_, false, it.u, qdot_per_u_);  // N(q_n)·u
  trial_.setTime(state_.getTime() + h);
  trial_.updQ() = state_.getQ() + h * qdot_per_u_;
  trial_.updU() = it.u;
  trial_.updZ() = it.z;
  if (disk_block_) disk_block_->setTrial(state_, it.v, h, &trial_);
  system_.realize(trial_, SimTK::Stage::Time);
  matter.normalizeQuaternions(trial_);
}

void BackwardEulerStepper::evaluate(const Iterate& it, double h) {
  setTrial(it, h);
  const auto start = std::chrono::steady_clock::now();
  double contact_s = 0;
  if (disk_block_) {
    system_.realize(trial_, SimTK::Stage::Velocity);
    contact_s = disk_block_->evaluateContacts(trial_);
  }
  system_.realize(trial_, SimTK::Stage::Acceleration);
  stats_.rigid_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() - contact_s;
  ++stats_.realizations;
}

bool BackwardEulerStepper::updateJacobian(double h, Iterate* it, bool at_predictor) {
  if (!trial_is_iterate_) calcResidual(h, it);
  const int nu = it->u.size();
  const int nz = it->z.size();
  if (disk_block_) disk_block_->beginMatrix(trial_, h, at_predictor);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Identity(nu, nu);
  z_diagonal_.setOnes(nz);
  if (rigid_frozen_) {
    // The rigid unknowns are held: r_u ≡ r_z ≡ 0 and the border vanishes, so Δu = Δz = 0.
    if (disk_block_) disk_block_->clearBorder();
  } else {
    jacobian = calcRigidJacobian(h, *it, disk_block_ != nullptr);
    Iterate plus = *it;
    // ż_i depends on z_i alone for activations, so one evaluation with every z perturbed gives
    // the diagonal of ∂r_z/∂z.
    if (nz > 0) {
      Eigen::VectorXd dz(nz);
      for (int i = 0; i < nz; ++i) {
        dz[i] = 1e-7 * std::max(1.0, std::abs(it->z[i]));
        plus.z[i] += dz[i];
      }
      calcResidual(h, &plus, false);
      for (int i = 0; i < nz; ++i) {
        z_diagonal_[i] = (plus.r_z[i] - it->r_z[i]) / dz[i];
        if (!(std::abs(z_diagonal_[i]) > 1e-12)) z_diagonal_[i] = 1.0;
      }
    }
  }
  trial_is_iterate_ = false;  // the trial now holds the last perturbed state
  ++stats_.jacobian_updates;
  jacobian_h_ = h;
  if (disk_block_) {
    jacobian_valid_ = disk_block_->endMatrix(jacobian);
    stats_.factorizations = disk_block_->getFactorizations();
    stats_.lagged_tangents = disk_block_->getLaggedTangents();
    if (!jacobian_valid_) last_failure_ = "the coupled Newton matrix is not positive definite or singular";
    return jacobian_valid_;
  }
  jacobian_lu_.compute(jacobian);
  jacobian_valid_ = true;
  return true;
}

Eigen::MatrixXd BackwardEulerStepper::calcRigidJacobian(double h, const Iterate& it, bool with_border) {
  const int nu = it.u.size();
  Eigen::MatrixXd jacobian(nu, nu);
  Iterate plus = it;
  // The perturbed states' disk forces expand the iterate's evaluation (DiskForces::setLinearized),
  // which trial_ must hold; the layers are not queried again for every column.
  const disk::DiskForces* disks = disk_block_ ? &disk_block_->getDiskForces() : nullptr;
  if (disks) {
    if (!trial_is_iterate_) evaluate(it, h);
    disks->setLinearized(trial_, true);
  }
  for (int j = 0; j < nu; ++j) {
    const double du = 1e-7 * std::max(1.0, std::abs(it.u[j]));
    plus.u[j] = it.u[j] + du;
    calcResidual(h, &plus, false);  // the disks' own forces do not depend on u
    jacobian.col(j) = (plus.r_u - it.r_u) / du;
    if (with_border) disk_block_->setBorderColumn(trial_, j, du, h);
    plus.u[j] = it.u[j];
  }
  if (disks) disks->setLinearized(trial_, false);
  trial_is_iterate_ = false;  // the trial now holds the last perturbed state
  return jacobian;
}

bool BackwardEulerStepper::solveUpdate(const Iterate& it, Eigen::VectorXd* du, std::vector<Eigen::VectorXd>* dv) {
  if (!disk_block_) {
    *du = -jacobian_lu_.solve(it.r_u);
    return true;
  }
  const bool solved = disk_block_->solve(it.r_v, it.r_u, dv, du);
  stats_.factorizations = disk_block_->getFactorizations();
  stats_.gmres_solves = disk_block_->getGmresSolves();
  stats_.gmres_iterations = disk_block_->getGmresIterations();
  if (!solved) last_failure_ = "the coupled Newton matrix is not positive definite or singular";
  return solved;
}

void BackwardEulerStepper::noteInversion() {
  if (disk_block_ && disk_block_->getInvertedElement() >= 0) last_failure_ = disk_block_->describeInversion();
}

void BackwardEulerStepper::calcResidual(double h, Iterate* it, bool with_disks, bool with_disk_tangent) {
  evaluate(*it, h);
  const SimTK::Vector& udot = trial_.getUDot();
  const SimTK::Vector& zdot = trial_.getZDot();
  it->r_u.resize(it->u.size());
  it->r_z.resize(it->z.size());
  double norm = 0;
  for (int i = 0; i < it->u.size(); ++i) {
    it->r_u[i] = rigid_frozen_ ? 0.0 : it->u[i] - state_.getU()[i] - h * udot[i];
    norm = std::max(norm, std::abs(it->r_u[i]));
  }
  for (int i = 0; i < it->z.size(); ++i) {
    it->r_z[i] = rigid_frozen_ ? 0.0 : it->z[i] - state_.getZ()[i] - h * zdot[i];
  }
  if (disk_block_ && with_disks) {
    // With disks the merit is the kinetic-energy norm √(r_uᵀ M_r r_u + Σ r_vᵀ M⁻¹ r_v): a
    // smooth norm in which Newton's direction descends, and one that weighs a light disk node's
    // residual by its mass rather than letting the lightest node decide.
    SimTK::Vector r(it->r_u.size()), Mr;
    for (int i = 0; i < r.size(); ++i) r[i] = it->r_u[i];
    system_.getMatterSubsystem().multiplyByM(trial_, r, Mr);
    double energy = 0;
    for (int i = 0; i < r.size(); ++i) energy += r[i] * Mr[i];
    energy += disk_block_->calcResidual(state_, trial_, it->v, h, &it->r_v, with_disk_tangent);
    norm = std::sqrt(std::max(0.0, energy));
  }
  trial_is_iterate_ = true;
  it->residual = std::isfinite(norm) && allFinite(zdot) ? norm : std::numeric_limits<double>::infinity();
}

bool BackwardEulerStepper::tryStep(double h) {
  // A trial state can be so far off (a huge Newton update) that Simbody refuses to realize it,
  // e.g. a non-finite inertia in G; that is a failed step to be cut, like a non-finite force.
  bool accepted = false;
  last_failure_ = "Newton did not converge or the state became non-finite";
  try {
    accepted = settings_.newton == NewtonMode::kLinearized ? tryLinearizedStep(h) : tryNewton(h);
  } catch (const std::exception& e) {
    last_failure_ = e.what();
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

bool BackwardEulerStepper::tryLinearizedStep(double h) {
  const int nu = state_.getNU();
  const int nz = state_.getNZ();
  const int num_disks = disk_block_ ? disk_block_->numDisks() : 0;
  if (disk_block_ && !disk_block_->beginStep(state_, h)) {
    noteInversion();
    return false;
  }
  Iterate current;
  current.u = state_.getU();
  current.z = state_.getZ();
  if (disk_block_) current.v = disk_block_->getVelocities(state_);
  calcResidual(h, &current, true, true);  // the matrix follows at this iterate
  if (!std::isfinite(current.residual) || !updateJacobian(h, &current, true)) {
    noteInversion();
    return false;
  }
  ++stats_.newton_iterations;
  Eigen::VectorXd du;
  std::vector<Eigen::VectorXd> dv;
  if (!solveUpdate(current, &du, &dv)) return false;
  for (int i = 0; i < nu; ++i) current.u[i] += du[i];
  for (int i = 0; i < nz; ++i) current.z[i] -= current.r_z[i] / z_diagonal_[i];
  for (int d = 0; d < num_disks; ++d) current.v[d] += dv[d];
  calcResidual(h, &current);  // realizes the new state (its residual is not driven to zero)
  jacobian_valid_ = false;    // the next step linearises afresh
  if (!std::isfinite(current.residual)) {
    noteInversion();
    return false;
  }
  // The update is followed by Newton corrections of the rigid unknowns (the disks' velocities
  // held): alone, it made a mandible meeting its bite planes bounce with growing amplitude
  // (measured: 9 kN against a steady 907 N in clenching). With disks only an update that missed a
  // rigid contact within the step is corrected, one whose rigid residual exceeds
  // kDiskModelCorrectionResidual: corrected always, the Gauss–Seidel split of a disk held
  // against a moving condyle drove the default jaw's rest and chewing into inverted tets
  // (measured: at 1.01 s and 0.40 s); never, its clench and chew bounced on the teeth between
  // 88 N and 13 kN from step to step, to penetrations past h (models/README.md).
  const bool correct =
      !rigid_frozen_ && (!disk_block_ || current.r_u.lpNorm<Eigen::Infinity>() > kDiskModelCorrectionResidual);
  if (disk_block_ && correct) {
    // Formed afresh at the update, not taken from the predictor's matrix: that one lacks the
    // contact the update missed, so its first correction would be refused and redone anyway.
    jacobian_lu_.compute(calcRigidJacobian(h, current, false));
    ++stats_.jacobian_updates;
  }
  const int corrections = correct ? correctRigid(h, &current) : 0;
  return acceptTrial(1 + corrections);
}

int BackwardEulerStepper::correctRigid(double h, Iterate* it) {
  // Newton on r_u, each update kept only if it lowers ‖r_u‖∞; when one does not, ∂r_u/∂u is
  // formed afresh at the current iterate (the rigid forces change abruptly within a step where
  // a mandible meets its bite planes).
  Iterate trial = *it;
  bool fresh_jacobian = false;
  int corrections = 0;
  while (corrections < kMaxRigidCorrections) {
    const Eigen::VectorXd du = -jacobian_lu_.solve(it->r_u);
    if (!du.allFinite() || du.lpNorm<Eigen::Infinity>() <= settings_.velocity_tolerance +
                                                             settings_.relative_tolerance * maxAbs(it->u)) {
      break;
    }
    for (int i = 0; i < du.size(); ++i) trial.u[i] = it->u[i] + du[i];
    calcResidual(h, &trial);
    ++stats_.newton_iterations;
    if (trial.residual < it->residual) {
      std::swap(*it, trial);
      fresh_jacobian = false;
      ++corrections;
      continue;
    }
    trial_is_iterate_ = false;  // trial_ holds the rejected iterate
    if (fresh_jacobian) break;
    jacobian_lu_.compute(calcRigidJacobian(h, *it, false));
    ++stats_.jacobian_updates;
    fresh_jacobian = true;
  }
  if (!trial_is_iterate_) calcResidual(h, it);
  return corrections;
}

bool BackwardEulerStepper::tryNewton(double h) {
  const int nu = state_.getNU();
  const int nz = state_.getNZ();
  const int num_disks = disk_block_ ? disk_block_->numDisks() : 0;
  if (disk_block_ && !disk_block_->beginStep(state_, h)) {
    noteInversion();
    return false;
  }
  // Explicit predictor from the accelerations at t_n (the disks keep their velocities).
  Iterate current, trial;
  current.u = rigid_frozen_ ? state_.getU() : state_.getU() + h * state_.getUDot();
  current.z = rigid_frozen_ ? state_.getZ() : state_.getZ() + h * state_.getZDot();
  if (disk_block_) current.v = disk_block_->getVelocities(state_);
  const bool new_matrix = !jacobian_valid_ || jacobian_h_ != h;
  calcResidual(h, &current, true, new_matrix);
  if (!std::isfinite(current.residual)) {
    noteInversion();
    return false;
  }
  bool fresh_jacobian = false;
  if (new_matrix) {
    if (!updateJacobian(h, &current, true)) return false;
    fresh_jacobian = true;
  }
  trial = current;
  Eigen::VectorXd du;
  std::vector<Eigen::VectorXd> dv;
  for (int iteration = 1; iteration <= settings_.max_iterations; ++iteration) {
    ++stats_.newton_iterations;
    if (!solveUpdate(current, &du, &dv)) return false;
    Eigen::VectorXd dz(nz);
    for (int i = 0; i < nz; ++i) dz[i] = -current.r_z[i] / z_diagonal_[i];
    const double max_du = du.lpNorm<Eigen::Infinity>();
    const double max_dz = nz > 0 ? dz.lpNorm<Eigen::Infinity>() : 0.0;
    double max_dx = 0;  // the disk nodes' position update h‖Δv‖∞ [m]
    for (int d = 0; d < num_disks; ++d) max_dx = std::max(max_dx, h * dv[d].lpNorm<Eigen::Infinity>());
    double max_force = 0;  // the disk nodes' residual force ‖r_v‖∞/h [N]
    for (int d = 0; d < num_disks; ++d) max_force = std::max(max_force, current.r_v[d].lpNorm<Eigen::Infinity>() / h);
    if (!std::isfinite(max_du) || !std::isfinite(max_dz) || !std::isfinite(max_dx)) return false;
    for (int i = 0; i < nu; ++i) trial.u[i] = current.u[i] + du[i];
    for (int i = 0; i < nz; ++i) trial.z[i] = current.z[i] + dz[i];
    for (int d = 0; d < num_disks; ++d) trial.v[d] = current.v[d] + dv[d];
    // Converged when the next update is below the tolerance: the current iterate, already
    // realized, is then within the tolerance of the solution and is accepted as it is.
    if (max_du <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial.u) &&
        max_dz <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial.z) &&
        (max_dx <= settings_.disk_position_tolerance_m || max_force <= settings_.disk_force_tolerance_n)) {
      if (!trial_is_iterate_) calcResidual(h, &current);
      return acceptTrial(iteration);
    }
    // Newton with a stale Jacobian (a contact made since it was formed) can run away: when the
    // residual does not fall, form the Jacobian afresh at the current iterate and redo the
    // update; with a fresh one, halve the u- and v-update until the residual falls (the
    // z-update is exact for activations and always taken whole). While z still moves, the
    // u-residual also answers to the z update (activations drive the muscles), which the
    // u-Jacobian leaves out: such steps are taken whole (block Gauss–Seidel; z settles in one or
    // two of them, its dynamics being independent of q and u).
    calcResidual(h, &trial);
    const bool z_settled =
        max_dz <= settings_.velocity_tolerance + settings_.relative_tolerance * maxAbs(trial.z);
    // (A stale matrix can still throw u and v far off, which shows as a residual grown tenfold:
    // that update goes through the refresh below instead.)
    if (!z_settled && std::isfinite(trial.residual) &&
        (fresh_jacobian || trial.residual < kRunawayRatio * current.residual)) {
      std::swap(current, trial);
      fresh_jacobian = false;
      continue;
    }
    // A stale matrix that only creeps (the residual falls by less than half) costs more
    // iterations than a new one: refresh it too.
    if (!(trial.residual < kSlowConvergenceRatio * current.residual) && !fresh_jacobian) {
      if (trial.residual < current.residual) {
        std::swap(current, trial);  // keep the progress; trial_ is realized at it
      } else {
        trial_is_iterate_ = false;  // trial_ holds the rejected iterate
      }
      if (!updateJacobian(h, &current, false)) return false;
      fresh_jacobian = true;
      continue;
    }
    for (int halving = 0; halving < 5 && !(trial.residual < current.residual); ++halving) {
      const double scale = std::ldexp(1.0, -(halving + 1));
      for (int i = 0; i < nu; ++i) trial.u[i] = current.u[i] + scale * du[i];
      for (int d = 0; d < num_disks; ++d) trial.v[d] = current.v[d] + scale * dv[d];
      calcResidual(h, &trial);
    }
    if (!std::isfinite(trial.residual)) {
      noteInversion();
      return false;
    }
    std::swap(current, trial);
    fresh_jacobian = false;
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
  // trial, whose q, u, z, t and disk nodes are all overwritten before use; its other discrete
  // variables are one step old, which only matters for hints such as a cable's continuation data.
  std::swap(state_, trial_);
  // Slow convergence means the Jacobian has gone stale: form a new one next step.
  if (iterations > 4) jacobian_valid_ = false;
  ++stats_.steps;
  BackwardEulerStepRecord record;
  record.time_s = state_.getTime();
  record.step_s = state_.getTime() - trial_.getTime();
  record.newton_iterations = iterations;
  if (disk_block_) {
    record.contact_nodes = disk_block_->getContactCount();
    stats_.contact_nodes += record.contact_nodes;
    stats_.max_contact_nodes = std::max(stats_.max_contact_nodes, record.contact_nodes);
    const internal::DiskBlockTimes& times = disk_block_->getTimes();
    stats_.assembly_s = times.assembly_s;
    stats_.contact_s = times.contact_s;
    stats_.factorization_s = times.factorization_s;
    stats_.solve_s = times.solve_s;
    stats_.contact_pairs_computed = times.contact_pairs_computed;
    stats_.contact_pairs_kept = times.contact_pairs_kept;
    stats_.contact_pairs_linearized = times.contact_pairs_linearized;
  }
  records_.push_back(record);
  return true;
}

void BackwardEulerStepper::advance(double h) {
  if (tryStep(h)) return;
  ++stats_.step_cuts;
  if (0.5 * h < settings_.min_step_s) {
    throw std::runtime_error("backward Euler failed at t = " + std::to_string(state_.getTime()) +
                             " s with a step of " + std::to_string(h) + " s, the smallest allowed: " +
                             last_failure_);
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
