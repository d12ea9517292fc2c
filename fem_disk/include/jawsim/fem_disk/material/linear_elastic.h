#pragma once
/// @file
/// Isotropic small-strain linear elasticity (Hooke's law), written in the F-interface of
/// `Material` so that it can stand in for the hyperelastic materials.

#include <string>

#include "jawsim/fem_disk/material/material.h"

namespace jawsim::fem {

/// ε = sym(F) − I (the small-strain tensor of the displacement gradient F − I),
///   W = μ ε:ε + λ/2 (tr ε)²,   P = σ = 2με + λ tr(ε) I,
///   A_ijkl = μ (δ_ik δ_jl + δ_il δ_jk) + λ δ_ij δ_kl   (constant),
/// with μ, λ from (E, ν) (see lame.h). P is the small-strain stress for every stress measure.
///
/// Not objective: a finite rigid rotation R gives ε = sym(R) − I ≠ 0, i.e. spurious stress of
/// order μ θ² for a rotation angle θ. Use it for small displacements and small rotations only
/// (verification problems, linearised analyses). It is defined for every F, including J ≤ 0,
/// which it does not detect.
class LinearElasticMaterial final : public Material {
 public:
  /// @param youngs_modulus_pa  E [Pa], finite and > 0
  /// @param poisson_ratio      ν [-], −1 < ν < 0.5
  /// Throws InputError naming the parameter, its value and the fix.
  LinearElasticMaterial(double youngs_modulus_pa, double poisson_ratio);

  double getYoungsModulus() const { return youngs_modulus_; }  ///< E [Pa]
  double getPoissonRatio() const { return poisson_ratio_; }    ///< ν [-]
  double getLameLambda() const { return lambda_; }             ///< λ [Pa]

  std::string getName() const override { return "linear-elastic"; }
  double calcEnergyDensity(const Eigen::Matrix3d& F) const override;
  Eigen::Matrix3d calcFirstPiolaStress(const Eigen::Matrix3d& F) const override;
  /// The constant tangent (precomputed in the constructor).
  Matrix9d calcFirstPiolaTangent(const Eigen::Matrix3d& F) const override;
  void calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                            Matrix9d* A) const override;
  double getShearModulus() const override { return mu_; }    ///< μ = E / (2(1 + ν)) [Pa]
  double getBulkModulus() const override { return kappa_; }  ///< κ = λ + 2μ/3 [Pa]

 private:
  double youngs_modulus_, poisson_ratio_;
  double mu_, lambda_, kappa_;
  Matrix9d tangent_;
};

}  // namespace jawsim::fem
