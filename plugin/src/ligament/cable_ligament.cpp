#include "jawsim/plugin/ligament/cable_ligament.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/ligament/cylinder_wrap_geometry.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::ligament {
namespace {

// Lift-off tolerance relative to the radius: below it the Simbody path is not trusted.
constexpr double kLiftOffTolerance = 1e-6;

}  // namespace

namespace internal {

// A point of the path on its Simbody body.
struct PathStation {
  SimTK::MobilizedBody body;
  SimTK::Vec3 station_B;
};

class CableLigamentImpl : public SimTK::Force::Custom::Implementation {
 public:
  CableLigamentImpl(std::string name, LigamentLaw law, SimTK::CablePath path)
      : name_(std::move(name)), law_(law), path_(path) {}

  // Wrap set-up (only with a cylinder).
  void setWrap(int segment, const SimTK::MobilizedBody& cylinder_body, const SimTK::Transform& X_BS,
               double radius_m, WrapSide side, PathStation before, PathStation after) {
    wrap_segment_ = segment;
    cylinder_body_ = cylinder_body;
    X_BS_ = X_BS;
    radius_m_ = radius_m;
    side_ = side;
    before_ = before;
    after_ = after;
  }

  const std::string& getName() const { return name_; }
  const LigamentLaw& getLaw() const { return law_; }
  const SimTK::CablePath& getPath() const { return path_; }
  int getWrapSegment() const { return wrap_segment_; }

  double calcWrapClearance(const SimTK::State& state) const {
    if (wrap_segment_ < 0) return std::numeric_limits<double>::quiet_NaN();
    const SimTK::Transform X_GS = cylinder_body_.getBodyTransform(state) * X_BS_;
    const SimTK::Vec3 a_G = before_.body.findStationLocationInGround(state, before_.station_B);
    const SimTK::Vec3 b_G = after_.body.findStationLocationInGround(state, after_.station_B);
    const Eigen::Vector3d a_S = toEigen(~X_GS * a_G), b_S = toEigen(~X_GS * b_G);
    return radius_m_ - calcLineOffsetTowardSide(a_S, b_S, side_);
  }

  // Throws once the cable has left its cylinder, where Simbody's path is wrong.
  void checkWrapped(const SimTK::State& state) const {
    if (wrap_segment_ < 0) return;
    const double clearance = calcWrapClearance(state);
    if (clearance >= -kLiftOffTolerance * radius_m_) return;
    std::ostringstream problem;
    problem << "the cable lifted off its wrap cylinder at t = " << state.getTime()
            << " s (the straight line clears it by " << -clearance
            << " m); Simbody 3.7 cable paths cannot lift off and touch down again";
    throw fem::InputError("ligament '" + name_ + "'", problem.str(),
                          "place the wrap cylinder so that the ligament stays on it over the "
                          "whole motion, or remove the cylinder");
  }

  double getLength(const SimTK::State& state) const {
    checkWrapped(state);
    return path_.getCableLength(state);
  }
  double getLengtheningSpeed(const SimTK::State& state) const {
    checkWrapped(state);
    return path_.getCableLengthDot(state);
  }
  double getTension(const SimTK::State& state) const {
    return law_.calcTension(getLength(state), getLengtheningSpeed(state));
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& /*particle_forces*/,
                 SimTK::Vector& /*mobility_forces*/) const override {
    // applyBodyForces ignores a tension ≤ 0 (slack), as the law returns while slack.
    path_.applyBodyForces(state, getTension(state), body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    return law_.calcPotentialEnergy(getLength(state));
  }

  // The force depends on the cable kinematics of the CableTrackerSubsystem, which realizes
  // before this subsystem's Dynamics stage; nothing else to realize here.

 private:
  std::string name_;
  LigamentLaw law_;
  SimTK::CablePath path_;
  int wrap_segment_ = -1;
  SimTK::MobilizedBody cylinder_body_;
  SimTK::Transform X_BS_;
  double radius_m_ = 0;
  WrapSide side_ = +1;
  PathStation before_, after_;
};

}  // namespace internal

namespace {

// Builds the implementation: the law, the cable path with its obstacles and the wrap hints.
internal::CableLigamentImpl* makeImpl(SimTK::CableTrackerSubsystem& cables,
                                      const model::JawModel& model, int ligament_index,
                                      const std::vector<SimTK::MobilizedBody>& mobilized_bodies) {
  JAWSIM_THROW_UNLESS(ligament_index >= 0 &&
                          ligament_index < static_cast<int>(model.ligaments.size()),
                      "CableLigament", "ligament index " + std::to_string(ligament_index) +
                          " is not one of the model's " + std::to_string(model.ligaments.size()),
                      "pass an index into JawModel::ligaments");
  const model::Ligament& ligament = model.ligaments[ligament_index];
  const std::string where = "ligament '" + ligament.name + "'";
  const LigamentLaw law = LigamentLaw::fromModel(ligament);
  const int num_points = static_cast<int>(ligament.points.size());
  JAWSIM_THROW_UNLESS(num_points >= 2, where,
                      "has " + std::to_string(num_points) + " point(s), needs >= 2",
                      "give an origin and a termination <point> (and any via points between)");
  JAWSIM_THROW_UNLESS(mobilized_bodies.size() == model.bodies.size(), "CableLigament",
                      "got " + std::to_string(mobilized_bodies.size()) +
                          " mobilized bodies for a model of " +
                          std::to_string(model.bodies.size()) + " bodies",
                      "pass one MobilizedBody per model body");
  auto checkBody = [&](int body, const std::string& what) {
    JAWSIM_THROW_UNLESS(body >= 0 && body < static_cast<int>(model.bodies.size()), where,
                        what + " refers to body index " + std::to_string(body) +
                            ", which does not exist",
                        "name a link of the model");
  };
  for (int i = 0; i < num_points; ++i) checkBody(ligament.points[i].body, "point " + std::to_string(i));

  auto station = [&](int i) {
    return internal::PathStation{mobilized_bodies[ligament.points[i].body],
                                 toVec3(ligament.points[i].p_B_m)};
  };

  // The wrap cylinder: which segment it sits in and on which side, from the initial pose.
  int wrap_segment = -1;
  SimTK::Transform X_BS;
  WrapSide side = +1;
  CylinderWrapHints hints;
  if (ligament.has_wrap_cylinder) {
    const model::WrapCylinder& cylinder = ligament.wrap_cylinder;
    checkBody(cylinder.body, "the wrap cylinder");
    JAWSIM_THROW_UNLESS(std::isfinite(cylinder.radius_m) && cylinder.radius_m > 0, where,
                        "wrap cylinder radius " + std::to_string(cylinder.radius_m) +
                            " m is not a finite length > 0",
                        "give a positive radius");
    const double axis_norm = cylinder.axis_B.norm();
    JAWSIM_THROW_UNLESS(std::isfinite(axis_norm) && axis_norm > 0 && cylinder.p_B_center_m.allFinite(),
                        where, "wrap cylinder axis or centre is zero or not finite",
                        "give a finite centre and a non-zero axis");
    X_BS = SimTK::Transform(SimTK::Rotation(SimTK::UnitVec3(toVec3(cylinder.axis_B / axis_norm)),
                                            SimTK::ZAxis),
                            toVec3(cylinder.p_B_center_m));
    Eigen::Matrix3d R_GB;
    Eigen::Vector3d p_GB;
    model::calcInitialBodyPose(model, cylinder.body, &R_GB, &p_GB);
    const SimTK::Transform X_GB(
        SimTK::Rotation(SimTK::Mat33(R_GB(0, 0), R_GB(0, 1), R_GB(0, 2), R_GB(1, 0), R_GB(1, 1),
                                     R_GB(1, 2), R_GB(2, 0), R_GB(2, 1), R_GB(2, 2)),
                        true),
        toVec3(p_GB));
    const SimTK::Transform X_SG = ~(X_GB * X_BS);
    std::vector<Eigen::Vector3d> p_S(num_points);
    for (int i = 0; i < num_points; ++i) {
      p_S[i] = toEigen(X_SG * toVec3(model::calcInitialPointInWorld(model, ligament.points[i])));
    }
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i + 1 < num_points; ++i) {
      const double distance = calcSegmentDistanceToAxis(p_S[i], p_S[i + 1]);
      if (distance < best) best = distance, wrap_segment = i;
    }
    const double radius = cylinder.radius_m;
    JAWSIM_THROW_UNLESS(best < radius, where,
                        "its straight path misses the wrap cylinder at the initial pose (nearest "
                        "segment passes " + std::to_string(best) + " m from the axis, radius " +
                            std::to_string(radius) + " m); Simbody 3.7 cannot start a cable "
                            "lifted off an obstacle",
                        "move the cylinder so that the initial straight path cuts it, or remove it");
    const Eigen::Vector3d& a = p_S[wrap_segment];
    const Eigen::Vector3d& b = p_S[wrap_segment + 1];
    JAWSIM_THROW_UNLESS(a.head<2>().norm() > radius && b.head<2>().norm() > radius, where,
                        "point " + std::to_string(a.head<2>().norm() > radius ? wrap_segment + 1
                                                                                 : wrap_segment) +
                            " lies inside its wrap cylinder at the initial pose",
                        "move the point or the cylinder so the point is outside the cylinder");
    side = calcShorterWrapSide(a, b);
    hints = calcCylinderWrapHints(a, b, radius, side);
  }

  // The path: origin, [via points and the cylinder in order], termination. Simbody inserts
  // each new obstacle just before the termination point.
  SimTK::CablePath path(cables, mobilized_bodies[ligament.points.front().body],
                        toVec3(ligament.points.front().p_B_m),
                        mobilized_bodies[ligament.points.back().body],
                        toVec3(ligament.points.back().p_B_m));
  auto addCylinder = [&]() {
    SimTK::CableObstacle::Surface surface(path, mobilized_bodies[ligament.wrap_cylinder.body], X_BS,
                                          SimTK::ContactGeometry::Cylinder(ligament.wrap_cylinder.radius_m));
    surface.setNearPoint(toVec3(hints.near_point_S));
    surface.setContactPointHints(toVec3(hints.p_hint_S), toVec3(hints.q_hint_S));
  };
  for (int i = 1; i + 1 < num_points; ++i) {
    if (wrap_segment == i - 1) addCylinder();
    SimTK::CableObstacle::ViaPoint via(path, mobilized_bodies[ligament.points[i].body],
                                       toVec3(ligament.points[i].p_B_m));
  }
  if (wrap_segment == num_points - 2) addCylinder();

  auto* impl = new internal::CableLigamentImpl(ligament.name, law, path);
  if (wrap_segment >= 0) {
    impl->setWrap(wrap_segment, mobilized_bodies[ligament.wrap_cylinder.body], X_BS,
                  ligament.wrap_cylinder.radius_m, side, station(wrap_segment),
                  station(wrap_segment + 1));
  }
  return impl;
}

}  // namespace

CableLigament::CableLigament(SimTK::GeneralForceSubsystem& forces,
                             SimTK::CableTrackerSubsystem& cables, const model::JawModel& model,
                             int ligament_index,
                             const std::vector<SimTK::MobilizedBody>& mobilized_bodies)
    : SimTK::Force::Custom(forces, makeImpl(cables, model, ligament_index, mobilized_bodies)) {}

const internal::CableLigamentImpl& CableLigament::getImpl() const {
  return dynamic_cast<const internal::CableLigamentImpl&>(getImplementation());
}

const std::string& CableLigament::getName() const { return getImpl().getName(); }
const LigamentLaw& CableLigament::getLaw() const { return getImpl().getLaw(); }
const SimTK::CablePath& CableLigament::getCablePath() const { return getImpl().getPath(); }
bool CableLigament::hasWrapCylinder() const { return getImpl().getWrapSegment() >= 0; }
int CableLigament::getWrapSegment() const { return getImpl().getWrapSegment(); }
double CableLigament::getLength(const SimTK::State& state) const {
  return getImpl().getLength(state);
}
double CableLigament::getLengtheningSpeed(const SimTK::State& state) const {
  return getImpl().getLengtheningSpeed(state);
}
double CableLigament::getTension(const SimTK::State& state) const {
  return getImpl().getTension(state);
}
double CableLigament::getWrapClearance(const SimTK::State& state) const {
  return getImpl().calcWrapClearance(state);
}

}  // namespace jawsim::plugin::ligament
