#include "jawsim/fem_disk/solver/static_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/solver/linear_system.h"

namespace jawsim::fem {
namespace {

double calcPotential(const FemData& data, const Eigen::VectorXd& f_ext, const Eigen::VectorXd& x) {
  return data.strain_energy - f_ext.dot(x);
}

// The tangent predictor of a prescribed motion δ (FEBio's approach): from the current
// equilibrium, the free DOFs follow by one linear solve K_ff Δ_f = r_f − K_fc δ_c, so the
// first Newton iterate is consistent with the moved boundary instead of squeezing the motion
// into the elements next to it. Returns false (x unchanged) when the predicted state inverts an
// element or the predictor is not needed.
bool predictPrescribedMotion(const FemModel& model, const std::vector<char>& is_fixed,
                             const Eigen::VectorXd& prescribed_increment, const Eigen::VectorXd& f_ext,
                             FemData* data, SymmetricSolver* solver, Eigen::VectorXd* x) {
  if (prescribed_increment.lpNorm<Eigen::Infinity>() == 0) return false;
  calcFemState(model, *x, AssemblyOutput::kForceAndStiffness, data);
  if (data->first_invalid_element >= 0) return false;
  Eigen::VectorXd rhs = data->internal_force + f_ext;
  rhs -= data->stiffness.selfadjointView<Eigen::Upper>() * prescribed_increment;
  for (Eigen::Index i = 0; i < rhs.size(); ++i) if (is_fixed[i]) rhs[i] = 0;
  eliminateFixedDofs(is_fixed, &data->stiffness);
  Eigen::VectorXd free_increment;
  try {
    solver->solve(data->stiffness, rhs, &free_increment);
  } catch (const std::runtime_error&) {
    return false;
  }
  const Eigen::VectorXd predicted = *x + free_increment + prescribed_increment;
  calcFemState(model, predicted, AssemblyOutput::kEnergy, data);
  if (data->first_invalid_element >= 0) return false;
  *x = predicted;
  return true;
}

}  // namespace

NewtonReport solveStaticEquilibrium(const FemModel& model, const StaticLoad& load,
                                    const NewtonOptions& options, Eigen::VectorXd* x) {
  const int n = model.numDofs();
  JAWSIM_ASSERT(x->size() == n);
  JAWSIM_ASSERT(load.fixed_dofs.size() == load.fixed_positions_m.size());
  std::vector<char> is_fixed(n, 0);
  Eigen::VectorXd prescribed_increment = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < load.fixed_dofs.size(); ++k) {
    const int dof = load.fixed_dofs[k];
    JAWSIM_ASSERT(dof >= 0 && dof < n);
    is_fixed[dof] = 1;
    prescribed_increment[dof] = load.fixed_positions_m[k] - (*x)[dof];
  }
  const Eigen::VectorXd f_ext = load.external_force_n.size() == n ? load.external_force_n : Eigen::VectorXd::Zero(n);
  const auto freeResidual = [&](const FemData& data) {
    Eigen::VectorXd r = data.internal_force + f_ext;
    for (int i = 0; i < n; ++i) if (is_fixed[i]) r[i] = 0;
    return r;
  };
  const Eigen::Vector3d extent = model.getRestMesh().nodes.rowwise().maxCoeff() - model.getRestMesh().nodes.rowwise().minCoeff();
  const double model_size = extent.norm();

  NewtonReport report;
  FemData data(model);
  FemData trial(model);
  SymmetricSolver solver;
  Eigen::VectorXd dx;
  double force_scale = f_ext.norm();
  // FEBio convergence test state: ‖R_0‖², |u_0·R_0|, the last step and the step's increment U.
  double febio_r0_sq = 0;
  double febio_e0 = 0;
  double last_alpha = 0;
  Eigen::VectorXd last_dx;
  Eigen::VectorXd step_increment = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd x_start = *x;
  if (!predictPrescribedMotion(model, is_fixed, prescribed_increment, f_ext, &data, &solver, x)) {
    *x += prescribed_increment;  // no predictor (or it would invert an element): move the constrained DOFs alone
  }
  step_increment = *x - x_start;  // FEBio's U: the free DOFs' increment of this load step
  for (int i = 0; i < n; ++i) if (is_fixed[i]) step_increment[i] = 0;
  bool last_step_full = false;  // a line-search-cut step is no evidence of convergence
  for (int iteration = 0; iteration <= options.max_iterations; ++iteration) {
    calcFemState(model, *x, AssemblyOutput::kForceAndStiffness, &data);
    if (data.first_invalid_element >= 0) {
      report.failure = "element " + std::to_string(data.first_invalid_element) + " is inverted (J ≤ 0)";
      return report;
    }
    const Eigen::VectorXd r = freeResidual(data);
    report.residual_norm_n = r.norm();
    if (iteration == 0) force_scale = std::max(force_scale, report.residual_norm_n);
    double reaction = 0;
    for (int i = 0; i < n; ++i) if (is_fixed[i]) reaction += data.internal_force[i] * data.internal_force[i];
    force_scale = std::max(force_scale, std::sqrt(reaction));
    bool converged = false;
    if (options.test == ConvergenceTest::kJawsim) {
      const bool residual_small = report.residual_norm_n <= options.force_tolerance * force_scale ||
                                  report.residual_norm_n == 0;
      const bool step_small = iteration > 0 && last_step_full &&
                              report.step_norm_m <= options.displacement_tolerance * model_size;
      converged = residual_small || step_small;
    } else {
      const FebioTolerances& tol = options.febio;
      const double r_sq = r.squaredNorm();
      if (iteration == 0) febio_r0_sq = r_sq;
      if (r_sq < tol.min_residual) {
        converged = true;
      } else if (iteration > 0) {
        const double step_sq = report.step_norm_m * report.step_norm_m;
        const double energy = std::abs(last_alpha * last_dx.dot(r));
        const bool r_ok = !(tol.rtol > 0) || r_sq <= tol.rtol * febio_r0_sq;
        const bool d_ok = !(tol.dtol > 0) || step_sq <= tol.dtol * tol.dtol * step_increment.squaredNorm();
        const bool e_ok = !(tol.etol > 0) || energy <= tol.etol * febio_e0;
        converged = r_ok && d_ok && e_ok;
      }
    }
    if (converged) {
      report.converged = true;
      report.iterations = iteration;
      report.indefinite_fallbacks = solver.getIndefiniteFallbacks();
      return report;
    }
    if (iteration == options.max_iterations) break;

    eliminateFixedDofs(is_fixed, &data.stiffness);
    try {
      solver.solve(data.stiffness, r, &dx);
    } catch (const std::runtime_error& e) {
      report.failure = std::string("linear solve failed: ") + e.what();
      return report;
    }
    if (iteration == 0) febio_e0 = std::abs(dx.dot(r));
    // Backtracking on the potential Π (whose gradient is −r) where Δx descends, else on ‖r‖.
    const double pi0 = calcPotential(data, f_ext, *x);
    const double slope = -r.dot(dx);
    double alpha = 1;
    int halvings = 0;
    for (; halvings <= options.max_line_search_halvings; ++halvings, alpha *= 0.5) {
      const Eigen::VectorXd x_trial = *x + alpha * dx;
      calcFemState(model, x_trial, options.line_search ? AssemblyOutput::kForce : AssemblyOutput::kEnergy, &trial);
      if (trial.first_invalid_element >= 0) continue;  // never step into an inverted element
      if (!options.line_search) break;
      const bool descent_ok = slope < 0 && calcPotential(trial, f_ext, x_trial) <= pi0 + 1e-4 * alpha * slope;
      const bool residual_ok = freeResidual(trial).norm() < report.residual_norm_n;
      if (descent_ok || residual_ok) break;
    }
    if (halvings > options.max_line_search_halvings) {
      // No acceptable step: take the shortest one that keeps all elements valid, if any.
      alpha = std::ldexp(1.0, -options.max_line_search_halvings);
      calcFemState(model, *x + alpha * dx, AssemblyOutput::kEnergy, &trial);
      if (trial.first_invalid_element >= 0) {
        report.failure = "the Newton step inverts element " + std::to_string(trial.first_invalid_element) +
                         " at every line-search length";
        report.iterations = iteration + 1;
        return report;
      }
    }
    report.line_search_cuts += std::min(halvings, options.max_line_search_halvings);
    last_step_full = alpha == 1;
    *x += alpha * dx;
    report.step_norm_m = alpha * dx.norm();
    if (options.test == ConvergenceTest::kFebio) {
      step_increment += alpha * dx;
      last_alpha = alpha;
      last_dx = dx;
    }
    report.iterations = iteration + 1;
  }
  report.indefinite_fallbacks = solver.getIndefiniteFallbacks();
  report.failure = "no convergence in " + std::to_string(options.max_iterations) +
                   " iterations (residual " + std::to_string(report.residual_norm_n) + " N)";
  return report;
}

}  // namespace jawsim::fem
