#pragma once
/// @file
/// BitePlaneContact: one model::BitePlane as a Simbody force element. A point P fixed on the
/// jaw must stay on the side of a plane (fixed to the plane body, usually the skull) that the
/// plane's unit normal n points to; the lineage's unilateral PlanarConnector, made compliant.
///
/// Signed distance d = n·(p_P − p_O) (O the plane's point, n and O moving with the plane body),
/// penetration δ = −d, and its rate δ̇ = −n·(v_P − v_C), with v_C the velocity of the plane
/// body's material point coincident with P (this is exactly dδ/dt, the rotation of n included).
/// The PenaltyLaw force f(δ, δ̇) ≥ 0 acts along +n on P, and −f·n on the plane body at the
/// same spatial point, so the pair conserves linear and angular momentum. With dissipation 0
/// the contact is conservative with the potential energy V(δ) of PenaltyLaw.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "jawsim/plugin/contact/penalty_law.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::contact {

namespace internal {
class BitePlaneContactImpl;
}

/// Contact kinematics and force of a bite plane at one state.
struct BitePlaneKinematics {
  double penetration_m = 0;             ///< δ = −d (negative while clear)
  double penetration_rate_m_per_s = 0;  ///< δ̇ (only with velocities)
  double normal_force_N = 0;            ///< f ≥ 0, the bite force
  SimTK::UnitVec3 normal_G;             ///< n in G
  SimTK::Vec3 p_G_point_m;              ///< the jaw point P in G
};

/// A bite plane (see the file comment). A handle: copies refer to the same force element.
class BitePlaneContact : public SimTK::Force::Custom {
 public:
  /// Adds model.bite_planes[index] to `forces`.
  /// @param mobilized_bodies the Simbody body of each model body (indices of model.bodies).
  /// @throws InputError if the index, a body index, the normal (zero or not finite) or the
  ///         penalty parameters are invalid.
  BitePlaneContact(SimTK::GeneralForceSubsystem& forces, const model::JawModel& model, int index,
                   const std::vector<SimTK::MobilizedBody>& mobilized_bodies);

  /// The model bite plane's name.
  const std::string& getName() const;
  /// The Hunt–Crossley penalty law of the contact.
  const PenaltyLaw& getLaw() const;

  /// Penetration δ [m] (negative while the point is clear); state realized to Position.
  double getPenetration(const SimTK::State& state) const;
  /// Normal (bite) force f ≥ 0 [N]; state realized to Velocity.
  double getNormalForce(const SimTK::State& state) const;
  /// Everything at once; state realized to Velocity.
  BitePlaneKinematics calcKinematics(const SimTK::State& state) const;

 private:
  const internal::BitePlaneContactImpl& getImpl() const;
};

}  // namespace jawsim::plugin::contact
