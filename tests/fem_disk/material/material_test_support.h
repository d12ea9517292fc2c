#pragma once
/// @file
/// Shared helpers for the material tests: reproducible deformation-gradient samples that cover
/// J far from 1, near-inversion and large rotations; vec(F) conversions; Cauchy stress.

#include <cmath>
#include <functional>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/material/material.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/neo_hookean.h"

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

/// A named material factory for parameterised tests.
struct MaterialCase {
  std::string name;
  std::function<std::shared_ptr<const fem::Material>()> make;
};

inline std::ostream& operator<<(std::ostream& os, const MaterialCase& c) { return os << c.name; }

// (A named function, not a lambda: gtest's macro already has a parameter called `info`.)
inline std::string caseName(const ::testing::TestParamInfo<MaterialCase>& param_info) {
  return param_info.param.name;
}

/// One instance of every material, with edge cases (auxetic ν, near incompressibility, the
/// paper's disk parameters, C1 = 0, C2 = 0, both volumetric laws).
inline std::vector<MaterialCase> allMaterials() {
  using fem::VolumetricEnergy;
  using fem::VolumetricLaw;
  return {
      {"linear_elastic", [] { return std::make_shared<fem::LinearElasticMaterial>(3.0, 0.3); }},
      {"linear_elastic_auxetic",
       [] { return std::make_shared<fem::LinearElasticMaterial>(2.0, -0.4); }},
      {"neo_hookean", [] { return std::make_shared<fem::NeoHookeanMaterial>(3.0, 0.3); }},
      {"neo_hookean_nearly_incompressible",
       [] { return std::make_shared<fem::NeoHookeanMaterial>(2.7e6, 0.49); }},
      {"mooney_rivlin_quadratic",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             1.0, 0.5, VolumetricEnergy(VolumetricLaw::kQuadratic, 20.0));
       }},
      {"mooney_rivlin_logarithmic",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             1.0, 0.5, VolumetricEnergy(VolumetricLaw::kLogarithmic, 20.0));
       }},
      {"mooney_rivlin_paper_disk_logarithmic",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             9e5, 9e2, VolumetricEnergy(VolumetricLaw::kLogarithmic, 9e7));
       }},
      {"mooney_rivlin_paper_disk_quadratic",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
       }},
      {"mooney_rivlin_c1_only",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             2.0, 0.0, VolumetricEnergy(VolumetricLaw::kLogarithmic, 5.0));
       }},
      {"mooney_rivlin_c2_only",
       [] {
         return std::make_shared<fem::MooneyRivlinMaterial>(
             0.0, 2.0, VolumetricEnergy(VolumetricLaw::kQuadratic, 5.0));
       }},
  };
}

/// Cauchy stress σ = P Fᵀ / J [Pa].
inline Eigen::Matrix3d calcCauchyStress(const Eigen::Matrix3d& P, const Eigen::Matrix3d& F) {
  return P * F.transpose() / F.determinant();
}

}  // namespace jawsim::test
