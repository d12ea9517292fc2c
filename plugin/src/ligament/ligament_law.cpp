#include "jawsim/plugin/ligament/ligament_law.h"

#include <cmath>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::ligament {
namespace {

std::string describe(const char* name, double value) {
  std::ostringstream os;
  os << name << " = " << value;
  return os.str();
}

}  // namespace

LigamentLaw::LigamentLaw(double stiffness_N_per_m, double rest_length_m, double damping_Ns_per_m,
                         double toe_strain, const std::string& where)
    : stiffness_N_per_m_(stiffness_N_per_m),
      rest_length_m_(rest_length_m),
      damping_Ns_per_m_(damping_Ns_per_m),
      toe_strain_(toe_strain),
      toe_stretch_m_(toe_strain * rest_length_m) {
  JAWSIM_THROW_UNLESS(std::isfinite(stiffness_N_per_m) && stiffness_N_per_m >= 0, where,
                      describe("stiffness_N_per_m", stiffness_N_per_m) + " is not a finite k >= 0",
                      "give a non-negative stiffness in N/m");
  JAWSIM_THROW_UNLESS(std::isfinite(rest_length_m) && rest_length_m > 0, where,
                      describe("rest_length", rest_length_m) + " m is not a finite length > 0",
                      "give a positive rest length (or rest_length=\"initial\")");
  JAWSIM_THROW_UNLESS(std::isfinite(damping_Ns_per_m) && damping_Ns_per_m >= 0, where,
                      describe("damping_Ns_per_m", damping_Ns_per_m) + " is not a finite c >= 0",
                      "give a non-negative damping in N*s/m");
  JAWSIM_THROW_UNLESS(std::isfinite(toe_strain) && toe_strain >= 0, where,
                      describe("toe_strain", toe_strain) + " is not a finite strain >= 0",
                      "give 0 for a linear law or the strain at the end of the toe region");
}

LigamentLaw LigamentLaw::fromModel(const model::Ligament& ligament) {
  return LigamentLaw(ligament.stiffness_N_per_m, ligament.rest_length_m, ligament.damping_Ns_per_m,
                     ligament.toe_strain, "ligament '" + ligament.name + "'");
}

void LigamentLaw::calcElasticBranch(double stretch_m, double* force_N,
                                    double* slope_N_per_m) const {
  if (stretch_m < toe_stretch_m_) {  // toe region (never entered when Δt = 0)
    *force_N = stiffness_N_per_m_ * stretch_m * stretch_m / (2 * toe_stretch_m_);
    *slope_N_per_m = stiffness_N_per_m_ * stretch_m / toe_stretch_m_;
  } else {
    *force_N = stiffness_N_per_m_ * (stretch_m - toe_stretch_m_ / 2);
    *slope_N_per_m = stiffness_N_per_m_;
  }
}

double LigamentLaw::calcElasticTension(double length_m) const {
  const double stretch = length_m - rest_length_m_;
  if (!(stretch > 0)) return 0;
  double force = 0, slope = 0;
  calcElasticBranch(stretch, &force, &slope);
  return force;
}

double LigamentLaw::calcTension(double length_m, double lengthening_speed_m_per_s) const {
  return calcTensionAndDerivatives(length_m, lengthening_speed_m_per_s).tension_N;
}

LigamentTension LigamentLaw::calcTensionAndDerivatives(double length_m,
                                                       double lengthening_speed_m_per_s) const {
  LigamentTension result;
  const double stretch = length_m - rest_length_m_;
  if (!(stretch > 0)) return result;  // slack: no force, no damping
  double elastic = 0, slope = 0;
  calcElasticBranch(stretch, &elastic, &slope);
  const double total = elastic + damping_Ns_per_m_ * lengthening_speed_m_per_s;
  if (!(total > 0)) return result;  // fast shortening: damping would push; clamp (tension-only)
  result.tension_N = total;
  result.dTension_dLength_N_per_m = slope;
  result.dTension_dSpeed_Ns_per_m = damping_Ns_per_m_;
  return result;
}

double LigamentLaw::calcPotentialEnergy(double length_m) const {
  const double stretch = length_m - rest_length_m_;
  if (!(stretch > 0)) return 0;
  const double k = stiffness_N_per_m_, dt = toe_stretch_m_;
  if (stretch < dt) return k * stretch * stretch * stretch / (6 * dt);
  // Toe part up to Δt, then the linear part: ∫_{Δt}^{Δ} k(x − Δt/2) dx.
  return k * dt * dt / 6 + k * (stretch * stretch - dt * dt) / 2 - k * dt * (stretch - dt) / 2;
}

}  // namespace jawsim::plugin::ligament
