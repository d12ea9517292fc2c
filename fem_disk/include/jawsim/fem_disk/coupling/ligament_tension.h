#pragma once
/// @file
/// The tension law of the disk ligaments (lineage: ArtiSynth LigamentAxialMaterial, as used by the
/// JawFemModel capsule ligaments; Sagl et al. 2019): tension-only, linear in the elongation above
/// the rest length L0, with a smooth toe over a window of width w = blend_fraction · L0 centred
/// on L0, and damping that acts only while taut (issue 3's ligament convention).
///
/// With s = (l − L0 + w/2) / w:
///   Fe(l) = 0                       for s ≤ 0   (slack)
///         = k w s² / 2              for 0 < s < 1 (the cubic Hermite blend of ArtiSynth between
///                                   Fc = 0 at s = 0 (slope 0, compression stiffness 0) and
///                                   Fe = k w/2 at s = 1 (slope k); with these end values its
///                                   cubic coefficient vanishes and the blend is this quadratic)
///         = k (l − L0)              for s ≥ 1
///   σ(l)  = smoothstep(s) = s²(3 − 2s) clamped to [0, 1]: the damping fades in over the window
///   F(l, l̇) = max(0, Fe(l) + c σ(l) l̇)
/// F is C¹ in (l, l̇) wherever the max is inactive, which keeps Newton's quadratic convergence
/// through the slack/taut transition. blend_fraction = 0 gives the sharp law F = max(0,
/// k (l − L0) + c l̇) for l > L0, else 0.
///
/// Differences from the ArtiSynth code (LigamentAxialMaterial.computeF), on purpose:
///  - ArtiSynth evaluates its Hermite end values at the current length (Fe = k(l − L0) inside
///    the window), which makes the blend negative (compressive, down to −k w/8 at l = L0) and
///    not C¹ (slope 2k at the upper end); its computeDFdl omits that dependence. Here the end
///    values are the values at the window ends, the Hermite interpolant ArtiSynth's comment
///    intends: non-negative, monotone and C¹.
///  - ArtiSynth adds c l̇ in every regime (also slack, and it may push); here damping acts only
///    while taut and the total never pushes (tension-only), as issue 3's ligaments do.
/// Lineage parameters: k = 250 N/mm = 2.5e5 N/m, c = 50 N·s/m, L0 = initial length + slack.

#include <string>

namespace jawsim::fem {

struct LigamentTensionParameters {
  double stiffness_N_per_m = 2.5e5;  ///< k, elongation stiffness
  double damping_Ns_per_m = 50;      ///< c, acts while taut
  double rest_length_m = 0;          ///< L0 > 0
  double blend_fraction = 0.01;      ///< w / L0 ∈ [0, 1): ArtiSynth's default 1 %
};

/// @throws InputError(where, ...) naming the parameter unless k ≥ 0, c ≥ 0, L0 > 0 and
/// 0 ≤ blend_fraction < 1, all finite.
void validateLigamentTensionParameters(const LigamentTensionParameters& parameters, const std::string& where);

/// The tension and its partial derivatives at one length and lengthening speed.
struct LigamentTension {
  double tension_n = 0;            ///< F ≥ 0 [N]
  double elastic_n = 0;            ///< Fe [N]
  double dElastic_dLength = 0;     ///< dFe/dl [N/m]
  double dTension_dLength = 0;     ///< ∂F/∂l = dFe/dl + c σ'(l) l̇ [N/m] (0 where clamped)
  double dTension_dSpeed = 0;      ///< ∂F/∂l̇ = c σ(l) [N·s/m] (0 where clamped)
  double damping_fraction = 0;     ///< σ(l) ∈ [0, 1]
  bool taut = false;               ///< l > L0 − w/2 (Fe > 0)
  bool clamped = false;            ///< taut, but Fe + c σ l̇ ≤ 0 (fast shortening): F = 0
};

/// Evaluates the law at length l [m] and lengthening speed l̇ [m/s]. Parameters are assumed valid.
LigamentTension calcLigamentTension(const LigamentTensionParameters& parameters, double length_m,
                                    double speed_m_per_s);

}  // namespace jawsim::fem
