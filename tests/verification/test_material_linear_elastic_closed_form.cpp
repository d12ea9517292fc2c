// Small-strain linear elasticity against Hooke's law in closed form: uniaxial stress,
// hydrostatic strain, simple shear, and the energy W = ½ σ : ε.

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/linear_elastic.h"

namespace jawsim::test {
namespace {

constexpr double kE = 2.6e6;  // Pa
constexpr double kNu = 0.3;
constexpr double kMu = 1e6;     // Pa
constexpr double kKappa = kE / (3 * (1 - 2 * kNu));  // Pa

const fem::LinearElasticMaterial& material() {
  static const fem::LinearElasticMaterial m(kE, kNu);
  return m;
}

TEST(LinearElasticClosedForm, UniaxialStress) {
  for (double strain : {-0.02, 1e-4, 0.05}) {
    // ε = diag(−ν e, −ν e, e) is the uniaxial-stress state σ = diag(0, 0, E e), exactly.
    const Eigen::Matrix3d F = Eigen::Vector3d(1 - kNu * strain, 1 - kNu * strain, 1 + strain).asDiagonal();
    const Eigen::Matrix3d P = material().calcFirstPiolaStress(F);
    Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
    expected(2, 2) = kE * strain;
    EXPECT_LE((P - expected).norm(), 1e-9 * kE * std::abs(strain));
    EXPECT_NEAR(material().calcEnergyDensity(F), 0.5 * kE * strain * strain,
                1e-9 * kE * strain * strain);
  }
}

TEST(LinearElasticClosedForm, HydrostaticStrain) {
  const double strain = 0.01;
  const Eigen::Matrix3d P = material().calcFirstPiolaStress((1 + strain) * Eigen::Matrix3d::Identity());
  EXPECT_LE((P - 3 * kKappa * strain * Eigen::Matrix3d::Identity()).norm(), 1e-9 * kKappa * strain);
}

TEST(LinearElasticClosedForm, SimpleShear) {
  const double gamma = 0.03;
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 1) = gamma;
  const Eigen::Matrix3d P = material().calcFirstPiolaStress(F);
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(0, 1) = expected(1, 0) = kMu * gamma;  // τ = μ γ
  EXPECT_LE((P - expected).norm(), 1e-9 * kMu * gamma);
  EXPECT_NEAR(material().calcEnergyDensity(F), 0.5 * kMu * gamma * gamma, 1e-9 * kMu * gamma * gamma);
}

TEST(LinearElasticClosedForm, EnergyIsHalfStressTimesStrainAndTheTangentIsConstant) {
  const fem::Matrix9d A0 = material().calcFirstPiolaTangent(Eigen::Matrix3d::Identity());
  for (const Eigen::Matrix3d& F : makeDeformationSamples()) {
    const Eigen::Matrix3d strain = 0.5 * (F + F.transpose()) - Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d sigma = material().calcFirstPiolaStress(F);
    EXPECT_NEAR(material().calcEnergyDensity(F), 0.5 * (sigma.array() * strain.array()).sum(),
                1e-12 * kE * strain.squaredNorm());
    EXPECT_EQ(material().calcFirstPiolaTangent(F), A0);
  }
}

}  // namespace
}  // namespace jawsim::test
