// Volumetric locking of linear tets and its remedy. A nearly incompressible Mooney-Rivlin
// cantilever (L/h = 10) under a small tip load is compared against Timoshenko beam theory
// (Cowper's shear coefficient), the converged small-deflection reference. The element
// formulation locks (far too stiff); the nodal-averaged pressure formulation must recover the
// reference closely on the same mesh, and converge towards it under refinement.
#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/solver/static_solver.h"

namespace jawsim::fem {
namespace {

constexpr double kLength = 20e-3, kSide = 2e-3;
constexpr double kC1 = 9e5, kC2 = 9e2;

struct Beam {
  double reference_tip_m;
  double tip_load_n;
};

Beam timoshenkoReference(double kappa) {
  const double mu = 2 * (kC1 + kC2);
  const double E = 9 * kappa * mu / (3 * kappa + mu);
  const double nu = (3 * kappa - 2 * mu) / (2 * (3 * kappa + mu));
  const double I = std::pow(kSide, 4) / 12, A = kSide * kSide;
  const double shear_coefficient = 10 * (1 + nu) / (12 + 11 * nu);  // Cowper 1966, rectangle
  const double compliance = std::pow(kLength, 3) / (3 * E * I) + kLength / (shear_coefficient * mu * A);
  const double tip = 1e-3 * kLength;  // small deflection: the linear regime of the material
  return {tip, tip / compliance};
}

// Tip deflection (mean z displacement of the free end) of the FE cantilever.
double solveTip(double kappa, VolumetricFormulation formulation, int n_side) {
  const TetMesh mesh = makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(kLength, kSide, kSide),
                                      Eigen::Vector3i(10 * n_side, n_side, n_side));
  FemModelOptions options;
  options.volumetric = formulation;
  const FemModel model(mesh, std::make_shared<MooneyRivlinMaterial>(kC1, kC2, VolumetricEnergy(VolumetricLaw::kQuadratic, kappa)),
                       options, "cantilever");
  StaticLoad load;
  load.external_force_n = Eigen::VectorXd::Zero(model.numDofs());
  std::vector<int> tip_nodes;
  for (int node = 0; node < mesh.numNodes(); ++node) {
    const double x = mesh.nodes(0, node);
    if (x < 1e-12) {
      for (int i = 0; i < 3; ++i) {
        load.fixed_dofs.push_back(3 * node + i);
        load.fixed_positions_m.push_back(mesh.nodes(i, node));
      }
    } else if (x > kLength - 1e-12) {
      tip_nodes.push_back(node);
    }
  }
  const double load_n = timoshenkoReference(kappa).tip_load_n;
  for (int node : tip_nodes) load.external_force_n[3 * node + 2] = -load_n / static_cast<double>(tip_nodes.size());
  Eigen::VectorXd x = model.getRestPositions();
  const NewtonReport report = solveStaticEquilibrium(model, load, {}, &x);
  EXPECT_TRUE(report.converged) << report.failure;
  double tip = 0;
  for (int node : tip_nodes) tip += mesh.nodes(2, node) - x[3 * node + 2];
  return tip / static_cast<double>(tip_nodes.size());
}

TEST(Verification, NodalPressureRemovesVolumetricLockingInBending) {
  // Compressible control (κ/μ = 2, ν ≈ 0.29): no volumetric locking, only the bending error of
  // linear tets. With the remedy, the nearly incompressible beam must behave like it.
  const double mu = 2 * (kC1 + kC2);
  const auto ratio = [](double kappa, VolumetricFormulation f, int n) {
    return solveTip(kappa, f, n) / timoshenkoReference(kappa).reference_tip_m;
  };
  std::vector<double> nodal_by_mesh;
  for (int n : {2, 3, 4}) {
    const double control = ratio(2 * mu, VolumetricFormulation::kElement, n);
    const double element_50 = ratio(50 * mu, VolumetricFormulation::kElement, n);  // the paper's disk, κ = 9e7 Pa
    const double nodal_50 = ratio(50 * mu, VolumetricFormulation::kNodal, n);
    const double element_1000 = ratio(1000 * mu, VolumetricFormulation::kElement, n);  // ν ≈ 0.4995
    const double nodal_1000 = ratio(1000 * mu, VolumetricFormulation::kNodal, n);
    std::printf("%d tets across: tip / Timoshenko: compressible %.3f | κ/μ=50 element %.3f nodal %.3f | "
                "κ/μ=1000 element %.3f nodal %.3f\n", n, control, element_50, nodal_50, element_1000, nodal_1000);
    EXPECT_LT(element_1000, 0.25 * control);           // the element formulation locks ...
    EXPECT_GT(nodal_1000, 0.8 * control);              // ... the nodal one does not
    EXPECT_GT(nodal_50, element_50 + 0.1);
    nodal_by_mesh.push_back(nodal_1000);
  }
  // Refinement converges towards the beam solution: monotone, and the Richardson extrapolation
  // (second order in h, h₃/h₄ = 4/3) within 10% of Timoshenko.
  EXPECT_LT(nodal_by_mesh[0], nodal_by_mesh[1]);
  EXPECT_LT(nodal_by_mesh[1], nodal_by_mesh[2]);
  const double extrapolated = nodal_by_mesh[2] + (nodal_by_mesh[2] - nodal_by_mesh[1]) / (16.0 / 9.0 - 1.0);
  std::printf("Richardson-extrapolated nodal tip / Timoshenko: %.3f\n", extrapolated);
  EXPECT_NEAR(extrapolated, 1.0, 0.1);
}

}  // namespace
}  // namespace jawsim::fem
