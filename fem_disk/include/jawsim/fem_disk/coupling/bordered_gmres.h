#pragma once
/// @file
/// Solves the bordered system of the coupled implicit step (bordered_solver.h)
///
///   K [x; y] = [f; g],   K = [ A_1 … B_1 ; ⋱ ⋮ ; E_1 … C ]   (A_i sparse SPD, upper storage)
///
/// by GMRES (Saad & Schultz 1986) preconditioned on the left with a BorderedSolver factorised at
/// an earlier matrix K̂: it minimises ‖K̂⁻¹(b − K z)‖ over the Krylov space of K̂⁻¹K. Between two
/// steps of the jaw the disks' matrix changes little (it is dominated by the damping stiffness
/// hβK_c, which only turns with the elements), so K̂⁻¹K ≈ I and a few iterations — each one
/// product with K and one preconditioner solve — replace a numeric factorisation and its border.
/// The measure of convergence, the preconditioned residual, is the error's estimate K̂⁻¹K δ ≈ δ.

#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"
#include "jawsim/fem_disk/coupling/bordered_solver.h"

namespace jawsim::fem {

/// The bordered matrix K, by reference (nothing is copied; it must outlive the solve).
struct BorderedMatrix {
  std::vector<const SparseMatrix*> A_upper;  ///< [blocks] n_i × n_i, upper triangle
  std::vector<const Eigen::MatrixXd*> B;     ///< [blocks] n_i × m
  std::vector<const Eigen::MatrixXd*> E;     ///< [blocks] m × n_i
  const Eigen::MatrixXd* C = nullptr;        ///< m × m
};

struct BorderedGmresOptions {
  /// Converged when ‖K̂⁻¹(b − K z)‖₂ ≤ relative_tolerance · ‖K̂⁻¹ b‖₂.
  double relative_tolerance = 1e-10;
  /// Iterations (each one K product and one K̂⁻¹ solve) before giving up (no restart).
  int max_iterations = 20;
  /// Apply K̂⁻¹ with single-precision copies of the blocks' factors (half the memory traffic of
  /// the triangular solves; K̂⁻¹ then carries a relative rounding of ~1e-7·cond(Â), which GMRES
  /// absorbs like any other preconditioner error). Products with K and the Krylov basis stay double.
  bool single_precision_preconditioner = false;
};

struct BorderedGmresReport {
  bool converged = false;
  int iterations = 0;              ///< Krylov iterations taken (0: b = 0)
  double relative_residual = 0;    ///< the last ‖K̂⁻¹(b − K z)‖₂ / ‖K̂⁻¹ b‖₂
};

/// z = [K v] for a stacked v = [x_1; …; x_k; y] (blocks in order, then the border; v and z of
/// length Σ n_i + m); the blocks' products run on up to two threads (calcBlockThreads).
void multiplyBordered(const BorderedMatrix& K, const Eigen::VectorXd& v, Eigen::VectorXd* z);

/// Solves K (x, y) = (f, g) by left-preconditioned GMRES with `preconditioner`'s factors and
/// border (set, same block sizes as K). x and y hold the last iterate also when it did not
/// converge (report.converged false); the caller then refactorises.
BorderedGmresReport solveBorderedByGmres(const BorderedMatrix& K, BorderedSolver& preconditioner,
                                         const std::vector<Eigen::VectorXd>& f, const Eigen::VectorXd& g,
                                         std::vector<Eigen::VectorXd>* x, Eigen::VectorXd* y,
                                         const BorderedGmresOptions& options = {});

}  // namespace jawsim::fem
