// Mesh convergence against a closed form: pure bending of a linear-elastic block. The exact
// field (Timoshenko & Goodier) u_x = κxz, u_y = −νκyz, u_z = −κ/2 (x² + ν(z² − y²)) carries
// σ_xx = Eκz and no other stress; it is quadratic, so linear tets do not reproduce it, and
// the nodal displacement error must fall as O(h²) under refinement.
#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"

namespace jawsim::fem {
namespace {

constexpr double kLength = 10e-3, kWidth = 4e-3, kCurvature = 1.0, kNu = 0.3;

Eigen::Vector3d exactDisplacement(const Eigen::Vector3d& X) {
  const double x = X.x(), y = X.y(), z = X.z();
  return {kCurvature * x * z, -kNu * kCurvature * y * z, -0.5 * kCurvature * (x * x + kNu * (z * z - y * y))};
}

// RMS error of the interior nodes relative to the largest exact displacement.
double solveAndMeasure(int n) {
  const TetMesh mesh = makeBoxTetMesh(Eigen::Vector3d(0, -kWidth / 2, -kWidth / 2),
                                      Eigen::Vector3d(kLength, kWidth / 2, kWidth / 2), Eigen::Vector3i(2 * n, n, n));
  const FemModel model(mesh, std::make_shared<LinearElasticMaterial>(1e6, kNu), {}, "bending block");
  const Eigen::Vector3d lo = mesh.nodes.rowwise().minCoeff(), hi = mesh.nodes.rowwise().maxCoeff();
  StaticLoad load;
  std::vector<int> interior;
  for (int node = 0; node < mesh.numNodes(); ++node) {
    const Eigen::Vector3d X = mesh.nodes.col(node);
    const bool boundary = ((X - lo).array().abs() < 1e-12).any() || ((X - hi).array().abs() < 1e-12).any();
    if (!boundary) {
      interior.push_back(node);
      continue;
    }
    const Eigen::Vector3d target = X + exactDisplacement(X);
    for (int i = 0; i < 3; ++i) {
      load.fixed_dofs.push_back(3 * node + i);
      load.fixed_positions_m.push_back(target[i]);
    }
  }
  Eigen::VectorXd x = model.getRestPositions();
  const NewtonReport report = solveStaticEquilibrium(model, load, {}, &x);
  EXPECT_TRUE(report.converged) << report.failure;
  double sum = 0, largest = 0;
  for (int node : interior) {
    const Eigen::Vector3d X = mesh.nodes.col(node);
    sum += (x.segment<3>(3 * node) - X - exactDisplacement(X)).squaredNorm();
  }
  for (int node = 0; node < mesh.numNodes(); ++node) largest = std::max(largest, exactDisplacement(mesh.nodes.col(node)).norm());
  return std::sqrt(sum / static_cast<double>(interior.size())) / largest;
}

TEST(Verification, PureBendingDisplacementConvergesAtSecondOrder) {
  const double e2 = solveAndMeasure(2), e4 = solveAndMeasure(4), e8 = solveAndMeasure(8);
  const double rate_coarse = std::log2(e2 / e4), rate_fine = std::log2(e4 / e8);
  std::printf("pure bending RMS error: n=2 %.3e, n=4 %.3e, n=8 %.3e; rates %.2f, %.2f\n", e2, e4, e8, rate_coarse, rate_fine);
  EXPECT_LT(e8, e4);
  EXPECT_LT(e4, e2);
  EXPECT_GT(rate_fine, 1.7);
  EXPECT_LT(rate_fine, 2.5);
  EXPECT_LT(e8, 0.01);
}

}  // namespace
}  // namespace jawsim::fem
