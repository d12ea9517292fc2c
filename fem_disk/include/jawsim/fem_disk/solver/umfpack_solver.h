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

  void analyzePattern(const GeneralSparseMatrix& A);
  /// Returns false if A is numerically singular.
  bool factorize(const GeneralSparseMatrix& A);
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) const;

 private:
  void* symbolic_ = nullptr;
  void* numeric_ = nullptr;
  const GeneralSparseMatrix* factored_ = nullptr;
  Eigen::Index rows_ = 0;
};

}  // namespace jawsim::fem
