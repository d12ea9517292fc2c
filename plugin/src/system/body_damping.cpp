#include "jawsim/plugin/system/body_damping.h"

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::system {

BodyDamping::BodyDamping(const SimTK::MobilizedBody& body, double linear_Ns_per_m,
                         double angular_Nms_per_rad)
    : body_(body), linear_Ns_per_m_(linear_Ns_per_m), angular_Nms_per_rad_(angular_Nms_per_rad) {
  JAWSIM_ASSERT(linear_Ns_per_m >= 0 && angular_Nms_per_rad >= 0);
}

void BodyDamping::calcForce(const SimTK::State& state,
                            SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                            SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                            SimTK::Vector& /*mobility_forces*/) const {
  const SimTK::SpatialVec& V_GB = body_.getBodyVelocity(state);  // (ω, v of B's origin) in G
  // Applied at B's origin, so the moment needs no r × F term.
  body_forces[body_.getMobilizedBodyIndex()] +=
      SimTK::SpatialVec(-angular_Nms_per_rad_ * V_GB[0], -linear_Ns_per_m_ * V_GB[1]);
}

SimTK::Real BodyDamping::calcPotentialEnergy(const SimTK::State& /*state*/) const { return 0; }

}  // namespace jawsim::plugin::system
