// CartilageLayer: face classification of closed thin shells (articular / bone side / rim), the
// articular-only BVH, thickness measures, and bad input.

#include <gtest/gtest.h>

#include <cmath>

#include "fem_disk/contact/contact_builders.h"
#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

constexpr double kInner = 10e-3, kThickness = 0.4e-3, kHalfAngle = 1.0;

TriMesh makeCap() { return test::makeSphericalCapShell(kInner, kThickness, kHalfAngle, 40, 120); }

TEST(CartilageLayer, CapShellBuilderIsAClosedOutwardShell) {
  const TriMesh cap = makeCap();
  const SurfaceReport report = checkSurface(cap);
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_GT(report.signed_volume, 0);
}

TEST(CartilageLayer, ConvexCapFacingOutwardHasTheOuterFaceArticular) {
  // A condyle-like cap: the joint (disk) lies outside the sphere.
  const TriMesh cap = makeCap();
  const CartilageLayer layer = CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 2 * kInner), "cap.obj");
  const TriMesh& articular = layer.getArticularSurface();
  ASSERT_GT(articular.numTriangles(), 0);
  for (int v = 0; v < articular.numVertices(); ++v) {
    EXPECT_NEAR(articular.vertices.col(v).norm(), kInner + kThickness, 1e-12);
  }
  // Each face is the whole cap face (40 rings × 120 sectors = 9480 triangles); the rim is 240.
  EXPECT_EQ(articular.numTriangles(), 120 + 2 * 39 * 120);
  const double cap_factor = 2 * M_PI * (1 - std::cos(kHalfAngle));
  EXPECT_NEAR(layer.getArticularArea(), cap_factor * std::pow(kInner + kThickness, 2), 2e-3 * layer.getArticularArea());
  EXPECT_NEAR(layer.getBoneSideArea(), cap_factor * kInner * kInner, 2e-3 * layer.getBoneSideArea());
  // The rim band: 2π R sin α × h.
  EXPECT_NEAR(layer.getRimArea(), 2 * M_PI * kInner * std::sin(kHalfAngle) * kThickness, 0.05 * layer.getRimArea());
  int rim = 0;
  for (CartilageFace f : layer.getShellFaces()) rim += f == CartilageFace::kRim;
  EXPECT_EQ(rim, 2 * 120);
  // Thickness: 2V/A slightly under h (the rim adds area), the rays measure h.
  EXPECT_NEAR(layer.getMeasuredThickness(), kThickness, 0.05 * kThickness);
  EXPECT_NEAR(layer.getRayThickness(), kThickness, 0.01 * kThickness);
  // Normals point into the joint (outwards here).
  for (int t = 0; t < articular.numTriangles(); t += 97) {
    const Eigen::Vector3d c = articular.vertices.col(articular.triangles(0, t));
    EXPECT_GT(layer.getTriangleNormals().col(t).dot(c.normalized()), 0.99);
  }
}

TEST(CartilageLayer, ConcaveCapFacingItsCentreHasTheInnerFaceArticular) {
  // A fossa-like cap: the joint lies on the concave side.
  const TriMesh cap = makeCap();
  const CartilageLayer layer = CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 0.5 * kInner), "fossa.obj");
  const TriMesh& articular = layer.getArticularSurface();
  for (int v = 0; v < articular.numVertices(); ++v) EXPECT_NEAR(articular.vertices.col(v).norm(), kInner, 1e-12);
  for (int t = 0; t < articular.numTriangles(); t += 97) {
    const Eigen::Vector3d c = articular.vertices.col(articular.triangles(0, t));
    EXPECT_LT(layer.getTriangleNormals().col(t).dot(c.normalized()), -0.99);
  }
}

TEST(CartilageLayer, QueriesNeverReturnTheBoneSideFace) {
  const TriMesh cap = makeCap();
  const CartilageLayer layer = CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 2 * kInner), "cap.obj");
  // Points just under the inner (bone-side) face: the closest articular point is a layer thickness away.
  for (double theta : {0.0, 0.3, 0.7}) {
    const Eigen::Vector3d direction(std::sin(theta), 0, std::cos(theta));
    const Eigen::Vector3d query = (kInner - 0.01e-3) * direction;
    const TriangleBvh::ClosestPoint cp = layer.getBvh().findClosestPoint(query);
    ASSERT_GE(cp.triangle, 0);
    EXPECT_EQ(layer.getShellFaces()[static_cast<size_t>(layer.getArticularToShellTriangle()[static_cast<size_t>(cp.triangle)])],
              CartilageFace::kArticular);
    EXPECT_NEAR(cp.distance, kThickness + 0.01e-3, 2e-6);
  }
}

TEST(CartilageLayer, PseudoNormalsAreUnitAndBoundaryIsTheRim) {
  const TriMesh cap = makeCap();
  const CartilageLayer layer = CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 2 * kInner), "cap.obj");
  for (int v = 0; v < layer.getArticularSurface().numVertices(); ++v) {
    EXPECT_NEAR(layer.getVertexNormals().col(v).norm(), 1.0, 1e-12);
  }
  int boundary = 0;
  for (unsigned char b : layer.getBoundaryEdges()) boundary += b;
  EXPECT_EQ(boundary, 120);  // the last ring's edges
}

TEST(CartilageLayer, OpenSurfaceLayerKeepsTheGivenThickness) {
  const TriMesh plane = test::makeSquareGrid(4, 1e-2, 0.0);
  const CartilageLayer layer = CartilageLayer::fromArticularSurface(plane, 0.4e-3, "plane");
  EXPECT_DOUBLE_EQ(layer.getMeasuredThickness(), 0.4e-3);
  EXPECT_NEAR(layer.getArticularArea(), 4e-4, 1e-16);
  EXPECT_EQ(layer.getArticularSurface().numTriangles(), 32);
  EXPECT_TRUE(layer.getShellFaces().empty());
  EXPECT_NEAR(layer.getTriangleNormals().col(0).z(), 1.0, 1e-15);
}

TEST(CartilageLayer, RefusesANonClosedShellNamingTheFile) {
  TriMesh cap = makeCap();
  cap.triangles.conservativeResize(3, cap.triangles.cols() - 1);  // a hole
  try {
    CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 1), "cartilage_mandible_left.obj");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().rfind("cartilage_mandible_left.obj", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("boundary"), std::string::npos) << e.what();
  }
}

TEST(CartilageLayer, RefusesASolidThatIsNotAThinShell) {
  // A solid ball: every ray crosses the whole ball and lands on the same (only) face component.
  const TriMesh ball = makeIcosphere(5e-3, 3);
  EXPECT_THROW(CartilageLayer::fromClosedShell(ball, Eigen::Vector3d(0, 0, 1), "ball.obj"), InputError);
}

TEST(CartilageLayer, RefusesAnInwardShellAndBadOpenSurfaces) {
  TriMesh cap = makeCap();
  cap.triangles.row(1).swap(cap.triangles.row(2));
  EXPECT_THROW(CartilageLayer::fromClosedShell(cap, Eigen::Vector3d(0, 0, 1), "inward.obj"), InputError);
  const TriMesh plane = test::makeSquareGrid(2, 1e-2, 0.0);
  EXPECT_THROW(CartilageLayer::fromArticularSurface(plane, 0.0, "plane"), InputError);
  EXPECT_THROW(CartilageLayer::fromArticularSurface(plane, std::nan(""), "plane"), InputError);
  TriMesh flipped = plane;
  std::swap(flipped.triangles(1, 0), flipped.triangles(2, 0));
  EXPECT_THROW(CartilageLayer::fromArticularSurface(flipped, 1e-3, "plane"), InputError);
  TriMesh bad = plane;
  bad.vertices(0, 0) = std::nan("");
  EXPECT_THROW(CartilageLayer::fromArticularSurface(bad, 1e-3, "plane"), InputError);
  EXPECT_THROW(CartilageLayer::fromClosedShell(makeCap(), Eigen::Vector3d(std::nan(""), 0, 0), "cap"), InputError);
}

}  // namespace
}  // namespace jawsim::fem
