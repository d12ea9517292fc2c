#include "jawsim/plugin/ligament/segmented_ligament.h"

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::ligament {
namespace internal {

class SegmentedLigamentImpl : public SimTK::Force::Custom::Implementation {
 public:
  struct Station {
    SimTK::MobilizedBody body;
    SimTK::Vec3 p_B;
  };

  SegmentedLigamentImpl(std::string name, LigamentLaw law, std::vector<Station> stations)
      : name_(std::move(name)), law_(std::move(law)), stations_(std::move(stations)) {}

  const std::string& getName() const { return name_; }
  const LigamentLaw& getLaw() const { return law_; }

  double calcLength(const SimTK::State& state) const {
    double length = 0;
    for (size_t i = 0; i + 1 < stations_.size(); ++i) length += (location(state, i + 1) - location(state, i)).norm();
    return length;
  }

  double calcLengtheningSpeed(const SimTK::State& state) const {
    double speed = 0;
    for (size_t i = 0; i + 1 < stations_.size(); ++i) {
      const SimTK::Vec3 d = location(state, i + 1) - location(state, i);
      const double l = d.norm();
      if (l > 0) speed += ~(d / l) * (velocity(state, i + 1) - velocity(state, i));
    }
    return speed;
  }

  double calcTension(const SimTK::State& state) const {
    return law_.calcTension(calcLength(state), calcLengtheningSpeed(state));
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& /*mobility_forces*/) const override {
    const double tension = calcTension(state);
    if (!(tension > 0)) return;
    for (size_t i = 0; i + 1 < stations_.size(); ++i) {
      const SimTK::Vec3 d = location(state, i + 1) - location(state, i);
      const double l = d.norm();
      if (!(l > 0)) continue;
      const SimTK::Vec3 pull = tension * d / l;  // on the segment's first end, toward the second
      stations_[i].body.applyForceToBodyPoint(state, stations_[i].p_B, pull, body_forces);
      stations_[i + 1].body.applyForceToBodyPoint(state, stations_[i + 1].p_B, -pull, body_forces);
    }
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    return law_.calcPotentialEnergy(calcLength(state));
  }

 private:
  SimTK::Vec3 location(const SimTK::State& state, size_t i) const {
    return stations_[i].body.findStationLocationInGround(state, stations_[i].p_B);
  }
  SimTK::Vec3 velocity(const SimTK::State& state, size_t i) const {
    return stations_[i].body.findStationVelocityInGround(state, stations_[i].p_B);
  }

  std::string name_;
  LigamentLaw law_;
  std::vector<Station> stations_;  ///< [points]
};

}  // namespace internal

namespace {

internal::SegmentedLigamentImpl* makeImpl(const model::JawModel& model, int ligament_index,
                                          const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(ligament_index >= 0 && ligament_index < static_cast<int>(model.ligaments.size()),
                      "SegmentedLigament", "ligament index " + std::to_string(ligament_index) + " is out of range",
                      "pass an index into model.ligaments");
  const model::Ligament& ligament = model.ligaments[ligament_index];
  const std::string where = "ligament '" + ligament.name + "'";
  JAWSIM_THROW_UNLESS(!ligament.has_wrap_cylinder, where, "has a wrap cylinder",
                      "build wrapped ligaments as a CableLigament");
  JAWSIM_THROW_UNLESS(ligament.points.size() >= 2, where, "has fewer than 2 points",
                      "give an origin and a termination point");
  std::vector<internal::SegmentedLigamentImpl::Station> stations;
  for (const model::BodyPoint& point : ligament.points) {
    JAWSIM_THROW_UNLESS(point.body >= 0 && point.body < static_cast<int>(mobilized_bodies.size()), where,
                        "names body index " + std::to_string(point.body) + ", which is out of range",
                        "pass one mobilized body per model body");
    stations.push_back({mobilized_bodies[point.body], toVec3(point.p_B_m)});
  }
  return new internal::SegmentedLigamentImpl(ligament.name, LigamentLaw::fromModel(ligament), std::move(stations));
}

}  // namespace

SegmentedLigament::SegmentedLigament(SimTK::GeneralForceSubsystem& forces, const model::JawModel& model,
                                     int ligament_index,
                                     const std::vector<SimTK::MobilizedBody>& mobilized_bodies)
    : SimTK::Force::Custom(forces, makeImpl(model, ligament_index, mobilized_bodies)) {}

const internal::SegmentedLigamentImpl& SegmentedLigament::getImpl() const {
  return dynamic_cast<const internal::SegmentedLigamentImpl&>(getImplementation());
}

const std::string& SegmentedLigament::getName() const { return getImpl().getName(); }
const LigamentLaw& SegmentedLigament::getLaw() const { return getImpl().getLaw(); }
double SegmentedLigament::getLength(const SimTK::State& state) const { return getImpl().calcLength(state); }
double SegmentedLigament::getLengtheningSpeed(const SimTK::State& state) const {
  return getImpl().calcLengtheningSpeed(state);
}
double SegmentedLigament::getTension(const SimTK::State& state) const { return getImpl().calcTension(state); }

}  // namespace jawsim::plugin::ligament
