#pragma once
/// @file
/// CHOLMOD sparse Cholesky for symmetric positive definite FEM systems: the symbolic analysis
/// (fill-reducing ordering, supernodal structure) is done once per sparsity pattern and the
/// numeric factorisation is redone in place as values change.

#include <memory>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"

namespace jawsim::fem {

class CholmodSolver {
 public:
  CholmodSolver();
  ~CholmodSolver();
  CholmodSolver(const CholmodSolver&) = delete;
  CholmodSolver& operator=(const CholmodSolver&) = delete;

  /// Symbolic analysis of an upper-triangular pattern. Must precede `factorize`; call again
  /// only if the pattern changes.
  void analyzePattern(const SparseMatrix& upper);
  /// Numeric factorisation A = L Lᵀ with the analysed pattern. Returns false if A is not
  /// positive definite (then `getFailedColumn()` names the column where it broke down).
  bool factorize(const SparseMatrix& upper);
  /// x = A⁻¹ b with the last successful factorisation (a precondition, checked).
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd* x);
  /// X = A⁻¹ B for every column of B at once: one pass through the factor (the supernodal solve
  /// then runs on BLAS-3 blocks), cheaper than a solve per column.
  void solve(const Eigen::MatrixXd& B, Eigen::MatrixXd* X);

  /// x ≈ A⁻¹ b through a single-precision copy of the last factorisation's L (made on the first
  /// call after each `factorize`): the solve streams half the bytes, and its relative error is
  /// about 1e-7 · cond(A) instead of 1e-16 · cond(A). Meant for preconditioning (it is a fixed
  /// linear map up to that rounding). A simplicial factor (small matrices) is solved exactly.
  void solveSinglePrecision(const Eigen::VectorXd& b, Eigen::VectorXd* x);

  /// Whether `analyzePattern` has run.
  bool isAnalyzed() const;
  /// The 0-based column at which the last `factorize` found A not positive definite; −1 after
  /// a successful factorisation.
  int getFailedColumn() const;
  /// Non-zeros of L (the fill-in: memory and solve cost grow with it).
  long getFactorNonZeros() const;
  /// Whether CHOLMOD chose its supernodal method (BLAS-3 dense blocks; GPL module).
  bool isSupernodal() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jawsim::fem
