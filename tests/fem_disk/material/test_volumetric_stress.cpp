// The shared volumetric stress/tangent (volumetric_stress.h): cof F, ∂(cof F)/∂F, and
// addVolumetricStressAndTangent against central differences of U(det F), for both laws,
// plus its accumulate-not-overwrite contract.

#include <random>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"
#include "jawsim/fem_disk/material/volumetric_stress.h"
#include "support/finite_difference.h"

namespace jawsim::test {
namespace {

using fem::Matrix9d;
using fem::VolumetricEnergy;
using fem::VolumetricLaw;

// Same step/tolerance reasoning as test_material_derivatives.cpp.
constexpr double kFdStep = 1e-6;
constexpr double kFdRelativeTolerance = 1e-6;

TEST(Cofactor, EqualsDeterminantTimesInverseTranspose) {
  for (const Eigen::Matrix3d& F : makeDeformationSamples()) {
    const Eigen::Matrix3d H = fem::calcCofactor(F);
    EXPECT_LE(relativeError(H, F.determinant() * F.inverse().transpose()), 1e-12);
    EXPECT_NEAR(F.col(0).dot(H.col(0)), F.determinant(), 1e-14);
  }
}

TEST(Cofactor, DerivativeMatchesFiniteDifferencesForEveryF) {
  // Including inverted and singular F: the formula has no inverse in it.
  std::vector<Eigen::Matrix3d> samples = makeDeformationSamples();
  samples.push_back(Eigen::Vector3d(1.0, 2.0, -0.5).asDiagonal());
  Eigen::Matrix3d singular = Eigen::Matrix3d::Random();
  singular.col(2) = singular.col(0) + singular.col(1);
  samples.push_back(singular);
  const int checks_before = derivativeChecksRun();
  for (const Eigen::Matrix3d& F : samples) {
    Matrix9d dH = Matrix9d::Zero();
    fem::addCofactorDerivative(F, 1.0, &dH);
    const Eigen::MatrixXd dH_fd = calcNumericalJacobian(
        [](const Eigen::VectorXd& x) { return toVec(fem::calcCofactor(fromVec(x))); }, toVec(F),
        kFdStep);
    // cof F is quadratic in F: central differences are exact up to rounding.
    EXPECT_LE(relativeError(dH, dH_fd), 1e-8);
    EXPECT_EQ(dH, dH.transpose());  // symmetric entry by entry (∂²J/∂F∂F)
  }
  EXPECT_EQ(derivativeChecksRun() - checks_before, static_cast<int>(samples.size()));
}

class VolumetricStress : public ::testing::TestWithParam<VolumetricLaw> {};

TEST_P(VolumetricStress, StressAndTangentAreDerivativesOfUOfDetF) {
  const VolumetricEnergy U(GetParam(), 3.0);
  const auto stress = [&](const Eigen::Matrix3d& F) {
    Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
    Matrix9d A = Matrix9d::Zero();
    const double J = F.determinant();
    fem::addVolumetricStressAndTangent(F, J, U.calcPressure(J), U.calcPressureDerivative(J), &P,
                                       &A);
    return P;
  };
  const std::vector<Eigen::Matrix3d> samples = makeDeformationSamples();
  const int checks_before = derivativeChecksRun();
  for (const Eigen::Matrix3d& F : samples) {
    const double J = F.determinant();
    Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
    Matrix9d A = Matrix9d::Zero();
    fem::addVolumetricStressAndTangent(F, J, U.calcPressure(J), U.calcPressureDerivative(J), &P,
                                       &A);
    const Eigen::VectorXd P_fd = calcNumericalGradient(
        [&](const Eigen::VectorXd& x) { return U.calcEnergy(fromVec(x).determinant()); }, toVec(F),
        kFdStep);
    const Eigen::MatrixXd A_fd = calcNumericalJacobian(
        [&](const Eigen::VectorXd& x) { return toVec(stress(fromVec(x))); }, toVec(F), kFdStep);
    // At J = 1 (up to rounding) P vanishes and a purely relative error is meaningless:
    // measure it against the pressure stress of a 1e-3 volume change, 1e-3 κ |cof F|, there.
    const double floor = 1e-3 * U.getBulkModulus() * fem::calcCofactor(F).norm();
    EXPECT_LT(relativeError(toVec(P), P_fd, floor), kFdRelativeTolerance) << "J = " << J;
    EXPECT_LT(relativeError(A, A_fd), kFdRelativeTolerance) << "J = " << J;
    // The documented form: P = U'(J) J F⁻ᵀ.
    EXPECT_LE(relativeError(P, U.calcPressure(J) * J * F.inverse().transpose(), floor), 1e-12);
  }
  EXPECT_EQ(derivativeChecksRun() - checks_before, 2 * static_cast<int>(samples.size()));
}

TEST_P(VolumetricStress, AccumulatesIntoItsOutputs) {
  const VolumetricEnergy U(GetParam(), 3.0);
  const Eigen::Matrix3d F = makeDeformationSamples()[7];
  const double J = F.determinant();
  Eigen::Matrix3d P_alone = Eigen::Matrix3d::Zero();
  Matrix9d A_alone = Matrix9d::Zero();
  fem::addVolumetricStressAndTangent(F, J, U.calcPressure(J), U.calcPressureDerivative(J),
                                     &P_alone, &A_alone);
  const Eigen::Matrix3d P0 = Eigen::Matrix3d::Random();
  const Matrix9d A0 = Matrix9d::Random();
  Eigen::Matrix3d P = P0;
  Matrix9d A = A0;
  fem::addVolumetricStressAndTangent(F, J, U.calcPressure(J), U.calcPressureDerivative(J), &P, &A);
  EXPECT_LE(relativeError(P, P0 + P_alone), 1e-15);
  EXPECT_LE(relativeError(A, A0 + A_alone), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(BothLaws, VolumetricStress,
                         ::testing::Values(VolumetricLaw::kQuadratic, VolumetricLaw::kLogarithmic),
                         [](const ::testing::TestParamInfo<VolumetricLaw>& law) {
                           return fem::toString(law.param);
                         });

}  // namespace
}  // namespace jawsim::test
