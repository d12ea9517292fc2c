// TmjSphereMeshContact, the distributed (elastic-foundation-like) rigid TMJ:
//  - on a flat patch the static penetration converges, with mesh refinement, to the closed form
//    of the continuous model m·g = π·k·(R − δ)·δ² (≈ π·k·R·δ², e = 1), the force tends to the
//    plane normal, and a damped sphere settles there under gravity;
//  - on a tilted patch the sphere slides frictionless (½·g·sin α·t², energy conserved);
//  - force = −∇V by finite differences on a patch, over a ridge and on the medial axis of a
//    concave cavity, where the force is Lipschitz-continuous along a line crossing the axis
//    (the old single-closest-point model jumped there);
//  - energy is conserved by a sphere bouncing inside a cavity (no dissipation);
//  - a surface the centre is behind exerts nothing; the reaction on a free surface body
//    conserves momentum.
#include "jawsim/plugin/contact/tmj_sphere_mesh_contact.h"

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "fem_disk/geometry/surface_builders.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"
#include "jawsim/plugin/simbody_conversions.h"
#include "support/finite_difference.h"

namespace jawsim::plugin::contact {
namespace {

using Eigen::Vector3d;

constexpr double kMass = 0.2, kG = 9.81, kRadius = 0.005;
constexpr double kPi = 3.14159265358979323846;

// A flat square patch [−half, half]² in z = 0 of n×n cells, two triangles each, normals +z.
fem::TriMesh makeFlatPatch(double half, int n) { return test::makeGrid(n, n, -half, half, -half, half, 0); }

// An icosphere with its triangles reversed: normals into the cavity.
fem::TriMesh makeCavity(const Vector3d& semi_axes, int subdivisions) {
  fem::TriMesh mesh = fem::makeIcosphere(1.0, subdivisions);
  mesh.vertices = semi_axes.asDiagonal() * mesh.vertices;
  mesh.triangles.row(1).swap(mesh.triangles.row(2));
  return mesh;
}

model::JawModel makeModel(fem::TriMesh mesh, double k, double exponent, double c, double radius = kRadius) {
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
  tmj.condyle_radius_m = radius;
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

  /// The sphere centre at p, at rest; realized to Velocity.
  void place(const Vector3d& p) {
    mandible.setQToFitTranslation(state, toVec3(p));
    mandible.setU(state, SimTK::Vec6(0));
    system.realize(state, SimTK::Stage::Velocity);
  }
  Vector3d force() const {
    return toEigen(contact.getForceOnMandibleInGround(state));
  }

  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::Force::UniformGravity gravity_force;
  SimTK::MobilizedBody::Free mandible;
  std::vector<SimTK::MobilizedBody> bodies;
  TmjSphereMeshContact contact;
  SimTK::State state;
};

// The continuous model on an infinite plane, e = 1: F(δ) = π·k·(R − δ)·δ² (the integral of
// k·(R − d)·(R − δ)/d over the disc where d < R), and V(δ) = π·k·(R·δ³/3 − δ⁴/4).
double calcPlaneForce(double k, double radius, double delta) { return kPi * k * (radius - delta) * delta * delta; }
double calcPlaneEnergy(double k, double radius, double delta) {
  return kPi * k * (radius * delta * delta * delta / 3 - delta * delta * delta * delta / 4);
}
// The δ with F(δ) = load, by bisection (F increases on [0, 2R/3]).
double solvePlanePenetration(double k, double radius, double load) {
  double lo = 0, hi = radius / 2;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    (calcPlaneForce(k, radius, mid) < load ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

// The centre height z above the patch at (x, y) where the contact carries `load` along z, by
// bisection on the discretised model (F_z decreases with z).
double solveMeshHeight(Rig& rig, double x, double y, double load) {
  double lo = kRadius / 2, hi = kRadius;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    rig.place(Vector3d(x, y, mid));
    (rig.force().z() > load ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

TEST(TmjSphereMeshContact, StaticPenetrationOnAFlatPatchConvergesToTheClosedForm) {
  const double k = 2e10, load = kMass * kG;  // the converter's TMJ stiffness
  const double expected = solvePlanePenetration(k, kRadius, load);
  const double leading_order = std::sqrt(load / (kPi * k * kRadius));  // m·g = π·k·R·δ²
  const double patch_radius = std::sqrt(2 * kRadius * expected);      // a ≈ 0.89 mm
  ASSERT_NEAR(expected, 7.92e-5, 1e-6);
  // The error depends on where the sphere sits relative to the grid: its RMS over placements.
  const std::vector<Eigen::Vector2d> placements = {{1.23e-5, -3.71e-5}, {-4.4e-5, 2.9e-5}, {7.7e-5, 6.1e-5},
                                                   {-9.3e-5, -1.7e-5}, {3.1e-6, 8.8e-5}, {5.5e-5, -6.6e-5}};
  std::vector<double> errors;
  for (const int n : {12, 24, 48, 96}) {    // cells of a/3.6 … a/29 on a 3 mm patch
    Rig rig(makeModel(makeFlatPatch(0.0015, n), k, 1.0, 0.0), SimTK::Vec3(0));
    double sum_squared = 0, worst_tangential = 0;
    for (const Eigen::Vector2d& xy : placements) {
      const double z = solveMeshHeight(rig, xy.x(), xy.y(), load);
      sum_squared += std::pow((kRadius - z - expected) / expected, 2);
      rig.place(Vector3d(xy.x(), xy.y(), z));
      const Vector3d f = rig.force();
      worst_tangential = std::max(worst_tangential, std::hypot(f.x(), f.y()) / f.z());
    }
    const double error = std::sqrt(sum_squared / static_cast<double>(placements.size()));
    std::printf("n %3d  h/a %.3f  RMS relative penetration error %.2e  worst tangential/normal %.1e  "
                "triangles %d\n",
                n, 0.003 / n / patch_radius, error, worst_tangential,
                rig.contact.getGeometry(rig.state).num_contact_triangles);
    EXPECT_LT(worst_tangential, 1e-3) << n;  // the force is along the plane normal …
    errors.push_back(error);
  }
  // … and the penetration converges, roughly 4× per halving of h (second order), to 10⁻⁴.
  for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], 0.5 * errors[i - 1]) << i;
  EXPECT_LT(errors.back(), 1e-4);
  // The exact integral, not its leading order π·k·R·δ², is what the quadrature converges to.
  EXPECT_LT(errors.back(), 0.2 * std::abs(leading_order - expected) / expected);
}

TEST(TmjSphereMeshContact, DampedSphereSettlesOnAFlatPatchUnderGravity) {
  const double k = 2e10, c = 10;
  const int n = 64;  // cells of a/19
  Rig rig(makeModel(makeFlatPatch(0.0015, n), k, 1.0, c), SimTK::Vec3(0, 0, -kG));
  const double x = 2.1e-5, y = 1.7e-5;
  rig.place(Vector3d(x, y, kRadius + 2e-5));
  EXPECT_FALSE(rig.contact.getGeometry(rig.state).in_contact);  // 20 µm above
  EXPECT_EQ(rig.force().norm(), 0.0);
  EXPECT_EQ(rig.contact.getContactPointInGround(rig.state).norm(), 0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-8);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  stepper.stepTo(0.5);  // Hunt–Crossley decay rate 1.5·c·m·g/(2m) ≈ 74/s: at rest
  const SimTK::State& s = integrator.getState();
  rig.system.realize(s, SimTK::Stage::Velocity);
  const TmjContactKinematics kin = rig.contact.calcKinematics(s);
  ASSERT_TRUE(kin.geometry.in_contact);
  const SimTK::Vec3 center = rig.mandible.getBodyOriginLocation(s);
  const double penetration = kRadius - center[2];
  const double expected = solvePlanePenetration(k, kRadius, kMass * kG);
  EXPECT_NEAR(penetration, expected, 3e-3 * expected);  // the mesh's discretisation error
  // At rest the contact carries the weight, along the normal, through the centre (up to a
  // residual rocking in the quadrature's tangential ripple, which the radial dissipation damps
  // only weakly: its lever is the patch radius over R).
  EXPECT_NEAR((kin.force_on_mandible_G_N - SimTK::Vec3(0, 0, kMass * kG)).norm(), 0, 5e-5 * kMass * kG);
  EXPECT_NEAR(kin.normal_force_N, kMass * kG, 1e-5 * kMass * kG);
  EXPECT_NEAR((kin.geometry.direction_B - Vector3d::UnitZ()).norm(), 0, 5e-5);
  EXPECT_NEAR((kin.p_G_contact_m - center).norm(), 0, 1e-15);
  EXPECT_NEAR((rig.contact.getContactPointInGround(s) - center).norm(), 0, 1e-15);
  // The geometry summary: the patch's triangles inside the sphere, over the disc of radius a.
  const double patch_area = kPi * (2 * kRadius * penetration - penetration * penetration);
  EXPECT_NEAR(kin.geometry.contact_area_m2, patch_area, 0.03 * patch_area);
  EXPECT_GT(kin.geometry.num_contact_triangles, 1000);
  EXPECT_LE(kin.geometry.penetration_m, penetration);  // the deepest centroid is off the axis
  EXPECT_GT(kin.geometry.penetration_m, penetration - std::pow(0.003 / n, 2) / kRadius);
  EXPECT_NEAR(rig.system.calcPotentialEnergy(s) - kMass * kG * center[2], calcPlaneEnergy(k, kRadius, penetration),
              5e-3 * calcPlaneEnergy(k, kRadius, penetration));
}

TEST(TmjSphereMeshContact, SphereSlidesFrictionlessDownATiltedPatch) {
  const double alpha = 0.3, k = 1e9;  // tilt about x; no dissipation
  const Eigen::Matrix3d R = Eigen::AngleAxisd(alpha, Vector3d::UnitX()).toRotationMatrix();
  fem::TriMesh mesh = makeFlatPatch(0.008, 80);  // 0.2 mm cells, a ≈ 1.9 mm
  mesh.vertices = R * mesh.vertices;
  const Vector3d normal = R * Vector3d::UnitZ(), downhill = R * Vector3d(0, -1, 0);
  ASSERT_LT(downhill.z(), 0);
  Rig rig(makeModel(mesh, k, 1.0, 0.0), SimTK::Vec3(0, 0, -kG));
  // Start at the normal equilibrium of the continuous model, 2 mm up the slope, at rest.
  const double delta = solvePlanePenetration(k, kRadius, kMass * kG * std::cos(alpha));
  const Vector3d start = -0.002 * downhill + (kRadius - delta) * normal + Vector3d(0.00007, 0, 0);
  rig.place(start);
  const double e0 = rig.system.calcEnergy(rig.state);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  const double duration = 0.05;
  double worst_angle = 0, worst_slide = 0;
  for (int i = 1; i <= 25; ++i) {
    const double t = duration * i / 25;
    stepper.stepTo(t);
    const SimTK::State& s = integrator.getState();
    rig.system.realize(s, SimTK::Stage::Velocity);
    const TmjContactKinematics kin = rig.contact.calcKinematics(s);
    ASSERT_TRUE(kin.geometry.in_contact) << "t = " << t;
    // Frictionless: the force is along the mesh normal (up to the quadrature's ripple) …
    const Vector3d f = toEigen(kin.force_on_mandible_G_N);
    worst_angle = std::max(worst_angle, (f.normalized() - normal).norm());
    // … the tangential motion is that of a frictionless slide, and energy is conserved.
    const Vector3d travelled = toEigen(rig.mandible.getBodyOriginLocation(s)) - start;
    const double slide = 0.5 * kG * std::sin(alpha) * t * t;
    worst_slide = std::max(worst_slide, std::abs(travelled.dot(downhill) - slide) / slide);
    EXPECT_NEAR(travelled.x(), 0, 1e-6) << "t = " << t;
    EXPECT_NEAR(rig.system.calcEnergy(s), e0, 1e-7 * std::abs(e0) + 1e-9) << "t = " << t;
  }
  std::printf("worst force direction error %.2e, worst relative slide error %.2e\n", worst_angle, worst_slide);
  EXPECT_LT(worst_angle, 5e-3);
  EXPECT_LT(worst_slide, 5e-3);
  // It slid over many 0.2 mm cells.
  EXPECT_GT(0.5 * kG * std::sin(alpha) * duration * duration, 0.0035);
}

// The elastic force at the centre p (at rest) and the potential energy there.
Vector3d calcForceAt(Rig& rig, const Vector3d& p) {
  rig.place(p);
  return rig.force();
}
double calcEnergyAt(Rig& rig, const Vector3d& p) {
  rig.mandible.setQToFitTranslation(rig.state, toVec3(p));
  rig.system.realize(rig.state, SimTK::Stage::Position);
  return rig.contact.getGeometry(rig.state).potential_energy_J;
}

void expectForceIsMinusEnergyGradient(Rig& rig, const Vector3d& p) {
  const Eigen::VectorXd gradient = test::calcNumericalGradient(
      [&](const Eigen::VectorXd& q) { return calcEnergyAt(rig, Vector3d(q)); }, Eigen::VectorXd(p), 1e-8);
  const Vector3d f = calcForceAt(rig, p);
  ASSERT_TRUE(rig.contact.getGeometry(rig.state).in_contact) << p.transpose();
  EXPECT_GT(f.norm(), 0.0);
  EXPECT_LT(test::relativeError(Eigen::VectorXd(f), -gradient, 1e-9), 1e-6)
      << p.transpose() << "\nforce    " << f.transpose() << "\n−∇V      " << -gradient.transpose();
  // V itself is the sum the geometry reports, and the system's potential energy.
  EXPECT_EQ(rig.system.calcPotentialEnergy(rig.state), rig.contact.getGeometry(rig.state).potential_energy_J);
}

TEST(TmjSphereMeshContact, ForceIsMinusTheEnergyGradientOnAPatchARidgeAndAMedialAxis) {
  const int checks_before = test::derivativeChecksRun();
  {  // A coarse flat patch (few triangles in contact) and an exponent e = 1.5.
    Rig rig(makeModel(makeFlatPatch(0.004, 16), 3e9, 1.5, 0.0), SimTK::Vec3(0));
    expectForceIsMinusEnergyGradient(rig, Vector3d(0.00031, -0.00017, kRadius - 3e-4));
  }
  {  // A ridge: two finely cut slopes meeting at a convex edge along y.
    fem::TriMesh mesh = makeFlatPatch(0.006, 40);
    for (int v = 0; v < mesh.numVertices(); ++v) mesh.vertices(2, v) = -0.3 * std::abs(mesh.vertices(0, v));
    Rig rig(makeModel(mesh, 1e9, 1.0, 0.0), SimTK::Vec3(0));
    expectForceIsMinusEnergyGradient(rig, Vector3d(0.0004, 0.001, kRadius - 3e-4));
  }
  {  // The medial axis of an elongated concave cavity: touching both sides of it at once.
    Rig rig(makeModel(makeCavity(Vector3d(0.015, 0.01, 0.01), 4), 1e9, 1.0, 0.0, 0.0102), SimTK::Vec3(0));
    expectForceIsMinusEnergyGradient(rig, Vector3d(0.0003, 2e-5, -1e-5));
    EXPECT_GT(rig.contact.getGeometry(rig.state).num_contact_triangles, 100);
  }
  EXPECT_EQ(test::derivativeChecksRun() - checks_before, 3);
}

TEST(TmjSphereMeshContact, ForceIsContinuousAcrossTheMedialAxisOfACavity) {
  // A sphere slightly larger than the cavity's narrow width touches both sides at once; along
  // lines across the long axis (the medial axis) the closest point of the mesh jumps from one
  // side to the other, but the distributed force changes by no more than its Lipschitz bound:
  // ‖∂F/∂C‖ ≤ k·Σ A_t·max(1, δ_t/d_t) over the triangles in contact at either end.
  const double k = 1e9, radius = 0.0102, step = 1e-6;
  Rig rig(makeModel(makeCavity(Vector3d(0.015, 0.01, 0.01), 4), k, 1.0, 0.0, radius), SimTK::Vec3(0));
  for (const Vector3d& direction : {Vector3d(0, 1, 0), Vector3d(0, 0.6, -0.8), Vector3d(0.3, 0.5, 0.8).normalized()}) {
    const Vector3d origin(0.0004, 0, 0);  // on the medial axis (the x axis)
    Vector3d previous_force = calcForceAt(rig, origin - 200 * step * direction);
    TmjContactGeometry previous = rig.contact.getGeometry(rig.state);
    double largest_jump = 0;
    for (int i = -199; i <= 200; ++i) {
      const Vector3d force = calcForceAt(rig, origin + i * step * direction);
      const TmjContactGeometry& g = rig.contact.getGeometry(rig.state);
      ASSERT_TRUE(g.in_contact);
      const double deepest = std::max(g.penetration_m, previous.penetration_m);
      const double lipschitz =
          k * (g.contact_area_m2 + previous.contact_area_m2) * std::max(1.0, deepest / (radius - deepest));
      const double jump = (force - previous_force).norm();
      EXPECT_LE(jump, lipschitz * step) << "at " << i << " along " << direction.transpose();
      largest_jump = std::max(largest_jump, jump / (lipschitz * step));
      // Across the axis the force points back toward it (restoring), from both sides.
      if (std::abs(i) > 5) {
        EXPECT_LT(force.dot(direction) * i, 0.0) << i;
      }
      previous_force = force;
      previous = g;
    }
    // The jumps are well inside the bound (while the resultant on each side is tens of N, the
    // size of the old model's jump).
    EXPECT_LT(largest_jump, 0.5);
    calcForceAt(rig, origin + 200 * step * direction);
    const Vector3d e = rig.contact.getGeometry(rig.state).elastic_force_B_N;
    EXPECT_GT(rig.contact.getGeometry(rig.state).contact_area_m2 * k *
                  rig.contact.getGeometry(rig.state).penetration_m / 4,
              e.norm());  // the resultant is a small difference of large one-sided forces
  }
}

TEST(TmjSphereMeshContact, EnergyIsConservedBouncingInsideACavity) {
  const double k = 1e9;
  Rig rig(makeModel(makeCavity(Vector3d::Constant(0.02), 4), k, 1.0, 0.0), SimTK::Vec3(0));
  rig.place(Vector3d(0.002, -0.001, 0.0005));
  rig.mandible.setUToFitLinearVelocity(rig.state, SimTK::Vec3(0.25, 0.12, -0.1));
  rig.system.realize(rig.state, SimTK::Stage::Velocity);
  const double e0 = rig.system.calcEnergy(rig.state);
  ASSERT_GT(e0, 0);
  SimTK::RungeKuttaMersonIntegrator integrator(rig.system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(rig.system, integrator);
  stepper.initialize(rig.state);
  int bounces = 0;
  bool was_in_contact = false;
  double worst = 0, deepest = 0;
  for (int i = 1; i <= 2000; ++i) {
    stepper.stepTo(0.5 * i / 2000);
    const SimTK::State& s = integrator.getState();
    rig.system.realize(s, SimTK::Stage::Velocity);
    const TmjContactGeometry& g = rig.contact.getGeometry(s);
    if (g.in_contact && !was_in_contact) ++bounces;
    was_in_contact = g.in_contact;
    if (g.in_contact) deepest = std::max(deepest, g.penetration_m);
    worst = std::max(worst, std::abs(rig.system.calcEnergy(s) - e0) / e0);
  }
  std::printf("%d bounces, deepest %.3e m, worst relative energy error %.2e\n", bounces, deepest, worst);
  EXPECT_GE(bounces, 4);
  EXPECT_GT(deepest, 5e-4);  // real contacts, over many triangles
  EXPECT_LT(worst, 1e-6);
}

TEST(TmjSphereMeshContact, SurfaceTheCentreIsBehindExertsNothing) {
  // Two parallel patches with normals +z, at z = 0 and z = 2 mm; the centre at z = 1 mm is in
  // front of the lower one and behind the upper one, and the sphere overlaps both.
  const fem::TriMesh lower = makeFlatPatch(0.006, 30);
  fem::TriMesh both = lower;
  both.vertices.conservativeResize(3, 2 * lower.numVertices());
  both.vertices.rightCols(lower.numVertices()) = lower.vertices;
  both.vertices.rightCols(lower.numVertices()).row(2).setConstant(0.002);
  both.triangles.conservativeResize(3, 2 * lower.numTriangles());
  both.triangles.rightCols(lower.numTriangles()) = lower.triangles.array() + lower.numVertices();
  Rig rig_lower(makeModel(lower, 1e9, 1.0, 0.0), SimTK::Vec3(0));
  Rig rig_both(makeModel(both, 1e9, 1.0, 0.0), SimTK::Vec3(0));
  const Vector3d p(0.0003, 0.0001, 0.001);
  const Vector3d f_lower = calcForceAt(rig_lower, p);
  const Vector3d f_both = calcForceAt(rig_both, p);
  EXPECT_GT(f_lower.z(), 1.0);
  EXPECT_EQ(f_both, f_lower);  // the upper patch adds nothing
  EXPECT_TRUE(rig_both.contact.getGeometry(rig_both.state).center_behind_surface);
  EXPECT_FALSE(rig_lower.contact.getGeometry(rig_lower.state).center_behind_surface);
  EXPECT_EQ(rig_both.contact.getGeometry(rig_both.state).num_contact_triangles,
            rig_lower.contact.getGeometry(rig_lower.state).num_contact_triangles);
  // Only behind the single patch: no force, no energy, flagged; the penetration has no
  // front-side triangle to measure: −∞ (the run output maps it to 0).
  Rig alone(makeModel(lower, 1e9, 1.0, 0.0), SimTK::Vec3(0));
  EXPECT_EQ(calcForceAt(alone, Vector3d(0.0003, 0.0001, -0.001)).norm(), 0.0);
  EXPECT_TRUE(alone.contact.getGeometry(alone.state).center_behind_surface);
  EXPECT_FALSE(alone.contact.getGeometry(alone.state).in_contact);
  EXPECT_EQ(alone.system.calcPotentialEnergy(alone.state), 0.0);
  EXPECT_EQ(alone.contact.getPenetration(alone.state), -std::numeric_limits<double>::infinity());
  // In front but clear (a triangle within R, no centroid inside): a penetration ≤ 0; far: −∞.
  calcForceAt(alone, Vector3d(0, 0, kRadius - 1e-7));  // above a vertex: centroids ≥ 0.3 mm off axis
  EXPECT_LE(alone.contact.getPenetration(alone.state), 0.0);
  EXPECT_GT(alone.contact.getPenetration(alone.state), -1e-5);
  EXPECT_FALSE(alone.contact.getGeometry(alone.state).in_contact);
  calcForceAt(alone, Vector3d(0, 0, 0.02));
  EXPECT_EQ(alone.contact.getPenetration(alone.state), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(alone.contact.getGeometry(alone.state).triangle, -1);
}

TEST(TmjSphereMeshContact, ReactionOnAFreeSurfaceBodyConservesMomentum) {
  // The articular surface on a second free body (a "skull" that can move): the action on the
  // condyle and the reaction on the surface body act at the same point, so the total linear and
  // angular momentum stay constant while the two bodies push each other apart.
  model::JawModel model = makeModel(makeFlatPatch(0.006, 30), 1e9, 1.0, 2.0);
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
  bodies[1].setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(0.2, SimTK::XAxis), SimTK::Vec3(0.0003, 0.0001, kRadius - 2e-4)));
  bodies[2].setQToFitTransform(state, SimTK::Transform(SimTK::Rotation(-0.1, SimTK::YAxis), SimTK::Vec3(0)));
  bodies[1].setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(1, 0, 2), SimTK::Vec3(0.01, 0.02, -0.03)));
  bodies[2].setUToFitVelocity(state, SimTK::SpatialVec(SimTK::Vec3(0, -1, 0), SimTK::Vec3(0, 0, 0.01)));
  system.realize(state, SimTK::Stage::Velocity);
  ASSERT_TRUE(contact.getGeometry(state).in_contact);
  ASSERT_GT(contact.getGeometry(state).num_contact_triangles, 20);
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
