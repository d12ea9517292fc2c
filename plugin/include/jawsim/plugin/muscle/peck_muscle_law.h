#pragma once
/// @file
/// The Peck et al. (2000) muscle law, as in the ArtiSynth lineage (PeckAxialMuscle) that the
/// Sagl et al. (2019) jaw model uses:
///
///   Peck C.C., Langenbach G.E.J., Hannam A.G. (2000), "Dynamic simulation of muscle and
///   articular properties during human wide jaw opening", Arch. Oral Biol. 45:963–982.
///
/// With path length l, optimal path length lopt, tendon ratio r and maximum length lmax:
///
///   normalised fibre length   l̃  = (l − r·lopt) / ((1 − r)·lopt)
///   active force-length       fa = ½(1 + cos 2πl̃)   for 0.5 < l̃ < 1.5, else 0
///                                  (1 at l̃ = 1, 0 at both ends, C¹ there)
///   passive force-length      fp = 0 for l ≤ lopt, (l − lopt)/(lmax − lopt) up to lmax,
///                                  1 beyond (a linear ramp of the whole path, not the fibre)
///   tension                   F  = Fmax·(a·fa + pf·fp) + d·l̇       [N]
///
/// where pf is the passive fraction and d the damping. There is no force-velocity curve: the
/// damping d·l̇ is the only velocity dependence, and it is not clamped, so a fast-shortening
/// muscle with damping can push (as the lineage's dashpot does).

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/muscle/tension_derivatives.h"

namespace jawsim::plugin::muscle {

/// l̃ = (l − r·lopt)/((1 − r)·lopt) [-] for path length `length_m` [m].
double calcPeckNormalizedFibreLength(const model::Muscle& muscle, double length_m);

/// Active force-length multiplier fa(l̃) = ½(1 + cos 2πl̃) on 0.5 < l̃ < 1.5, else 0 [-].
double calcPeckActiveForceLength(double normalized_fibre_length);

/// dfa/dl̃ = −π·sin 2πl̃ on 0.5 < l̃ < 1.5, else 0 [-].
double calcPeckActiveForceLengthSlope(double normalized_fibre_length);

/// Passive multiplier fp(l) [-]: 0 for l ≤ lopt, (l − lopt)/(lmax − lopt) up to lmax, then 1.
/// Requires lmax > lopt.
double calcPeckPassiveForceLength(double length_m, double optimal_length_m, double max_length_m);

/// dfp/dl [1/m]: 1/(lmax − lopt) for lopt < l < lmax, else 0 (the ramp's branch at the kinks
/// l = lopt and l = lmax is the outer, flat one).
double calcPeckPassiveForceLengthSlope(double length_m, double optimal_length_m,
                                       double max_length_m);

/// Tension F = Fmax·(a·fa + pf·fp) + d·l̇ [N] for activation `activation` [-], path length
/// `length_m` [m] and lengthening speed `lengthening_speed_m_per_s` [m/s] (positive while
/// lengthening). The parameters are muscle.max_force_N, optimal_length_m, tendon_ratio,
/// damping_Ns_per_m and muscle.peck; validateMuscleLaw() (muscle_law.h) checks them.
double calcPeckTension(const model::Muscle& muscle, double activation, double length_m,
                       double lengthening_speed_m_per_s);

/// The partial derivatives of calcPeckTension():
///   ∂F/∂l = Fmax·(a·fa'(l̃)/((1 − r)·lopt) + pf·fp'(l)),  ∂F/∂l̇ = d,  ∂F/∂a = Fmax·fa(l̃).
TensionDerivatives calcPeckTensionDerivatives(const model::Muscle& muscle, double activation,
                                              double length_m, double lengthening_speed_m_per_s);

}  // namespace jawsim::plugin::muscle
