// U(J), U'(J), U''(J) of both volumetric laws: closed forms, central-difference derivative
// checks from near inversion to strong expansion, J ≤ 0 → NaN, parsing, and bad κ.

#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"
#include "support/finite_difference.h"

namespace jawsim::test {
namespace {

using fem::VolumetricEnergy;
using fem::VolumetricLaw;

constexpr double kBulkModulus = 7.5;  // Pa
const double kVolumeRatios[] = {1e-2, 0.05, 0.3, 0.7, 0.95, 1.0, 1.05, 1.4, 3.0, 10.0};

class VolumetricLaws : public ::testing::TestWithParam<VolumetricLaw> {};

TEST_P(VolumetricLaws, PressureAndItsDerivativeAreDerivativesOfTheEnergy) {
  const VolumetricEnergy U(GetParam(), kBulkModulus);
  const int checks_before = derivativeChecksRun();
  int checks = 0;
  for (double J : kVolumeRatios) {
    // Step relative to J: U varies on the scale J (ln J, 1/J), so h = 1e-6 J keeps the
    // truncation error ≈ 1e-12 relative and rounding ≈ 1e-10 relative; tolerance 1e-7.
    const double h = 1e-6 * J;
    Eigen::VectorXd x(1);
    x[0] = J;
    const double dU = calcNumericalGradient(
        [&](const Eigen::VectorXd& y) { return U.calcEnergy(y[0]); }, x, h / std::max(1.0, J))[0];
    const double d2U = calcNumericalGradient(
        [&](const Eigen::VectorXd& y) { return U.calcPressure(y[0]); }, x, h / std::max(1.0, J))[0];
    checks += 2;
    EXPECT_NEAR(U.calcPressure(J), dU, 1e-7 * std::max(std::abs(dU), kBulkModulus * 1e-3))
        << "J = " << J;
    EXPECT_NEAR(U.calcPressureDerivative(J), d2U, 1e-7 * std::abs(d2U)) << "J = " << J;
  }
  EXPECT_EQ(derivativeChecksRun() - checks_before, checks);
}

TEST_P(VolumetricLaws, RestStateHasNoEnergyNoPressureAndStiffnessKappa) {
  const VolumetricEnergy U(GetParam(), kBulkModulus);
  EXPECT_EQ(U.calcEnergy(1.0), 0.0);
  EXPECT_EQ(U.calcPressure(1.0), 0.0);
  EXPECT_DOUBLE_EQ(U.calcPressureDerivative(1.0), kBulkModulus);
  EXPECT_EQ(U.getBulkModulus(), kBulkModulus);
  EXPECT_EQ(U.getLaw(), GetParam());
}

TEST_P(VolumetricLaws, InvertedVolumeGivesNaN) {
  const VolumetricEnergy U(GetParam(), kBulkModulus);
  for (double J : {0.0, -1e-3, -2.0}) {
    EXPECT_TRUE(std::isnan(U.calcEnergy(J))) << J;
    EXPECT_TRUE(std::isnan(U.calcPressure(J))) << J;
    EXPECT_TRUE(std::isnan(U.calcPressureDerivative(J))) << J;
  }
}

INSTANTIATE_TEST_SUITE_P(BothLaws, VolumetricLaws,
                         ::testing::Values(VolumetricLaw::kQuadratic, VolumetricLaw::kLogarithmic),
                         [](const ::testing::TestParamInfo<VolumetricLaw>& law) {
                           return fem::toString(law.param);
                         });

TEST(VolumetricEnergy, ClosedForms) {
  const VolumetricEnergy quadratic(VolumetricLaw::kQuadratic, 4.0);
  const VolumetricEnergy logarithmic(VolumetricLaw::kLogarithmic, 4.0);
  const double J = 1.7;
  EXPECT_DOUBLE_EQ(quadratic.calcEnergy(J), 2.0 * 0.7 * 0.7);
  EXPECT_DOUBLE_EQ(quadratic.calcPressure(J), 4.0 * 0.7);
  EXPECT_DOUBLE_EQ(logarithmic.calcEnergy(J), 2.0 * std::log(J) * std::log(J));
  EXPECT_DOUBLE_EQ(logarithmic.calcPressure(J), 4.0 * std::log(J) / J);
  EXPECT_DOUBLE_EQ(logarithmic.calcPressureDerivative(J), 4.0 * (1 - std::log(J)) / (J * J));
}

TEST(VolumetricEnergy, ParsesAndPrintsTheLawNames) {
  EXPECT_EQ(fem::parseVolumetricLaw("quadratic", "x"), VolumetricLaw::kQuadratic);
  EXPECT_EQ(fem::parseVolumetricLaw("logarithmic", "x"), VolumetricLaw::kLogarithmic);
  EXPECT_EQ(fem::toString(VolumetricLaw::kQuadratic), "quadratic");
  EXPECT_EQ(fem::toString(VolumetricLaw::kLogarithmic), "logarithmic");
  try {
    fem::parseVolumetricLaw("cubic", "disk.urdf:12");
    FAIL() << "an unknown law must throw";
  } catch (const fem::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("disk.urdf:12"), std::string::npos) << message;
    EXPECT_NE(message.find("'cubic'"), std::string::npos) << message;
    EXPECT_NE(message.find("Fix:"), std::string::npos) << message;
  }
}

TEST(VolumetricEnergy, RejectsABulkModulusThatIsNotPositiveAndFinite) {
  for (double kappa : {0.0, -9e7, -1e-9, std::nan(""), std::numeric_limits<double>::infinity()}) {
    try {
      VolumetricEnergy(VolumetricLaw::kLogarithmic, kappa);
      FAIL() << "κ = " << kappa << " must be rejected";
    } catch (const fem::InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("bulk modulus κ"), std::string::npos) << message;
      EXPECT_NE(message.find("κ > 0"), std::string::npos) << message;
    }
  }
  // The value is printed legibly, not as std::to_string's "-0.000000".
  try {
    VolumetricEnergy(VolumetricLaw::kQuadratic, -1e-9);
    FAIL();
  } catch (const fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("κ = -1e-09 Pa"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jawsim::test
