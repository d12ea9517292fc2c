#pragma once
/// @file
/// Uncoupled hyperelasticity (FEBio's split): W(F) = W̄(F̄) + U(J), with F̄ = J^(−1/3) F.

#include "jawsim/fem_disk/material/material.h"
#include "jawsim/fem_disk/material/volumetric_energy.h"

namespace jawsim::fem {

/// A material whose energy splits into an isochoric part W̄ (a function of F̄ = J^(−1/3) F
/// only) and a volumetric part U(J). The split lets the element use a different volume
/// measure for U (the nodal-averaged pressure of `VolumetricFormulation::kNodal`), which is
/// how linear tets avoid volumetric locking.
class UncoupledMaterial : public Material {
 public:
  explicit UncoupledMaterial(VolumetricEnergy volumetric) : volumetric_(volumetric) {}

  const VolumetricEnergy& getVolumetricEnergy() const { return volumetric_; }

  /// Isochoric energy density W̄(F) [J/m³], its stress ∂W̄/∂F [Pa] and tangent ∂²W̄/∂F² [Pa].
  virtual double calcIsochoricEnergyDensity(const Eigen::Matrix3d& F) const = 0;
  virtual void calcIsochoricStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                             Matrix9d* A) const = 0;

  // Material: W = W̄ + U(J), P = P̄ + U'(J) J F⁻ᵀ, A = Ā + ∂(U'(J) J F⁻ᵀ)/∂F.
  double calcEnergyDensity(const Eigen::Matrix3d& F) const final;
  Eigen::Matrix3d calcFirstPiolaStress(const Eigen::Matrix3d& F) const final;
  Matrix9d calcFirstPiolaTangent(const Eigen::Matrix3d& F) const final;
  void calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                            Matrix9d* A) const final;
  double getBulkModulus() const final { return volumetric_.getBulkModulus(); }

 private:
  VolumetricEnergy volumetric_;
};

}  // namespace jawsim::fem
