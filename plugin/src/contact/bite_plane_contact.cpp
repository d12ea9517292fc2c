#include "jawsim/plugin/contact/bite_plane_contact.h"

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::contact {
namespace internal {

class BitePlaneContactImpl : public SimTK::Force::Custom::Implementation {
 public:
  BitePlaneContactImpl(std::string name, PenaltyLaw law, SimTK::MobilizedBody jaw,
                       SimTK::Vec3 p_J_point, SimTK::MobilizedBody plane, SimTK::Vec3 p_B_plane,
                       SimTK::UnitVec3 normal_B)
      : name_(std::move(name)),
        law_(law),
        jaw_(jaw),
        p_J_point_(p_J_point),
        plane_(plane),
        p_B_plane_(p_B_plane),
        normal_B_(normal_B) {}

  const std::string& getName() const { return name_; }
  const PenaltyLaw& getLaw() const { return law_; }

  double calcPenetration(const SimTK::State& state) const {
    const SimTK::Vec3 p_G_point = jaw_.findStationLocationInGround(state, p_J_point_);
    const SimTK::Vec3 p_G_plane = plane_.findStationLocationInGround(state, p_B_plane_);
    const SimTK::UnitVec3 normal_G = plane_.getBodyRotation(state) * normal_B_;
    return -SimTK::dot(normal_G, p_G_point - p_G_plane);
  }

  BitePlaneKinematics calcKinematics(const SimTK::State& state) const {
    BitePlaneKinematics k;
    k.p_G_point_m = jaw_.findStationLocationInGround(state, p_J_point_);
    k.normal_G = plane_.getBodyRotation(state) * normal_B_;
    k.penetration_m = calcPenetration(state);
    // Velocity of the plane body's material point coincident with P.
    const SimTK::Vec3 p_B_coincident = plane_.findStationAtGroundPoint(state, k.p_G_point_m);
    const SimTK::Vec3 v_G_coincident = plane_.findStationVelocityInGround(state, p_B_coincident);
    const SimTK::Vec3 v_G_point = jaw_.findStationVelocityInGround(state, p_J_point_);
    k.penetration_rate_m_per_s = -SimTK::dot(k.normal_G, v_G_point - v_G_coincident);
    k.normal_force_N = law_.calcForce(k.penetration_m, k.penetration_rate_m_per_s);
    return k;
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& /*mobility_forces*/) const override {
    if (!(calcPenetration(state) > 0)) return;  // clear: nothing to do (and no velocity work)
    const BitePlaneKinematics k = calcKinematics(state);
    if (!(k.normal_force_N > 0)) return;
    const SimTK::Vec3 force_G = k.normal_force_N * k.normal_G;
    jaw_.applyForceToBodyPoint(state, p_J_point_, force_G, body_forces);
    plane_.applyForceToBodyPoint(state, plane_.findStationAtGroundPoint(state, k.p_G_point_m),
                                 -force_G, body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    return law_.calcPotentialEnergy(calcPenetration(state));
  }

 private:
  std::string name_;
  PenaltyLaw law_;
  SimTK::MobilizedBody jaw_;
  SimTK::Vec3 p_J_point_;
  SimTK::MobilizedBody plane_;
  SimTK::Vec3 p_B_plane_;
  SimTK::UnitVec3 normal_B_;
};

}  // namespace internal

namespace {

internal::BitePlaneContactImpl* makeImpl(const model::JawModel& model, int index,
                                         const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(index >= 0 && index < static_cast<int>(model.bite_planes.size()),
                      "BitePlaneContact", "bite plane index " + std::to_string(index) +
                          " is not one of the model's " + std::to_string(model.bite_planes.size()),
                      "pass an index into JawModel::bite_planes");
  JAWSIM_THROW_UNLESS(mobilized_bodies.size() == model.bodies.size(), "BitePlaneContact",
                      "got " + std::to_string(mobilized_bodies.size()) +
                          " mobilized bodies for a model of " + std::to_string(model.bodies.size()) +
                          " bodies",
                      "pass one MobilizedBody per model body");
  const model::BitePlane& plane = model.bite_planes[index];
  const std::string where = "bite plane '" + plane.name + "'";
  const int num_bodies = static_cast<int>(model.bodies.size());
  JAWSIM_THROW_UNLESS(plane.point.body >= 0 && plane.point.body < num_bodies &&
                          plane.plane_body >= 0 && plane.plane_body < num_bodies,
                      where, "refers to a body that does not exist", "name links of the model");
  const double normal_norm = plane.normal_B.norm();
  JAWSIM_THROW_UNLESS(std::isfinite(normal_norm) && normal_norm > 0 && plane.p_B_plane_m.allFinite() &&
                          plane.point.p_B_m.allFinite(),
                      where, "the plane normal is zero or a coordinate is not finite",
                      "give a finite point and a non-zero normal toward the allowed side");
  return new internal::BitePlaneContactImpl(
      plane.name, PenaltyLaw(plane.law, where), mobilized_bodies[plane.point.body],
      toVec3(plane.point.p_B_m), mobilized_bodies[plane.plane_body], toVec3(plane.p_B_plane_m),
      SimTK::UnitVec3(toVec3(plane.normal_B)));
}

}  // namespace

BitePlaneContact::BitePlaneContact(SimTK::GeneralForceSubsystem& forces,
                                   const model::JawModel& model, int index,
                                   const std::vector<SimTK::MobilizedBody>& mobilized_bodies)
    : SimTK::Force::Custom(forces, makeImpl(model, index, mobilized_bodies)) {}

const internal::BitePlaneContactImpl& BitePlaneContact::getImpl() const {
  return dynamic_cast<const internal::BitePlaneContactImpl&>(getImplementation());
}

const std::string& BitePlaneContact::getName() const { return getImpl().getName(); }
const PenaltyLaw& BitePlaneContact::getLaw() const { return getImpl().getLaw(); }
double BitePlaneContact::getPenetration(const SimTK::State& state) const {
  return getImpl().calcPenetration(state);
}
double BitePlaneContact::getNormalForce(const SimTK::State& state) const {
  return getImpl().calcKinematics(state).normal_force_N;
}
BitePlaneKinematics BitePlaneContact::calcKinematics(const SimTK::State& state) const {
  return getImpl().calcKinematics(state);
}

}  // namespace jawsim::plugin::contact
