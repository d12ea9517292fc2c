#pragma once
/// @file
/// Quasi-static equilibrium of an FemModel: find x with f_int(x) + f_ext = 0 under Dirichlet
/// constraints, by Newton's method with a backtracking line search on the total potential
/// Π(x) = W(x) − f_extᵀ(x − X) (hyperelastic, dead loads), in load steps.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"

namespace jawsim::fem {

/// Boundary conditions at one instant: prescribed DOFs (position values [m]) and nodal forces.
struct StaticLoad {
  std::vector<int> fixed_dofs;           ///< DOF indices 3n + i
  std::vector<double> fixed_positions_m; ///< target position of each fixed DOF [m]
  Eigen::VectorXd external_force_n;      ///< [3N] dead nodal forces [N] (empty: none)
};

/// Which test ends the Newton iterations.
enum class ConvergenceTest {
  /// jawsim's own: converged when EITHER ‖r_free‖ ≤ force_tolerance·(force scale) OR the
  /// last full (uncut) Newton step had ‖Δx‖ ≤ displacement_tolerance·(model size); see
  /// NewtonOptions.
  kJawsim,
  /// FEBio's (FESolidSolver2 / FENewtonSolver), checked after every iteration k ≥ 1 with the
  /// line-search factor s, the free-DOF residual R, the Newton step u and the total free
  /// displacement increment U of this load step; converged when ALL enabled tests pass:
  ///   rtol > 0:  ‖R_k‖² ≤ rtol·‖R_0‖²             (rtol compares squared norms, as FEBio)
  ///   dtol > 0:  s²‖u_k‖² ≤ dtol²·‖U_k‖²
  ///   etol > 0:  s|u_k·R_k| ≤ etol·|u_0·R_0|
  /// or when ‖R_k‖² < min_residual (FEBio's min_residual, also tested before iteration 1).
  kFebio,
};

/// FEBio's solver tolerances (its defaults), used when NewtonOptions::test is kFebio.
struct FebioTolerances {
  double dtol = 0.001;          ///< displacement tolerance (0: test off)
  double etol = 0.01;           ///< energy tolerance (0: test off)
  double rtol = 0;              ///< residual tolerance (0: test off, FEBio's default)
  double min_residual = 1e-20;  ///< squared-residual floor that counts as converged
};

struct NewtonOptions {
  int max_iterations = 30;
  /// kJawsim: converged when ‖r_free‖ ≤ force_tolerance·(force scale), the scale being the
  /// largest of ‖f_ext‖, the first iteration's ‖r_free‖ and the reaction ‖f_int‖ on the fixed
  /// DOFs seen so far; or when a full Newton step has ‖Δx‖ ≤ displacement_tolerance·(the
  /// mesh's bounding-box diagonal). Both relative.
  double force_tolerance = 1e-8;
  double displacement_tolerance = 1e-10;
  bool line_search = true;
  int max_line_search_halvings = 12;
  ConvergenceTest test = ConvergenceTest::kJawsim;
  FebioTolerances febio;  ///< used only when test == kFebio
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual_norm_n = 0;    ///< final ‖r_free‖ [N]
  double step_norm_m = 0;        ///< last ‖Δx‖ [m]
  int line_search_cuts = 0;
  int indefinite_fallbacks = 0;  ///< solves that used LU because K was not positive definite
  std::string failure;           ///< why it did not converge (empty when converged)
};

/// Newton solve from the initial guess in `x` (3N, m). A prescribed motion of the fixed DOFs
/// is applied through the tangent predictor first (the free DOFs follow by one linear solve
/// from the current state), falling back to moving the fixed DOFs alone if that would invert
/// an element. `x` holds the result. Never throws for non-convergence: see the report.
NewtonReport solveStaticEquilibrium(const FemModel& model, const StaticLoad& load,
                                    const NewtonOptions& options, Eigen::VectorXd* x);

}  // namespace jawsim::fem
