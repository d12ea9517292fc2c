#pragma once
/// @file
/// The tension-only force law of a ligament: a pure function of the path length l [m] and the
/// lengthening speed l̇ [m/s], independent of Simbody.
///
/// With the stretch Δ = l − l0 (l0 the rest length):
///  - linear (toe_strain = 0): Fe = k·Δ for Δ > 0, 0 when slack (Δ ≤ 0);
///  - with a toe region (Blankevoort et al. 1991, J Biomech Eng 113:263, eq. 1, written in
///    lengths): with Δt = ε_t·l0 the stretch at the end of the toe region,
///      Fe = k·Δ²/(2Δt)      for 0 < Δ < Δt,
///      Fe = k·(Δ − Δt/2)    for Δ ≥ Δt,
///    which is C¹ at Δ = Δt (value k·Δt/2, slope k on both sides) and at Δ = 0 (value and slope 0).
/// Damping acts only while taut: F = max(0, Fe + c·l̇) for Δ > 0 and F = 0 otherwise, so the
/// ligament never pushes (tension-only) and a slack ligament dissipates nothing.
///
/// The elastic potential energy is V(l) = ∫ Fe dl: k·Δ²/2 (linear), k·Δ³/(6Δt) in the toe
/// region and k·Δt²/6 + k·(Δ² − Δt²)/2 − k·Δt·(Δ − Δt)/2 beyond it. With c = 0 the law is
/// conservative (F = dV/dl), which the energy-conservation tests of CableLigament rely on.

#include <string>

#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::ligament {

/// Tension [N] and its partial derivatives at one (l, l̇).
struct LigamentTension {
  double tension_N = 0;             ///< F ≥ 0
  double dTension_dLength_N_per_m = 0;    ///< ∂F/∂l (0 where F is clamped at 0)
  double dTension_dSpeed_Ns_per_m = 0;    ///< ∂F/∂l̇ (c while taut and unclamped, else 0)
};

/// The ligament law of the file comment. Immutable and cheap to copy.
class LigamentLaw {
 public:
  /// @param stiffness_N_per_m k ≥ 0 (the slope of the linear region)
  /// @param rest_length_m l0 > 0
  /// @param damping_Ns_per_m c ≥ 0
  /// @param toe_strain ε_t ≥ 0 (0: purely linear)
  /// @param where names the ligament in error messages (e.g. "ligament 'sphenomandibular'")
  /// @throws InputError unless every parameter is finite and in its range.
  LigamentLaw(double stiffness_N_per_m, double rest_length_m, double damping_Ns_per_m,
              double toe_strain, const std::string& where = "ligament law");

  /// The law of a model ligament (its stiffness, rest length, damping and toe strain).
  static LigamentLaw fromModel(const model::Ligament& ligament);

  /// Elastic tension Fe(l) [N] (no damping), ≥ 0.
  double calcElasticTension(double length_m) const;
  /// Total tension F(l, l̇) = max(0, Fe + c·l̇) while taut, else 0 [N].
  double calcTension(double length_m, double lengthening_speed_m_per_s) const;
  /// F and its analytic partial derivatives ∂F/∂l, ∂F/∂l̇ (one-sided where F is clamped or at
  /// the slack point: the derivative of the branch that applies at (l, l̇)).
  LigamentTension calcTensionAndDerivatives(double length_m,
                                            double lengthening_speed_m_per_s) const;
  /// Elastic potential energy V(l) = ∫_{l0}^{l} Fe dl [J]; 0 while slack.
  double calcPotentialEnergy(double length_m) const;

  double getStiffness() const { return stiffness_N_per_m_; }   ///< k [N/m]
  double getRestLength() const { return rest_length_m_; }      ///< l0 [m]
  double getDamping() const { return damping_Ns_per_m_; }      ///< c [N·s/m]
  double getToeStrain() const { return toe_strain_; }          ///< ε_t (0: linear)
  /// Δt = ε_t·l0 [m], the stretch at the end of the toe region (0 for a linear law).
  double getToeStretch() const { return toe_stretch_m_; }

 private:
  // Fe and dFe/dl at stretch Δ > 0.
  void calcElasticBranch(double stretch_m, double* force_N, double* slope_N_per_m) const;

  double stiffness_N_per_m_;
  double rest_length_m_;
  double damping_Ns_per_m_;
  double toe_strain_;
  double toe_stretch_m_;
};

}  // namespace jawsim::plugin::ligament
