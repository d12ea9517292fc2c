#pragma once
/// @file
/// First-order excitation → activation dynamics in the form of Zajac (1989) and Winters (1995):
///
///   ȧ = (u − a)·(u/τ_act + (1 − u)/τ_deact),   u clamped to [0, 1],
///
///   Zajac F.E. (1989), "Muscle and tendon: properties, models, scaling, and application to
///   biomechanics and motor control", Crit. Rev. Biomed. Eng. 17:359–411.
///   Winters J.M. (1995), "An improved muscle-reflex actuator for use in large-scale
///   neuromusculoskeletal models", Ann. Biomed. Eng. 23:359–374.
///
/// For u = 1 the rate is (1 − a)/τ_act, so a step 0 → 1 rises as 1 − exp(−t/τ_act); for
/// u = 0 it is −a/τ_deact, so a step 1 → 0 decays as exp(−t/τ_deact). For u in [0, 1] and a
/// in [0, 1] the activation stays in [0, 1].

namespace jawsim::plugin::muscle {

/// u clamped to [0, 1] (a NaN stays NaN, so a bad excitation is not hidden).
double clampExcitation(double excitation);

/// ȧ [1/s] for excitation `excitation` (clamped to [0, 1]) and activation `activation` [-],
/// with time constants `activation_time_s` = τ_act > 0 and `deactivation_time_s` = τ_deact > 0.
double calcActivationRate(double excitation, double activation, double activation_time_s,
                          double deactivation_time_s);

/// ∂ȧ/∂a = −(u/τ_act + (1 − u)/τ_deact) [1/s] (u clamped), for an implicit step.
double calcActivationRateSlope(double excitation, double activation_time_s,
                               double deactivation_time_s);

}  // namespace jawsim::plugin::muscle
