// Material-level patch checks: the undeformed state is stress- and energy-free, the
// hyperelastic materials are objective and isotropic, and rigid rotations give zero Cauchy
// stress. Linear elasticity is not objective: it is checked in the small-rotation limit.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "support/finite_difference.h"

namespace jawsim::test {
namespace {

class MaterialPatch : public ::testing::TestWithParam<MaterialCase> {
 protected:
  void SetUp() override { material_ = GetParam().make(); }
  // A stress scale for absolute comparisons: the small-strain shear modulus.
  double mu() const { return material_->getShearModulus(); }
  std::shared_ptr<const fem::Material> material_;
};

// The finite-strain materials: all but small-strain elasticity, which is not objective
// (see LinearElasticity.SmallRotations).
class HyperelasticPatch : public MaterialPatch {};

std::vector<MaterialCase> hyperelasticMaterials() {
  std::vector<MaterialCase> cases;
  for (const MaterialCase& c : allMaterials()) {
    if (!dynamic_cast<const fem::LinearElasticMaterial*>(c.make().get())) cases.push_back(c);
  }
  return cases;
}

TEST_P(MaterialPatch, UndeformedStateHasNoEnergyAndNoStress) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  EXPECT_NEAR(material_->calcEnergyDensity(I), 0.0, 1e-15 * mu());
  EXPECT_LE(material_->calcFirstPiolaStress(I).norm(), 1e-15 * mu());
  Eigen::Matrix3d P;
  fem::Matrix9d A;
  material_->calcStressAndTangent(I, &P, &A);
  EXPECT_LE(P.norm(), 1e-15 * mu());
  // The tangent at rest is the linear-elastic one: positive definite on symmetric
  // directions, with the shear modulus on a pure shear.
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = 1;
  EXPECT_NEAR(toVec(shear).dot(A * toVec(shear)), 4 * mu(), 1e-12 * mu());
}

TEST_P(HyperelasticPatch, EnergyAndStressAreObjective) {
  std::mt19937 rng(7);
  for (const Eigen::Matrix3d& F : makeDeformationSamples()) {
    const Eigen::Matrix3d Q = makeRandomRotation(rng);
    const double W = material_->calcEnergyDensity(F);
    const Eigen::Matrix3d P = material_->calcFirstPiolaStress(F);
    EXPECT_NEAR(material_->calcEnergyDensity(Q * F), W, 1e-12 * std::abs(W));
    EXPECT_LE(relativeError(material_->calcFirstPiolaStress(Q * F), Q * P), 1e-12);
  }
}

TEST_P(HyperelasticPatch, EnergyAndStressAreIsotropic) {
  std::mt19937 rng(8);
  for (const Eigen::Matrix3d& F : makeDeformationSamples()) {
    const Eigen::Matrix3d Q = makeRandomRotation(rng);
    const double W = material_->calcEnergyDensity(F);
    EXPECT_NEAR(material_->calcEnergyDensity(F * Q), W, 1e-12 * std::abs(W));
    EXPECT_LE(relativeError(material_->calcFirstPiolaStress(F * Q),
                            material_->calcFirstPiolaStress(F) * Q),
              1e-12);
  }
}

TEST_P(HyperelasticPatch, RigidRotationsGiveZeroCauchyStress) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Matrix3d R = makeRandomRotation(rng);
    EXPECT_NEAR(material_->calcEnergyDensity(R), 0.0, 1e-13 * mu());
    EXPECT_LE(calcCauchyStress(material_->calcFirstPiolaStress(R), R).norm(), 1e-13 * mu());
  }
  // A rotation of a deformed state changes the Cauchy stress only by the rotation.
  const Eigen::Matrix3d F = makeDeformationSamples()[9];
  const Eigen::Matrix3d R = makeRotation(2.5, Eigen::Vector3d(1, -2, 0.5));
  const Eigen::Matrix3d sigma = calcCauchyStress(material_->calcFirstPiolaStress(F), F);
  EXPECT_LE(relativeError(calcCauchyStress(material_->calcFirstPiolaStress(R * F), R * F),
                          R * sigma * R.transpose()),
            1e-12);
}

INSTANTIATE_TEST_SUITE_P(AllMaterials, MaterialPatch, ::testing::ValuesIn(allMaterials()),
                         caseName);
INSTANTIATE_TEST_SUITE_P(FiniteStrainMaterials, HyperelasticPatch,
                         ::testing::ValuesIn(hyperelasticMaterials()), caseName);

// Small-strain elasticity sees a rotation by θ as the strain sym(R) − I = O(θ²): the spurious
// stress must vanish quadratically with θ (and an infinitesimal rotation I + Ω, Ω skew, is
// exactly stress-free), while a finite rotation does produce stress — its documented limit.
TEST(LinearElasticity, SmallRotations) {
  const fem::LinearElasticMaterial material(3.0, 0.3);
  const double mu = material.getShearModulus();
  const Eigen::Vector3d axis(0.3, -1.0, 0.7);
  double previous_ratio = 0;
  for (double theta : {1e-2, 1e-3, 1e-4}) {
    const Eigen::Matrix3d R = makeRotation(theta, axis);
    const double stress = material.calcFirstPiolaStress(R).norm();
    // sym(R) − I = (1 − cos θ)(n nᵀ − I) ≈ θ²/2 (n nᵀ − I): |σ| ≤ (2μ + 3λ) θ² in norm.
    EXPECT_LE(stress, (2 * mu + 3 * material.getLameLambda()) * theta * theta);
    const double ratio = stress / (theta * theta);
    if (previous_ratio > 0) {
      EXPECT_NEAR(ratio, previous_ratio, 1e-3 * previous_ratio);
    }
    previous_ratio = ratio;
  }
  EXPECT_GT(previous_ratio, 0.1 * mu);  // the θ² term is really there

  Eigen::Matrix3d omega;
  omega << 0, -0.2, 0.1, 0.2, 0, -0.3, -0.1, 0.3, 0;
  const Eigen::Matrix3d infinitesimal_rotation = Eigen::Matrix3d::Identity() + omega;
  EXPECT_LE(material.calcFirstPiolaStress(infinitesimal_rotation).norm(), 1e-15 * mu);
  EXPECT_NEAR(material.calcEnergyDensity(infinitesimal_rotation), 0.0, 1e-15 * mu);

  const Eigen::Matrix3d quarter_turn = makeRotation(M_PI / 2, Eigen::Vector3d::UnitZ());
  EXPECT_GT(material.calcFirstPiolaStress(quarter_turn).norm(), mu);  // not objective
}

}  // namespace
}  // namespace jawsim::test
