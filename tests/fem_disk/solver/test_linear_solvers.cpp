// CHOLMOD and UMFPACK wrappers against dense factorisations; pattern reuse across numeric
// refactorisations; detection of non-positive-definite matrices; the LU fallback.
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "jawsim/fem_disk/solver/cholmod_solver.h"
#include "jawsim/fem_disk/solver/linear_system.h"
#include "jawsim/fem_disk/solver/umfpack_solver.h"
#include "../../support/vector_block.h"

namespace jawsim::fem {
namespace {

// A 3-D grid Laplacian plus `shift`·I (SPD for shift > 0), in upper-triangular storage.
SparseMatrix gridMatrix(int n, double shift, double scale = 1.0) {
  const int size = n * n * n;
  std::vector<Eigen::Triplet<double>> entries;
  const auto index = [n](int i, int j, int k) { return (i * n + j) * n + k; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int r = index(i, j, k);
        entries.emplace_back(r, r, scale * (6 + shift));
        if (i + 1 < n) entries.emplace_back(r, index(i + 1, j, k), -scale);
        if (j + 1 < n) entries.emplace_back(r, index(i, j + 1, k), -scale);
        if (k + 1 < n) entries.emplace_back(r, index(i, j, k + 1), -scale);
      }
  SparseMatrix A(size, size);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

Eigen::VectorXd randomVector(Eigen::Index n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) v[i] = g(rng);
  return v;
}

TEST(CholmodSolver, SolvesAndRefactorisesWithTheSameAnalysis) {
  SparseMatrix A = gridMatrix(8, 0.5);
  const Eigen::VectorXd b = randomVector(A.rows(), 1);
  CholmodSolver solver;
  solver.analyzePattern(A);
  ASSERT_TRUE(solver.factorize(A));
  Eigen::VectorXd x;
  solver.solve(b, &x);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(SparseMatrix(A.selfadjointView<Eigen::Upper>()));
  EXPECT_LT((dense * x - b).norm(), 1e-12 * b.norm());
  EXPECT_GT(solver.getFactorNonZeros(), A.nonZeros());
  // New values, same pattern: refactorise without a new analysis.
  const SparseMatrix A2 = gridMatrix(8, 2.0, 3.0);
  ASSERT_TRUE(solver.factorize(A2));
  solver.solve(b, &x);
  const Eigen::VectorXd expected = Eigen::MatrixXd(SparseMatrix(A2.selfadjointView<Eigen::Upper>())).llt().solve(b);
  EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm());
}

TEST(CholmodSolver, SolvesManyColumnsAtOnceLikeOneByOne) {
  const SparseMatrix A = gridMatrix(8, 0.5);
  CholmodSolver solver;
  solver.analyzePattern(A);
  ASSERT_TRUE(solver.factorize(A));
  Eigen::MatrixXd B(A.rows(), 5);
  for (int j = 0; j < B.cols(); ++j) B.col(j) = randomVector(A.rows(), 10 + j);
  Eigen::MatrixXd X;
  solver.solve(B, &X);
  ASSERT_EQ(X.rows(), B.rows());
  ASSERT_EQ(X.cols(), B.cols());
  const Eigen::MatrixXd dense = Eigen::MatrixXd(SparseMatrix(A.selfadjointView<Eigen::Upper>()));
  EXPECT_LT((dense * X - B).norm(), 1e-12 * B.norm());
  // Interleaved with single solves (separate buffers), and again with fewer columns.
  Eigen::VectorXd x;
  solver.solve(Eigen::VectorXd(B.col(3)), &x);
  EXPECT_LT((x - X.col(3)).norm(), 1e-13 * x.norm());
  solver.solve(Eigen::MatrixXd(B.leftCols(2)), &X);
  EXPECT_LT((dense * X - B.leftCols(2)).norm(), 1e-12 * B.norm());
  solver.solve(Eigen::MatrixXd(A.rows(), 0), &X);
  EXPECT_EQ(X.cols(), 0);
}

TEST(CholmodSolver, SolvesInSinglePrecisionToFloatRounding) {
  const SparseMatrix A = test::expandToThreeDofs(gridMatrix(10, 0.5));
  CholmodSolver solver;
  solver.analyzePattern(A);
  ASSERT_TRUE(solver.factorize(A));
  ASSERT_TRUE(solver.isSupernodal());  // else the single-precision path is not exercised
  const Eigen::VectorXd b = randomVector(A.rows(), 3);
  Eigen::VectorXd exact, approximate;
  solver.solve(b, &exact);
  solver.solveSinglePrecision(b, &approximate);
  const double error = (approximate - exact).norm() / exact.norm();
  // Float rounding of L (2⁻²⁴ ≈ 6e-8) times a modest condition number; an indexing error in the
  // supernodal loops would be O(1), and a double-precision solve ~1e-15.
  EXPECT_LT(error, 1e-5);
  EXPECT_GT(error, 1e-12);
  // Refactorised with new values: the float copy follows the new factor.
  const SparseMatrix A2 = SparseMatrix(3.0 * A);
  ASSERT_TRUE(solver.factorize(A2));
  solver.solveSinglePrecision(b, &approximate);
  EXPECT_LT((3.0 * approximate - exact).norm(), 1e-5 * exact.norm());
  // In place (x the same vector as b).
  Eigen::VectorXd in_place = b;
  solver.solveSinglePrecision(in_place, &in_place);
  EXPECT_EQ(in_place, approximate);
}

TEST(CholmodSolver, SolvesASimplicialFactorExactlyWhenAskedForSinglePrecision) {
  const SparseMatrix A = gridMatrix(4, 0.5);
  CholmodSolver solver;
  solver.analyzePattern(A);
  ASSERT_TRUE(solver.factorize(A));
  ASSERT_FALSE(solver.isSupernodal());
  const Eigen::VectorXd b = randomVector(A.rows(), 4);
  Eigen::VectorXd exact, approximate;
  solver.solve(b, &exact);
  solver.solveSinglePrecision(b, &approximate);
  EXPECT_EQ(approximate, exact);
}

TEST(CholmodSolver, ReportsANonPositiveDefiniteMatrix) {
  const SparseMatrix A = gridMatrix(5, -2.7);  // spectrum spans zero: indefinite
  CholmodSolver solver;
  solver.analyzePattern(A);
  EXPECT_FALSE(solver.factorize(A));
  EXPECT_GE(solver.getFailedColumn(), 0);
  EXPECT_LT(solver.getFailedColumn(), A.rows());
}

TEST(UmfpackSolver, SolvesAnUnsymmetricSystem) {
  const SparseMatrix upper = gridMatrix(6, 1.0);
  GeneralSparseMatrix A = upper.selfadjointView<Eigen::Upper>();
  // Make it unsymmetric: scale the strictly lower part.
  for (int col = 0; col < A.outerSize(); ++col)
    for (GeneralSparseMatrix::InnerIterator it(A, col); it; ++it)
      if (it.row() > col) it.valueRef() *= 0.3;
  A.makeCompressed();
  const Eigen::VectorXd b = randomVector(A.rows(), 2);
  UmfpackSolver solver;
  solver.analyzePattern(A);
  ASSERT_TRUE(solver.factorize(A));
  Eigen::VectorXd x;
  solver.solve(b, &x);
  EXPECT_LT((Eigen::MatrixXd(A) * x - b).norm(), 1e-12 * b.norm());
}

TEST(SymmetricSolver, FallsBackToLuForIndefiniteMatrices) {
  // Shift −2.7: indefinite but well away from the grid Laplacian's eigenvalues (−3 is one).
  const SparseMatrix A = gridMatrix(5, -2.7);
  const Eigen::VectorXd b = randomVector(A.rows(), 3);
  SymmetricSolver solver;
  Eigen::VectorXd x;
  solver.solve(A, b, &x);
  EXPECT_EQ(solver.getIndefiniteFallbacks(), 1);
  EXPECT_LT((Eigen::MatrixXd(SparseMatrix(A.selfadjointView<Eigen::Upper>())) * x - b).norm(), 1e-10 * b.norm());
}

TEST(EliminateFixedDofs, ReplacesRowsAndColumnsByTheIdentity) {
  SparseMatrix A = gridMatrix(3, 1.0);
  std::vector<char> fixed(A.rows(), 0);
  fixed[4] = fixed[13] = 1;
  eliminateFixedDofs(fixed, &A);
  const Eigen::MatrixXd dense = Eigen::MatrixXd(SparseMatrix(A.selfadjointView<Eigen::Upper>()));
  for (int i = 0; i < dense.rows(); ++i) {
    for (int dof : {4, 13}) {
      EXPECT_EQ(dense(i, dof), i == dof ? 1.0 : 0.0);
      EXPECT_EQ(dense(dof, i), i == dof ? 1.0 : 0.0);
    }
  }
}

}  // namespace
}  // namespace jawsim::fem
