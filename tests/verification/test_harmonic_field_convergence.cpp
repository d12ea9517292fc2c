// Mesh convergence against a closed form. For linear elasticity, u = ∇φ with φ harmonic
// solves Navier's equations without body force (div u = Δφ = 0 and Δu = ∇Δφ = 0). With
// φ = a e^{kx} cos(ky) the field is not polynomial, so linear tets do not reproduce it (on a
// uniform mesh they are nodally exact for quadratics), and with the exact displacement
// prescribed on the boundary the interior nodal error must fall as O(h²).
#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"

namespace jawsim::fem {
namespace {

constexpr double kSize = 10e-3;                // m
constexpr double kWave = 3.14159265358979 / kSize;  // 1/m
constexpr double kAmplitude = 1e-6 / kWave;    // |u| ≤ e^π µm ≈ 23 µm: small strain

Eigen::Vector3d exactDisplacement(const Eigen::Vector3d& X) {
  const double e = std::exp(kWave * X.x());
  return kAmplitude * kWave * Eigen::Vector3d(e * std::cos(kWave * X.y()), -e * std::sin(kWave * X.y()), 0);
}

// RMS error of the interior nodes relative to the largest exact displacement.
double solveAndMeasure(int n) {
  const TetMesh mesh = makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(kSize, kSize, kSize / 2),
                                      Eigen::Vector3i(n, n, n / 2));
  const FemModel model(mesh, std::make_shared<LinearElasticMaterial>(1e6, 0.3), {}, "harmonic block");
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
  EXPECT_TRUE(report.converged) << report.failure << " after " << report.iterations << " iterations, residual " << report.residual_norm_n << ", cuts " << report.line_search_cuts;
  double sum = 0, largest = 0;
  for (int node : interior) {
    const Eigen::Vector3d X = mesh.nodes.col(node);
    sum += (x.segment<3>(3 * node) - X - exactDisplacement(X)).squaredNorm();
  }
  for (int node = 0; node < mesh.numNodes(); ++node) largest = std::max(largest, exactDisplacement(mesh.nodes.col(node)).norm());
  return std::sqrt(sum / static_cast<double>(interior.size())) / largest;
}

TEST(Verification, HarmonicFieldDisplacementConvergesAtSecondOrder) {
  const double e4 = solveAndMeasure(4), e8 = solveAndMeasure(8), e16 = solveAndMeasure(16);
  const double rate_coarse = std::log2(e4 / e8), rate_fine = std::log2(e8 / e16);
  std::printf("harmonic field RMS error: n=4 %.3e, n=8 %.3e, n=16 %.3e; rates %.2f, %.2f\n", e4, e8, e16,
              rate_coarse, rate_fine);
  EXPECT_GT(rate_coarse, 1.5);
  EXPECT_GT(rate_fine, 1.8);
  EXPECT_LT(rate_fine, 2.3);
  EXPECT_LT(e16, 5e-3);
}

}  // namespace
}  // namespace jawsim::fem
