#pragma once
/// @file
/// Compressible neo-Hookean material in FEBio's form (FEBio Theory Manual, "Neo-Hookean";
/// Bonet & Wood 2008, §6.4.3, eq. 6.28).

#include <string>

#include "jawsim/fem_disk/material/material.h"

namespace jawsim::fem {

/// W = μ/2 (I1 − 3) − μ ln J + λ/2 (ln J)², with I1 = tr(FᵀF), J = det F and the Lamé
/// parameters μ, λ of (E, ν). Then
///   P = μ F + (λ ln J − μ) F⁻ᵀ,   σ = (μ/J)(B − I) + (λ ln J / J) I,
///   A = μ 𝕀 + U''(J) cof F ⊗ cof F + U'(J) ∂(cof F)/∂F
/// with U(J) = −μ ln J + λ/2 (ln J)², U' = (λ ln J − μ)/J, U'' = (λ + μ − λ ln J)/J².
/// At small strain it reduces to linear elasticity with the same μ and λ. For J ≤ 0 every
/// result is NaN (the element layer reports the inversion).
class NeoHookeanMaterial final : public Material {
 public:
  /// @param youngs_modulus_pa  E [Pa], finite and > 0
  /// @param poisson_ratio      ν [-], −1 < ν < 0.5
  /// Throws InputError naming the parameter, its value and the fix.
  NeoHookeanMaterial(double youngs_modulus_pa, double poisson_ratio);

  double getYoungsModulus() const { return youngs_modulus_; }  ///< E [Pa]
  double getPoissonRatio() const { return poisson_ratio_; }    ///< ν [-]
  double getLameLambda() const { return lambda_; }             ///< λ [Pa]

  std::string getName() const override { return "neo-hookean"; }
  double calcEnergyDensity(const Eigen::Matrix3d& F) const override;
  Eigen::Matrix3d calcFirstPiolaStress(const Eigen::Matrix3d& F) const override;
  Matrix9d calcFirstPiolaTangent(const Eigen::Matrix3d& F) const override;
  void calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                            Matrix9d* A) const override;
  double getShearModulus() const override { return mu_; }    ///< μ = E / (2(1 + ν)) [Pa]
  double getBulkModulus() const override { return kappa_; }  ///< κ = λ + 2μ/3 [Pa]

 private:
  double youngs_modulus_, poisson_ratio_;
  double mu_, lambda_, kappa_;
};

}  // namespace jawsim::fem
