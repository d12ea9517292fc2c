#include "jawsim/fem_disk/coupling/bordered_solver.h"

#include <stdexcept>
#include <string>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

void BorderedSolver::analyzePattern(const SparseMatrix& A_upper) {
  cholmod_.analyzePattern(A_upper);
  factorized_ = bordered_ = false;
}

bool BorderedSolver::factorize(const SparseMatrix& A_upper) {
  if (!cholmod_.isAnalyzed()) cholmod_.analyzePattern(A_upper);
  bordered_ = false;
  factorized_ = cholmod_.factorize(A_upper);
  n_ = A_upper.rows();
  return factorized_;
}

void BorderedSolver::setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& E,
                               const Eigen::Ref<const Eigen::MatrixXd>& C) {
  JAWSIM_ASSERT(factorized_);
  const Eigen::Index m = C.rows();
  JAWSIM_ASSERT(C.cols() == m && B.rows() == n_ && B.cols() == m && E.rows() == m && E.cols() == n_);
  C_size_ = m;
  Z_.resize(n_, m);
  Eigen::VectorXd column, solution;
  for (Eigen::Index j = 0; j < m; ++j) {
    column = B.col(j);
    cholmod_.solve(column, &solution);
    Z_.col(j) = solution;
  }
  E_ = E;
  // Column by column (matrix-vector products): Eigen would run this thin GEMM on its OpenMP
  // team, which on 2 busy cores made m = 12 take 17× as long as m = 6 (measured).
  Eigen::MatrixXd EZ(m, m);
  for (Eigen::Index j = 0; j < m; ++j) EZ.col(j).noalias() = E_ * Z_.col(j);
  S_ = C - EZ;
  rcond_ = 1;
  if (m > 0) {
    lu_.compute(S_);
    rcond_ = lu_.rcond();
    // S is a difference: judge its smallest singular value (≈ rcond ‖S‖₁) against the size of the
    // terms it came from, since cancellation to round-off leaves a "well-conditioned" noise matrix.
    const double terms = C.lpNorm<1>() + EZ.lpNorm<1>();
    const double smallest = rcond_ * S_.lpNorm<1>();
    if (!(smallest > kSingularTolerance * terms)) {
      bordered_ = false;
      throw std::runtime_error("bordered solve: the Schur complement S = C - E A^-1 B is singular (smallest singular "
                               "value ~" + std::to_string(smallest) + " against terms of size " + std::to_string(terms) +
                               "): the coupled system has no unique solution");
    }
  }
  bordered_ = true;
}

void BorderedSolver::setBorder(const Eigen::SparseMatrix<double>& B, const Eigen::SparseMatrix<double>& E,
                               const Eigen::Ref<const Eigen::MatrixXd>& C) {
  setBorder(Eigen::MatrixXd(B), Eigen::MatrixXd(E), C);
}

void BorderedSolver::solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd* x, Eigen::VectorXd* y) {
  JAWSIM_ASSERT(factorized_ && bordered_);
  JAWSIM_ASSERT(f.size() == n_ && g.size() == C_size_);
  Eigen::VectorXd x0;
  cholmod_.solve(f, &x0);
  if (C_size_ == 0) {
    *x = std::move(x0);
    y->resize(0);
    return;
  }
  *y = lu_.solve(g - E_ * x0);
  *x = x0 - Z_ * *y;
}

}  // namespace jawsim::fem
