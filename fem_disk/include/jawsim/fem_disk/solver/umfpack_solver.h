#pragma once
/// @file
/// UMFPACK sparse LU for general (unsymmetric or indefinite) systems: symbolic analysis once
/// per pattern, numeric factorisation as values change.

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace jawsim::fem {

/// Full (both triangles) compressed-column matrix.
using GeneralSparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

class UmfpackSolver {
 public:
  UmfpackSolver() = default;
  ~UmfpackSolver();
  UmfpackSolver(const UmfpackSolver&) = delete;
  UmfpackSolver& operator=(const UmfpackSolver&) = delete;

  /// Symbolic analysis (column ordering) of a square, compressed matrix with sorted row
  /// indices. Throws std::runtime_error if UMFPACK rejects it.
  void analyzePattern(const GeneralSparseMatrix& A);
  /// Numeric LU of A on the analysed pattern. Returns false if A is numerically singular.
  /// A must stay alive and unchanged until the last `solve`.
  bool factorize(const GeneralSparseMatrix& A);
  /// x = A⁻¹ b with the last successful factorisation. Throws std::runtime_error on failure.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) const;

 private:
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  const GeneralSparseMatrix* factored_ = nullptr;
  Eigen::Index rows_ = 0;
};

}  // namespace jawsim::fem
