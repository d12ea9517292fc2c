#include "jawsim/plugin/muscle/thelen_muscle_law.h"

#include <cmath>

namespace jawsim::plugin::muscle {
namespace {
double optimalFibreLength(const model::Muscle& muscle) {
  return (1 - muscle.tendon_ratio) * muscle.optimal_length_m;
}
}  // namespace

double calcThelenNormalizedFibreLength(const model::Muscle& muscle, double length_m) {
  return (length_m - muscle.tendon_ratio * muscle.optimal_length_m) / optimalFibreLength(muscle);
}

double calcThelenNormalizedFibreVelocity(const model::Muscle& muscle,
                                         double lengthening_speed_m_per_s) {
  return lengthening_speed_m_per_s /
         (muscle.thelen.max_contraction_velocity_per_s * optimalFibreLength(muscle));
}

double calcThelenActiveForceLength(const model::ThelenParameters& params,
                                   double normalized_fibre_length) {
  const double x = normalized_fibre_length - 1;
  return std::exp(-x * x / params.fl_shape);
}

double calcThelenActiveForceLengthSlope(const model::ThelenParameters& params,
                                        double normalized_fibre_length) {
  const double x = normalized_fibre_length - 1;
  return -2 * x / params.fl_shape * std::exp(-x * x / params.fl_shape);
}

double calcThelenPassiveForceLength(const model::ThelenParameters& params,
                                    double normalized_fibre_length) {
  if (normalized_fibre_length <= 1) return 0;
  const double k = params.passive_shape;
  // expm1 keeps the small-strain end accurate (the curve starts at 0 with a finite slope).
  return std::expm1(k * (normalized_fibre_length - 1) / params.passive_strain_at_fmax) /
         std::expm1(k);
}

double calcThelenPassiveForceLengthSlope(const model::ThelenParameters& params,
                                         double normalized_fibre_length) {
  if (normalized_fibre_length <= 1) return 0;
  const double k = params.passive_shape;
  const double e0 = params.passive_strain_at_fmax;
  return (k / e0) * std::exp(k * (normalized_fibre_length - 1) / e0) / std::expm1(k);
}

ThelenForceVelocity calcThelenForceVelocity(const model::ThelenParameters& params,
                                            double activation, double normalized_fibre_velocity) {
  const double v = normalized_fibre_velocity;
  const double k = 0.25 + 0.75 * activation;
  const double dk_da = 0.75;
  const double af = params.fv_shape_af;
  ThelenForceVelocity fv;
  if (v <= 0) {
    if (v <= -k) return fv;  // shortening faster than the curve's zero: no active force
    const double den = k - v / af;
    fv.multiplier = (k + v) / den;
    fv.d_dv = k * (1 + 1 / af) / (den * den);
    fv.d_da = -v * (1 + 1 / af) / (den * den) * dk_da;
  } else {
    const double flen = params.fv_max_lengthening;
    const double dc_dv = (2 + 2 / af) / (flen - 1);
    const double c = v * dc_dv;
    const double den = k + c;
    fv.multiplier = (c * flen + k) / den;
    fv.d_dv = k * (flen - 1) / (den * den) * dc_dv;
    fv.d_da = c * (1 - flen) / (den * den) * dk_da;
  }
  return fv;
}

double calcThelenTension(const model::Muscle& muscle, double activation, double length_m,
                         double lengthening_speed_m_per_s) {
  const model::ThelenParameters& p = muscle.thelen;
  const double lt = calcThelenNormalizedFibreLength(muscle, length_m);
  const double vt = calcThelenNormalizedFibreVelocity(muscle, lengthening_speed_m_per_s);
  const double fl = calcThelenActiveForceLength(p, lt);
  const double fv = calcThelenForceVelocity(p, activation, vt).multiplier;
  return muscle.max_force_N * (activation * fl * fv + calcThelenPassiveForceLength(p, lt)) +
         muscle.damping_Ns_per_m * lengthening_speed_m_per_s;
}

TensionDerivatives calcThelenTensionDerivatives(const model::Muscle& muscle, double activation,
                                                double length_m,
                                                double lengthening_speed_m_per_s) {
  const model::ThelenParameters& p = muscle.thelen;
  const double lo = optimalFibreLength(muscle);
  const double lt = calcThelenNormalizedFibreLength(muscle, length_m);
  const double vt = calcThelenNormalizedFibreVelocity(muscle, lengthening_speed_m_per_s);
  const double fl = calcThelenActiveForceLength(p, lt);
  const ThelenForceVelocity fv = calcThelenForceVelocity(p, activation, vt);
  const double fmax = muscle.max_force_N;
  TensionDerivatives d;
  d.dF_dl_N_per_m = fmax *
                    (activation * calcThelenActiveForceLengthSlope(p, lt) * fv.multiplier +
                     calcThelenPassiveForceLengthSlope(p, lt)) /
                    lo;
  d.dF_dldot_Ns_per_m = fmax * activation * fl * fv.d_dv / (p.max_contraction_velocity_per_s * lo) +
                        muscle.damping_Ns_per_m;
  d.dF_da_N = fmax * fl * (fv.multiplier + activation * fv.d_da);
  return d;
}

}  // namespace jawsim::plugin::muscle
