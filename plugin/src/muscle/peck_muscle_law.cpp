#include "jawsim/plugin/muscle/peck_muscle_law.h"

#include <cmath>

namespace jawsim::plugin::muscle {
namespace {
constexpr double kPi = 3.14159265358979323846;

bool isOnActiveLimb(double normalized_fibre_length) {
  return normalized_fibre_length > 0.5 && normalized_fibre_length < 1.5;
}
}  // namespace

double calcPeckNormalizedFibreLength(const model::Muscle& muscle, double length_m) {
  const double lopt = muscle.optimal_length_m;
  const double r = muscle.tendon_ratio;
  return (length_m - r * lopt) / ((1 - r) * lopt);
}

double calcPeckActiveForceLength(double normalized_fibre_length) {
  if (!isOnActiveLimb(normalized_fibre_length)) return 0;
  return 0.5 * (1 + std::cos(2 * kPi * normalized_fibre_length));
}

double calcPeckActiveForceLengthSlope(double normalized_fibre_length) {
  if (!isOnActiveLimb(normalized_fibre_length)) return 0;
  return -kPi * std::sin(2 * kPi * normalized_fibre_length);
}

double calcPeckPassiveForceLength(double length_m, double optimal_length_m, double max_length_m) {
  if (length_m <= optimal_length_m) return 0;
  if (length_m >= max_length_m) return 1;
  return (length_m - optimal_length_m) / (max_length_m - optimal_length_m);
}

double calcPeckPassiveForceLengthSlope(double length_m, double optimal_length_m,
                                       double max_length_m) {
  if (length_m <= optimal_length_m || length_m >= max_length_m) return 0;
  return 1 / (max_length_m - optimal_length_m);
}

double calcPeckTension(const model::Muscle& muscle, double activation, double length_m,
                       double lengthening_speed_m_per_s) {
  const double fa = calcPeckActiveForceLength(calcPeckNormalizedFibreLength(muscle, length_m));
  const double fp =
      calcPeckPassiveForceLength(length_m, muscle.optimal_length_m, muscle.peck.max_length_m);
  return muscle.max_force_N * (activation * fa + muscle.peck.passive_fraction * fp) +
         muscle.damping_Ns_per_m * lengthening_speed_m_per_s;
}

TensionDerivatives calcPeckTensionDerivatives(const model::Muscle& muscle, double activation,
                                              double length_m,
                                              double /*lengthening_speed_m_per_s*/) {
  const double lt = calcPeckNormalizedFibreLength(muscle, length_m);
  const double dlt_dl = 1 / ((1 - muscle.tendon_ratio) * muscle.optimal_length_m);
  const double dfp_dl =
      calcPeckPassiveForceLengthSlope(length_m, muscle.optimal_length_m, muscle.peck.max_length_m);
  TensionDerivatives d;
  d.dF_dl_N_per_m = muscle.max_force_N * (activation * calcPeckActiveForceLengthSlope(lt) * dlt_dl +
                                          muscle.peck.passive_fraction * dfp_dl);
  d.dF_dldot_Ns_per_m = muscle.damping_Ns_per_m;
  d.dF_da_N = muscle.max_force_N * calcPeckActiveForceLength(lt);
  return d;
}

}  // namespace jawsim::plugin::muscle
