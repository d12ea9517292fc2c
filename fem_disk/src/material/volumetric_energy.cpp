#include "jawsim/fem_disk/material/volumetric_energy.h"

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "parameter_checks.h"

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
  // std::to_string would print a tiny κ such as 1e-9 as "0.000000": format it legibly.
  internal::requirePositiveFinite(bulk_modulus_pa, "bulk modulus κ", "κ", " Pa",
                                  "give κ > 0 in Pa (the paper's disk uses κ = 9e7 Pa)");
}

namespace {
// J ≤ 0 is an inverted (or collapsed) volume: no law is defined there, and the quadratic
// law would otherwise return plausible finite numbers that hide the inversion.
constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();
}  // namespace

double VolumetricEnergy::calcEnergy(double J) const {
  if (!(J > 0)) return kNotANumber;
  if (law_ == VolumetricLaw::kQuadratic) return 0.5 * kappa_ * (J - 1) * (J - 1);
  const double lnJ = std::log(J);
  return 0.5 * kappa_ * lnJ * lnJ;
}

double VolumetricEnergy::calcPressure(double J) const {
  if (!(J > 0)) return kNotANumber;
  if (law_ == VolumetricLaw::kQuadratic) return kappa_ * (J - 1);
  return kappa_ * std::log(J) / J;
}

double VolumetricEnergy::calcPressureDerivative(double J) const {
  if (!(J > 0)) return kNotANumber;
  if (law_ == VolumetricLaw::kQuadratic) return kappa_;
  return kappa_ * (1 - std::log(J)) / (J * J);
}

}  // namespace jawsim::fem
