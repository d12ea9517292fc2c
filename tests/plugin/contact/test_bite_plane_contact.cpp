// BitePlaneContact: a body falling under gravity onto a plane rests at δ = m·g/k with bite force
// m·g; with c = 0 a bouncing body conserves energy; a plane on a second free body conserves the
// total momentum (action and reaction at the same point).
#include "jawsim/plugin/contact/bite_plane_contact.h"

#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::contact {
namespace {

using Eigen::Vector3d;

constexpr double kMass = 0.2, kG = 9.81;

model::JawModel makeModel(double k, double c, const Vector3d& normal, bool plane_on_free_body) {
  model::JawModel model;
  model.bodies.resize(plane_on_free_body ? 3 : 2);
  model.bodies[0].name = "skull";
  for (size_t b = 1; b < model.bodies.size(); ++b) {
    model.bodies[b].name = b == 1 ? "mandible" : "plate";
    model.bodies[b].joint = model::JointType::kFloating;
    model.bodies[b].parent = 0;
    model.bodies[b].mass_kg = kMass;
  }
  model::BitePlane plane;
  plane.name = "molars";
  plane.point = {1, Vector3d::Zero()};
  plane.plane_body = plane_on_free_body ? 2 : 0;
  plane.p_B_plane_m = Vector3d(0, 0, 0.001);
  plane.normal_B = normal;
  plane.law.stiffness = k;
  plane.law.exponent = 1;
  plane.law.dissipation_s_per_m = c;
  model.bite_planes.push_back(plane);
  return model;
}

struct Rig {
  Rig(const model::JawModel& model, double gravity)
      : matter(system), forces(system), gravity_force(forces, matter, SimTK::Vec3(0, 0, -gravity)) {
    const SimTK::Body::Rigid body(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::UnitInertia(1e-4)));
    bodies.push_back(matter.Ground());
    for (size_t b = 1; b < model.bodies.size(); ++b) {
      bodies.push_back(SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform()));
    }
    contact = std::make_unique<BitePlaneContact>(forces, model, 0, bodies);
    state = system.realizeTopology();
  }
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::UniformGravity gravity_force;
  std::vector<SimTK::MobilizedBody> bodies;
  std::unique_ptr<BitePlaneContact> contact;
  SimTK::State state;
};

TEST(BitePlaneContact, FallingBodyComesToRestAtWeightOverStiffness) {
  const double k = 1e4, c = 20;  // c near critical damping at the resting contact
  Rig rig(makeModel(k, c, Vector3d::UnitZ(), false), kG);
  SimTK::MobilizedBody& jaw = rig.bodies[1];
  jaw.setQToFitTranslation(rig.state, SimTK::Vec3(0.003, -0.002, 0.002));  // 1 mm above the plane
  rig.system.realize(rig.state, SimTK::Stage::Velocity);
  EXPECT_NEAR(rig.contact->getPenetration(rig.state), -0.001, 1e-15);
  EXPECT_EQ(rig.contact->getNormalForce(rig.state), 0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  stepper.stepTo(1.0);  // the contact's decay rate is ~150/s: at rest up to integration error
  const SimTK::State& s = integrator.getState();
  rig.system.realize(s, SimTK::Stage::Velocity);
  const BitePlaneKinematics kin = rig.contact->calcKinematics(s);
  EXPECT_NEAR(kin.penetration_m, kMass * kG / k, 1e-6 * kMass * kG / k);
  EXPECT_NEAR(kin.normal_force_N, kMass * kG, 1e-6 * kMass * kG);
  EXPECT_NEAR(kin.penetration_rate_m_per_s, 0, 1e-7);
  EXPECT_NEAR((kin.normal_G - SimTK::UnitVec3(0, 0, 1)).norm(), 0, 1e-15);
  EXPECT_NEAR(rig.system.calcPotentialEnergy(s) - kMass * kG * kin.p_G_point_m[2],
              0.5 * k * kin.penetration_m * kin.penetration_m, 1e-15);
}

TEST(BitePlaneContact, BouncingWithoutDissipationConservesEnergy) {
  Rig rig(makeModel(5e3, 0, Vector3d(0.2, 0.1, 1).normalized(), false), kG);
  rig.bodies[1].setQToFitTranslation(rig.state, SimTK::Vec3(0, 0, 0.003));
  rig.bodies[1].setUToFitVelocity(rig.state, SimTK::SpatialVec(SimTK::Vec3(1, 2, 0), SimTK::Vec3(0.05, 0, -0.1)));
  rig.system.realize(rig.state, SimTK::Stage::Velocity);
  const double e0 = rig.system.calcEnergy(rig.state);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  double max_force = 0, worst = 0;
  bool left_again = false;
  for (int i = 1; i <= 400; ++i) {
    stepper.stepTo(0.5 * i / 400);
    const SimTK::State& s = integrator.getState();
    rig.system.realize(s, SimTK::Stage::Velocity);
    max_force = std::max(max_force, rig.contact->getNormalForce(s));
    if (max_force > 0 && rig.contact->getPenetration(s) < 0) left_again = true;
    worst = std::max(worst, std::abs(rig.system.calcEnergy(s) - e0) / std::abs(e0));
  }
  // It really bounced: a peak of v·√(k m) ≈ 6 N at 0.2 m/s impact, then off the plane again.
  EXPECT_GT(max_force, 2 * kMass * kG);
  EXPECT_TRUE(left_again);
  EXPECT_LT(worst, 1e-6);
}

TEST(BitePlaneContact, ReactionOnAFreePlaneBodyConservesMomentum) {
  Rig rig(makeModel(2e4, 5, Vector3d(0, 0.3, 1).normalized(), true), 0.0);
  rig.bodies[1].setQToFitTranslation(rig.state, SimTK::Vec3(0.002, 0, 0.0008));  // 0.2 mm in
  rig.bodies[1].setUToFitVelocity(rig.state, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0.01, 0, -0.05)));
  rig.bodies[2].setUToFitVelocity(rig.state, SimTK::SpatialVec(SimTK::Vec3(0.5, 0, 0), SimTK::Vec3(0)));
  rig.system.realize(rig.state, SimTK::Stage::Acceleration);
  const SimTK::Vec3 p0 = rig.matter.calcSystemCentralMomentum(rig.state)[1];
  const SimTK::Vec3 h0 = rig.matter.calcSystemMomentumAboutGroundOrigin(rig.state)[0];
  EXPECT_GT(rig.contact->getNormalForce(rig.state), 1.0);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  stepper.stepTo(0.05);
  const SimTK::State& s = integrator.getState();
  rig.system.realize(s, SimTK::Stage::Velocity);
  EXPECT_NEAR((rig.matter.calcSystemCentralMomentum(s)[1] - p0).norm(), 0, 1e-10);
  EXPECT_NEAR((rig.matter.calcSystemMomentumAboutGroundOrigin(s)[0] - h0).norm(), 0, 1e-10);
  // The plate was pushed: its velocity changed.
  EXPECT_GT((rig.bodies[2].getBodyOriginVelocity(s) - SimTK::Vec3(0.5, 0, 0)).norm(), 1e-3);
}

TEST(BitePlaneContact, RefusesAZeroNormal) {
  const model::JawModel model = makeModel(1e4, 0, Vector3d::Zero(), false);
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const std::vector<SimTK::MobilizedBody> bodies = {matter.Ground(), matter.Ground()};
  EXPECT_THROW(BitePlaneContact(forces, model, 0, bodies), fem::InputError);
}

}  // namespace
}  // namespace jawsim::plugin::contact
