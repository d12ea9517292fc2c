#include "jawsim/fem_disk/coupling/bordered_solver.h"

#include <stdexcept>
#include <string>

#include "jawsim/fem_disk/core/block_threads.h"
#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

BorderedSolver::BorderedSolver(int num_blocks) : blocks_(static_cast<size_t>(num_blocks)) {
  JAWSIM_ASSERT(num_blocks >= 1);
}

void BorderedSolver::analyzePattern(const SparseMatrix& A_upper, int block) {
  blocks_[block].cholmod->analyzePattern(A_upper);
  blocks_[block].factorized = bordered_ = false;
}

bool BorderedSolver::factorize(const SparseMatrix& A_upper, int block) {
  bordered_ = false;
  return factorizeBlock(A_upper, block);
}

bool BorderedSolver::factorizeBlock(const SparseMatrix& A_upper, int block) {
  Block& b = blocks_[block];
  if (!b.cholmod->isAnalyzed()) b.cholmod->analyzePattern(A_upper);
  b.factorized = b.cholmod->factorize(A_upper);
  b.n = A_upper.rows();
  return b.factorized;
}

bool BorderedSolver::factorizeBlocks(const std::vector<const SparseMatrix*>& A_upper) {
  JAWSIM_ASSERT(A_upper.size() == blocks_.size());
  const int n = numBlocks();
  int failures = 0;
  bordered_ = false;
  const int threads = calcBlockThreads(n);
#pragma omp parallel for num_threads(threads) schedule(static, 1) reduction(+ : failures) if (threads > 1)
  for (int i = 0; i < n; ++i) failures += factorizeBlock(*A_upper[static_cast<size_t>(i)], i) ? 0 : 1;
  return failures == 0;
}

void BorderedSolver::setBorders(const std::vector<Eigen::MatrixXd>& B, const std::vector<Eigen::MatrixXd>& E,
                                const Eigen::Ref<const Eigen::MatrixXd>& C) {
  const Eigen::Index m = C.rows();
  JAWSIM_ASSERT(C.cols() == m && B.size() == blocks_.size() && E.size() == blocks_.size());
  C_size_ = m;
  Eigen::MatrixXd EZ = Eigen::MatrixXd::Zero(m, m);
  const int num_blocks = numBlocks();
  const int threads = calcBlockThreads(num_blocks);
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (int i = 0; i < num_blocks; ++i) {
    Block& b = blocks_[static_cast<size_t>(i)];
    JAWSIM_ASSERT(b.factorized && B[i].rows() == b.n && B[i].cols() == m && E[i].rows() == m && E[i].cols() == b.n);
    b.cholmod->solve(B[i], &b.Z);  // all m columns in one pass through the factor
    b.E = E[i];
  }
  for (size_t i = 0; i < blocks_.size(); ++i) {
    const Block& b = blocks_[i];
    // Column by column (matrix-vector products): Eigen would run this thin GEMM on its OpenMP
    // team, which on 2 busy cores made m = 12 take 17× as long as m = 6 (measured).
    for (Eigen::Index j = 0; j < m; ++j) EZ.col(j).noalias() += b.E * b.Z.col(j);
  }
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

void BorderedSolver::setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& E,
                               const Eigen::Ref<const Eigen::MatrixXd>& C) {
  JAWSIM_ASSERT(blocks_.size() == 1);
  setBorders({Eigen::MatrixXd(B)}, {Eigen::MatrixXd(E)}, C);
}

void BorderedSolver::setBorder(const Eigen::SparseMatrix<double>& B, const Eigen::SparseMatrix<double>& E,
                               const Eigen::Ref<const Eigen::MatrixXd>& C) {
  setBorder(Eigen::MatrixXd(B), Eigen::MatrixXd(E), C);
}

void BorderedSolver::solve(const std::vector<Eigen::VectorXd>& f, const Eigen::VectorXd& g,
                           std::vector<Eigen::VectorXd>* x, Eigen::VectorXd* y, bool single_precision_blocks) {
  JAWSIM_ASSERT(bordered_ && f.size() == blocks_.size() && g.size() == C_size_);
  x->resize(blocks_.size());
  const int num_blocks = numBlocks();
  const int threads = calcBlockThreads(num_blocks);
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (int i = 0; i < num_blocks; ++i) {
    JAWSIM_ASSERT(f[i].size() == blocks_[i].n);
    if (single_precision_blocks) {
      blocks_[i].cholmod->solveSinglePrecision(f[i], &(*x)[i]);
    } else {
      blocks_[i].cholmod->solve(f[i], &(*x)[i]);
    }
  }
  Eigen::VectorXd reduced = g;
  if (C_size_ > 0) {
    for (size_t i = 0; i < blocks_.size(); ++i) reduced.noalias() -= blocks_[i].E * (*x)[i];
  }
  if (C_size_ == 0) {
    y->resize(0);
    return;
  }
  *y = lu_.solve(reduced);
  for (size_t i = 0; i < blocks_.size(); ++i) (*x)[i].noalias() -= blocks_[i].Z * *y;
}

void BorderedSolver::solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd* x, Eigen::VectorXd* y) {
  JAWSIM_ASSERT(blocks_.size() == 1);
  std::vector<Eigen::VectorXd> xs;
  solve(std::vector<Eigen::VectorXd>{f}, g, &xs, y);
  *x = std::move(xs[0]);
}

}  // namespace jawsim::fem
