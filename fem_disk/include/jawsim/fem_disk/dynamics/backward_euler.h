#pragma once
/// @file
/// Implicit (backward) Euler for M v̇ + D v + f_int(x) = f_ext, ẋ = v, on one FemModel:
///   M (v⁺ − v) = h [f_ext − f_int(x + h v⁺) − D v⁺],   x⁺ = x + h v⁺.
/// "Linearised" takes one Newton step from v⁺ = v (ArtiSynth's ConstrainedBackwardEuler); "full"
/// iterates to convergence. The matrix is M + h D + h² K. Rayleigh damping D = αM + βK uses
/// the stiffness at the step's first iterate (x + h v), held over the step, so that the
/// damping force is linear in v⁺ and full Newton converges quadratically.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"

namespace jawsim::fem {

enum class MassMatrixType { kLumped, kConsistent };
enum class BackwardEulerMode { kLinearized, kFullNewton };

struct BackwardEulerOptions {
  MassMatrixType mass = MassMatrixType::kLumped;
  BackwardEulerMode mode = BackwardEulerMode::kLinearized;
  int max_newton_iterations = 20;
  /// Full Newton stops when ‖Δv‖ ≤ tol·max(‖v⁺‖, ‖v‖), or when h‖Δv‖ is below 1e-14 of the
  /// body's size (the correction no longer moves any node measurably).
  double velocity_tolerance = 1e-10;
};

/// State of one FEM body: positions and velocities, node-major (3n + i) [m, m/s].
struct FemBodyState {
  Eigen::VectorXd x;
  Eigen::VectorXd v;
};

struct StepReport {
  bool ok = true;
  int newton_iterations = 0;
  int first_invalid_element = -1;  ///< an element inverted at the end of the step (ok = false)
  std::string failure;
};

/// Steps an FEM body by h [s]. `fixed_dofs` have prescribed velocities `fixed_velocities`
/// over the step [m/s]. `external_force` [3N, N] may be empty. Keeps its matrices and
/// factorisation between steps.
class BackwardEulerIntegrator {
 public:
  BackwardEulerIntegrator(const FemModel& model, BackwardEulerOptions options);
  ~BackwardEulerIntegrator();

  StepReport step(double h, const std::vector<int>& fixed_dofs,
                  const std::vector<double>& fixed_velocities,
                  const Eigen::VectorXd& external_force, FemBodyState* state);

  /// Kinetic energy ½ vᵀ M v [J] with this integrator's mass matrix.
  double calcKineticEnergy(const Eigen::VectorXd& v) const;
  /// M a with this integrator's mass matrix [N] for a [3N, m/s²].
  Eigen::VectorXd calcInertiaForce(const Eigen::VectorXd& a) const;
  /// The damping force D v = (αM + βK) v [N] of the last step, with the stiffness that step
  /// held (see the file comment); zero β needs no step.
  Eigen::VectorXd calcDampingForce(const Eigen::VectorXd& v) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jawsim::fem
