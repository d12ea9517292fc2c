#include "jawsim/fem_disk/coupling/ligament_tension.h"

#include <cmath>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {
namespace {
std::string describe(const char* name, double value) { return std::string(name) + " = " + std::to_string(value); }
}  // namespace

void validateLigamentTensionParameters(const LigamentTensionParameters& p, const std::string& where) {
  JAWSIM_THROW_UNLESS(std::isfinite(p.stiffness_N_per_m) && p.stiffness_N_per_m >= 0, where,
                      describe("stiffness_N_per_m", p.stiffness_N_per_m) + " is not a finite k >= 0",
                      "give the elongation stiffness in N/m (the lineage uses 2.5e5)");
  JAWSIM_THROW_UNLESS(std::isfinite(p.damping_Ns_per_m) && p.damping_Ns_per_m >= 0, where,
                      describe("damping_Ns_per_m", p.damping_Ns_per_m) + " is not a finite c >= 0",
                      "give the damping in N*s/m (the lineage uses 50)");
  JAWSIM_THROW_UNLESS(std::isfinite(p.rest_length_m) && p.rest_length_m > 0, where,
                      describe("rest_length_m", p.rest_length_m) + " is not a finite L0 > 0",
                      "give the rest length in m (initial length + slack)");
  JAWSIM_THROW_UNLESS(std::isfinite(p.blend_fraction) && p.blend_fraction >= 0 && p.blend_fraction < 1, where,
                      describe("blend_fraction", p.blend_fraction) + " is not in [0, 1)",
                      "give the toe window as a fraction of the rest length (ArtiSynth: 0.01)");
}

LigamentTension calcLigamentTension(const LigamentTensionParameters& p, double length_m, double speed_m_per_s) {
  LigamentTension t;
  const double k = p.stiffness_N_per_m;
  const double c = p.damping_Ns_per_m;
  const double L0 = p.rest_length_m;
  const double w = p.blend_fraction * L0;
  double dSigma_dLength = 0;
  if (w > 0) {
    const double s = (length_m - L0 + 0.5 * w) / w;
    if (s <= 0) return t;  // slack: no force, no damping
    t.taut = true;
    if (s >= 1) {
      t.elastic_n = k * (length_m - L0);
      t.dElastic_dLength = k;
      t.damping_fraction = 1;
    } else {
      t.elastic_n = 0.5 * k * w * s * s;
      t.dElastic_dLength = k * s;
      t.damping_fraction = s * s * (3 - 2 * s);
      dSigma_dLength = 6 * s * (1 - s) / w;
    }
  } else {
    if (!(length_m > L0)) return t;
    t.taut = true;
    t.elastic_n = k * (length_m - L0);
    t.dElastic_dLength = k;
    t.damping_fraction = 1;
  }
  const double total = t.elastic_n + c * t.damping_fraction * speed_m_per_s;
  if (!(total > 0)) {  // fast shortening: the damping would push; tension-only
    t.clamped = true;
    return t;
  }
  t.tension_n = total;
  t.dTension_dLength = t.dElastic_dLength + c * dSigma_dLength * speed_m_per_s;
  t.dTension_dSpeed = c * t.damping_fraction;
  return t;
}

}  // namespace jawsim::fem
