#include "jawsim/plugin/muscle/point_to_point_muscle.h"

#include <string>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/muscle_law.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::muscle {
namespace internal {

using SimTK::State;
using SimTK::Vec3;

namespace {
// Below this length the line of action is undefined (the stations coincide); no force is
// applied there. Far below any muscle's length (centimetres).
constexpr double kMinLength_m = 1e-12;
}  // namespace

class PointToPointMuscleImpl : public SimTK::Force::Custom::Implementation {
 public:
  PointToPointMuscleImpl(const SimTK::MobilizedBody& origin_body,
                         const SimTK::MobilizedBody& insertion_body, const model::Muscle& muscle,
                         const MuscleActivations& activations, int muscle_index)
      : origin_body_(origin_body),
        insertion_body_(insertion_body),
        p_O_origin_m_(toVec3(muscle.origin.p_B_m)),
        p_I_insertion_m_(toVec3(muscle.insertion.p_B_m)),
        muscle_(muscle),
        activations_(activations),
        muscle_index_(muscle_index) {}

  const model::Muscle& getMuscle() const { return muscle_; }

  // The line from origin to insertion: length, unit direction (origin → insertion) in G.
  struct Line {
    double length_m = 0;
    Vec3 direction_G{0, 0, 0};
  };

  Line calcLine(const State& state) const {
    const Vec3 p_GO = origin_body_.findStationLocationInGround(state, p_O_origin_m_);
    const Vec3 p_GI = insertion_body_.findStationLocationInGround(state, p_I_insertion_m_);
    const Vec3 r_OI_G = p_GI - p_GO;
    Line line;
    line.length_m = r_OI_G.norm();
    if (line.length_m > kMinLength_m) line.direction_G = r_OI_G / line.length_m;
    return line;
  }

  double calcLengtheningSpeed(const State& state, const Line& line) const {
    const Vec3 v_GO = origin_body_.findStationVelocityInGround(state, p_O_origin_m_);
    const Vec3 v_GI = insertion_body_.findStationVelocityInGround(state, p_I_insertion_m_);
    return SimTK::dot(v_GI - v_GO, line.direction_G);
  }

  double calcTension(const State& state, const Line& line) const {
    return calcMuscleTension(muscle_, activations_.getActivation(state, muscle_index_),
                             line.length_m, calcLengtheningSpeed(state, line));
  }

  TensionDerivatives calcTensionDerivatives(const State& state) const {
    const Line line = calcLine(state);
    return calcMuscleTensionDerivatives(muscle_, activations_.getActivation(state, muscle_index_),
                                        line.length_m, calcLengtheningSpeed(state, line));
  }

  void calcForce(const State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces_G,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const Line line = calcLine(state);
    if (line.length_m <= kMinLength_m) return;
    const Vec3 force_on_origin_G = calcTension(state, line) * line.direction_G;
    origin_body_.applyForceToBodyPoint(state, p_O_origin_m_, force_on_origin_G, body_forces_G);
    insertion_body_.applyForceToBodyPoint(state, p_I_insertion_m_, -force_on_origin_G,
                                          body_forces_G);
  }

  SimTK::Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  SimTK::MobilizedBody origin_body_;
  SimTK::MobilizedBody insertion_body_;
  Vec3 p_O_origin_m_;      // origin station in the origin body's frame
  Vec3 p_I_insertion_m_;   // insertion station in the insertion body's frame
  model::Muscle muscle_;
  MuscleActivations activations_;
  int muscle_index_;
};

namespace {
PointToPointMuscleImpl* makeImpl(SimTK::GeneralForceSubsystem& forces,
                                 const SimTK::MobilizedBody& origin_body,
                                 const SimTK::MobilizedBody& insertion_body,
                                 const model::Muscle& muscle, const MuscleActivations& activations,
                                 int muscle_index) {
  JAWSIM_THROW_UNLESS(forces.isInSystem(), "muscle '" + muscle.name + "'",
                      "the GeneralForceSubsystem belongs to no MultibodySystem",
                      "construct it with the MultibodySystem first");
  validateMuscleLaw(muscle);
  JAWSIM_THROW_UNLESS(muscle_index >= 0 && muscle_index < activations.getNumMuscles(),
                      "muscle '" + muscle.name + "'",
                      "activation index " + std::to_string(muscle_index) + " is outside the " +
                          std::to_string(activations.getNumMuscles()) + " activations",
                      "pass the muscle's index in the model's muscle list");
  return new PointToPointMuscleImpl(origin_body, insertion_body, muscle, activations,
                                    muscle_index);
}
}  // namespace
}  // namespace internal

PointToPointMuscle::PointToPointMuscle(SimTK::GeneralForceSubsystem& forces,
                                       const SimTK::MobilizedBody& origin_body,
                                       const SimTK::MobilizedBody& insertion_body,
                                       const model::Muscle& muscle,
                                       const MuscleActivations& activations, int muscle_index)
    : SimTK::Force::Custom(forces, internal::makeImpl(forces, origin_body, insertion_body, muscle,
                                                      activations, muscle_index)) {}

const internal::PointToPointMuscleImpl& PointToPointMuscle::getMuscleImpl() const {
  return dynamic_cast<const internal::PointToPointMuscleImpl&>(getImplementation());
}

const model::Muscle& PointToPointMuscle::getMuscle() const { return getMuscleImpl().getMuscle(); }

double PointToPointMuscle::calcLength(const SimTK::State& state) const {
  return getMuscleImpl().calcLine(state).length_m;
}

double PointToPointMuscle::calcLengtheningSpeed(const SimTK::State& state) const {
  const internal::PointToPointMuscleImpl& muscle_impl = getMuscleImpl();
  return muscle_impl.calcLengtheningSpeed(state, muscle_impl.calcLine(state));
}

double PointToPointMuscle::calcTension(const SimTK::State& state) const {
  const internal::PointToPointMuscleImpl& muscle_impl = getMuscleImpl();
  return muscle_impl.calcTension(state, muscle_impl.calcLine(state));
}

TensionDerivatives PointToPointMuscle::calcTensionDerivatives(const SimTK::State& state) const {
  return getMuscleImpl().calcTensionDerivatives(state);
}

}  // namespace jawsim::plugin::muscle
