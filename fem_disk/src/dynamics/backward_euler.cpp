#include "jawsim/fem_disk/dynamics/backward_euler.h"

#include <stdexcept>

#include "jawsim/fem_disk/assembly/corotated_stiffness.h"
#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/solver/linear_system.h"

namespace jawsim::fem {

struct BackwardEulerIntegrator::Impl {
  const FemModel& model;
  BackwardEulerOptions options;
  FemData data;
  SparseMatrix system;         // S = (1 + hα) M + (hβ + h²) K on the stiffness pattern
  std::vector<int> diagonal;   // value position of each diagonal entry
  Eigen::VectorXd lumped_mass; // per DOF [kg]
  SymmetricSolver solver;
  double model_size;           // bounding-box diagonal [m]
  SparseMatrix damping_stiffness;  // K at the step's predictor, for D = αM + βK

  Impl(const FemModel& m, BackwardEulerOptions o) : model(m), options(o), data(m), system(m.getStiffnessPattern()) {
    const Eigen::Matrix3Xd& X = m.getRestMesh().nodes;
    model_size = (X.rowwise().maxCoeff() - X.rowwise().minCoeff()).norm();
    const SparseMatrix& pattern = m.getStiffnessPattern();
    diagonal.resize(m.numDofs());
    for (int col = 0; col < m.numDofs(); ++col) {
      diagonal[col] = pattern.outerIndexPtr()[col + 1] - 1;  // rows sorted: the diagonal is last
      JAWSIM_ASSERT(pattern.innerIndexPtr()[diagonal[col]] == col);
    }
    lumped_mass.resize(m.numDofs());
    for (int node = 0; node < m.numNodes(); ++node) lumped_mass.segment<3>(3 * node).setConstant(m.getLumpedMass()[node]);
  }

  // y = M v with the chosen mass matrix.
  Eigen::VectorXd applyMass(const Eigen::VectorXd& v) const {
    if (options.mass == MassMatrixType::kLumped) return lumped_mass.cwiseProduct(v);
    return model.getConsistentMass().selfadjointView<Eigen::Upper>() * v;
  }
  void formSystem(double h) {
    const FemModelOptions& fo = model.getOptions();
    const double mass_factor = 1 + h * fo.rayleigh_mass_per_s;
    const Eigen::Index nnz = system.nonZeros();
    Eigen::Map<Eigen::VectorXd> S(system.valuePtr(), nnz);
    S = (h * h) * Eigen::Map<const Eigen::VectorXd>(data.stiffness.valuePtr(), nnz);
    if (fo.rayleigh_stiffness_s > 0) {
      S += (h * fo.rayleigh_stiffness_s) * Eigen::Map<const Eigen::VectorXd>(damping_stiffness.valuePtr(), nnz);
    }
    if (options.mass == MassMatrixType::kLumped) {
      for (int dof = 0; dof < model.numDofs(); ++dof) S[diagonal[dof]] += mass_factor * lumped_mass[dof];
    } else {
      S += mass_factor * Eigen::Map<const Eigen::VectorXd>(model.getConsistentMass().valuePtr(), nnz);
    }
  }
};

namespace {
StepReport inversionReport(int element, const char* when) {
  StepReport report;
  report.ok = false;
  report.first_invalid_element = element;
  report.failure = "element " + std::to_string(element) + " inverted (J ≤ 0) " + when;
  return report;
}
}  // namespace

BackwardEulerIntegrator::BackwardEulerIntegrator(const FemModel& model, BackwardEulerOptions options)
    : impl_(std::make_unique<Impl>(model, options)) {}
BackwardEulerIntegrator::~BackwardEulerIntegrator() = default;

double BackwardEulerIntegrator::calcKineticEnergy(const Eigen::VectorXd& v) const {
  return 0.5 * v.dot(impl_->applyMass(v));
}

Eigen::VectorXd BackwardEulerIntegrator::calcInertiaForce(const Eigen::VectorXd& a) const {
  return impl_->applyMass(a);
}

Eigen::VectorXd BackwardEulerIntegrator::calcDampingForce(const Eigen::VectorXd& v) const {
  const FemModelOptions& options = impl_->model.getOptions();
  Eigen::VectorXd force = options.rayleigh_mass_per_s * impl_->applyMass(v);
  if (options.rayleigh_stiffness_s > 0) {
    JAWSIM_ASSERT(impl_->damping_stiffness.nonZeros() > 0);  // set by the first step
    const Eigen::VectorXd stiffness_times_v = impl_->damping_stiffness.selfadjointView<Eigen::Upper>() * v;
    force += options.rayleigh_stiffness_s * stiffness_times_v;
  }
  return force;
}

StepReport BackwardEulerIntegrator::step(double h, const std::vector<int>& fixed_dofs,
                                         const std::vector<double>& fixed_velocities,
                                         const Eigen::VectorXd& external_force, FemBodyState* state) {
  Impl& s = *impl_;
  const FemModel& model = s.model;
  const int n = model.numDofs();
  JAWSIM_ASSERT(h > 0 && state->x.size() == n && state->v.size() == n);
  JAWSIM_ASSERT(fixed_dofs.size() == fixed_velocities.size());
  std::vector<char> is_fixed(n, 0);
  Eigen::VectorXd v_new = state->v;
  for (size_t k = 0; k < fixed_dofs.size(); ++k) {
    is_fixed[fixed_dofs[k]] = 1;
    v_new[fixed_dofs[k]] = fixed_velocities[k];
  }
  const bool has_force = external_force.size() == n;
  const Eigen::VectorXd M_v = s.applyMass(state->v);
  const double alpha = model.getOptions().rayleigh_mass_per_s;
  const double beta = model.getOptions().rayleigh_stiffness_s;
  const int max_iterations = s.options.mode == BackwardEulerMode::kLinearized ? 1 : s.options.max_newton_iterations;

  StepReport report;
  Eigen::VectorXd dv;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const Eigen::VectorXd x_new = state->x + h * v_new;
    calcFemState(model, x_new, AssemblyOutput::kForceAndStiffness, &s.data);
    if (s.data.first_invalid_element >= 0) return inversionReport(s.data.first_invalid_element, "during the Newton iterations");
    // R(v⁺) = M(v⁺ − v) − h [f_ext + f_int(x + h v⁺) − (αM + βK) v⁺];  ∂R/∂v⁺ ≈ S.
    const Eigen::VectorXd M_vnew = s.applyMass(v_new);
    Eigen::VectorXd residual = M_vnew - M_v - h * s.data.internal_force + h * alpha * M_vnew;
    // Stiffness-proportional damping uses the tangent of the step's first iterate (the
    // predictor x + h v), held for the whole step: the damping force is then linear in v⁺
    // and the Newton matrix below is its exact Jacobian.
    if (beta > 0) {
      if (iteration == 0 && model.getOptions().stiffness_damping == StiffnessDamping::kTangent) {
        s.damping_stiffness = s.data.stiffness;
      } else if (iteration == 0) {
        const int inverted = calcCorotatedLinearStiffness(model, state->x + h * state->v, &s.damping_stiffness);
        if (inverted >= 0) return inversionReport(inverted, "at the step's predictor");
      }
      const Eigen::VectorXd damping_force = s.damping_stiffness.selfadjointView<Eigen::Upper>() * v_new;
      residual += (h * beta) * damping_force;
    }
    if (has_force) residual -= h * external_force;
    for (int i = 0; i < n; ++i) if (is_fixed[i]) residual[i] = 0;
    s.formSystem(h);
    eliminateFixedDofs(is_fixed, &s.system);
    try {
      s.solver.solve(s.system, -residual, &dv);
    } catch (const std::runtime_error& e) {
      report.ok = false;
      report.failure = std::string("linear solve failed: ") + e.what();
      return report;
    }
    v_new += dv;
    report.newton_iterations = iteration + 1;
    // Converged when the correction is small relative to the velocity, or when the position
    // change it would make (h·Δv) is below round-off of the body's size (a body at rest).
    const double speed = std::max(v_new.norm(), state->v.norm());
    const bool relative_small = speed > 0 && dv.norm() <= s.options.velocity_tolerance * speed;
    if (relative_small || h * dv.norm() <= 1e-14 * s.model_size) break;
    if (iteration + 1 == max_iterations && s.options.mode == BackwardEulerMode::kFullNewton) {
      report.ok = false;
      report.failure = "backward Euler Newton did not converge in " + std::to_string(max_iterations) + " iterations";
      return report;
    }
  }
  const Eigen::VectorXd x_new = state->x + h * v_new;
  calcFemState(model, x_new, AssemblyOutput::kEnergy, &s.data);
  if (s.data.first_invalid_element >= 0) return inversionReport(s.data.first_invalid_element, "at the end of the step");
  state->x = x_new;
  state->v = v_new;
  return report;
}

}  // namespace jawsim::fem
