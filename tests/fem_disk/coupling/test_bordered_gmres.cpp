// GMRES on the bordered system with a stale bordered factorisation as its preconditioner,
// against a dense LU of the whole system: the product with K, one iteration with the exact
// preconditioner, convergence to the tolerance with a stale one (two blocks, unsymmetric border),
// and the report of a solve that runs out of iterations.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "../../support/random_matrix.h"
#include "../../support/vector_block.h"

#include "jawsim/fem_disk/coupling/bordered_gmres.h"

namespace jawsim::fem {
namespace {

using test::randomMatrix;

// An SPD block like a disk's step matrix: a 3-D grid Laplacian (stiffness) plus a diagonal
// (mass), its couplings scaled by `stiffness`; upper triangle.
SparseMatrix gridBlock(int n, double stiffness, double mass) {
  const auto index = [n](int i, int j, int k) { return (i * n + j) * n + k; };
  std::vector<Eigen::Triplet<double>> entries;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const int r = index(i, j, k);
        entries.emplace_back(r, r, 6 * stiffness + mass);
        if (i + 1 < n) entries.emplace_back(r, index(i + 1, j, k), -stiffness);
        if (j + 1 < n) entries.emplace_back(r, index(i, j + 1, k), -stiffness);
        if (k + 1 < n) entries.emplace_back(r, index(i, j, k + 1), -stiffness);
      }
  SparseMatrix A(n * n * n, n * n * n);
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

// Two blocks (125 and 216 unknowns, or larger ones) and a border of m = 6.
struct System {
  std::vector<SparseMatrix> A;
  std::vector<Eigen::MatrixXd> B, E;
  Eigen::MatrixXd C;

  BorderedMatrix view() const {
    BorderedMatrix K;
    for (size_t i = 0; i < A.size(); ++i) {
      K.A_upper.push_back(&A[i]);
      K.B.push_back(&B[i]);
      K.E.push_back(&E[i]);
    }
    K.C = &C;
    return K;
  }
  Eigen::MatrixXd dense() const {
    const Eigen::Index m = C.rows();
    Eigen::Index n = 0;
    for (const SparseMatrix& a : A) n += a.rows();
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    Eigen::Index offset = 0;
    for (size_t i = 0; i < A.size(); ++i) {
      const Eigen::Index ni = A[i].rows();
      K.block(offset, offset, ni, ni) = Eigen::MatrixXd(SparseMatrix(A[i].selfadjointView<Eigen::Upper>()));
      K.block(offset, n, ni, m) = B[i];
      K.block(n, offset, m, ni) = E[i];
      offset += ni;
    }
    K.bottomRightCorner(m, m) = C;
    return K;
  }
};

// `change` scales how far the system is from the one at change = 0 (stiffness, mass, border).
// `large`: blocks of 3000 and 2187 unknowns (3 per grid point), factorised supernodally.
System makeSystem(double change, bool large = false) {
  System s;
  const int m = 6;
  if (large) {
    s.A = {test::expandToThreeDofs(gridBlock(10, 1.0 + change, 0.1 * (1 + 3 * change))),
           test::expandToThreeDofs(gridBlock(9, 2.0 * (1 - change), 0.2))};
  } else {
    s.A = {gridBlock(5, 1.0 + change, 0.1 * (1 + 3 * change)), gridBlock(6, 2.0 * (1 - change), 0.2)};
  }
  for (size_t i = 0; i < s.A.size(); ++i) {
    const Eigen::Index n = s.A[i].rows();
    s.B.push_back(randomMatrix(n, m, 10 + i, 0.05) + change * randomMatrix(n, m, 20 + i, 0.05));
    s.E.push_back(randomMatrix(m, n, 30 + i, 0.05) + change * randomMatrix(m, n, 40 + i, 0.05));
  }
  s.C = Eigen::MatrixXd::Identity(m, m) * 3 + randomMatrix(m, m, 50, 0.3) + change * randomMatrix(m, m, 60, 0.3);
  return s;
}

void factorizeAt(const System& s, BorderedSolver* solver) {
  for (size_t i = 0; i < s.A.size(); ++i) solver->analyzePattern(s.A[i], static_cast<int>(i));
  ASSERT_TRUE(solver->factorizeBlocks({&s.A[0], &s.A[1]}));
  solver->setBorders(s.B, s.E, s.C);
}

Eigen::VectorXd stack(const std::vector<Eigen::VectorXd>& x, const Eigen::VectorXd& y) {
  Eigen::Index n = y.size();
  for (const Eigen::VectorXd& xi : x) n += xi.size();
  Eigen::VectorXd v(n);
  Eigen::Index offset = 0;
  for (const Eigen::VectorXd& xi : x) {
    v.segment(offset, xi.size()) = xi;
    offset += xi.size();
  }
  v.tail(y.size()) = y;
  return v;
}

struct RightHandSide {
  std::vector<Eigen::VectorXd> f;
  Eigen::VectorXd g;
};

RightHandSide makeRightHandSide(const System& s) {
  RightHandSide b;
  for (size_t i = 0; i < s.A.size(); ++i) b.f.push_back(randomMatrix(s.A[i].rows(), 1, 70 + i, 1.0));
  b.g = randomMatrix(s.C.rows(), 1, 80, 1.0);
  return b;
}

TEST(BorderedGmres, MultipliesLikeTheDenseMatrix) {
  const System s = makeSystem(0.3);
  const Eigen::MatrixXd K = s.dense();
  const Eigen::VectorXd v = randomMatrix(K.rows(), 1, 90, 1.0);
  Eigen::VectorXd z;
  multiplyBordered(s.view(), v, &z);
  EXPECT_LT((z - K * v).norm(), 1e-13 * (K * v).norm());
}

TEST(BorderedGmres, TakesOneIterationWithTheExactPreconditioner) {
  const System s = makeSystem(0.0);
  BorderedSolver solver(2);
  factorizeAt(s, &solver);
  const RightHandSide b = makeRightHandSide(s);
  std::vector<Eigen::VectorXd> x;
  Eigen::VectorXd y;
  const BorderedGmresReport report = solveBorderedByGmres(s.view(), solver, b.f, b.g, &x, &y);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.iterations, 1);
  const Eigen::VectorXd expected = s.dense().partialPivLu().solve(stack(b.f, b.g));
  EXPECT_LT((stack(x, y) - expected).norm(), 1e-11 * expected.norm());
}

TEST(BorderedGmres, ConvergesToTheNewSystemWithAStalePreconditioner) {
  const System stale = makeSystem(0.0);
  BorderedSolver solver(2);
  factorizeAt(stale, &solver);
  std::vector<int> iterations;
  for (const double change : {0.01, 0.1}) {
    SCOPED_TRACE(change);
    const System current = makeSystem(change);
    const RightHandSide b = makeRightHandSide(current);
    const Eigen::VectorXd expected = current.dense().partialPivLu().solve(stack(b.f, b.g));
    // The stale factors alone are off by about the change...
    std::vector<Eigen::VectorXd> x;
    Eigen::VectorXd y;
    solver.solve(b.f, b.g, &x, &y);
    EXPECT_GT((stack(x, y) - expected).norm(), 0.1 * change * expected.norm());
    // ...and GMRES removes that error in a few iterations, fewer for the smaller change.
    BorderedGmresOptions options;
    options.relative_tolerance = 1e-10;
    const BorderedGmresReport report = solveBorderedByGmres(current.view(), solver, b.f, b.g, &x, &y, options);
    EXPECT_TRUE(report.converged);
    EXPECT_LE(report.relative_residual, options.relative_tolerance);
    EXPECT_GT(report.iterations, 1);
    EXPECT_LE(report.iterations, change < 0.05 ? 6 : 12);
    EXPECT_LT((stack(x, y) - expected).norm(), 1e-8 * expected.norm());
    iterations.push_back(report.iterations);
  }
  ASSERT_EQ(iterations.size(), 2u);
  EXPECT_LT(iterations[0], iterations[1]);
}

TEST(BorderedGmres, ConvergesAsWellWithASinglePrecisionPreconditioner) {
  const System stale = makeSystem(0.0, true);
  BorderedSolver solver(2);
  factorizeAt(stale, &solver);
  const System current = makeSystem(0.05, true);
  const RightHandSide b = makeRightHandSide(current);
  BorderedGmresOptions options;
  options.relative_tolerance = 1e-10;
  std::vector<Eigen::VectorXd> x_double, x_single;
  Eigen::VectorXd y_double, y_single;
  const BorderedGmresReport exact = solveBorderedByGmres(current.view(), solver, b.f, b.g, &x_double, &y_double, options);
  options.single_precision_preconditioner = true;
  const BorderedGmresReport single = solveBorderedByGmres(current.view(), solver, b.f, b.g, &x_single, &y_single, options);
  ASSERT_TRUE(exact.converged);
  ASSERT_TRUE(single.converged);
  EXPECT_GT(single.iterations, 1);
  EXPECT_LE(single.iterations, exact.iterations + 1);
  // The true residual, in double: the float factors change the path, not the answer.
  const Eigen::VectorXd rhs = stack(b.f, b.g);
  Eigen::VectorXd product;
  multiplyBordered(current.view(), stack(x_single, y_single), &product);
  EXPECT_LT((product - rhs).norm(), 1e-8 * rhs.norm());
  EXPECT_LT((stack(x_single, y_single) - stack(x_double, y_double)).norm(), 1e-8 * stack(x_double, y_double).norm());
  // ...and the preconditioner really was the float one: its solves differ from the double ones.
  std::vector<Eigen::VectorXd> p_double, p_single;
  Eigen::VectorXd q_double, q_single;
  solver.solve(b.f, b.g, &p_double, &q_double);
  solver.solve(b.f, b.g, &p_single, &q_single, true);
  const double difference = (stack(p_single, q_single) - stack(p_double, q_double)).norm() / stack(p_double, q_double).norm();
  EXPECT_GT(difference, 1e-12);
  EXPECT_LT(difference, 1e-5);
}

TEST(BorderedGmres, ReportsASolveThatRunsOutOfIterations) {
  const System stale = makeSystem(0.0);
  BorderedSolver solver(2);
  factorizeAt(stale, &solver);
  const System current = makeSystem(0.5);
  const RightHandSide b = makeRightHandSide(current);
  BorderedGmresOptions options;
  options.max_iterations = 2;
  options.relative_tolerance = 1e-12;
  std::vector<Eigen::VectorXd> x;
  Eigen::VectorXd y;
  const BorderedGmresReport report = solveBorderedByGmres(current.view(), solver, b.f, b.g, &x, &y, options);
  EXPECT_FALSE(report.converged);
  EXPECT_EQ(report.iterations, 2);
  EXPECT_GT(report.relative_residual, options.relative_tolerance);
  EXPECT_LT(report.relative_residual, 1.0);  // GMRES never increases the residual
  ASSERT_EQ(x.size(), 2u);
  EXPECT_EQ(x[1].size(), current.A[1].rows());
  EXPECT_EQ(y.size(), current.C.rows());
}

TEST(BorderedGmres, ReturnsZeroForAZeroRightHandSide) {
  const System s = makeSystem(0.0);
  BorderedSolver solver(2);
  factorizeAt(s, &solver);
  const RightHandSide b = makeRightHandSide(s);
  std::vector<Eigen::VectorXd> zeros{Eigen::VectorXd::Zero(b.f[0].size()), Eigen::VectorXd::Zero(b.f[1].size())};
  std::vector<Eigen::VectorXd> x;
  Eigen::VectorXd y;
  const BorderedGmresReport report =
      solveBorderedByGmres(s.view(), solver, zeros, Eigen::VectorXd::Zero(b.g.size()), &x, &y);
  EXPECT_TRUE(report.converged);
  EXPECT_EQ(report.iterations, 0);
  EXPECT_EQ(stack(x, y).lpNorm<Eigen::Infinity>(), 0.0);
}

}  // namespace
}  // namespace jawsim::fem
