#include "jawsim/plugin/contact/penalty_law.h"

#include <cmath>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::contact {

PenaltyLaw::PenaltyLaw(const model::PenaltyLaw& parameters, const std::string& where)
    : parameters_(parameters) {
  JAWSIM_THROW_UNLESS(std::isfinite(parameters.stiffness) && parameters.stiffness >= 0, where,
                      "stiffness " + std::to_string(parameters.stiffness) +
                          " is not a finite k >= 0",
                      "give a non-negative stiffness in N/m^exponent");
  JAWSIM_THROW_UNLESS(std::isfinite(parameters.exponent) && parameters.exponent >= 1, where,
                      "exponent " + std::to_string(parameters.exponent) + " is not a finite e >= 1",
                      "give 1 (linear) or e.g. 1.5 (Hertz)");
  JAWSIM_THROW_UNLESS(
      std::isfinite(parameters.dissipation_s_per_m) && parameters.dissipation_s_per_m >= 0, where,
      "dissipation_s_per_m " + std::to_string(parameters.dissipation_s_per_m) +
          " is not a finite c >= 0",
      "give a non-negative Hunt-Crossley dissipation in s/m");
}

double PenaltyLaw::calcForce(double penetration_m, double penetration_rate_m_per_s) const {
  return calcForceAndDerivatives(penetration_m, penetration_rate_m_per_s).force_N;
}

PenaltyForce PenaltyLaw::calcForceAndDerivatives(double penetration_m,
                                                 double penetration_rate_m_per_s) const {
  PenaltyForce result;
  if (!(penetration_m > 0)) return result;
  const double k = parameters_.stiffness, e = parameters_.exponent;
  const double damping_factor = 1 + 1.5 * parameters_.dissipation_s_per_m * penetration_rate_m_per_s;
  if (!(damping_factor > 0)) return result;  // separating fast: clamped at 0, no pull
  const double elastic = k * std::pow(penetration_m, e);
  result.force_N = elastic * damping_factor;
  result.dForce_dPenetration_N_per_m = k * e * std::pow(penetration_m, e - 1) * damping_factor;
  result.dForce_dRate_Ns_per_m = 1.5 * parameters_.dissipation_s_per_m * elastic;
  return result;
}

double PenaltyLaw::calcPotentialEnergy(double penetration_m) const {
  if (!(penetration_m > 0)) return 0;
  const double e = parameters_.exponent;
  return parameters_.stiffness * std::pow(penetration_m, e + 1) / (e + 1);
}

}  // namespace jawsim::plugin::contact
