// The bordered (Schur complement) solve of the coupled step against a dense LU of the whole
// system: A from fem_disk's assembly of a small box (neo-Hookean tangent + consistent mass/h²),
// random couplings, symmetric and unsymmetric borders, sparse couplings, no border, refactorising
// with the same analysis, a singular Schur complement and a non-SPD FEM block.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>

#include "../../support/random_matrix.h"

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/coupling/bordered_solver.h"
#include "jawsim/fem_disk/material/neo_hookean.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"

namespace jawsim::fem {
namespace {

using test::randomMatrix;

// A backward-Euler-like FEM block K(x) + M/h² of a 4 × 3 × 2 mm box (neo-Hookean, E = 1 MPa),
// upper triangle, evaluated at a state stretched by (1 + strain, 1 + strain/2, 1 + strain/4).
// (The body is free: in a compressed or sheared state its linearised rotations have a negative
// stiffness that can exceed M/h², and A is then indefinite; mild tension keeps it positive.)
struct FemBlock {
  SparseMatrix upper;
  Eigen::MatrixXd dense;
};

FemBlock makeFemBlock(double time_step_s, double strain) {
  FemModelOptions options;
  options.density_kg_per_m3 = 1150;
  const FemModel model(makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(4e-3, 3e-3, 2e-3), Eigen::Vector3i(4, 3, 2)),
                       std::make_shared<NeoHookeanMaterial>(1e6, 0.45), options, "box");
  Eigen::VectorXd x = model.getRestPositions();
  for (int n = 0; n < model.numNodes(); ++n) {
    x[3 * n] *= 1 + strain;
    x[3 * n + 1] *= 1 + 0.5 * strain;
    x[3 * n + 2] *= 1 + 0.25 * strain;
  }
  FemData data(model);
  calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
  FemBlock block;
  block.upper = data.stiffness;
  const SparseMatrix& M = model.getConsistentMass();
  Eigen::Map<Eigen::VectorXd>(block.upper.valuePtr(), block.upper.nonZeros()) +=
      Eigen::Map<const Eigen::VectorXd>(M.valuePtr(), M.nonZeros()) / (time_step_s * time_step_s);
  block.dense = Eigen::MatrixXd(SparseMatrix(block.upper.selfadjointView<Eigen::Upper>()));
  return block;
}

double solveAndCompare(BorderedSolver& solver, const FemBlock& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& E,
                       const Eigen::MatrixXd& C, unsigned seed) {
  const Eigen::Index n = A.dense.rows(), m = C.rows();
  const Eigen::VectorXd f = randomMatrix(n, 1, seed, 1.0), g = randomMatrix(m, 1, seed + 1, 1.0);
  Eigen::VectorXd x, y;
  solver.solve(f, g, &x, &y);
  Eigen::MatrixXd full(n + m, n + m);
  full << A.dense, B, E, C;
  Eigen::VectorXd rhs(n + m), mine(n + m);
  rhs << f, g;
  mine << x, y;
  const Eigen::VectorXd reference = full.fullPivLu().solve(rhs);
  return (mine - reference).norm() / reference.norm();
}

TEST(BorderedSolver, SymmetricBorderMatchesADenseSolve) {
  const FemBlock A = makeFemBlock(1e-3, 0.1);
  const Eigen::Index n = A.dense.rows(), m = 6;
  const double scale = A.dense.diagonal().mean();
  const Eigen::MatrixXd B = randomMatrix(n, m, 1, 0.1 * scale);
  Eigen::MatrixXd C = randomMatrix(m, m, 2, scale);
  C = C * C.transpose() + m * scale * Eigen::MatrixXd::Identity(m, m);
  BorderedSolver solver;
  solver.analyzePattern(A.upper);
  ASSERT_TRUE(solver.factorize(A.upper));
  solver.setBorder(B, C);
  EXPECT_LT(solveAndCompare(solver, A, B, B.transpose(), C, 3), 1e-10);
  // S = C − Bᵀ A⁻¹ B, independently.
  const Eigen::MatrixXd S = C - B.transpose() * A.dense.llt().solve(B);
  EXPECT_LT((solver.getSchurComplement() - S).norm(), 1e-10 * S.norm());
  EXPECT_EQ(solver.numFemDofs(), n);
  EXPECT_EQ(solver.numBorderDofs(), m);
}

TEST(BorderedSolver, UnsymmetricIndefiniteBorderMatchesADenseSolve) {
  const FemBlock A = makeFemBlock(1e-3, 0.1);
  const Eigen::Index n = A.dense.rows();
  const double scale = A.dense.diagonal().mean();
  BorderedSolver solver;
  ASSERT_TRUE(solver.factorize(A.upper));  // analyses on first use
  for (const Eigen::Index m : {1, 6, 12}) {
    const Eigen::MatrixXd B = randomMatrix(n, m, 10 + static_cast<unsigned>(m), 0.2 * scale);
    const Eigen::MatrixXd E = randomMatrix(m, n, 20 + static_cast<unsigned>(m), 0.2 * scale);
    // Unsymmetric, indefinite rigid block (eigenvalues of both signs), kept well away from singular.
    Eigen::MatrixXd C = randomMatrix(m, m, 30 + static_cast<unsigned>(m), scale);
    for (Eigen::Index i = 0; i < m; ++i) C(i, i) += (i % 2 ? -4.0 : 4.0) * m * scale;
    solver.setBorder(B, E, C);
    EXPECT_LT(solveAndCompare(solver, A, B, E, C, 40), 1e-10) << "m = " << m;
    EXPECT_GT(solver.getSchurReciprocalCondition(), 1e-6);
  }
}

TEST(BorderedSolver, SparseCouplingsAndRefactorisationWithTheSameAnalysis) {
  BorderedSolver solver;
  const FemBlock A1 = makeFemBlock(1e-3, 0.0);
  solver.analyzePattern(A1.upper);
  ASSERT_TRUE(solver.factorize(A1.upper));
  const Eigen::Index n = A1.dense.rows(), m = 6;
  const double scale = A1.dense.diagonal().mean();
  // Couplings touching only a few nodes (like ligament attachments and contact nodes).
  Eigen::SparseMatrix<double> B(n, m), E(m, n);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> row(0, static_cast<int>(n) - 1);
  std::normal_distribution<double> normal;
  for (int k = 0; k < 40; ++k) {
    const int r = row(rng), c = k % static_cast<int>(m);
    B.coeffRef(r, c) += scale * normal(rng);
    E.coeffRef(c, row(rng)) += scale * normal(rng);
  }
  B.makeCompressed();
  E.makeCompressed();
  Eigen::MatrixXd C = randomMatrix(m, m, 6, scale) + 10 * scale * Eigen::MatrixXd::Identity(m, m);
  solver.setBorder(B, E, C);
  EXPECT_LT(solveAndCompare(solver, A1, Eigen::MatrixXd(B), Eigen::MatrixXd(E), C, 7), 1e-10);
  // New values on the same pattern (another state and time step): no new analysis needed.
  const FemBlock A2 = makeFemBlock(5e-4, 0.05);
  ASSERT_TRUE(solver.factorize(A2.upper));
  solver.setBorder(B, E, C);
  EXPECT_LT(solveAndCompare(solver, A2, Eigen::MatrixXd(B), Eigen::MatrixXd(E), C, 8), 1e-10);
}

TEST(BorderedSolver, NoBorderIsAPlainSolve) {
  const FemBlock A = makeFemBlock(1e-3, 0.1);
  BorderedSolver solver;
  ASSERT_TRUE(solver.factorize(A.upper));
  const Eigen::Index n = A.dense.rows();
  solver.setBorder(Eigen::MatrixXd(n, 0), Eigen::MatrixXd(0, n), Eigen::MatrixXd(0, 0));
  const Eigen::VectorXd f = randomMatrix(n, 1, 9, 1.0);
  Eigen::VectorXd x, y;
  solver.solve(f, Eigen::VectorXd(0), &x, &y);
  EXPECT_EQ(y.size(), 0);
  EXPECT_LT((A.dense * x - f).norm(), 1e-12 * f.norm());
}

TEST(BorderedSolver, ReportsASingularCoupledSystemAndANonDefiniteFemBlock) {
  const FemBlock A = makeFemBlock(1e-5, 0.1);  // M/h² dominates: well conditioned
  const Eigen::Index n = A.dense.rows(), m = 3;
  const Eigen::MatrixXd B = randomMatrix(n, m, 11, 1.0);
  // C = Bᵀ A⁻¹ B makes S = 0: the coupled matrix is singular.
  const Eigen::MatrixXd C = B.transpose() * A.dense.llt().solve(B);
  BorderedSolver solver;
  ASSERT_TRUE(solver.factorize(A.upper));
  EXPECT_THROW(solver.setBorder(B, C), std::runtime_error);
  SparseMatrix negative = A.upper;
  negative *= -1.0;
  EXPECT_FALSE(solver.factorize(negative));
}

// Two FEM blocks (two disks) on one unsymmetric border, against a dense LU of the whole arrow
// matrix [A₁ 0 B₁; 0 A₂ B₂; E₁ E₂ C].
TEST(BorderedSolver, TwoFemBlocksShareOneBorder) {
  const FemBlock A1 = makeFemBlock(1e-3, 0.1), A2 = makeFemBlock(2e-3, 0.05);
  const Eigen::Index n1 = A1.dense.rows(), n2 = A2.dense.rows(), m = 6;
  const double scale = A1.dense.diagonal().mean();
  const Eigen::MatrixXd B1 = randomMatrix(n1, m, 51, 0.2 * scale), B2 = randomMatrix(n2, m, 52, 0.2 * scale);
  const Eigen::MatrixXd E1 = randomMatrix(m, n1, 53, 0.2 * scale), E2 = randomMatrix(m, n2, 54, 0.2 * scale);
  Eigen::MatrixXd C = randomMatrix(m, m, 55, scale);
  for (Eigen::Index i = 0; i < m; ++i) C(i, i) += 4.0 * m * scale;
  BorderedSolver solver(2);
  ASSERT_TRUE(solver.factorize(A1.upper, 0));
  ASSERT_TRUE(solver.factorize(A2.upper, 1));
  solver.setBorders({B1, B2}, {E1, E2}, C);
  const Eigen::VectorXd f1 = randomMatrix(n1, 1, 56, 1.0), f2 = randomMatrix(n2, 1, 57, 1.0),
                        g = randomMatrix(m, 1, 58, 1.0);
  std::vector<Eigen::VectorXd> x;
  Eigen::VectorXd y;
  solver.solve({f1, f2}, g, &x, &y);
  const Eigen::Index n = n1 + n2 + m;
  Eigen::MatrixXd full = Eigen::MatrixXd::Zero(n, n);
  full.block(0, 0, n1, n1) = A1.dense;
  full.block(n1, n1, n2, n2) = A2.dense;
  full.block(0, n1 + n2, n1, m) = B1;
  full.block(n1, n1 + n2, n2, m) = B2;
  full.block(n1 + n2, 0, m, n1) = E1;
  full.block(n1 + n2, n1, m, n2) = E2;
  full.block(n1 + n2, n1 + n2, m, m) = C;
  Eigen::VectorXd rhs(n), mine(n);
  rhs << f1, f2, g;
  mine << x[0], x[1], y;
  const Eigen::VectorXd reference = full.fullPivLu().solve(rhs);
  EXPECT_LT((mine - reference).norm() / reference.norm(), 1e-10);
  EXPECT_EQ(solver.numBlocks(), 2);
  EXPECT_EQ(solver.numFemDofs(1), n2);
}

}  // namespace
}  // namespace jawsim::fem
