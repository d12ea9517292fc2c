#pragma once
/// @file
/// The uncoupled Mooney-Rivlin material (FEBio Theory Manual, "Mooney-Rivlin"; ArtiSynth's
/// MooneyRivlinMaterial; the TMJ disk of Sagl et al. 2019 uses C1 = 9e5 Pa, C2 = 9e2 Pa,
/// κ = 9e7 Pa).

#include <string>

#include "jawsim/fem_disk/material/uncoupled_material.h"

namespace jawsim::fem {

/// W = C1 (Ī1 − 3) + C2 (Ī2 − 3) + U(J), where Ī1 = J^(−2/3) I1 and Ī2 = J^(−4/3) I2 are the
/// invariants of B̄ = J^(−2/3) B (I1 = tr C, I2 = ½ (I1² − tr C²), C = FᵀF, B = FFᵀ) and U is
/// the chosen `VolumetricEnergy`. Small-strain shear modulus μ = 2 (C1 + C2), bulk modulus κ.
///
/// Stress and tangent are closed-form (Holzapfel 2000, §6.5 with the invariant derivatives
/// of §6.2; written in the two-point ∂P/∂F form): with W̄ = C1 J^(−2/3) I1 + C2 J^(−4/3) I2 − 3(C1 + C2)
/// as a function of (I1, I2, J),
///   P̄ = W̄_I1 ∂I1/∂F + W̄_I2 ∂I2/∂F + W̄_J cof F,  ∂I1/∂F = 2F,  ∂I2/∂F = 2(I1 F − F C),
/// and Ā collects the products of these gradients with the second partials of W̄ plus the
/// second derivatives of I1, I2 and J. For J ≤ 0 every result is NaN.
class MooneyRivlinMaterial final : public UncoupledMaterial {
 public:
  /// @param c1_pa  C1 [Pa], finite and ≥ 0
  /// @param c2_pa  C2 [Pa], finite and ≥ 0, with C1 + C2 > 0 (otherwise μ = 0)
  /// @param volumetric  U(J) and κ (κ > 0 is checked by VolumetricEnergy)
  /// Throws InputError naming the parameter, its value and the fix.
  MooneyRivlinMaterial(double c1_pa, double c2_pa, VolumetricEnergy volumetric);

  double getC1() const { return c1_; }  ///< C1 [Pa]
  double getC2() const { return c2_; }  ///< C2 [Pa]

  std::string getName() const override { return "mooney-rivlin"; }
  double getShearModulus() const override { return 2 * (c1_ + c2_); }  ///< μ = 2(C1 + C2) [Pa]

  double calcIsochoricEnergyDensity(const Eigen::Matrix3d& F) const override;
  Eigen::Matrix3d calcIsochoricStress(const Eigen::Matrix3d& F) const override;
  void calcIsochoricStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                     Matrix9d* A) const override;
  double calcIsochoricEnergyStressAndTangent(const Eigen::Matrix3d& F, double pressure,
                                             double pressure_derivative, Eigen::Matrix3d* P,
                                             Matrix9d* A) const override;

 private:
  double c1_, c2_;
};

}  // namespace jawsim::fem
