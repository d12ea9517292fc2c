// Uncoupled Mooney-Rivlin against closed forms: uniaxial tension and compression,
// equibiaxial tension and simple shear, at finite κ (the lateral-free condition solved
// exactly) and in the incompressible limit κ → ∞.
//
// The reference Cauchy stresses here are derived independently of the material code, from the
// principal-stretch form of the energy (Ogden 1984; Holzapfel 2000, eq. 6.85):
//   W(λ1, λ2, λ3) = C1 (J^(−2/3) I1 − 3) + C2 (J^(−4/3) I2 − 3) + U(J),
//   I1 = Σ λi², I2 = λ1²λ2² + λ2²λ3² + λ3²λ1², J = λ1 λ2 λ3,
//   σi = (λi / J) ∂W/∂λi
//      = (1/J) [C1 J^(−2/3) (2λi² − ⅔ I1) + C2 J^(−4/3) (2λi² (I1 − λi²) − ⁴⁄₃ I2)] + U'(J),
// using λi ∂J/∂λi = J, λi ∂I1/∂λi = 2λi², λi ∂I2/∂λi = 2λi² (I1 − λi²).

#include <cmath>
#include <functional>
#include <vector>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"

namespace jawsim::test {
namespace {

using fem::MooneyRivlinMaterial;
using fem::VolumetricEnergy;
using fem::VolumetricLaw;

struct MooneyRivlinParameters {
  double c1, c2, kappa;
  VolumetricLaw law;
};

// U'(J) of the two laws, written out here rather than taken from VolumetricEnergy.
double volumetricPressure(const MooneyRivlinParameters& m, double J) {
  return m.law == VolumetricLaw::kQuadratic ? m.kappa * (J - 1) : m.kappa * std::log(J) / J;
}

// The principal Cauchy stresses for principal stretches `stretch` (formula in the header).
Eigen::Vector3d principalCauchyStress(const MooneyRivlinParameters& m,
                                      const Eigen::Vector3d& stretch) {
  const Eigen::Vector3d sq = stretch.array().square();
  const double J = stretch.prod();
  const double I1 = sq.sum();
  const double I2 = sq[0] * sq[1] + sq[1] * sq[2] + sq[2] * sq[0];
  const double j23 = std::pow(J, -2.0 / 3.0);
  const double j43 = j23 * j23;
  Eigen::Vector3d sigma;
  for (int i = 0; i < 3; ++i) {
    sigma[i] = (m.c1 * j23 * (2 * sq[i] - 2.0 / 3.0 * I1) +
                m.c2 * j43 * (2 * sq[i] * (I1 - sq[i]) - 4.0 / 3.0 * I2)) /
                   J +
               volumetricPressure(m, J);
  }
  return sigma;
}

// Newton's method on one scalar unknown x > 0 with a central-difference derivative: the
// residual functions here are smooth closed forms, so this converges quadratically. It stops
// once a step changes x by less than 1e-14 relative: with quadratic convergence the iterate
// after that step is accurate to rounding. (A residual test would have to know the rounding
// level of the residual, ε κ, which grows with κ.)
double solveScalar(const std::function<double(double)>& residual, double x0) {
  double x = x0;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double h = 1e-6 * x;
    const double slope = (residual(x + h) - residual(x - h)) / (2 * h);
    const double step = residual(x) / slope;
    x -= step;
    if (std::abs(step) <= 1e-14 * x) return x;
  }
  ADD_FAILURE() << "Newton did not converge";
  return x;
}

MooneyRivlinMaterial makeMaterial(const MooneyRivlinParameters& m) {
  return MooneyRivlinMaterial(m.c1, m.c2, VolumetricEnergy(m.law, m.kappa));
}

Eigen::Matrix3d materialCauchyStress(const fem::Material& material, const Eigen::Matrix3d& F) {
  return calcCauchyStress(material.calcFirstPiolaStress(F), F);
}

// Uniaxial stress along z: stretches (a, a, λ) with the lateral stretch a from σ1 = 0.
double solveLateralStretchClosedForm(const MooneyRivlinParameters& m, double stretch) {
  return solveScalar(
      [&](double a) { return principalCauchyStress(m, Eigen::Vector3d(a, a, stretch))[0]; },
      1 / std::sqrt(stretch));
}

// The same lateral-free condition solved on the material itself: Newton on P_xx(a) with the
// material's own tangent, d P_xx / d a = A(xx, xx) + A(xx, yy) (P_xx = 0 ⇔ σ_xx = 0 for
// diagonal F).
double solveLateralStretchWithMaterial(const fem::Material& material, double stretch) {
  double a = 1 / std::sqrt(stretch);
  for (int iteration = 0; iteration < 50; ++iteration) {
    const Eigen::Matrix3d F = Eigen::Vector3d(a, a, stretch).asDiagonal();
    Eigen::Matrix3d P;
    fem::Matrix9d A;
    material.calcStressAndTangent(F, &P, &A);
    const double step = P(0, 0) / (A(fem::vecIndex(0, 0), fem::vecIndex(0, 0)) +
                                   A(fem::vecIndex(0, 0), fem::vecIndex(1, 1)));
    a -= step;
    if (std::abs(step) <= 1e-14 * a) return a;  // as in solveScalar
  }
  ADD_FAILURE() << "Newton on the material did not converge";
  return a;
}

double incompressibleUniaxialStress(double c1, double c2, double stretch) {
  return 2 * (stretch * stretch - 1 / stretch) * (c1 + c2 / stretch);
}

double incompressibleEquibiaxialStress(double c1, double c2, double stretch) {
  return 2 * (stretch * stretch - std::pow(stretch, -4)) * (c1 + stretch * stretch * c2);
}

// --- The literature reference value ---------------------------------------------------------

TEST(MooneyRivlinClosedForm, ReferenceUniaxialValue) {
  // C1 = 1, C2 = 0.5, κ = 1000, logarithmic U, λ = 1.5: σzz = 4.21034 (issue 2's reference).
  const MooneyRivlinParameters m{1.0, 0.5, 1000.0, VolumetricLaw::kLogarithmic};
  const MooneyRivlinMaterial material = makeMaterial(m);
  const double a = solveLateralStretchWithMaterial(material, 1.5);
  const Eigen::Matrix3d sigma =
      materialCauchyStress(material, Eigen::Vector3d(a, a, 1.5).asDiagonal());
  EXPECT_NEAR(sigma(2, 2), 4.21034, 1e-5);
  EXPECT_NEAR(principalCauchyStress(m, Eigen::Vector3d(a, a, 1.5))[2], 4.21034, 1e-5);
}

// --- Uniaxial tension and compression at finite κ ------------------------------------------

struct UniaxialCase {
  double stretch;
  MooneyRivlinParameters m;
};

class MooneyRivlinUniaxial : public ::testing::TestWithParam<UniaxialCase> {};

TEST_P(MooneyRivlinUniaxial, MatchesTheClosedFormWithTheLateralFreeConditionSolved) {
  const UniaxialCase& c = GetParam();
  const MooneyRivlinMaterial material = makeMaterial(c.m);
  const double a_closed_form = solveLateralStretchClosedForm(c.m, c.stretch);
  const double a_material = solveLateralStretchWithMaterial(material, c.stretch);
  EXPECT_NEAR(a_material, a_closed_form, 1e-12);

  const Eigen::Vector3d sigma_expected =
      principalCauchyStress(c.m, Eigen::Vector3d(a_closed_form, a_closed_form, c.stretch));
  // In the principal frame, and in a rotated frame (exercises the off-diagonal terms).
  const Eigen::Matrix3d F = Eigen::Vector3d(a_closed_form, a_closed_form, c.stretch).asDiagonal();
  const Eigen::Matrix3d Q = makeRotation(0.9, Eigen::Vector3d(1, 2, 3));
  for (const Eigen::Matrix3d& R : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), Q}) {
    const Eigen::Matrix3d sigma = R.transpose() * materialCauchyStress(material, R * F * R.transpose()) * R;
    const double scale = std::abs(sigma_expected[2]);
    EXPECT_NEAR(sigma(2, 2), sigma_expected[2], 1e-11 * scale);
    EXPECT_NEAR(sigma(0, 0), 0.0, 1e-11 * scale);
    EXPECT_NEAR(sigma(1, 1), 0.0, 1e-11 * scale);
    EXPECT_NEAR(sigma(0, 1), 0.0, 1e-11 * scale);
    EXPECT_NEAR(sigma(1, 2), 0.0, 1e-11 * scale);
  }
  // Tension pulls, compression pushes; a finite κ lets the volume change with the load sign.
  const double J = a_closed_form * a_closed_form * c.stretch;
  if (c.stretch > 1) {
    EXPECT_GT(sigma_expected[2], 0);
    EXPECT_GT(J, 1);
  } else {
    EXPECT_LT(sigma_expected[2], 0);
    EXPECT_LT(J, 1);
  }
}

INSTANTIATE_TEST_SUITE_P(
    TensionAndCompression, MooneyRivlinUniaxial,
    ::testing::Values(UniaxialCase{1.5, {1.0, 0.5, 1000.0, VolumetricLaw::kLogarithmic}},
                      UniaxialCase{1.5, {1.0, 0.5, 1000.0, VolumetricLaw::kQuadratic}},
                      UniaxialCase{2.5, {1.0, 0.5, 10.0, VolumetricLaw::kLogarithmic}},
                      UniaxialCase{0.7, {1.0, 0.5, 1000.0, VolumetricLaw::kLogarithmic}},
                      UniaxialCase{0.7, {1.0, 0.5, 1000.0, VolumetricLaw::kQuadratic}},
                      UniaxialCase{0.4, {1.0, 0.5, 10.0, VolumetricLaw::kQuadratic}},
                      UniaxialCase{1.2, {9e5, 9e2, 9e7, VolumetricLaw::kQuadratic}},
                      UniaxialCase{0.8, {9e5, 9e2, 9e7, VolumetricLaw::kLogarithmic}}));

// --- The incompressible limit ---------------------------------------------------------------

class MooneyRivlinIncompressibleLimit : public ::testing::TestWithParam<VolumetricLaw> {};

TEST_P(MooneyRivlinIncompressibleLimit, UniaxialStressConvergesAsKappaGrows) {
  const double c1 = 1.0, c2 = 0.5;
  for (double stretch : {1.5, 0.7}) {
    const double limit = incompressibleUniaxialStress(c1, c2, stretch);
    double previous_error = 0;
    for (double kappa : {1e3, 1e4, 1e5, 1e6}) {
      const MooneyRivlinMaterial material =
          makeMaterial({c1, c2, kappa, GetParam()});
      const double a = solveLateralStretchWithMaterial(material, stretch);
      const double sigma =
          materialCauchyStress(material, Eigen::Vector3d(a, a, stretch).asDiagonal())(2, 2);
      const double error = std::abs(sigma - limit);
      // The volume change, and with it the error, is O(σ/κ): a tenfold κ cuts it tenfold
      // (from κ/μ ≈ 300 on; below that the higher-order terms still show).
      if (previous_error > 0) {
        EXPECT_NEAR(previous_error / error, 10.0, 1.0) << "κ = " << kappa << ", λ = " << stretch;
      }
      EXPECT_LT(error, 50 * std::abs(limit) / kappa) << "κ = " << kappa;
      previous_error = error;
    }
    EXPECT_LT(previous_error, 1e-4 * std::abs(limit));
  }
}

TEST_P(MooneyRivlinIncompressibleLimit, EquibiaxialStressConvergesAsKappaGrows) {
  const double c1 = 1.0, c2 = 0.5, stretch = 1.3;
  const double limit = incompressibleEquibiaxialStress(c1, c2, stretch);
  double previous_error = 0;
  for (double kappa : {1e3, 1e4, 1e5, 1e6}) {
    const MooneyRivlinParameters m{c1, c2, kappa, GetParam()};
    const double c = solveScalar(
        [&](double t) { return principalCauchyStress(m, Eigen::Vector3d(stretch, stretch, t))[2]; },
        1 / (stretch * stretch));
    const double sigma = materialCauchyStress(makeMaterial(m),
                                              Eigen::Vector3d(stretch, stretch, c).asDiagonal())(0, 0);
    const double error = std::abs(sigma - limit);
    if (previous_error > 0) {
      EXPECT_NEAR(previous_error / error, 10.0, 1.0) << "κ = " << kappa;
    }
    previous_error = error;
  }
  EXPECT_LT(previous_error, 1e-4 * limit);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, MooneyRivlinIncompressibleLimit,
                         ::testing::Values(VolumetricLaw::kQuadratic, VolumetricLaw::kLogarithmic),
                         [](const ::testing::TestParamInfo<VolumetricLaw>& law) {
                           return fem::toString(law.param);
                         });

// --- Equibiaxial tension at finite κ --------------------------------------------------------

TEST(MooneyRivlinClosedForm, EquibiaxialTensionWithTheThicknessFreeConditionSolved) {
  for (VolumetricLaw law : {VolumetricLaw::kQuadratic, VolumetricLaw::kLogarithmic}) {
    for (double stretch : {1.2, 1.6, 0.85}) {
      const MooneyRivlinParameters m{1.0, 0.5, 1000.0, law};
      const double c = solveScalar(
          [&](double t) { return principalCauchyStress(m, Eigen::Vector3d(stretch, stretch, t))[2]; },
          1 / (stretch * stretch));
      const Eigen::Vector3d expected = principalCauchyStress(m, Eigen::Vector3d(stretch, stretch, c));
      const Eigen::Matrix3d sigma = materialCauchyStress(
          makeMaterial(m), Eigen::Vector3d(stretch, stretch, c).asDiagonal());
      const double scale = std::abs(expected[0]);
      EXPECT_NEAR(sigma(0, 0), expected[0], 1e-11 * scale);
      EXPECT_NEAR(sigma(1, 1), expected[0], 1e-11 * scale);
      EXPECT_NEAR(sigma(2, 2), 0.0, 1e-11 * scale);
      // Close to, but not at, the incompressible value: κ/μ = 333 here.
      const double limit = incompressibleEquibiaxialStress(m.c1, m.c2, stretch);
      EXPECT_NEAR(expected[0], limit, 0.05 * std::abs(limit));
      EXPECT_NE(expected[0], limit);
    }
  }
}

// --- Simple shear ---------------------------------------------------------------------------
// F = I + γ e_x ⊗ e_y has J = 1 exactly, so U'(1) = 0 and only the isochoric part acts. From
// σ = 2 dev[(C1 + C2 I1) B − C2 B²] with B = F Fᵀ:
//   σxy = 2γ (C1 + C2),  σxx = ⅔ γ² (2C1 + C2),  σyy = −⅔ γ² (C1 + 2C2),  σzz = ⅔ γ² (C2 − C1),
// σxz = σyz = 0, and the universal relation σxx − σyy = γ σxy.

TEST(MooneyRivlinClosedForm, SimpleShear) {
  for (VolumetricLaw law : {VolumetricLaw::kQuadratic, VolumetricLaw::kLogarithmic}) {
    for (double gamma : {0.05, 0.5, 1.0, 2.0, -1.3}) {
      const double c1 = 1.0, c2 = 0.5;
      const MooneyRivlinMaterial material = makeMaterial({c1, c2, 1000.0, law});
      Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
      F(0, 1) = gamma;
      const Eigen::Matrix3d sigma = materialCauchyStress(material, F);
      const double tolerance = 1e-12 * (1 + gamma * gamma);
      EXPECT_NEAR(sigma(0, 1), 2 * gamma * (c1 + c2), tolerance);
      EXPECT_NEAR(sigma(1, 0), 2 * gamma * (c1 + c2), tolerance);
      EXPECT_NEAR(sigma(0, 0), 2.0 / 3.0 * gamma * gamma * (2 * c1 + c2), tolerance);
      EXPECT_NEAR(sigma(1, 1), -2.0 / 3.0 * gamma * gamma * (c1 + 2 * c2), tolerance);
      EXPECT_NEAR(sigma(2, 2), 2.0 / 3.0 * gamma * gamma * (c2 - c1), tolerance);
      EXPECT_NEAR(sigma(0, 2), 0.0, tolerance);
      EXPECT_NEAR(sigma(1, 2), 0.0, tolerance);
      EXPECT_NEAR(sigma(0, 0) - sigma(1, 1), gamma * sigma(0, 1), tolerance);
      // The shear response is linear in γ at every amount of shear: μ = 2(C1 + C2).
      EXPECT_NEAR(sigma(0, 1) / gamma, material.getShearModulus(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace jawsim::test
