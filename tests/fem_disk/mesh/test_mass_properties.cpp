// Mass properties of closed triangle surfaces (divergence theorem, Eberly/Mirtich) against
// closed forms: a tetrahedron's moments, boxes, a sphere, and the parallel axis theorem.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mass_properties.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"

namespace jawsim::fem {
namespace {

/// The closed-form inertia of a solid box of mass m and side lengths (a, b, c) about its centre,
/// in its own axes: m/12 · diag(b² + c², a² + c², a² + b²).
Eigen::Matrix3d boxInertia(double m, const Eigen::Vector3d& sides) {
  const Eigen::Vector3d s2 = sides.cwiseProduct(sides);
  return (m / 12.0) * Eigen::Vector3d(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y()).asDiagonal();
}

TriMesh unitTetrahedron() {
  TriMesh tet;
  tet.vertices.resize(3, 4);
  tet.vertices << 0, 1, 0, 0,  //
      0, 0, 1, 0,              //
      0, 0, 0, 1;
  tet.triangles.resize(3, 4);
  tet.triangles << 0, 0, 0, 1,  //
      2, 1, 3, 2,               //
      1, 3, 2, 3;
  return tet;
}

TriMesh concatenate(const TriMesh& a, const TriMesh& b) {
  TriMesh both;
  both.vertices.resize(3, a.numVertices() + b.numVertices());
  both.vertices << a.vertices, b.vertices;
  both.triangles.resize(3, a.numTriangles() + b.numTriangles());
  both.triangles << a.triangles, (b.triangles.array() + a.numVertices()).matrix();
  return both;
}

TEST(MassProperties, UnitTetrahedronMatchesItsMonomialIntegrals) {
  // ∫1 = 1/6, ∫x = 1/24, ∫x² = 1/60, ∫xy = 1/120 over the tetrahedron x, y, z ≥ 0, x + y + z ≤ 1.
  const SolidMassProperties tet = calcSolidMassProperties(unitTetrahedron(), "tetrahedron");
  EXPECT_NEAR(tet.volume, 1.0 / 6, 1e-15);
  EXPECT_TRUE(tet.centroid.isApprox(Eigen::Vector3d::Constant(0.25), 1e-14));
  // About the origin (density 1): diagonal ∫(y² + z²) = 1/30, products −∫xy = −1/120.
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Constant(-1.0 / 120);
  about_origin.diagonal().setConstant(1.0 / 30);
  const Eigen::Matrix3d computed = calcInertiaAboutPoint(makeRigidMass(tet, tet.volume), Eigen::Vector3d::Zero());
  EXPECT_LT((computed - about_origin).norm(), 1e-15);
}

TEST(MassProperties, BoxSurfaceOfATetMeshMatchesTheClosedForm) {
  const Eigen::Vector3d lower(-1.0, 0.5, 2.0), upper(2.0, 1.5, 4.5);
  const TriMesh box = extractSurface(makeBoxTetMesh(lower, upper, Eigen::Vector3i(3, 4, 5))).surface;
  const SolidMassProperties props = calcSolidMassProperties(box, "box");
  const Eigen::Vector3d sides = upper - lower;
  EXPECT_NEAR(props.volume, sides.prod(), 1e-12);
  EXPECT_LT((props.centroid - 0.5 * (lower + upper)).norm(), 1e-13);
  const double mass = 7.0;
  const Eigen::Matrix3d expected = boxInertia(mass, sides);
  EXPECT_LT((props.getInertiaForMass(mass) - expected).norm(), 1e-12 * expected.norm());
}

TEST(MassProperties, RotatedTranslatedBoxFollowsTheRotation) {
  const Eigen::Matrix3d R =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()) * Eigen::AngleAxisd(-1.2, Eigen::Vector3d::UnitZ()))
          .toRotationMatrix();
  const Eigen::Vector3d center(30.0, -50.0, 12.0), half(15.0, 4.5, 35.0);
  const SolidMassProperties props = calcSolidMassProperties(makeBoxSurface(center, R, half), "rotated box");
  EXPECT_NEAR(props.volume, 8 * half.prod(), 1e-9 * props.volume);
  EXPECT_LT((props.centroid - center).norm(), 1e-11);
  const Eigen::Matrix3d expected = R * boxInertia(0.05, 2 * half) * R.transpose();
  const Eigen::Matrix3d computed = props.getInertiaForMass(0.05);
  EXPECT_LT((computed - expected).norm(), 1e-11 * expected.norm());
  // Off-diagonal terms are really exercised: the rotated tensor is far from diagonal.
  EXPECT_GT(std::abs(expected(0, 1)) + std::abs(expected(1, 2)), 0.1 * expected.norm());
}

TEST(MassProperties, FarFromTheOriginKeepsItsAccuracy) {
  const Eigen::Vector3d half(1.0, 2.0, 3.0);
  const SolidMassProperties near = calcSolidMassProperties(
      makeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), half), "box at the origin");
  const SolidMassProperties far = calcSolidMassProperties(
      makeBoxSurface(Eigen::Vector3d(1e5, -2e5, 3e5), Eigen::Matrix3d::Identity(), half), "far box");
  EXPECT_NEAR(far.volume, near.volume, 1e-9 * near.volume);
  EXPECT_LT((far.unit_density_inertia - near.unit_density_inertia).norm(), 1e-8 * near.unit_density_inertia.norm());
}

TEST(MassProperties, ParallelAxisTheoremAboutACubeCorner) {
  // A cube of side a and mass m about a corner: Ixx = 2/3 m a², Ixy = −m a²/4 (closed form).
  const double a = 2.0, m = 3.0;
  const SolidMassProperties cube = calcSolidMassProperties(
      makeBoxSurface(Eigen::Vector3d::Constant(a / 2), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Constant(a / 2)),
      "cube");
  Eigen::Matrix3d expected = Eigen::Matrix3d::Constant(-m * a * a / 4);
  expected.diagonal().setConstant(2.0 / 3.0 * m * a * a);
  const Eigen::Matrix3d computed = calcInertiaAboutPoint(makeRigidMass(cube, m), Eigen::Vector3d::Zero());
  EXPECT_LT((computed - expected).norm(), 1e-13 * expected.norm());
}

TEST(MassProperties, TwoBodiesInOneMeshEqualTheirCombination) {
  // One surface with two disjoint closed components (density 1) against the two computed
  // apart and combined with the parallel axis theorem: two independent paths.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  const TriMesh a = makeBoxSurface(Eigen::Vector3d(-5, 1, 0), R, Eigen::Vector3d(1, 2, 3));
  const TriMesh b = makeIcosphere(1.5, 3, Eigen::Vector3d(4, -2, 7));
  const SolidMassProperties both = calcSolidMassProperties(concatenate(a, b), "box and sphere");
  const SolidMassProperties pa = calcSolidMassProperties(a, "box"), pb = calcSolidMassProperties(b, "sphere");
  const RigidMass combined = combineRigidMasses({makeRigidMass(pa, pa.volume), makeRigidMass(pb, pb.volume)});
  EXPECT_NEAR(both.volume, pa.volume + pb.volume, 1e-12 * both.volume);
  EXPECT_LT((both.centroid - combined.com).norm(), 1e-12);
  EXPECT_LT((both.unit_density_inertia - combined.inertia_about_com).norm(), 1e-11 * combined.inertia_about_com.norm());
  // The combination is not just the sum of the parts' own inertias.
  EXPECT_GT((combined.inertia_about_com - pa.unit_density_inertia - pb.unit_density_inertia).norm(),
            combined.inertia_about_com.norm() * 0.5);
}

TEST(MassProperties, IcosphereConvergesToTheSolidSphere) {
  const double r = 0.012, m = 0.3;
  const Eigen::Vector3d center(0.01, -0.02, 0.05);
  const double exact_volume = 4.0 / 3.0 * M_PI * r * r * r;
  const double exact_moment = 0.4 * m * r * r;
  double previous_volume_error = INFINITY, previous_moment_error = INFINITY;
  for (int n = 1; n <= 5; ++n) {
    const SolidMassProperties sphere = calcSolidMassProperties(makeIcosphere(r, n, center), "icosphere");
    const double volume_error = std::abs(sphere.volume - exact_volume) / exact_volume;
    const Eigen::Matrix3d inertia = sphere.getInertiaForMass(m);
    const double moment_error = (inertia - exact_moment * Eigen::Matrix3d::Identity()).norm() / exact_moment;
    EXPECT_LT((sphere.centroid - center).norm(), 1e-12 * r * 1e3);
    // The inscribed polyhedron's error is O(h²): it drops about 4× with each subdivision.
    EXPECT_LT(volume_error, previous_volume_error / 3) << n;
    EXPECT_LT(moment_error, previous_moment_error / 3) << n;
    previous_volume_error = volume_error;
    previous_moment_error = moment_error;
  }
  EXPECT_LT(previous_volume_error, 2e-3);
  EXPECT_LT(previous_moment_error, 2e-3);
}

TEST(MassProperties, RefusesOpenAndInwardSurfaces) {
  TriMesh box = makeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones());
  TriMesh inverted = box;
  inverted.triangles.row(1).swap(inverted.triangles.row(2));
  try {
    calcSolidMassProperties(inverted, "inverted box");
    FAIL() << "an inward surface must be refused";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where(), "inverted box");
    EXPECT_NE(std::string(error.what()).find("inward"), std::string::npos) << error.what();
  }
  TriMesh open = box;
  open.triangles.conservativeResize(3, 11);
  EXPECT_THROW(calcSolidMassProperties(open, "open box"), InputError);
}

TEST(MassProperties, CombineAndBoxArgumentsAreChecked) {
  EXPECT_THROW(combineRigidMasses({}), InputError);
  RigidMass negative;
  negative.mass = -1;
  EXPECT_THROW(combineRigidMasses({negative}), InputError);
  EXPECT_THROW(combineRigidMasses({RigidMass{}}), InputError);  // zero total
  EXPECT_THROW(makeBoxSurface(Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 1)),
               InputError);
  EXPECT_THROW(makeBoxSurface(Eigen::Vector3d::Zero(), -Eigen::Matrix3d::Identity(), Eigen::Vector3d::Ones()),
               InputError);
}

TEST(MassProperties, PrincipalMomentsAreTheSortedEigenvalues) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(3, -1, 2).normalized()).toRotationMatrix();
  const Eigen::Matrix3d inertia = R * Eigen::Vector3d(5.0, 2.0, 4.0).asDiagonal() * R.transpose();
  EXPECT_LT((calcPrincipalMoments(inertia) - Eigen::Vector3d(2.0, 4.0, 5.0)).norm(), 1e-13);
}

}  // namespace
}  // namespace jawsim::fem
