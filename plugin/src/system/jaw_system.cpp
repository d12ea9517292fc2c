#include "jawsim/plugin/system/jaw_system.h"

#include <cmath>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/simbody_conversions.h"
#include "jawsim/plugin/system/body_damping.h"

namespace jawsim::plugin::system {
namespace {

/// Mass properties about the body origin (Simbody's convention) from the model's COM-centred
/// inertia (the loader has checked it is SPD and obeys the triangle inequalities).
SimTK::MassProperties calcMassProperties(const model::Body& body) {
  const SimTK::Vec3 com = toVec3(body.p_B_com_m);
  const SimTK::Inertia about_com(toMat33(0.5 * (body.inertia_com_B_kgm2 +
                                                 body.inertia_com_B_kgm2.transpose())));
  return SimTK::MassProperties(body.mass_kg, com, about_com.shiftFromMassCenter(com, body.mass_kg));
}

}  // namespace

JawSystem::JawSystem(std::shared_ptr<const model::JawModel> model,
                     std::shared_ptr<const muscle::ExcitationSource> excitations,
                     const SystemOptions& options)
    : model_(std::move(model)),
      excitations_(std::move(excitations)),
      matter_(system_),
      forces_(system_),
      cables_(system_) {
  JAWSIM_ASSERT(model_ != nullptr && excitations_ != nullptr);
  const model::JawModel& m = *model_;
  JAWSIM_ASSERT(!m.bodies.empty() && m.bodies[0].joint == model::JointType::kRoot);

  mobilized_bodies_.resize(m.bodies.size());
  mobilized_bodies_[0] = matter_.updGround();
  for (size_t b = 1; b < m.bodies.size(); ++b) {
    const model::Body& body = m.bodies[b];
    JAWSIM_ASSERT(body.parent >= 0 && body.parent < static_cast<int>(b));  // tree order
    const SimTK::Body::Rigid rigid(calcMassProperties(body));
    const SimTK::Transform X_PF(SimTK::Rotation(toMat33(body.R_PB), true), toVec3(body.p_PB_m));
    SimTK::MobilizedBody& parent = mobilized_bodies_[body.parent];
    if (body.joint == model::JointType::kFloating) {
      // X_FM(q = 0) is the identity, so q = 0 is the model's initial pose.
      mobilized_bodies_[b] = SimTK::MobilizedBody::Free(parent, X_PF, rigid, SimTK::Transform());
      if (body.linear_damping_Ns_per_m > 0 || body.angular_damping_Nms_per_rad > 0) {
        SimTK::Force::Custom(forces_, new BodyDamping(mobilized_bodies_[b], body.linear_damping_Ns_per_m,
                                                      body.angular_damping_Nms_per_rad));
      }
    } else {
      mobilized_bodies_[b] = SimTK::MobilizedBody::Weld(parent, X_PF, rigid, SimTK::Transform());
    }
  }
  if (options.gravity) SimTK::Force::Gravity(forces_, matter_, toVec3(m.gravity_G_m_per_s2));

  activations_ = muscle::MuscleActivations(forces_, m.muscles, excitations_);
  for (size_t i = 0; i < m.muscles.size(); ++i) {
    const model::Muscle& muscle = m.muscles[i];
    muscles_.emplace_back(forces_, mobilized_bodies_[muscle.origin.body],
                          mobilized_bodies_[muscle.insertion.body], muscle, activations_,
                          static_cast<int>(i));
  }
  for (int i = 0; i < static_cast<int>(m.ligaments.size()); ++i) {
    if (m.ligaments[i].has_wrap_cylinder) {
      ligament_slots_.push_back({true, static_cast<int>(cable_ligaments_.size())});
      cable_ligaments_.emplace_back(forces_, cables_, m, i, mobilized_bodies_);
    } else {
      ligament_slots_.push_back({false, static_cast<int>(segmented_ligaments_.size())});
      segmented_ligaments_.emplace_back(forces_, m, i, mobilized_bodies_);
    }
  }
  for (int i = 0; i < static_cast<int>(m.tmj_contacts.size()); ++i) {
    tmj_contacts_.emplace_back(forces_, m, i, mobilized_bodies_);
  }
  for (int i = 0; i < static_cast<int>(m.bite_planes.size()); ++i) {
    bite_planes_.emplace_back(forces_, m, i, mobilized_bodies_);
  }
  for (int i = 0; i < static_cast<int>(m.tooth_contacts.size()); ++i) {
    tooth_contacts_.push_back(contact::TmjSphereMeshContact::makeToothContact(forces_, m, i, mobilized_bodies_));
  }
  if (!m.disks.empty()) {
    disk_forces_ = disk::DiskForces(forces_, std::make_shared<const disk::DiskSet>(m, options.gravity), mobilized_bodies_);
  }

  system_.realizeTopology();
}

JawSystem::~JawSystem() = default;

SimTK::State JawSystem::makeInitialState() const {
  SimTK::State state = system_.getDefaultState();
  system_.realize(state, SimTK::Stage::Position);
  return state;
}

SimTK::Vec3 JawSystem::findMarkerLocationInGround(const SimTK::State& state, int marker) const {
  const model::Marker& m = model_->markers[marker];
  return mobilized_bodies_[m.point.body].findStationLocationInGround(state, toVec3(m.point.p_B_m));
}

double JawSystem::calcInterincisalGap(const SimTK::State& state) const {
  if (model_->upper_incisor_marker < 0 || model_->lower_incisor_marker < 0) return 0;
  return (findMarkerLocationInGround(state, model_->lower_incisor_marker) -
          findMarkerLocationInGround(state, model_->upper_incisor_marker))
      .norm();
}

MuscleSample JawSystem::calcMuscleSample(const SimTK::State& state, int muscle) const {
  const muscle::PointToPointMuscle& m = muscles_[muscle];
  MuscleSample sample;
  sample.excitation = activations_.getExcitation(state, muscle);
  sample.activation = activations_.getActivation(state, muscle);
  sample.length_m = m.calcLength(state);
  sample.lengthening_speed_m_per_s = m.calcLengtheningSpeed(state);
  sample.tension_N = m.calcTension(state);
  return sample;
}

LigamentSample JawSystem::calcLigamentSample(const SimTK::State& state, int ligament) const {
  const LigamentSlot slot = ligament_slots_[ligament];
  auto sampleOf = [&state](const auto& l) {
    LigamentSample sample;
    sample.length_m = l.getLength(state);
    sample.lengthening_speed_m_per_s = l.getLengtheningSpeed(state);
    sample.tension_N = l.getTension(state);
    return sample;
  };
  return slot.wrapped ? sampleOf(cable_ligaments_[slot.index]) : sampleOf(segmented_ligaments_[slot.index]);
}

TmjSample JawSystem::calcTmjSample(const SimTK::State& state, int contact) const {
  TmjSample sample;
  const contact::TmjContactKinematics k = tmj_contacts_[contact].calcKinematics(state);
  sample.force_on_mandible_G_N = k.force_on_mandible_G_N;
  sample.contact_point_G_m = k.p_G_contact_m;
  sample.penetration_m = std::isfinite(k.geometry.penetration_m) ? k.geometry.penetration_m : 0.0;
  sample.contact_area_m2 = k.geometry.contact_area_m2;
  sample.contact_triangles = k.geometry.num_contact_triangles;
  return sample;
}

double JawSystem::calcBiteForce(const SimTK::State& state, int plane) const {
  return bite_planes_[plane].getNormalForce(state);
}

double JawSystem::calcToothForce(const SimTK::State& state, int contact) const {
  return tooth_contacts_[contact].getForceOnMandibleInGround(state).norm();
}

}  // namespace jawsim::plugin::system
