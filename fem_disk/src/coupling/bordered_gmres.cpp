#include "jawsim/fem_disk/coupling/bordered_gmres.h"

#include <cmath>

#include <Eigen/Dense>

#include "jawsim/fem_disk/core/block_threads.h"
#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {
namespace {

/// Offsets of the blocks in the stacked vector: [blocks + 1], the last one the border's.
std::vector<Eigen::Index> blockOffsets(const BorderedMatrix& K) {
  std::vector<Eigen::Index> offsets{0};
  for (const SparseMatrix* A : K.A_upper) offsets.push_back(offsets.back() + A->rows());
  return offsets;
}

void checkShapes(const BorderedMatrix& K) {
  JAWSIM_ASSERT(K.C != nullptr && K.C->rows() == K.C->cols());
  JAWSIM_ASSERT(K.B.size() == K.A_upper.size() && K.E.size() == K.A_upper.size());
  const Eigen::Index m = K.C->rows();
  for (size_t i = 0; i < K.A_upper.size(); ++i) {
    const Eigen::Index n = K.A_upper[i]->rows();
    JAWSIM_ASSERT(K.B[i]->rows() == n && K.B[i]->cols() == m && K.E[i]->rows() == m && K.E[i]->cols() == n);
  }
}

/// z = K̂⁻¹ v through the preconditioner's bordered solve.
void applyPreconditioner(BorderedSolver& preconditioner, const std::vector<Eigen::Index>& offsets,
                         const Eigen::VectorXd& v, Eigen::VectorXd* z, bool single_precision) {
  const size_t blocks = offsets.size() - 1;
  std::vector<Eigen::VectorXd> f(blocks), x;
  for (size_t i = 0; i < blocks; ++i) f[i] = v.segment(offsets[i], offsets[i + 1] - offsets[i]);
  const Eigen::VectorXd g = v.tail(v.size() - offsets.back());
  Eigen::VectorXd y;
  preconditioner.solve(f, g, &x, &y, single_precision);
  z->resize(v.size());
  for (size_t i = 0; i < blocks; ++i) z->segment(offsets[i], offsets[i + 1] - offsets[i]) = x[i];
  z->tail(y.size()) = y;
}

}  // namespace

void multiplyBordered(const BorderedMatrix& K, const Eigen::VectorXd& v, Eigen::VectorXd* z) {
  checkShapes(K);
  const std::vector<Eigen::Index> offsets = blockOffsets(K);
  const Eigen::Index m = K.C->rows();
  JAWSIM_ASSERT(v.size() == offsets.back() + m);
  z->resize(v.size());
  const Eigen::VectorXd y = v.tail(m);
  const int blocks = static_cast<int>(K.A_upper.size());
  const int threads = calcBlockThreads(blocks);
#pragma omp parallel for num_threads(threads) schedule(static, 1) if (threads > 1)
  for (int i = 0; i < blocks; ++i) {
    const Eigen::Index n = offsets[i + 1] - offsets[i];
    auto z_i = z->segment(offsets[i], n);
    z_i.noalias() = K.A_upper[i]->selfadjointView<Eigen::Upper>() * v.segment(offsets[i], n);
    z_i.noalias() += *K.B[i] * y;
  }
  Eigen::VectorXd border = *K.C * y;
  for (int i = 0; i < blocks; ++i) border.noalias() += *K.E[i] * v.segment(offsets[i], offsets[i + 1] - offsets[i]);
  z->tail(m) = border;
}

BorderedGmresReport solveBorderedByGmres(const BorderedMatrix& K, BorderedSolver& preconditioner,
                                         const std::vector<Eigen::VectorXd>& f, const Eigen::VectorXd& g,
                                         std::vector<Eigen::VectorXd>* x, Eigen::VectorXd* y,
                                         const BorderedGmresOptions& options) {
  checkShapes(K);
  JAWSIM_ASSERT(options.max_iterations >= 1 && options.relative_tolerance > 0);
  JAWSIM_ASSERT(preconditioner.numBlocks() == static_cast<int>(K.A_upper.size()) && f.size() == K.A_upper.size());
  JAWSIM_ASSERT(preconditioner.numBorderDofs() == K.C->rows() && g.size() == K.C->rows());
  const std::vector<Eigen::Index> offsets = blockOffsets(K);
  Eigen::VectorXd b(offsets.back() + g.size());
  for (size_t i = 0; i < f.size(); ++i) {
    JAWSIM_ASSERT(f[i].size() == offsets[i + 1] - offsets[i] && preconditioner.numFemDofs(static_cast<int>(i)) == f[i].size());
    b.segment(offsets[i], f[i].size()) = f[i];
  }
  b.tail(g.size()) = g;

  BorderedGmresReport report;
  const int max_iterations = options.max_iterations;
  std::vector<Eigen::VectorXd> basis(1);  // V: orthonormal basis of the Krylov space of K̂⁻¹K
  applyPreconditioner(preconditioner, offsets, b, &basis[0], options.single_precision_preconditioner);
  const double initial = basis[0].norm();
  Eigen::VectorXd solution = Eigen::VectorXd::Zero(b.size());
  if (initial > 0 && std::isfinite(initial)) {
    basis[0] /= initial;
    Eigen::MatrixXd hessenberg = Eigen::MatrixXd::Zero(max_iterations + 1, max_iterations);
    Eigen::VectorXd cosines(max_iterations), sines(max_iterations);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(max_iterations + 1);  // β e₁, rotated
    rhs[0] = initial;
    Eigen::VectorXd product, w;
    int k = 0;
    while (k < max_iterations) {
      multiplyBordered(K, basis[k], &product);
      applyPreconditioner(preconditioner, offsets, product, &w, options.single_precision_preconditioner);
      // Modified Gram–Schmidt (twice would only matter past tens of iterations).
      for (int i = 0; i <= k; ++i) {
        hessenberg(i, k) = basis[i].dot(w);
        w.noalias() -= hessenberg(i, k) * basis[i];
      }
      hessenberg(k + 1, k) = w.norm();
      for (int i = 0; i < k; ++i) {  // the earlier Givens rotations, then a new one for row k + 1
        const double a = hessenberg(i, k), c = hessenberg(i + 1, k);
        hessenberg(i, k) = cosines[i] * a + sines[i] * c;
        hessenberg(i + 1, k) = -sines[i] * a + cosines[i] * c;
      }
      const double radius = std::hypot(hessenberg(k, k), hessenberg(k + 1, k));
      if (!(radius > 0) || !std::isfinite(radius)) break;  // K̂⁻¹K singular on the Krylov space
      cosines[k] = hessenberg(k, k) / radius;
      sines[k] = hessenberg(k + 1, k) / radius;
      const double subdiagonal = hessenberg(k + 1, k);
      hessenberg(k, k) = radius;
      hessenberg(k + 1, k) = 0;
      rhs[k + 1] = -sines[k] * rhs[k];
      rhs[k] *= cosines[k];
      ++k;
      report.relative_residual = std::abs(rhs[k]) / initial;
      if (report.relative_residual <= options.relative_tolerance) {
        report.converged = true;
        break;
      }
      if (!(subdiagonal > 0)) break;  // happy breakdown short of the tolerance: round-off level
      basis.push_back(w / subdiagonal);
    }
    report.iterations = k;
    if (k > 0) {
      const Eigen::VectorXd coefficients =
          hessenberg.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(rhs.head(k));
      for (int i = 0; i < k; ++i) solution.noalias() += coefficients[i] * basis[i];
    }
  } else {
    report.converged = initial == 0;
  }
  x->resize(f.size());
  for (size_t i = 0; i < f.size(); ++i) (*x)[i] = solution.segment(offsets[i], f[i].size());
  *y = solution.tail(g.size());
  return report;
}

}  // namespace jawsim::fem
