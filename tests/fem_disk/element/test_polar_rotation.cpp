// The polar rotation of F = R U against known factors, and its input checks.
#include "jawsim/fem_disk/element/polar_rotation.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace jawsim::fem {
namespace {

TEST(PolarRotation, RecoversTheRotationOfAKnownStretch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Matrix3d Q =
        Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    // U symmetric positive definite with stretches from 0.3 to 2 (strong compression included).
    const Eigen::Matrix3d B = Eigen::Matrix3d::Random();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(B + B.transpose());
    const Eigen::Vector3d stretches(0.3 + 0.05 * trial / 50.0, 1.0 + 0.2 * u(rng), 2.0);
    const Eigen::Matrix3d U = eigen.eigenvectors() * stretches.asDiagonal() * eigen.eigenvectors().transpose();
    const Eigen::Matrix3d R = calcPolarRotation(Q * U);
    EXPECT_LT((R - Q).norm(), 1e-12) << "trial " << trial;
    EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-13);
    EXPECT_NEAR(R.determinant(), 1, 1e-13);
  }
}

TEST(PolarRotation, IsTheIdentityForAPureStretch) {
  const Eigen::Matrix3d U = Eigen::Vector3d(0.5, 1.2, 3).asDiagonal();
  EXPECT_LT((calcPolarRotation(U) - Eigen::Matrix3d::Identity()).norm(), 1e-14);
}

TEST(PolarRotation, RejectsInvertedAndNonFiniteDeformations) {
  EXPECT_THROW(calcPolarRotation(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()), std::invalid_argument);
  EXPECT_THROW(calcPolarRotation(Eigen::Matrix3d::Zero()), std::invalid_argument);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(calcPolarRotation(nan), std::invalid_argument);
}

}  // namespace
}  // namespace jawsim::fem
