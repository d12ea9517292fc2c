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

/// U(J) and its first two derivatives. κ must be > 0 and finite (the constructor throws
/// InputError naming κ otherwise). For J ≤ 0 (an inverted volume) every function returns NaN,
/// for both laws, so an inversion can never pass as a finite energy.
class VolumetricEnergy {
 public:
  VolumetricEnergy(VolumetricLaw law, double bulk_modulus_pa);

  VolumetricLaw getLaw() const { return law_; }
  double getBulkModulus() const { return kappa_; }  ///< κ [Pa]

  double calcEnergy(double J) const;             ///< U(J) [J/m³]
  /// U'(J) [Pa], the hydrostatic pressure: κ (J − 1) or κ ln(J) / J.
  double calcPressure(double J) const;
  /// U''(J) [Pa]: κ or κ (1 − ln J) / J².
  double calcPressureDerivative(double J) const;

 private:
  VolumetricLaw law_;
  double kappa_;
};

}  // namespace jawsim::fem
