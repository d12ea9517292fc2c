#include "jawsim/fem_disk/material/linear_elastic.h"

#include "jawsim/fem_disk/material/lame.h"
#include "parameter_checks.h"

namespace jawsim::fem {

LinearElasticMaterial::LinearElasticMaterial(double youngs_modulus_pa, double poisson_ratio)
    : youngs_modulus_(youngs_modulus_pa), poisson_ratio_(poisson_ratio) {
  internal::requirePositiveFinite(youngs_modulus_pa, "LinearElasticMaterial: Young's modulus E",
                                  "E", " Pa", "give E > 0 in Pa");
  internal::requirePoissonRatio(poisson_ratio, "LinearElasticMaterial: Poisson's ratio ν");
  const LameParameters lame = calcLameParameters(youngs_modulus_pa, poisson_ratio);
  mu_ = lame.shear_modulus_pa;
  lambda_ = lame.lambda_pa;
  kappa_ = lame.bulk_modulus_pa;

  tangent_.setZero();
  for (int l = 0; l < 3; ++l) {
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) {
          tangent_(vecIndex(i, j), vecIndex(k, l)) =
              mu_ * ((i == k && j == l) + (i == l && j == k)) + lambda_ * (i == j && k == l);
        }
      }
    }
  }
}

namespace {
Eigen::Matrix3d calcSmallStrain(const Eigen::Matrix3d& F) {
  return 0.5 * (F + F.transpose()) - Eigen::Matrix3d::Identity();
}
}  // namespace

double LinearElasticMaterial::calcEnergyDensity(const Eigen::Matrix3d& F) const {
  const Eigen::Matrix3d strain = calcSmallStrain(F);
  const double trace = strain.trace();
  return mu_ * strain.squaredNorm() + 0.5 * lambda_ * trace * trace;
}

Eigen::Matrix3d LinearElasticMaterial::calcFirstPiolaStress(const Eigen::Matrix3d& F) const {
  const Eigen::Matrix3d strain = calcSmallStrain(F);
  return 2 * mu_ * strain + lambda_ * strain.trace() * Eigen::Matrix3d::Identity();
}

Matrix9d LinearElasticMaterial::calcFirstPiolaTangent(const Eigen::Matrix3d& /*F*/) const {
  return tangent_;
}

void LinearElasticMaterial::calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                                 Matrix9d* A) const {
  *P = calcFirstPiolaStress(F);
  *A = tangent_;
}

}  // namespace jawsim::fem
