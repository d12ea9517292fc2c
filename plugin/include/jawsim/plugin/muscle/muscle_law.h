#pragma once
/// @file
/// The muscle law a model::Muscle names (model::Muscle::law), behind one call, and the check
/// that its parameters make the law well defined.

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/muscle/tension_derivatives.h"

namespace jawsim::plugin::muscle {

/// Throws jawsim::fem::InputError, naming the muscle, unless its law's parameters are usable:
/// Fmax ≥ 0, lopt > 0, 0 ≤ r < 1, d ≥ 0, τ_act > 0, τ_deact > 0, all finite; for Peck
/// lmax > lopt and 0 ≤ pf; for Thelen γ, kPE, ε0, Af, Vmax > 0 and Flen > 1.
void validateMuscleLaw(const model::Muscle& muscle);

/// The tension [N] of `muscle` by its law (calcPeckTension or calcThelenTension) for
/// activation [-], path length [m] and lengthening speed [m/s].
double calcMuscleTension(const model::Muscle& muscle, double activation, double length_m,
                         double lengthening_speed_m_per_s);

/// The partial derivatives of calcMuscleTension() by the muscle's law.
TensionDerivatives calcMuscleTensionDerivatives(const model::Muscle& muscle, double activation,
                                                double length_m,
                                                double lengthening_speed_m_per_s);

}  // namespace jawsim::plugin::muscle
