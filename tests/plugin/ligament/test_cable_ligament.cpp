// CableLigament: path lengths against closed forms (straight via-point paths, wrapping over a
// cylinder in the plane and helically), lengthening speed against a time difference, the law
// applied through the cable (slack / taut), lift-off refused, and energy conservation of a free
// body held by always-taut ligaments.
#include "jawsim/plugin/ligament/cable_ligament.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/ligament/cylinder_wrap_geometry.h"
#include "jawsim/plugin/simbody_conversions.h"

namespace jawsim::plugin::ligament {
namespace {

using Eigen::Vector3d;

// Simbody 3.7 prints its cable path solver's iterations to std::cout; tests with a wrap
// cylinder silence it while they run.
class SilenceStdout {
 public:
  SilenceStdout() : saved_(std::cout.rdbuf(sink_.rdbuf())) {}
  ~SilenceStdout() { std::cout.rdbuf(saved_); }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

 private:
  std::ostringstream sink_;
  std::streambuf* saved_;
};

// A skull (root, = Ground) and a floating mandible at p_G_mandible (identity rotation).
model::JawModel makeTwoBodyModel(const Vector3d& p_G_mandible) {
  model::JawModel model;
  model.bodies.resize(2);
  model.bodies[0].name = "skull";
  model.bodies[1].name = "mandible";
  model.bodies[1].joint = model::JointType::kFloating;
  model.bodies[1].parent = 0;
  model.bodies[1].p_PB_m = p_G_mandible;
  model.bodies[1].mass_kg = 0.2;
  model.mandible = 1;
  return model;
}

model::Ligament makeLigament(const std::string& name, std::vector<model::BodyPoint> points,
                             double stiffness, double rest_length) {
  model::Ligament ligament;
  ligament.name = name;
  ligament.points = std::move(points);
  ligament.stiffness_N_per_m = stiffness;
  ligament.rest_length_m = rest_length;
  return ligament;
}

// The Simbody system of a two-body model: Ground and one free body.
struct Rig {
  explicit Rig(const SimTK::Vec3& gravity = SimTK::Vec3(0))
      : matter(system),
        cables(system),
        forces(system),
        gravity_force(forces, matter, gravity),
        mandible(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(0.2, SimTK::Vec3(0),
                                                          SimTK::UnitInertia(2e-4, 3e-4, 4e-4))),
                 SimTK::Transform()),
        bodies{matter.Ground(), mandible} {}
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::CableTrackerSubsystem cables;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::UniformGravity gravity_force;
  SimTK::MobilizedBody::Free mandible;
  std::vector<SimTK::MobilizedBody> bodies;
};

// Simbody 3.7 solves the wrapped path to about 6e-7 of its length (measured: 2.6e-8 m of
// 0.045 m) with a wrap arc of tens of degrees; its path errors converge to 1e-11, so this is the
// accuracy of its numerically integrated geodesic length.
constexpr double kWrapLengthTolerance = 1e-6;
// With a short arc, near lift-off (clearance below R/10), the error grows to 1e-5 of the length
// (measured: 4.1e-7 m of 0.041 m at clearance R/10, shrinking again toward tangency).
constexpr double kShortArcWrapLengthTolerance = 2e-5;

TEST(CableLigament, StraightPathThroughViaPointsIsTheSumOfSegments) {
  const Vector3d p_mandible(0.01, -0.02, 0.03);
  model::JawModel model = makeTwoBodyModel(p_mandible);
  model.ligaments.push_back(makeLigament(
      "via", {{0, Vector3d(0, 0, 0.05)}, {1, Vector3d(0.01, 0, 0)}, {0, Vector3d(0.04, 0.01, 0)},
              {1, Vector3d(-0.01, 0.02, 0.005)}},
      100, 0.05));
  Rig rig;
  CableLigament ligament(rig.forces, rig.cables, model, 0, rig.bodies);
  SimTK::State state = rig.system.realizeTopology();
  const SimTK::Transform X_GM(SimTK::Rotation(0.3, SimTK::UnitVec3(1, 2, 3)), toVec3(p_mandible));
  rig.mandible.setQToFitTransform(state, X_GM);
  rig.mandible.setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(0.5, -1, 2), SimTK::Vec3(0.1, 0.2, -0.05)));
  rig.system.realize(state, SimTK::Stage::Velocity);

  // Points in G by hand: ground points as given, mandible points through X_GM.
  const std::vector<SimTK::Vec3> p_G = {SimTK::Vec3(0, 0, 0.05), X_GM * SimTK::Vec3(0.01, 0, 0),
                                        SimTK::Vec3(0.04, 0.01, 0), X_GM * SimTK::Vec3(-0.01, 0.02, 0.005)};
  double expected = 0;
  for (size_t i = 0; i + 1 < p_G.size(); ++i) expected += (p_G[i + 1] - p_G[i]).norm();
  EXPECT_NEAR(ligament.getLength(state), expected, 1e-14);
  EXPECT_FALSE(ligament.hasWrapCylinder());
  EXPECT_TRUE(std::isnan(ligament.getWrapClearance(state)));

  // l̇ against a central time difference along q̇.
  const SimTK::Vector qdot = state.getQDot();
  const double h = 1e-6;
  SimTK::State moved = state;
  moved.updQ() = state.getQ() + h * qdot;
  rig.system.realize(moved, SimTK::Stage::Position);
  const double plus = ligament.getLength(moved);
  moved.updQ() = state.getQ() - h * qdot;
  rig.system.realize(moved, SimTK::Stage::Position);
  const double minus = ligament.getLength(moved);
  EXPECT_NEAR(ligament.getLengtheningSpeed(state), (plus - minus) / (2 * h), 1e-7);
}

TEST(CableLigament, SlackAppliesNoForceTautAppliesTheLinearLaw) {
  const Vector3d p_mandible(0, 0, -0.05);
  for (const double rest : {0.06, 0.04}) {  // slack (l = 0.05 < 0.06), then taut
    model::JawModel model = makeTwoBodyModel(p_mandible);
    model.ligaments.push_back(makeLigament("l", {{0, Vector3d::Zero()}, {1, Vector3d::Zero()}}, 300, rest));
    Rig rig;
    CableLigament ligament(rig.forces, rig.cables, model, 0, rig.bodies);
    SimTK::State state = rig.system.realizeTopology();
    rig.mandible.setQToFitTranslation(state, toVec3(p_mandible));
    rig.system.realize(state, SimTK::Stage::Acceleration);
    const double expected_tension = rest < 0.05 ? 300 * (0.05 - rest) : 0.0;
    EXPECT_NEAR(ligament.getTension(state), expected_tension, 1e-12);
    // The body is pulled up toward the origin point with a = F/m, no rotation.
    const SimTK::Vec3 a = rig.mandible.getBodyOriginAcceleration(state);
    EXPECT_NEAR(a[2], expected_tension / 0.2, 1e-10);
    EXPECT_NEAR(a[0], 0, 1e-12);
    EXPECT_NEAR(rig.mandible.getBodyAngularAcceleration(state).norm(), 0, 1e-10);
    EXPECT_NEAR(rig.system.calcPotentialEnergy(state), ligament.getLaw().calcPotentialEnergy(0.05), 1e-15);
  }
}

TEST(CylinderWrapGeometry, ClosedFormLengthsByHand) {
  // A = (−2, 0), B = (2, 0) around R = 1 on the left (+y): tangents √3 each, arc π/3.
  const Vector3d a(-2, 0, 0), b(2, 0, 0);
  EXPECT_EQ(calcShorterWrapSide(a, b), +1);
  EXPECT_NEAR(calcWrappedLength(a, b, 1.0, +1), 2 * std::sqrt(3.0) + M_PI / 3, 1e-14);
  EXPECT_NEAR(calcWrappedLength(a, b, 1.0, -1), 2 * std::sqrt(3.0) + M_PI / 3, 1e-14);
  // Helical: the unrolled path is a straight line.
  EXPECT_NEAR(calcWrappedLength(Vector3d(-2, 0, -0.5), Vector3d(2, 0, 0.7), 1.0, +1),
              std::hypot(2 * std::sqrt(3.0) + M_PI / 3, 1.2), 1e-14);
  // A line above the cylinder clears it: straight.
  EXPECT_NEAR(calcWrappedLength(Vector3d(-2, 1.5, 0), Vector3d(2, 1.5, 0), 1.0, +1), 4.0, 1e-15);
  EXPECT_NEAR(calcLineOffsetTowardSide(Vector3d(-2, 1.5, 0), Vector3d(2, 1.5, 0), +1), 1.5, 1e-15);
  EXPECT_NEAR(calcLineOffsetTowardSide(Vector3d(-2, 1.5, 0), Vector3d(2, 1.5, 0), -1), -1.5, 1e-15);
  // Hints: the tangent points from A and B on the top side, at the right heights.
  const CylinderWrapHints hints = calcCylinderWrapHints(a, b, 1.0, +1);
  EXPECT_NEAR((hints.p_hint_S - Vector3d(-0.5, std::sqrt(3.0) / 2, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR((hints.q_hint_S - Vector3d(0.5, std::sqrt(3.0) / 2, 0)).norm(), 0, 1e-14);
  EXPECT_NEAR((hints.near_point_S - Vector3d(0, 1, 0)).norm(), 0, 1e-14);
}

// A ligament from a ground point over a ground cylinder (axis along `axis_G`, centre `center_G`)
// to the mandible's origin, which the test moves.
struct WrapRig {
  WrapRig(const Vector3d& origin_G, const Vector3d& end_G, const Vector3d& center_G,
          const Vector3d& axis_G, double radius)
      : model(makeTwoBodyModel(end_G)) {
    model::Ligament ligament = makeLigament("wrap", {{0, origin_G}, {1, Vector3d::Zero()}}, 100, 1.0);
    ligament.has_wrap_cylinder = true;
    ligament.wrap_cylinder.body = 0;
    ligament.wrap_cylinder.p_B_center_m = center_G;
    ligament.wrap_cylinder.axis_B = axis_G;
    ligament.wrap_cylinder.radius_m = radius;
    model.ligaments.push_back(ligament);
    cable = std::make_unique<CableLigament>(rig.forces, rig.cables, model, 0, rig.bodies);
    state = rig.system.realizeTopology();
    moveEndTo(end_G);
  }
  void moveEndTo(const Vector3d& end_G) {
    rig.mandible.setQToFitTranslation(state, toVec3(end_G));
    rig.system.realize(state, SimTK::Stage::Position);
  }
  model::JawModel model;
  Rig rig;
  std::unique_ptr<CableLigament> cable;
  SimTK::State state;
};

TEST(CableLigament, WrappedLengthOverACylinderMatchesTheClosedForm) {
  SilenceStdout quiet;
  // Cylinder along G's z through (0, 0, 0.1) of radius 0.01; the cable passes through the axis.
  const Vector3d center(0, 0, 0.1), origin(-0.02, 0, 0.1), end(0.02, 0, 0.1);
  WrapRig wrap(origin, end, center, Vector3d::UnitZ(), 0.01);
  EXPECT_EQ(wrap.cable->getWrapSegment(), 0);
  EXPECT_NEAR(wrap.cable->getLength(wrap.state), 0.01 * (2 * std::sqrt(3.0) + M_PI / 3), kWrapLengthTolerance * 0.045);
  EXPECT_NEAR(wrap.cable->getWrapClearance(wrap.state), 0.01, 1e-15);
  // Sweep the end point in small steps (Simbody continues from the last path), in the plane and
  // out of it (a helix), up to just before lift-off; compare each length with the closed form.
  for (int i = 1; i <= 40; ++i) {
    const double s = i / 40.0;
    const Vector3d end_i(0.02 + 0.01 * s, 0.0085 * s, 0.1 + 0.015 * s);
    wrap.moveEndTo(end_i);
    const double expected = calcWrappedLength(origin - center, end_i - center, 0.01, +1);
    EXPECT_NEAR(wrap.cable->getLength(wrap.state), expected, kWrapLengthTolerance * expected) << "step " << i;
    EXPECT_GT(wrap.cable->getWrapClearance(wrap.state), 0);
  }
}

TEST(CableLigament, WrapsOnTheSideTheInitialPathPassesAndAlongAnyAxis) {
  SilenceStdout quiet;
  // Cylinder along (1, 1, 0)/√2; the cable passes below its axis (−z side): it wraps below.
  const Vector3d center(0.05, 0.05, 0), axis = Vector3d(1, 1, 0).normalized();
  const Vector3d across = axis.cross(Vector3d::UnitZ());  // perpendicular, horizontal
  const Vector3d origin = center - 0.03 * across - 0.004 * Vector3d::UnitZ();
  const Vector3d end = center + 0.03 * across - 0.004 * Vector3d::UnitZ() + 0.01 * axis;
  WrapRig wrap(origin, end, center, axis, 0.008);
  // In S (z along the axis) by hand: x_S, y_S span the cross-section.
  const SimTK::Rotation R_GS(SimTK::UnitVec3(toVec3(axis)), SimTK::ZAxis);
  const auto toS = [&](const Vector3d& p_G) {
    return toEigen(~R_GS * toVec3(p_G - center));
  };
  const WrapSide side = calcShorterWrapSide(toS(origin), toS(end));
  const double expected = calcWrappedLength(toS(origin), toS(end), 0.008, side);
  EXPECT_NEAR(wrap.cable->getLength(wrap.state), expected, kWrapLengthTolerance * expected);
  // The other side would be much longer: the path is on the near side.
  EXPECT_LT(expected, calcWrappedLength(toS(origin), toS(end), 0.008, -side) - 5e-4);
}

TEST(CableLigament, LiftOffIsRefusedNotSilentlyWrong) {
  SilenceStdout quiet;
  const Vector3d center(0, 0, 0), origin(-0.02, 0.005, 0), end(0.02, 0.005, 0);
  WrapRig wrap(origin, end, center, Vector3d::UnitZ(), 0.01);
  // Raise the end point until the straight line clears the top of the cylinder.
  double clearance = wrap.cable->getWrapClearance(wrap.state);
  int step = 0;
  while (clearance > -1e-5 && step < 400) {  // until clearly past the lift-off tolerance
    ++step;
    const Vector3d end_i(0.02, 0.005 + 0.0001 * step, 0);  // small steps: continuation
    wrap.moveEndTo(end_i);
    clearance = wrap.cable->getWrapClearance(wrap.state);
    if (clearance >= 0) {
      const double expected = calcWrappedLength(origin, end_i, 0.01, +1);
      const double tolerance = clearance > 0.1 * 0.01 ? kWrapLengthTolerance : kShortArcWrapLengthTolerance;
      EXPECT_NEAR(wrap.cable->getLength(wrap.state), expected, tolerance * expected)
          << "clearance " << clearance;
    }
  }
  ASSERT_LT(step, 400);
  try {
    wrap.cable->getLength(wrap.state);
    FAIL() << "expected InputError at lift-off";
  } catch (const fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ligament 'wrap'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lifted off"), std::string::npos) << e.what();
  }
  EXPECT_THROW(wrap.rig.system.realize(wrap.state, SimTK::Stage::Dynamics), std::exception);
}

TEST(CableLigament, RefusesACylinderTheInitialPathMisses) {
  const model::JawModel base = makeTwoBodyModel(Vector3d(0.02, 0.015, 0));
  model::JawModel model = base;
  model::Ligament ligament = makeLigament("missed", {{0, Vector3d(-0.02, 0.015, 0)}, {1, Vector3d::Zero()}}, 100, 0.03);
  ligament.has_wrap_cylinder = true;
  ligament.wrap_cylinder.body = 0;
  ligament.wrap_cylinder.radius_m = 0.01;
  model.ligaments.push_back(ligament);
  Rig rig;
  try {
    CableLigament cable(rig.forces, rig.cables, model, 0, rig.bodies);
    FAIL() << "expected InputError";
  } catch (const fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("misses the wrap cylinder"), std::string::npos) << e.what();
  }
}

// Total energy of a free body held by always-taut ligaments, integrated with RKM at 1e-9.
double integrateEnergyDrift(bool with_gravity, double toe_strain, double duration, bool with_wrap = false,
                            double speed_scale = 1.0) {
  // Six ligaments pull the body's points ±1 cm along each axis outward to skull anchors ±4 cm
  // along the same axis (slightly off-axis, different stiffnesses): a stable pretensioned rig.
  const Vector3d p0(0.001, -0.002, 0.0015);
  model::JawModel model = makeTwoBodyModel(p0);
  Rig rig(with_gravity ? SimTK::Vec3(0, 0, -9.81) : SimTK::Vec3(0));
  std::vector<CableLigament> ligaments;
  int index = 0;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      const Vector3d e = sign * Vector3d::Unit(axis);
      const Vector3d skew = 0.002 * Vector3d::Unit((axis + 1) % 3);
      std::vector<model::BodyPoint> points = {{0, 0.04 * e + skew}};
      if (index == 2) points.push_back({0, 0.025 * e + 0.002 * Vector3d::UnitZ()});  // a via point
      points.push_back({1, 0.01 * e});
      double initial = 0;
      for (size_t k = 0; k + 1 < points.size(); ++k) {
        initial += (model::calcInitialPointInWorld(model, points[k + 1]) -
                    model::calcInitialPointInWorld(model, points[k]))
                       .norm();
      }
      model::Ligament ligament = makeLigament("l" + std::to_string(index), points, 200 + 40 * index, 0.6 * initial);
      ligament.toe_strain = toe_strain;
      model.ligaments.push_back(ligament);
      ++index;
    }
  }
  if (with_wrap) {
    // A seventh ligament from a skull point over a skull cylinder (axis along x) to the body:
    // both ends 9 mm from the axis, the straight line through it, so the cable wraps ~84°.
    const Vector3d center(0.001, -0.014, 0.0115), body_point(0, -0.003, 0.01);
    model::Ligament ligament = makeLigament("wrapped", {{0, center - Vector3d(0, 0.009, 0)}, {1, body_point}}, 150, 0.0);
    ligament.has_wrap_cylinder = true;
    ligament.wrap_cylinder.body = 0;
    ligament.wrap_cylinder.p_B_center_m = center;
    ligament.wrap_cylinder.axis_B = Vector3d::UnitX();
    ligament.wrap_cylinder.radius_m = 0.006;
    // Rest length 0.8 × the initial wrapped length (approximately: the body point starts
    // ±1 mm off the symmetric position; the ligament only needs to stay taut).
    ligament.rest_length_m = 0.8 * (2 * std::sqrt(0.009 * 0.009 - 0.006 * 0.006) +
                                    0.006 * (M_PI - 2 * std::acos(0.006 / 0.009)));
    model.ligaments.push_back(ligament);
    ++index;
  }
  for (int i = 0; i < index; ++i) ligaments.emplace_back(rig.forces, rig.cables, model, i, rig.bodies);
  SimTK::State state = rig.system.realizeTopology();
  rig.mandible.setQToFitTranslation(state, toVec3(p0));
  rig.mandible.setUToFitVelocity(
      state, speed_scale * SimTK::SpatialVec(SimTK::Vec3(3, 2, -4), SimTK::Vec3(0.3, -0.2, 0.1)));
  rig.system.realize(state, SimTK::Stage::Velocity);
  const double e0 = rig.system.calcEnergy(state);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(state);
  double worst = 0;
  int in_toe = 0, beyond_toe = 0;
  for (int i = 1; i <= 20; ++i) {
    stepper.stepTo(duration * i / 20);
    const SimTK::State& s = integrator.getState();
    rig.system.realize(s, SimTK::Stage::Velocity);
    for (const CableLigament& l : ligaments) {
      const double stretch = l.getLength(s) - l.getLaw().getRestLength();
      EXPECT_GT(stretch, 0) << "ligament went slack";
      (stretch < l.getLaw().getToeStretch() ? in_toe : beyond_toe) += 1;
    }
    worst = std::max(worst, std::abs(rig.system.calcEnergy(s) - e0) / std::abs(e0));
  }
  // The motion must be real for the check to mean anything.
  EXPECT_GT(rig.system.calcKineticEnergy(integrator.getState()), 1e-3 * std::abs(e0));
  EXPECT_GT(beyond_toe, 0);
  if (toe_strain > 0) {
    EXPECT_GT(in_toe, 0) << "the toe region never ran";
  }
  return worst;
}

TEST(CableLigament, FreeBodyOnTautLigamentsConservesEnergy) {
  EXPECT_LT(integrateEnergyDrift(false, 0.0, 1.0), 1e-6);
}

TEST(CableLigament, FreeBodyWithADeeplyWrappedLigamentConservesEnergy) {
  // Measured 7.9e-8 over 1 s. (With a ~10° arc instead, Simbody's path Newton stalls and the
  // energy jumps by 1e-3: see cable_ligament.h.) Slower speeds keep the arc deep.
  SilenceStdout quiet;
  EXPECT_LT(integrateEnergyDrift(true, 0.0, 1.0, true, 0.3), 1e-6);
}

TEST(CableLigament, FreeBodyOnTautToeRegionLigamentsUnderGravityConservesEnergy) {
  // Toe strain 0.6: the end of the toe (0.36 of the initial length above rest) lies inside the
  // oscillation of the stretch (0.4 of it, ± some mm), so both branches of the law run.
  EXPECT_LT(integrateEnergyDrift(true, 0.6, 1.0), 1e-6);
}

}  // namespace
}  // namespace jawsim::plugin::ligament
