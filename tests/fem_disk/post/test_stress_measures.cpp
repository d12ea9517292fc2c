// Stress measures against closed forms: von Mises of the classical states, principal stresses of
// rotated diagonal tensors, and Cauchy stress from a neo-Hookean P written out here.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/post/stress_measures.h"

namespace jawsim::fem {
namespace {

Eigen::Matrix3d makeRandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

TEST(StressMeasures, VonMisesOfUniaxialShearAndHydrostaticStates) {
  std::mt19937 rng(1);
  for (const double s : {3.5e6, -2.0e5, 1.0}) {
    const Eigen::Matrix3d uniaxial = Eigen::Vector3d(s, 0, 0).asDiagonal();
    EXPECT_NEAR(calcVonMisesStress(uniaxial), std::abs(s), 1e-12 * std::abs(s));
    // Invariant: the same state in rotated axes.
    const Eigen::Matrix3d R = makeRandomRotation(rng);
    EXPECT_NEAR(calcVonMisesStress(R * uniaxial * R.transpose()), std::abs(s), 1e-12 * std::abs(s));
  }
  const double tau = 4.0e5;
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 1) = shear(1, 0) = tau;
  EXPECT_NEAR(calcVonMisesStress(shear), std::sqrt(3.0) * tau, 1e-9);
  const Eigen::Matrix3d hydrostatic = -7.0e6 * Eigen::Matrix3d::Identity();
  EXPECT_NEAR(calcVonMisesStress(hydrostatic), 0.0, 1e-8);
}

TEST(StressMeasures, VonMisesMatchesTheComponentFormula) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d s;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j <= i; ++j) s(i, j) = s(j, i) = 1e6 * unit(rng);
    const double expected = std::sqrt(0.5 * (std::pow(s(0, 0) - s(1, 1), 2) + std::pow(s(1, 1) - s(2, 2), 2) +
                                             std::pow(s(2, 2) - s(0, 0), 2)) +
                                      3.0 * (s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(2, 0) * s(2, 0)));
    EXPECT_NEAR(calcVonMisesStress(s), expected, 1e-9 * expected);
  }
}

TEST(StressMeasures, PrincipalStressesOfRotatedDiagonalTensorsAreRecoveredInDescendingOrder) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Vector3d d(unit(rng), unit(rng), unit(rng));
    if (trial % 5 == 1) d[1] = d[0];          // a repeated pair
    if (trial % 5 == 2) d.setConstant(d[0]);  // all equal
    if (trial % 5 == 3) d[2] = d[0] + 1e-9;   // nearly repeated
    d *= 1e6;
    const Eigen::Matrix3d R = makeRandomRotation(rng);
    const Eigen::Matrix3d sigma = R * d.asDiagonal() * R.transpose();
    std::sort(d.data(), d.data() + 3, [](double p, double q) { return p > q; });
    const Eigen::Vector3d principal = calcPrincipalStresses(sigma);
    EXPECT_LT((principal - d).norm(), 1e-9 * 1e6) << "expected " << d.transpose() << " got " << principal.transpose();
    EXPECT_GE(principal[0], principal[1]);
    EXPECT_GE(principal[1], principal[2]);
    EXPECT_EQ(calcMaxPrincipalStress(sigma), principal[0]);
    // The largest magnitude, signed: the sorted d's end of larger |d_i|.
    const double max_abs = std::abs(d[2]) > std::abs(d[0]) ? d[2] : d[0];
    EXPECT_NEAR(calcMaxAbsPrincipalStress(sigma), max_abs, 1e-9 * 1e6);
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

TEST(StressMeasures, MaxAbsPrincipalStressOfCompressionTensionAndShear) {
  // Compression under a small lateral tension: the compression, negative.
  EXPECT_EQ(calcMaxAbsPrincipalStress(Eigen::Vector3d(1e4, 0, -5e5).asDiagonal()), -5e5);
  EXPECT_EQ(calcMaxPrincipalStress(Eigen::Vector3d(1e4, 0, -5e5).asDiagonal()), 1e4);
  // Tension over a smaller compression: the tension.
  EXPECT_EQ(calcMaxAbsPrincipalStress(Eigen::Vector3d(-1e4, 2e5, 0).asDiagonal()), 2e5);
  // Hydrostatic pressure p: −p (every principal stress is).
  EXPECT_NEAR(calcMaxAbsPrincipalStress(-3e6 * Eigen::Matrix3d::Identity()), -3e6, 1e-6);
  // Pure shear τ: principal stresses ±τ, a tie resolved to +τ.
  Eigen::Matrix3d shear = Eigen::Matrix3d::Zero();
  shear(0, 2) = shear(2, 0) = 4e5;
  EXPECT_NEAR(std::abs(calcMaxAbsPrincipalStress(shear)), 4e5, 1e-6);
}

// Compressible neo-Hookean, written independently of the library's materials:
// P = μ (F − F⁻ᵀ) + λ ln J F⁻ᵀ, whose Cauchy stress is σ = μ/J (F Fᵀ − I) + λ ln J / J · I.
TEST(StressMeasures, CauchyStressFromANeoHookeanPiolaStressIsSymmetricAndMatchesTheClosedForm) {
  const double mu = 3.0e5, lambda = 1.2e6;
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-0.3, 0.3);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 9; ++i) F(i) += unit(rng);
    const double J = F.determinant();
    if (J <= 0.1) continue;
    const Eigen::Matrix3d F_inverse_transpose = F.inverse().transpose();
    const Eigen::Matrix3d P = mu * (F - F_inverse_transpose) + lambda * std::log(J) * F_inverse_transpose;
    const Eigen::Matrix3d expected =
        mu / J * (F * F.transpose() - Eigen::Matrix3d::Identity()) + lambda * std::log(J) / J * Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d sigma = calcCauchyStress(P, F);
    const double scale = expected.norm() + mu;
    EXPECT_LT((sigma - expected).norm(), 1e-12 * scale);
    EXPECT_LT((sigma - sigma.transpose()).norm(), 1e-12 * scale);
    ++checked;
  }
  EXPECT_GT(checked, 150);
}

TEST(StressMeasures, CauchyStressOfAHandWorkedStretchAndAnUnsymmetricPiolaStressIsKept) {
  // F = diag(2, 1, 1), P = diag(4, 1, 1): σ = P Fᵀ / J = diag(4·2, 1, 1) / 2.
  const Eigen::Matrix3d F = Eigen::Vector3d(2, 1, 1).asDiagonal();
  const Eigen::Matrix3d P = Eigen::Vector3d(4, 1, 1).asDiagonal();
  EXPECT_LT((calcCauchyStress(P, F) - Eigen::Matrix3d(Eigen::Vector3d(4, 0.5, 0.5).asDiagonal())).norm(), 1e-15);
  // A P that no hyperelastic material could give (P Fᵀ not symmetric) stays visible.
  Eigen::Matrix3d wrong_P = Eigen::Matrix3d::Zero();
  wrong_P(0, 1) = 1.0;
  const Eigen::Matrix3d sigma = calcCauchyStress(wrong_P, Eigen::Matrix3d::Identity());
  EXPECT_EQ(sigma(0, 1), 1.0);
  EXPECT_EQ(sigma(1, 0), 0.0);
}

TEST(StressMeasures, NonFiniteStressesAndInvertedDeformationsAreInputErrors) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix3d bad = Eigen::Matrix3d::Identity();
  bad(1, 2) = nan;
  EXPECT_THROW(calcVonMisesStress(bad), InputError);
  EXPECT_THROW(calcPrincipalStresses(bad), InputError);
  EXPECT_THROW(calcMaxPrincipalStress(bad), InputError);
  EXPECT_THROW(calcMaxAbsPrincipalStress(bad), InputError);
  EXPECT_THROW(calcCauchyStress(bad, Eigen::Matrix3d::Identity()), InputError);
  EXPECT_THROW(calcCauchyStress(Eigen::Matrix3d::Identity(), bad), InputError);
  const Eigen::Matrix3d inverted = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  EXPECT_THROW(calcCauchyStress(Eigen::Matrix3d::Identity(), inverted), InputError);
  EXPECT_THROW(calcCauchyStress(Eigen::Matrix3d::Identity(), Eigen::Matrix3d::Zero()), InputError);
}

}  // namespace
}  // namespace jawsim::fem
