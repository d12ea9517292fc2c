#include "jawsim/fem_disk/material/volumetric_energy.h"

#include <cmath>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

VolumetricLaw parseVolumetricLaw(const std::string& text, const std::string& where) {
  if (text == "quadratic") return VolumetricLaw::kQuadratic;
  if (text == "logarithmic") return VolumetricLaw::kLogarithmic;
  throw InputError(where, "unknown volumetric law '" + text + "'",
                   "use 'quadratic' (κ/2 (J−1)², ArtiSynth) or 'logarithmic' (κ/2 (ln J)², FEBio)");
}

std::string toString(VolumetricLaw law) {
  return law == VolumetricLaw::kQuadratic ? "quadratic" : "logarithmic";
}

VolumetricEnergy::VolumetricEnergy(VolumetricLaw law, double bulk_modulus_pa)
    : law_(law), kappa_(bulk_modulus_pa) {
  JAWSIM_THROW_UNLESS(std::isfinite(bulk_modulus_pa) && bulk_modulus_pa > 0, "bulk modulus κ",
                      "κ = " + std::to_string(bulk_modulus_pa) + " Pa is not a positive finite number",
                      "give κ > 0 in Pa (the paper's disk uses κ = 9e7 Pa)");
}

double VolumetricEnergy::calcEnergy(double J) const {
  if (law_ == VolumetricLaw::kQuadratic) return 0.5 * kappa_ * (J - 1) * (J - 1);
  const double lnJ = std::log(J);
  return 0.5 * kappa_ * lnJ * lnJ;
}

double VolumetricEnergy::calcPressure(double J) const {
  if (law_ == VolumetricLaw::kQuadratic) return kappa_ * (J - 1);
  return kappa_ * std::log(J) / J;
}

double VolumetricEnergy::calcPressureDerivative(double J) const {
  if (law_ == VolumetricLaw::kQuadratic) return kappa_;
  return kappa_ * (1 - std::log(J)) / (J * J);
}

}  // namespace jawsim::fem
