#include "jawsim/fem_disk/material/neo_hookean.h"

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/material/lame.h"
#include "jawsim/fem_disk/material/volumetric_stress.h"
#include "parameter_checks.h"

namespace jawsim::fem {

namespace {
constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();
}  // namespace

NeoHookeanMaterial::NeoHookeanMaterial(double youngs_modulus_pa, double poisson_ratio)
    : youngs_modulus_(youngs_modulus_pa), poisson_ratio_(poisson_ratio) {
  // Checked here too (calcLameParameters checks as well) so the message names this material.
  internal::requirePositiveFinite(youngs_modulus_pa, "NeoHookeanMaterial: Young's modulus E", "E",
                                  " Pa", "give E > 0 in Pa");
  internal::requirePoissonRatio(poisson_ratio, "NeoHookeanMaterial: Poisson's ratio ν");
  const LameParameters lame = calcLameParameters(youngs_modulus_pa, poisson_ratio);
  mu_ = lame.shear_modulus_pa;
  lambda_ = lame.lambda_pa;
  kappa_ = lame.bulk_modulus_pa;
}

double NeoHookeanMaterial::calcEnergyDensity(const Eigen::Matrix3d& F) const {
  const double J = F.determinant();
  if (!(J > 0)) return kNotANumber;
  const double ln_J = std::log(J);
  return 0.5 * mu_ * (F.squaredNorm() - 3) - mu_ * ln_J + 0.5 * lambda_ * ln_J * ln_J;
}

Eigen::Matrix3d NeoHookeanMaterial::calcFirstPiolaStress(const Eigen::Matrix3d& F) const {
  const Eigen::Matrix3d H = calcCofactor(F);
  const double J = F.col(0).dot(H.col(0));
  if (!(J > 0)) return Eigen::Matrix3d::Constant(kNotANumber);
  // (λ ln J − μ) F⁻ᵀ = ((λ ln J − μ)/J) cof F
  return mu_ * F + ((lambda_ * std::log(J) - mu_) / J) * H;
}

Matrix9d NeoHookeanMaterial::calcFirstPiolaTangent(const Eigen::Matrix3d& F) const {
  Eigen::Matrix3d P;
  Matrix9d A;
  calcStressAndTangent(F, &P, &A);
  return A;
}

void NeoHookeanMaterial::calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                              Matrix9d* A) const {
  const double J = F.determinant();
  if (!(J > 0)) {
    P->setConstant(kNotANumber);
    A->setConstant(kNotANumber);
    return;
  }
  // The μ/2 I1 term: P = μF, A = μ𝕀. The rest depends on J only: a volumetric term with
  // U' = (λ ln J − μ)/J and U'' = (λ + μ − λ ln J)/J².
  const double ln_J = std::log(J);
  *P = mu_ * F;
  *A = mu_ * Matrix9d::Identity();
  addVolumetricStressAndTangent(F, J, (lambda_ * ln_J - mu_) / J,
                                (lambda_ + mu_ - lambda_ * ln_J) / (J * J), P, A);
}

}  // namespace jawsim::fem
