#include "jawsim/plugin/muscle/activation_dynamics.h"

#include <algorithm>

namespace jawsim::plugin::muscle {

double clampExcitation(double excitation) {
  if (!(excitation == excitation)) return excitation;  // NaN passes through, visibly
  return std::clamp(excitation, 0.0, 1.0);
}

double calcActivationRate(double excitation, double activation, double activation_time_s,
                          double deactivation_time_s) {
  const double u = clampExcitation(excitation);
  return (u - activation) * (u / activation_time_s + (1 - u) / deactivation_time_s);
}

double calcActivationRateSlope(double excitation, double activation_time_s,
                               double deactivation_time_s) {
  const double u = clampExcitation(excitation);
  return -(u / activation_time_s + (1 - u) / deactivation_time_s);
}

}  // namespace jawsim::plugin::muscle
