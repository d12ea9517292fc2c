#pragma once
/// @file
/// The Thelen (2003) muscle law with OpenSim 4's Thelen2003Muscle curves and a rigid tendon:
///
///   Thelen D.G. (2003), "Adjustment of muscle mechanics model parameters to simulate dynamic
///   contractions in older adults", J. Biomech. Eng. 125:70–77.
///
/// The tendon is rigid and the pennation angle zero, so the fibre takes the whole path length
/// minus the tendon slack length r·lopt:
///
///   fibre length         lf = l − r·lopt,      optimal fibre length  lo = (1 − r)·lopt
///   normalised length    l̃  = lf/lo,           normalised velocity   ṽ  = l̇/(Vmax·lo)
///
/// (Vmax in optimal fibre lengths per second; ṽ > 0 while lengthening.) Curves (ThelenParameters):
///
///   active force-length   fl  = exp(−(l̃ − 1)²/γ)
///   passive force-length  fpe = (exp(kPE·(l̃ − 1)/ε0) − 1)/(exp(kPE) − 1)   for l̃ > 1, else 0
///                               (OpenSim's convention: the formula would go negative below
///                               l̃ = 1; fpe = 1 at l̃ = 1 + ε0, i.e. Fmax at strain ε0)
///   tension               F   = Fmax·(a·fl·fv(ṽ, a) + fpe) + d·l̇     [N]
///
/// Force-velocity. Thelen's eq. (6) gives the velocity for a normalised fibre force f̄:
///
///   ṽ = k·(f̄ − a·fl)/b,  k = 0.25 + 0.75·a,
///   b = a·fl + f̄/Af                               for f̄ ≤ a·fl (shortening),
///   b = (2 + 2/Af)·(Flen·a·fl − f̄)/(Flen − 1)     for f̄ > a·fl (lengthening).
///
/// It is linear-fractional in f̄ on each branch, so it inverts in closed form. Write A = a·fl.
///  - Shortening, ṽ ≤ 0: ṽ·(A + f̄/Af) = k·(f̄ − A)  ⇒  f̄ = A·(k + ṽ)/(k − ṽ/Af).
///    The denominator is ≥ k > 0; f̄ reaches 0 at ṽ = −k (−1 at full activation) and is
///    clamped at 0 for faster shortening (a muscle cannot push).
///  - Lengthening, ṽ > 0: with c = ṽ·(2 + 2/Af)/(Flen − 1), c·(Flen·A − f̄) = k·(f̄ − A)
///    ⇒  f̄ = A·(c·Flen + k)/(k + c), rising from A at ṽ = 0 to Flen·A as ṽ → ∞.
/// So f̄ = A·fv(ṽ, a) with fv continuous at ṽ = 0 (fv = 1 there); its slope is not: dfv/dṽ is
/// (1 + 1/Af)/k just below and 2·(1 + 1/Af)/k just above, as Thelen's eq. (6) implies.
/// (OpenSim replaces the curve by a linear extrapolation near its asymptotes when it integrates
/// fibre velocity; with a rigid tendon jawsim evaluates the force directly and needs no such
/// guard, since the closed form has no singularity for a ≥ 0.)

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/muscle/tension_derivatives.h"

namespace jawsim::plugin::muscle {

/// l̃ = (l − r·lopt)/((1 − r)·lopt) [-] for path length `length_m` [m].
double calcThelenNormalizedFibreLength(const model::Muscle& muscle, double length_m);

/// ṽ = l̇/(Vmax·(1 − r)·lopt) [-] for lengthening speed `lengthening_speed_m_per_s` [m/s].
double calcThelenNormalizedFibreVelocity(const model::Muscle& muscle,
                                         double lengthening_speed_m_per_s);

/// Active force-length multiplier fl(l̃) = exp(−(l̃ − 1)²/γ) [-].
double calcThelenActiveForceLength(const model::ThelenParameters& params,
                                   double normalized_fibre_length);

/// dfl/dl̃ = −2·(l̃ − 1)/γ · fl(l̃) [-].
double calcThelenActiveForceLengthSlope(const model::ThelenParameters& params,
                                        double normalized_fibre_length);

/// Passive multiplier fpe(l̃) [-]: (exp(kPE·(l̃ − 1)/ε0) − 1)/(exp(kPE) − 1) for l̃ > 1, else 0.
double calcThelenPassiveForceLength(const model::ThelenParameters& params,
                                    double normalized_fibre_length);

/// dfpe/dl̃ = (kPE/ε0)·exp(kPE·(l̃ − 1)/ε0)/(exp(kPE) − 1) for l̃ > 1, else 0 [-].
double calcThelenPassiveForceLengthSlope(const model::ThelenParameters& params,
                                         double normalized_fibre_length);

/// The force-velocity multiplier fv(ṽ, a) and its partials, so that the active fibre force
/// is f̄ = a·fl·fv (see the file comment for the closed form).
struct ThelenForceVelocity {
  double multiplier = 0;   ///< fv [-]; 1 at ṽ = 0, 0 for ṽ ≤ −(0.25 + 0.75a), → Flen as ṽ → ∞
  double d_dv = 0;         ///< ∂fv/∂ṽ [-] (the lengthening branch's slope at ṽ = 0 is not used:
                           ///< at ṽ = 0 the shortening branch's value is returned)
  double d_da = 0;         ///< ∂fv/∂a [-], through k = 0.25 + 0.75·a
};

/// fv(ṽ, a) and its partials for activation `activation` [-] and normalised fibre velocity
/// `normalized_fibre_velocity` [-] (Thelen 2003 eq. 6 inverted; file comment).
ThelenForceVelocity calcThelenForceVelocity(const model::ThelenParameters& params,
                                            double activation, double normalized_fibre_velocity);

/// Tension F = Fmax·(a·fl(l̃)·fv(ṽ, a) + fpe(l̃)) + d·l̇ [N] for activation [-], path length
/// `length_m` [m] and lengthening speed `lengthening_speed_m_per_s` [m/s]. The parameters are
/// muscle.max_force_N, optimal_length_m, tendon_ratio, damping_Ns_per_m and muscle.thelen;
/// validateMuscleLaw() (muscle_law.h) checks them.
double calcThelenTension(const model::Muscle& muscle, double activation, double length_m,
                         double lengthening_speed_m_per_s);

/// The partial derivatives of calcThelenTension():
///   ∂F/∂l = Fmax·(a·fl'·fv + fpe')/lo,  ∂F/∂l̇ = Fmax·a·fl·∂fv/∂ṽ/(Vmax·lo) + d,
///   ∂F/∂a = Fmax·fl·(fv + a·∂fv/∂a).
TensionDerivatives calcThelenTensionDerivatives(const model::Muscle& muscle, double activation,
                                                double length_m,
                                                double lengthening_speed_m_per_s);

}  // namespace jawsim::plugin::muscle
