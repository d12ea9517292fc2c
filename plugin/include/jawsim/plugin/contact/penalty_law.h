#pragma once
/// @file
/// The unilateral penalty law of the rigid contacts (bite planes, rigid TMJ), a pure function
/// of the penetration δ [m] and its rate δ̇ [m/s]: Hunt & Crossley (1975, J Appl Mech 42:440)
///
///   f = k·δ^e·(1 + 1.5·c·δ̇)   for δ > 0,   f = 0 otherwise,   and never below 0,
///
/// (k in N/m^e, e ≥ 1, c in s/m; 1.5·c is Hunt–Crossley's 3α/2 with α = c, as in Simbody's
/// HuntCrossleyForce). The clamp at 0 stops a separating contact from pulling. The elastic part
/// k·δ^e derives from V(δ) = k·δ^(e+1)/(e+1), the potential energy the force elements report,
/// so that with c = 0 a contact conserves energy.
/// The TMJ contact (tmj_sphere_mesh_contact.h) uses the same law as a pressure: k in Pa/m^e,
/// calcForce in Pa, calcPotentialEnergy in J/m², integrated over the articular surface.

#include <string>

#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::contact {

/// f and its partial derivatives at one (δ, δ̇).
struct PenaltyForce {
  double force_N = 0;              ///< f ≥ 0
  double dForce_dPenetration_N_per_m = 0;  ///< ∂f/∂δ (0 where f is clamped or δ ≤ 0)
  double dForce_dRate_Ns_per_m = 0;        ///< ∂f/∂δ̇
};

/// The Hunt–Crossley law of the file comment. Immutable and cheap to copy.
class PenaltyLaw {
 public:
  /// @param where names the contact in error messages.
  /// @throws InputError unless k ≥ 0, e ≥ 1 and c ≥ 0 are finite.
  explicit PenaltyLaw(const model::PenaltyLaw& parameters, const std::string& where = "penalty law");

  /// f(δ, δ̇) [N].
  double calcForce(double penetration_m, double penetration_rate_m_per_s) const;
  /// f with ∂f/∂δ = k·e·δ^(e−1)·(1 + 1.5·c·δ̇) and ∂f/∂δ̇ = 1.5·c·k·δ^e (both 0 where f is 0).
  PenaltyForce calcForceAndDerivatives(double penetration_m, double penetration_rate_m_per_s) const;
  /// V(δ) = k·δ^(e+1)/(e+1) for δ > 0, else 0 [J].
  double calcPotentialEnergy(double penetration_m) const;

  /// k, e and c as given.
  const model::PenaltyLaw& getParameters() const { return parameters_; }

 private:
  model::PenaltyLaw parameters_;
};

}  // namespace jawsim::plugin::contact
