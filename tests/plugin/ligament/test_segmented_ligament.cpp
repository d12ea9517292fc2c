// SegmentedLigament: the length through via points is the sum of the straight segments, the
// lengthening speed is the time derivative of that length, the forces are the tension along
// each segment (no net force or moment on the system), and a slack ligament pulls nothing.

#include "jawsim/plugin/ligament/segmented_ligament.h"

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "support/jaw_test_models.h"

namespace {

using jawsim::plugin::ligament::SegmentedLigament;
using jawsim::plugin::model::BodyPoint;
using jawsim::plugin::model::JawModel;

struct Rig {
  JawModel model = jaw_test::makeSkullAndMandible(Eigen::Vector3d(0, 0, 0));
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  std::vector<SimTK::MobilizedBody> bodies;
  SegmentedLigament ligament;

  /// Skull point → mandible via point → skull via point → mandible point, rest length
  /// `rest_length_m`, stiffness 300 N/m, damping 2 N·s/m.
  explicit Rig(double rest_length_m) {
    jawsim::plugin::model::Ligament l;
    l.name = "zigzag";
    l.points = {BodyPoint{0, {0.02, 0.0, 0.03}}, BodyPoint{1, {0.01, -0.01, 0.0}},
                BodyPoint{0, {-0.02, 0.01, 0.02}}, BodyPoint{1, {-0.015, 0.0, -0.005}}};
    l.stiffness_N_per_m = 300;
    l.damping_Ns_per_m = 2;
    l.rest_length_m = rest_length_m;
    model.ligaments = {l};
    const auto& b = model.bodies[1];
    const SimTK::Vec3 com(b.p_B_com_m.x(), b.p_B_com_m.y(), b.p_B_com_m.z());
    bodies = {matter.updGround(),
              SimTK::MobilizedBody::Free(matter.updGround(), SimTK::Transform(),
                                         SimTK::Body::Rigid(SimTK::MassProperties(0.2, com, SimTK::UnitInertia(1e-3))),
                                         SimTK::Transform())};
    ligament = SegmentedLigament(forces, model, 0, bodies);
    system.realizeTopology();
  }

  SimTK::Vec3 point(const SimTK::State& s, int i) const {
    const BodyPoint& p = model.ligaments[0].points[i];
    return bodies[p.body].findStationLocationInGround(s, SimTK::Vec3(p.p_B_m.x(), p.p_B_m.y(), p.p_B_m.z()));
  }
  SimTK::State movingState() const {
    SimTK::State s = system.getDefaultState();
    bodies[1].setQToFitTransform(s, SimTK::Transform(SimTK::Rotation(0.2, SimTK::Vec3(1, 2, 3).normalize()),
                                                     SimTK::Vec3(0.002, -0.001, -0.003)));
    bodies[1].setUToFitAngularVelocity(s, SimTK::Vec3(0.5, -1.0, 2.0));
    bodies[1].setUToFitLinearVelocity(s, SimTK::Vec3(0.03, 0.01, -0.02));
    system.realize(s, SimTK::Stage::Acceleration);
    return s;
  }
};

TEST(SegmentedLigament, LengthIsTheSumOfSegmentsAndSpeedItsDerivative) {
  Rig rig(0.05);
  const SimTK::State s = rig.movingState();
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += (rig.point(s, i + 1) - rig.point(s, i)).norm();
  EXPECT_NEAR(rig.ligament.getLength(s), sum, 1e-15);
  // d l / d t by a central difference along the motion (q̇ = N u).
  const double dt = 1e-6;
  SimTK::State ahead = s, behind = s;
  ahead.updQ() += dt * s.getQDot();
  behind.updQ() -= dt * s.getQDot();
  rig.system.realize(ahead, SimTK::Stage::Position);
  rig.system.realize(behind, SimTK::Stage::Position);
  const double fd = (rig.ligament.getLength(ahead) - rig.ligament.getLength(behind)) / (2 * dt);
  EXPECT_NEAR(rig.ligament.getLengtheningSpeed(s), fd, 1e-8 * std::max(1.0, std::abs(fd)));
}

TEST(SegmentedLigament, PullsWithTheLawsTensionAndNoNetForceOrMoment) {
  Rig rig(0.05);
  const SimTK::State s = rig.movingState();
  const double l = rig.ligament.getLength(s);
  ASSERT_GT(l, 0.05);
  const double expected = 300 * (l - 0.05) + 2 * rig.ligament.getLengtheningSpeed(s);
  EXPECT_NEAR(rig.ligament.getTension(s), expected, 1e-12);
  // The ligament's forces on skull and mandible together: zero force and zero moment about G's
  // origin, since every segment pulls its two ends together along their line.
  const SimTK::Vector_<SimTK::SpatialVec>& forces = rig.system.getRigidBodyForces(s, SimTK::Stage::Dynamics);
  SimTK::Vec3 force(0), moment(0);
  for (int b = 0; b < 2; ++b) {
    const SimTK::Vec3 origin = rig.bodies[b].getBodyOriginLocation(s);
    force += forces[b][1];
    moment += forces[b][0] + origin % forces[b][1];
  }
  EXPECT_LT(force.norm(), 1e-12);
  EXPECT_LT(moment.norm(), 1e-13);
  EXPECT_GT(forces[1][1].norm(), 0.1);
}

TEST(SegmentedLigament, PullsNothingWhileSlack) {
  Rig rig(1.0);
  const SimTK::State s = rig.movingState();
  EXPECT_EQ(rig.ligament.getTension(s), 0.0);
  EXPECT_EQ(rig.system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[1][1].norm(), 0.0);
  EXPECT_EQ(rig.system.calcPotentialEnergy(s), 0.0);
}

TEST(SegmentedLigament, RefusesAWrapCylinder) {
  Rig rig(0.05);
  JawModel model = rig.model;
  model.ligaments[0].has_wrap_cylinder = true;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  EXPECT_THROW(SegmentedLigament(forces, model, 0, rig.bodies), jawsim::fem::InputError);
}

}  // namespace
