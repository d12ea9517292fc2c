#pragma once
/// @file
/// Shared helpers for the material tests: reproducible deformation-gradient samples that cover
/// J far from 1, near-inversion and large rotations; vec(F) conversions; Cauchy stress.

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "jawsim/fem_disk/material/material.h"

namespace jawsim::test {

using Vector9d = Eigen::Matrix<double, 9, 1>;

/// vec(F) in the column-major layout of `jawsim::fem::vecIndex`.
inline Eigen::VectorXd toVec(const Eigen::Matrix3d& F) {
  return Eigen::Map<const Vector9d>(F.data());
}
inline Eigen::Matrix3d fromVec(const Eigen::VectorXd& v) {
  return Eigen::Map<const Eigen::Matrix3d>(v.data());
}

/// A rotation uniformly distributed on SO(3) (normalised Gaussian quaternion).
inline Eigen::Matrix3d makeRandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> normal(0, 1);
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// The rotation by `angle` [rad] about `axis`.
inline Eigen::Matrix3d makeRotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

/// F = Q₁ diag(s) Q₂ᵀ with random rotations Q₁, Q₂ (so large rotations are included), random
/// anisotropic principal stretches s, scaled so that det F = J exactly (up to rounding).
inline Eigen::Matrix3d makeDeformation(double J, double anisotropy, std::mt19937& rng) {
  std::normal_distribution<double> normal(0, anisotropy);
  Eigen::Vector3d log_stretch(normal(rng), normal(rng), normal(rng));
  log_stretch.array() += (std::log(J) - log_stretch.sum()) / 3;  // Σ ln s = ln J
  const Eigen::Vector3d stretch = log_stretch.array().exp();
  return makeRandomRotation(rng) * stretch.asDiagonal() * makeRandomRotation(rng).transpose();
}

/// The volume ratios the derivative checks cover: near inversion (1e-2), strong compression
/// (0.3), moderate, isochoric (1), and strong expansion (3).
inline const std::vector<double>& sampleVolumeRatios() {
  static const std::vector<double> ratios = {1e-2, 0.3, 0.7, 1.0, 1.4, 3.0};
  return ratios;
}

/// 24 reproducible deformation gradients: four per volume ratio of `sampleVolumeRatios`, with
/// principal-stretch anisotropy of 0.1 to 0.4 in ln s (the smallest stretch stays ≳ 0.05 so
/// that an FD step of 1e-6 is a small relative perturbation even at J = 1e-2).
inline std::vector<Eigen::Matrix3d> makeDeformationSamples(unsigned seed = 2019) {
  std::mt19937 rng(seed);
  std::vector<Eigen::Matrix3d> samples;
  const double anisotropies[] = {0.1, 0.2, 0.3, 0.4};
  for (double J : sampleVolumeRatios()) {
    for (double anisotropy : anisotropies) samples.push_back(makeDeformation(J, anisotropy, rng));
  }
  return samples;
}

/// Cauchy stress σ = P Fᵀ / J [Pa].
inline Eigen::Matrix3d calcCauchyStress(const Eigen::Matrix3d& P, const Eigen::Matrix3d& F) {
  return P * F.transpose() / F.determinant();
}

}  // namespace jawsim::test
