#pragma once
/// @file
/// The linear solve used by Newton and backward Euler: CHOLMOD on the symmetric matrix, and
/// UMFPACK on its full form when the matrix is not positive definite (e.g. past a buckling
/// point in a static solve). Dirichlet degrees of freedom are eliminated symmetrically.

#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/solver/cholmod_solver.h"
#include "jawsim/fem_disk/solver/umfpack_solver.h"

namespace jawsim::fem {

/// Replaces the rows and columns of `fixed` DOFs of an upper-triangular matrix by the identity
/// (in place, pattern unchanged). `is_fixed` has one entry per row.
void eliminateFixedDofs(const std::vector<char>& is_fixed, SparseMatrix* upper);

class SymmetricSolver {
 public:
  /// Solves A x = b for an upper-triangular symmetric A (pattern analysed on first use).
  /// Throws std::runtime_error if A is singular.
  void solve(const SparseMatrix& upper, const Eigen::VectorXd& b, Eigen::VectorXd* x);
  /// How many solves fell back to LU because A was not positive definite.
  int getIndefiniteFallbacks() const { return fallbacks_; }

 private:
  CholmodSolver cholmod_;
  int fallbacks_ = 0;
};

}  // namespace jawsim::fem
