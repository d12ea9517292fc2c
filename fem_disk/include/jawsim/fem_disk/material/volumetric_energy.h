#pragma once
/// @file
/// Volumetric energy U(J) of an uncoupled (deviatoric + volumetric) material, FEBio-style.

#include <string>

namespace jawsim::fem {

/// The choice of U(J), with bulk modulus κ [Pa]:
///  - kQuadratic:   U = κ/2 (J − 1)²   (ArtiSynth's default)
///  - kLogarithmic: U = κ/2 (ln J)²    (FEBio's default)
enum class VolumetricLaw { kQuadratic, kLogarithmic };

/// Parses "quadratic" / "logarithmic"; throws InputError naming `where` otherwise.
VolumetricLaw parseVolumetricLaw(const std::string& text, const std::string& where);
std::string toString(VolumetricLaw law);

/// U(J) and its first two derivatives. κ must be > 0 and J > 0.
class VolumetricEnergy {
 public:
  VolumetricEnergy(VolumetricLaw law, double bulk_modulus_pa);

  VolumetricLaw getLaw() const { return law_; }
  double getBulkModulus() const { return kappa_; }  ///< κ [Pa]

  double calcEnergy(double J) const;             ///< U(J) [J/m³]
  double calcPressure(double J) const;           ///< U'(J) [Pa] (the hydrostatic pressure)
  double calcPressureDerivative(double J) const; ///< U''(J) [Pa]

 private:
  VolumetricLaw law_;
  double kappa_;
};

}  // namespace jawsim::fem
