// TmjSphereMeshContact: a sphere resting on a flat triangulated patch under gravity (closed-form
// equilibrium penetration), sliding frictionless down a tilted patch (force along the mesh
// normal, tangential motion ½·g·sin α·t², energy conserved across triangle edges), and inside
// an icosphere cavity (penetration bounded by the radii; the sign test with both orientations).
#include "jawsim/plugin/contact/tmj_sphere_mesh_contact.h"

#include <cmath>
#include <memory>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::plugin::contact {
namespace {

using Eigen::Vector3d;

constexpr double kMass = 0.2, kG = 9.81, kRadius = 0.005;

// A flat square patch [−half, half]² in z = 0 of n×n cells, two triangles each, normals +z.
fem::TriMesh makeFlatPatch(double half, int n) {
  fem::TriMesh mesh;
  mesh.vertices.resize(3, (n + 1) * (n + 1));
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      mesh.vertices.col(j * (n + 1) + i) = Vector3d(-half + 2 * half * i / n, -half + 2 * half * j / n, 0);
    }
  }
  mesh.triangles.resize(3, 2 * n * n);
  int t = 0;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      mesh.triangles.col(t++) = Eigen::Vector3i(v00, v10, v11);
      mesh.triangles.col(t++) = Eigen::Vector3i(v00, v11, v01);
    }
  }
  return mesh;
}

model::JawModel makeModel(fem::TriMesh mesh, double k, double exponent, double c) {
  model::JawModel model;
  model.bodies.resize(2);
  model.bodies[0].name = "skull";
  model.bodies[1].name = "mandible";
  model.bodies[1].joint = model::JointType::kFloating;
  model.bodies[1].parent = 0;
  model.bodies[1].mass_kg = kMass;
  model::TmjContact tmj;
  tmj.name = "left";
  tmj.side = "left";
  tmj.condyle_center = {1, Vector3d::Zero()};
  tmj.condyle_radius_m = kRadius;
  tmj.surface_body = 0;
  tmj.surface_B_m = std::move(mesh);
  tmj.law.stiffness = k;
  tmj.law.exponent = exponent;
  tmj.law.dissipation_s_per_m = c;
  model.tmj_contacts.push_back(tmj);
  return model;
}

struct Rig {
  Rig(const model::JawModel& model, const SimTK::Vec3& gravity)
      : matter(system),
        forces(system),
        gravity_force(forces, matter, gravity),
        mandible(matter.Ground(), SimTK::Transform(),
                 SimTK::Body::Rigid(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::UnitInertia(1e-5))),
                 SimTK::Transform()),
        bodies{matter.Ground(), mandible},
        contact(forces, model, 0, bodies),
        state(system.realizeTopology()) {}
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::UniformGravity gravity_force;
  SimTK::MobilizedBody::Free mandible;
  std::vector<SimTK::MobilizedBody> bodies;
  TmjSphereMeshContact contact;
  SimTK::State state;
};

SimTK::Vec3 toVec3(const Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

TEST(TmjSphereMeshContact, SphereRestsOnAFlatPatchAtTheClosedFormPenetration) {
  const double k = 2e5, exponent = 1.5, c = 10;
  Rig rig(makeModel(makeFlatPatch(0.02, 8), k, exponent, c), SimTK::Vec3(0, 0, -kG));
  rig.mandible.setQToFitTranslation(rig.state, SimTK::Vec3(0.0013, -0.0021, kRadius + 0.0005));
  rig.system.realize(rig.state, SimTK::Stage::Velocity);
  EXPECT_FALSE(rig.contact.getGeometry(rig.state).in_contact);  // 0.5 mm above
  EXPECT_EQ(rig.contact.getForceOnMandibleInGround(rig.state).norm(), 0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  stepper.stepTo(1.0);  // decay rate ~75/s: at rest up to integration error
  const SimTK::State& s = integrator.getState();
  rig.system.realize(s, SimTK::Stage::Velocity);
  const double expected = std::pow(kMass * kG / k, 1 / exponent);
  const TmjContactKinematics kin = rig.contact.calcKinematics(s);
  ASSERT_TRUE(kin.geometry.in_contact);
  EXPECT_NEAR(kin.geometry.penetration_m, expected, 1e-6 * expected);
  EXPECT_NEAR((kin.force_on_mandible_G_N - SimTK::Vec3(0, 0, kMass * kG)).norm(), 0, 1e-6 * kMass * kG);
  const SimTK::Vec3 center = rig.mandible.getBodyOriginLocation(s);
  EXPECT_NEAR((kin.p_G_contact_m - SimTK::Vec3(center[0], center[1], -kin.geometry.penetration_m / 2)).norm(), 0, 1e-15);
  EXPECT_NEAR(center[2], kRadius - kin.geometry.penetration_m, 1e-15);
  EXPECT_NEAR((rig.contact.getContactPointInGround(s) - kin.p_G_contact_m).norm(), 0, 1e-15);
  EXPECT_NEAR(rig.system.calcPotentialEnergy(s) - kMass * kG * center[2],
              k * std::pow(expected, exponent + 1) / (exponent + 1), 1e-6 * kMass * kG * expected);
}

TEST(TmjSphereMeshContact, SphereSlidesFrictionlessDownATiltedPatch) {
  const double alpha = 0.3, k = 1e5;  // tilt about x; no dissipation
  const Eigen::Matrix3d R = Eigen::AngleAxisd(alpha, Vector3d::UnitX()).toRotationMatrix();
  fem::TriMesh mesh = makeFlatPatch(0.03, 12);  // 5 mm cells: the sphere crosses many edges
  mesh.vertices = R * mesh.vertices;
  const Vector3d normal = R * Vector3d::UnitZ(), downhill = R * Vector3d(0, -1, 0);
  ASSERT_LT(downhill.z(), 0);
  Rig rig(makeModel(mesh, k, 1.0, 0.0), SimTK::Vec3(0, 0, -kG));
  // Start at the normal equilibrium δ = m g cos α / k, 2 mm up the slope, at rest.
  const double delta = kMass * kG * std::cos(alpha) / k;
  const Vector3d start = -0.002 * downhill + (kRadius - delta) * normal + Vector3d(0.0007, 0, 0);
  rig.mandible.setQToFitTranslation(rig.state, toVec3(start));
  rig.system.realize(rig.state, SimTK::Stage::Velocity);
  const double e0 = rig.system.calcEnergy(rig.state);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  const double duration = 0.12;
  for (int i = 1; i <= 60; ++i) {
    const double t = duration * i / 60;
    stepper.stepTo(t);
    const SimTK::State& s = integrator.getState();
    rig.system.realize(s, SimTK::Stage::Velocity);
    const TmjContactKinematics kin = rig.contact.calcKinematics(s);
    ASSERT_TRUE(kin.geometry.in_contact) << "t = " << t;
    // Frictionless: the force is along the mesh normal, of the weight's normal component.
    const Vector3d f(kin.force_on_mandible_G_N[0], kin.force_on_mandible_G_N[1], kin.force_on_mandible_G_N[2]);
    EXPECT_NEAR((f.normalized() - normal).norm(), 0, 1e-12) << "t = " << t;
    EXPECT_NEAR(f.norm(), kMass * kG * std::cos(alpha), 1e-6 * kMass * kG);
    // The tangential motion is exactly that of a frictionless slide.
    const SimTK::Vec3 p = rig.mandible.getBodyOriginLocation(s);
    const Vector3d travelled = Vector3d(p[0], p[1], p[2]) - start;
    EXPECT_NEAR(travelled.dot(downhill), 0.5 * kG * std::sin(alpha) * t * t, 1e-9) << "t = " << t;
    EXPECT_NEAR(travelled.x(), 0, 1e-12);
    EXPECT_NEAR(rig.system.calcEnergy(s), e0, 1e-7 * std::abs(e0) + 1e-12);
  }
  // It slid over several 5 mm cells.
  EXPECT_GT(0.5 * kG * std::sin(alpha) * duration * duration, 0.015);
}

// Every face-plane distance from the origin, the smallest: the icosphere's inner radius.
double calcInnerRadius(const fem::TriMesh& mesh) {
  double inner = INFINITY;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Vector3d a = mesh.vertices.col(mesh.triangles(0, t)), b = mesh.vertices.col(mesh.triangles(1, t)),
                   c = mesh.vertices.col(mesh.triangles(2, t));
    inner = std::min(inner, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  return inner;
}

TEST(TmjSphereMeshContact, SphereInAnIcosphereCavityPenetratesByTheRadii) {
  const double cavity = 0.02;
  fem::TriMesh mesh = fem::makeIcosphere(cavity, 4);
  const double inner = calcInnerRadius(mesh);
  ASSERT_GT(inner, 0.998 * cavity);  // subdivision 4: faces within 0.12 % of the sphere
  fem::TriMesh inward = mesh;
  inward.triangles.row(1).swap(inward.triangles.row(2));  // normals into the cavity
  Rig rig(makeModel(inward, 1e5, 1.0, 0.0), SimTK::Vec3(0));
  for (const Vector3d& direction : {Vector3d(0.3, -0.5, 0.8).normalized(), Vector3d(-1, 0, 0),
                                    Vector3d(0.1, 0.9, -0.2).normalized()}) {
    for (const double offset : {0.0152, 0.0165}) {
      rig.mandible.setQToFitTranslation(rig.state, toVec3(offset * direction));
      rig.system.realize(rig.state, SimTK::Stage::Velocity);
      const TmjContactGeometry& g = rig.contact.getGeometry(rig.state);
      ASSERT_TRUE(g.in_contact);
      // The mesh lies between the inner radius and the cavity radius.
      EXPECT_GE(g.penetration_m, kRadius - (cavity - offset) - 1e-15);
      EXPECT_LE(g.penetration_m, kRadius - (inner - offset) + 1e-15);
      // The force pushes the sphere back toward the cavity centre.
      const SimTK::Vec3 f = rig.contact.getForceOnMandibleInGround(rig.state);
      EXPECT_GT(-SimTK::dot(f.normalize(), toVec3(direction)), std::cos(0.05));
      EXPECT_NEAR(f.norm(), 1e5 * g.penetration_m, 1e-9);
    }
    // Near the centre: farther than R from every triangle, no contact, no triangle searched.
    rig.mandible.setQToFitTranslation(rig.state, toVec3(0.005 * direction));
    rig.system.realize(rig.state, SimTK::Stage::Velocity);
    EXPECT_FALSE(rig.contact.getGeometry(rig.state).in_contact);
    EXPECT_EQ(rig.contact.getGeometry(rig.state).triangle, -1);
    EXPECT_EQ(rig.contact.getForceOnMandibleInGround(rig.state).norm(), 0.0);
  }
  // With the outward orientation the same sphere is behind the surface: no force, flagged.
  Rig outward(makeModel(mesh, 1e5, 1.0, 0.0), SimTK::Vec3(0));
  outward.mandible.setQToFitTranslation(outward.state, SimTK::Vec3(0.0165, 0, 0));
  outward.system.realize(outward.state, SimTK::Stage::Velocity);
  EXPECT_TRUE(outward.contact.getGeometry(outward.state).center_behind_surface);
  EXPECT_FALSE(outward.contact.getGeometry(outward.state).in_contact);
  EXPECT_EQ(outward.contact.getForceOnMandibleInGround(outward.state).norm(), 0.0);
}

TEST(TmjSphereMeshContact, GeneralizedForceIsMinusTheEnergyGradientAcrossAnEdge) {
  // Over a ridge (two patches meeting at a convex edge), with the centre in the edge's region:
  // the contact is conservative, f·u = −∂V/∂p, including where the face normal would jump.
  fem::TriMesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << -0.01, 0.01, 0.0, 0.0,  //
      0.0, 0.0, -0.02, 0.02,               //
      -0.003, -0.003, 0.0, 0.0;
  // Two triangles sharing the edge (2, 3) along y at x = 0, z = 0, sloping down to ±x.
  mesh.triangles.resize(3, 2);
  mesh.triangles.col(0) = Eigen::Vector3i(0, 2, 3);
  mesh.triangles.col(1) = Eigen::Vector3i(1, 3, 2);
  Rig rig(makeModel(mesh, 3e4, 1.5, 0.0), SimTK::Vec3(0));
  // Two centres in the edge's region (closest point on the edge), one in a face's region.
  for (const Vector3d& p : {Vector3d(0.0004, 0.001, kRadius - 3e-4), Vector3d(-0.0011, -0.002, 0.0046),
                            Vector3d(0.0025, 0.003, 0.004)}) {
    const auto energy = [&](const Vector3d& q) {
      rig.mandible.setQToFitTranslation(rig.state, toVec3(q));
      rig.system.realize(rig.state, SimTK::Stage::Position);
      return rig.system.calcPotentialEnergy(rig.state);
    };
    Vector3d gradient;
    for (int i = 0; i < 3; ++i) {
      const double h = 1e-8;
      gradient[i] = (energy(p + h * Vector3d::Unit(i)) - energy(p - h * Vector3d::Unit(i))) / (2 * h);
    }
    rig.mandible.setQToFitTranslation(rig.state, toVec3(p));
    rig.system.realize(rig.state, SimTK::Stage::Velocity);
    const TmjContactGeometry& g = rig.contact.getGeometry(rig.state);
    ASSERT_TRUE(g.in_contact) << g.triangle << " " << g.penetration_m << " " << g.center_behind_surface << " "
                              << g.p_B_closest_m.transpose() << " c " << g.p_B_center_m.transpose();
    const SimTK::Vec3 f = rig.contact.getForceOnMandibleInGround(rig.state);
    EXPECT_NEAR((Vector3d(f[0], f[1], f[2]) + gradient).norm(), 0, 1e-6 * gradient.norm()) << p.transpose();
  }
}

TEST(TmjSphereMeshContact, ReactionOnAFreeSurfaceBodyConservesMomentum) {
  // The articular surface on a second free body (a "skull" that can move): the action on the
  // condyle and the reaction on the surface body act at the same point, so the total linear and
  // angular momentum stay constant while the two bodies push each other apart.
  model::JawModel model = makeModel(makeFlatPatch(0.02, 6), 5e4, 1.5, 2.0);
  model.bodies.push_back(model.bodies[1]);
  model.bodies[2].name = "fossa";
  model.tmj_contacts[0].surface_body = 2;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Body::Rigid body(SimTK::MassProperties(kMass, SimTK::Vec3(0.001, 0, 0), SimTK::UnitInertia(1e-4)));
  const std::vector<SimTK::MobilizedBody> bodies = {
      matter.Ground(), SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform()),
      SimTK::MobilizedBody::Free(matter.Ground(), SimTK::Transform(), body, SimTK::Transform())};
  const TmjSphereMeshContact contact(forces, model, 0, bodies);
  SimTK::State state = system.realizeTopology();
  bodies[1].setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(0.2, SimTK::XAxis), SimTK::Vec3(0.003, 0.001, kRadius - 2e-4)));
  bodies[2].setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(-0.1, SimTK::YAxis), SimTK::Vec3(0)));
  bodies[1].setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(1, 0, 2), SimTK::Vec3(0.01, 0.02, -0.03)));
  bodies[2].setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(0, -1, 0), SimTK::Vec3(0, 0, 0.01)));
  system.realize(state, SimTK::Stage::Velocity);
  ASSERT_TRUE(contact.getGeometry(state).in_contact);
  const SimTK::SpatialVec momentum0 = matter.calcSystemMomentumAboutGroundOrigin(state);
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(state);
  stepper.stepTo(0.05);
  const SimTK::State& s = integrator.getState();
  system.realize(s, SimTK::Stage::Velocity);
  const SimTK::SpatialVec momentum = matter.calcSystemMomentumAboutGroundOrigin(s);
  EXPECT_NEAR((momentum[0] - momentum0[0]).norm(), 0, 1e-12);
  EXPECT_NEAR((momentum[1] - momentum0[1]).norm(), 0, 1e-12);
  // The contact did push: the bodies separated along the patch normal.
  EXPECT_FALSE(contact.getGeometry(s).in_contact);
}

}  // namespace
}  // namespace jawsim::plugin::contact
