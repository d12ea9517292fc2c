#include "jawsim/plugin/muscle/muscle_law.h"

#include <cmath>
#include <sstream>
#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/peck_muscle_law.h"
#include "jawsim/plugin/muscle/thelen_muscle_law.h"

namespace jawsim::plugin::muscle {
namespace {

// One parameter check: `ok` must hold and the value be finite; the message names the muscle,
// the parameter with its value and what is required of it.
void require(const model::Muscle& muscle, bool ok, const char* parameter, double value,
             const char* requirement) {
  if (ok && std::isfinite(value)) return;
  std::ostringstream problem;
  problem << parameter << " = " << value << " is invalid (must be finite and " << requirement
          << ")";
  throw fem::InputError("muscle '" + muscle.name + "'", problem.str(),
                        std::string("give the muscle a ") + parameter + " that is " + requirement);
}

}  // namespace

void validateMuscleLaw(const model::Muscle& m) {
  require(m, m.max_force_N >= 0, "max_force_N", m.max_force_N, ">= 0");
  require(m, m.optimal_length_m > 0, "optimal_length_m", m.optimal_length_m, "> 0");
  require(m, m.tendon_ratio >= 0 && m.tendon_ratio < 1, "tendon_ratio", m.tendon_ratio,
          "in [0, 1)");
  require(m, m.damping_Ns_per_m >= 0, "damping_Ns_per_m", m.damping_Ns_per_m, ">= 0");
  require(m, m.activation_time_s > 0, "activation_time_s", m.activation_time_s, "> 0");
  require(m, m.deactivation_time_s > 0, "deactivation_time_s", m.deactivation_time_s, "> 0");
  switch (m.law) {
    case model::MuscleLaw::kPeck:
      require(m, m.peck.max_length_m > m.optimal_length_m, "peck max_length_m",
              m.peck.max_length_m, "> optimal_length_m");
      require(m, m.peck.passive_fraction >= 0, "peck passive_fraction", m.peck.passive_fraction,
              ">= 0");
      return;
    case model::MuscleLaw::kThelen:
      require(m, m.thelen.fl_shape > 0, "thelen fl_shape", m.thelen.fl_shape, "> 0");
      require(m, m.thelen.passive_shape > 0, "thelen passive_shape", m.thelen.passive_shape,
              "> 0");
      require(m, m.thelen.passive_strain_at_fmax > 0, "thelen passive_strain_at_fmax",
              m.thelen.passive_strain_at_fmax, "> 0");
      require(m, m.thelen.fv_shape_af > 0, "thelen fv_shape_af", m.thelen.fv_shape_af, "> 0");
      require(m, m.thelen.fv_max_lengthening > 1, "thelen fv_max_lengthening",
              m.thelen.fv_max_lengthening, "> 1");
      require(m, m.thelen.max_contraction_velocity_per_s > 0,
              "thelen max_contraction_velocity_per_s", m.thelen.max_contraction_velocity_per_s,
              "> 0");
      return;
  }
  JAWSIM_ASSERT(false && "unknown muscle law");
}

double calcMuscleTension(const model::Muscle& muscle, double activation, double length_m,
                         double lengthening_speed_m_per_s) {
  switch (muscle.law) {
    case model::MuscleLaw::kPeck:
      return calcPeckTension(muscle, activation, length_m, lengthening_speed_m_per_s);
    case model::MuscleLaw::kThelen:
      return calcThelenTension(muscle, activation, length_m, lengthening_speed_m_per_s);
  }
  JAWSIM_ASSERT(false && "unknown muscle law");
  return 0;
}

TensionDerivatives calcMuscleTensionDerivatives(const model::Muscle& muscle, double activation,
                                                double length_m,
                                                double lengthening_speed_m_per_s) {
  switch (muscle.law) {
    case model::MuscleLaw::kPeck:
      return calcPeckTensionDerivatives(muscle, activation, length_m, lengthening_speed_m_per_s);
    case model::MuscleLaw::kThelen:
      return calcThelenTensionDerivatives(muscle, activation, length_m, lengthening_speed_m_per_s);
  }
  JAWSIM_ASSERT(false && "unknown muscle law");
  return {};
}

}  // namespace jawsim::plugin::muscle
