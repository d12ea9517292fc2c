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
  S_ = C - E_ * Z_;
  rcond_ = 1;
  if (m > 0) {
    lu_.compute(S_);
    rcond_ = lu_.rcond();
    if (!(rcond_ >= 1e-14)) {
      bordered_ = false;
      throw std::runtime_error("bordered solve: the Schur complement C - E A^-1 B is singular (reciprocal condition " +
                               std::to_string(rcond_) + "): the coupled system has no unique solution");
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
