// Compressible neo-Hookean (FEBio form) against closed forms: hydrostatic deformation,
// uniaxial strain, and uniaxial stress with the lateral-free condition solved exactly.
//
// Independent reference, from the principal-stretch form of the energy
//   W = μ/2 (Σ λi² − 3) − μ ln J + λ/2 (ln J)²,   σi = (λi / J) ∂W/∂λi
//     = [μ (λi² − 1) + λ ln J] / J                  (Bonet & Wood 2008, eq. 6.29).

#include <cmath>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/neo_hookean.h"

namespace jawsim::test {
namespace {

constexpr double kYoungsModulus = 2.6e6;  // Pa
constexpr double kPoissonRatio = 0.3;
constexpr double kMu = 1e6;               // E / (2(1 + ν)) [Pa]
constexpr double kLambda = 1.5e6;         // E ν / ((1 + ν)(1 − 2ν)) [Pa]

Eigen::Vector3d principalCauchyStress(const Eigen::Vector3d& stretch) {
  const double J = stretch.prod();
  return ((kMu * (stretch.array().square() - 1)) + kLambda * std::log(J)) / J;
}

Eigen::Matrix3d materialCauchyStress(const Eigen::Matrix3d& F) {
  const fem::NeoHookeanMaterial material(kYoungsModulus, kPoissonRatio);
  return calcCauchyStress(material.calcFirstPiolaStress(F), F);
}

TEST(NeoHookeanClosedForm, HydrostaticDeformation) {
  for (double s : {0.3, 0.8, 1.0, 1.25, 2.0}) {
    // σ = [μ (s² − 1) + 3λ ln s] / s³ on every axis, no shear.
    const double expected = (kMu * (s * s - 1) + 3 * kLambda * std::log(s)) / (s * s * s);
    const Eigen::Matrix3d sigma = materialCauchyStress(s * Eigen::Matrix3d::Identity());
    EXPECT_LE((sigma - expected * Eigen::Matrix3d::Identity()).norm(),
              1e-12 * std::max(kMu, std::abs(expected)))
        << "s = " << s;
  }
}

TEST(NeoHookeanClosedForm, UniaxialStrain) {
  for (double stretch : {0.5, 0.9, 1.1, 1.8}) {
    const Eigen::Matrix3d F = Eigen::Vector3d(1, 1, stretch).asDiagonal();
    const Eigen::Matrix3d sigma = materialCauchyStress(F);
    const double ln = std::log(stretch);
    EXPECT_NEAR(sigma(2, 2), (kMu * (stretch * stretch - 1) + kLambda * ln) / stretch, 1e-12 * kMu);
    EXPECT_NEAR(sigma(0, 0), kLambda * ln / stretch, 1e-12 * kMu);
    EXPECT_NEAR(sigma(1, 1), kLambda * ln / stretch, 1e-12 * kMu);
    EXPECT_NEAR(sigma(0, 1), 0.0, 1e-12 * kMu);
  }
}

TEST(NeoHookeanClosedForm, UniaxialStressWithTheLateralFreeConditionSolved) {
  for (double stretch : {0.6, 0.95, 1.05, 1.5, 2.5}) {
    // Lateral-free: σ1 = 0 ⇔ μ (a² − 1) + λ ln(a² λ_z) = 0. Newton with the exact derivative
    // 2μa + 2λ/a, from the contraction estimate a = λ_z^(−ν).
    double a = std::pow(stretch, -kPoissonRatio);
    for (int iteration = 0; iteration < 50; ++iteration) {
      const double residual = kMu * (a * a - 1) + kLambda * std::log(a * a * stretch);
      const double step = residual / (2 * kMu * a + 2 * kLambda / a);
      a -= step;
      if (std::abs(step) <= 1e-15 * a) break;
    }
    const Eigen::Vector3d expected = principalCauchyStress(Eigen::Vector3d(a, a, stretch));
    ASSERT_NEAR(expected[0], 0.0, 1e-8 * kMu);
    // σ_z = σ_z − σ_x = μ (λ_z² − a²) / J.
    EXPECT_NEAR(expected[2], kMu * (stretch * stretch - a * a) / (a * a * stretch), 1e-8 * kMu);
    const Eigen::Matrix3d sigma = materialCauchyStress(Eigen::Vector3d(a, a, stretch).asDiagonal());
    EXPECT_NEAR(sigma(2, 2), expected[2], 1e-11 * kMu) << "λ = " << stretch;
    EXPECT_NEAR(sigma(0, 0), 0.0, 1e-8 * kMu);
    // Small stretches: σ_z → E (λ − 1) and a → 1 − ν (λ − 1).
    if (std::abs(stretch - 1) < 0.1) {
      EXPECT_NEAR(sigma(2, 2) / (kYoungsModulus * (stretch - 1)), 1.0, 0.1);
      EXPECT_NEAR((1 - a) / (stretch - 1), kPoissonRatio, 0.05);
    }
  }
}

}  // namespace
}  // namespace jawsim::test
