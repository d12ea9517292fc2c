#pragma once
/// @file
/// BodyDamping: viscous damping of one body's motion relative to the world, the lineage's
/// "frame damping" and "rotary damping" (ArtiSynth RigidBody.setFrameDamping /
/// setRotaryDamping): a force −c·v on the body origin and a moment −c_r·ω, both in G.
/// Purely dissipative (zero potential energy).

#include <Simbody.h>

namespace jawsim::plugin::system {

class BodyDamping : public SimTK::Force::Custom::Implementation {
 public:
  /// `linear_Ns_per_m` c ≥ 0 and `angular_Nms_per_rad` c_r ≥ 0.
  BodyDamping(const SimTK::MobilizedBody& body, double linear_Ns_per_m,
              double angular_Nms_per_rad);

  /// Adds the moment −c_r·ω_GB and the force −c·v_GB at the body origin (both in G) to
  /// `body_forces`; state realized to Velocity.
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;
  /// 0 [J]: damping stores no energy.
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 private:
  SimTK::MobilizedBody body_;
  double linear_Ns_per_m_;
  double angular_Nms_per_rad_;
};

}  // namespace jawsim::plugin::system
