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
  for (double kappa_over_mu : {50.0, 1000.0}) {  // 50: the paper's disk (κ = 9e7 Pa); 1000: ν ≈ 0.4995
    const double kappa = kappa_over_mu * 2 * (kC1 + kC2);
    const double reference = timoshenkoReference(kappa).reference_tip_m;
    const double element = solveTip(kappa, VolumetricFormulation::kElement, 2) / reference;
    const double nodal = solveTip(kappa, VolumetricFormulation::kNodal, 2) / reference;
    const double nodal_fine = solveTip(kappa, VolumetricFormulation::kNodal, 3) / reference;
    std::printf("κ/μ = %g: tip / Timoshenko: element %.3f, nodal %.3f, nodal (finer) %.3f\n", kappa_over_mu,
                element, nodal, nodal_fine);
    EXPECT_GT(nodal, element + 0.1);        // the remedy is a large improvement
    EXPECT_NEAR(nodal, 1.0, 0.15);          // and close to the converged reference on a coarse mesh
    EXPECT_LT(std::abs(nodal_fine - 1.0), std::abs(nodal - 1.0) + 0.02);  // and not diverging
    if (kappa_over_mu > 100) EXPECT_LT(element, 0.6);  // the element formulation locks
  }
}

}  // namespace
}  // namespace jawsim::fem
