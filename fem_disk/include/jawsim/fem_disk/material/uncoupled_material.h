#pragma once
/// @file
/// Uncoupled hyperelasticity (FEBio's split): W(F) = W̄(F̄) + U(J), with F̄ = J^(−1/3) F.
/// References: FEBio Theory Manual, "Uncoupled hyperelastic materials"; Holzapfel 2000, §6.4.

#include "jawsim/fem_disk/material/material.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"

namespace jawsim::fem {

/// A material whose energy splits into an isochoric part W̄ (a function of F̄ = J^(−1/3) F
/// only) and a volumetric part U(J). The split lets the element use a different volume
/// measure for U (the nodal-averaged pressure of `VolumetricFormulation::kNodal`), which is
/// how linear tets avoid volumetric locking.
///
/// Inversion: for J = det F ≤ 0 every function returns non-finite values (NaN). The element
/// layer detects them (or J ≤ 0 itself) and reports the inverted element; a material has no
/// element or node to name.
class UncoupledMaterial : public Material {
 public:
  explicit UncoupledMaterial(VolumetricEnergy volumetric) : volumetric_(volumetric) {}

  const VolumetricEnergy& getVolumetricEnergy() const { return volumetric_; }

  /// Isochoric energy density W̄(F) [J/m³], its stress ∂W̄/∂F [Pa] and tangent ∂²W̄/∂F² [Pa]
  /// (layout of `vecIndex`). Because W̄ depends on F̄ only, W̄(αF) = W̄(F) for α > 0 and
  /// ∂W̄/∂F : F = 0. NaN for J ≤ 0.
  virtual double calcIsochoricEnergyDensity(const Eigen::Matrix3d& F) const = 0;
  virtual void calcIsochoricStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                             Matrix9d* A) const = 0;
  /// ∂W̄/∂F alone [Pa]. The default calls `calcIsochoricStressAndTangent` and drops the
  /// tangent; materials override it where the stress alone is much cheaper (residual-only
  /// evaluations such as line searches).
  virtual Eigen::Matrix3d calcIsochoricStress(const Eigen::Matrix3d& F) const;

  /// W̄(F) [J/m³], returned, with the stress and tangent of W̄ plus a volumetric term of a
  /// prescribed pressure p [Pa] and pressure stiffness dp/dJ [Pa] (layout of `vecIndex`):
  ///   P = ∂W̄/∂F + p cof F,   A = ∂²W̄/∂F² + dp/dJ cof F ⊗ cof F + p ∂(cof F)/∂F
  /// (the terms of `addVolumetricStressAndTangent`). p = U'(J), dp/dJ = U''(J) gives the
  /// whole material's P and A; p = dp/dJ = 0 the isochoric part alone; the nodal-pressure
  /// formulation passes its averaged pressure and 0. One call with shared kinematics: the
  /// assembly's hot path. The default composes `calcIsochoricEnergyDensity`,
  /// `calcIsochoricStressAndTangent` and `addVolumetricStressAndTangent`. The returned W̄
  /// equals `calcIsochoricEnergyDensity(F)` bitwise. NaN (every output) for J ≤ 0.
  virtual double calcIsochoricEnergyStressAndTangent(const Eigen::Matrix3d& F, double pressure,
                                                     double pressure_derivative,
                                                     Eigen::Matrix3d* P, Matrix9d* A) const;

  // Material: W = W̄ + U(J), P = P̄ + U'(J) J F⁻ᵀ, A = Ā + ∂(U'(J) J F⁻ᵀ)/∂F
  //   = Ā + U''(J) J² F⁻ᵀ ⊗ F⁻ᵀ + U'(J) ∂(J F⁻ᵀ)/∂F  (see volumetric_stress.h).
  double calcEnergyDensity(const Eigen::Matrix3d& F) const final;
  Eigen::Matrix3d calcFirstPiolaStress(const Eigen::Matrix3d& F) const final;
  Matrix9d calcFirstPiolaTangent(const Eigen::Matrix3d& F) const final;
  void calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                            Matrix9d* A) const final;
  double calcEnergyStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                    Matrix9d* A) const final;
  double getBulkModulus() const final { return volumetric_.getBulkModulus(); }

 private:
  VolumetricEnergy volumetric_;
};

}  // namespace jawsim::fem
