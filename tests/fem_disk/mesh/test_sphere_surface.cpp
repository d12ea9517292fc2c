// Icospheres: counts, radius, outward orientation, convergence of volume.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

TEST(Icosphere, CountsRadiusAndOrientation) {
  const Eigen::Vector3d center(1, 2, 3);
  double previous_error = INFINITY;
  for (int n = 0; n <= 4; ++n) {
    const TriMesh sphere = makeIcosphere(0.5, n, center);
    const int power = 1 << (2 * n);
    EXPECT_EQ(sphere.numVertices(), 10 * power + 2);
    EXPECT_EQ(sphere.numTriangles(), 20 * power);
    for (int v = 0; v < sphere.numVertices(); ++v) {
      EXPECT_NEAR((sphere.vertices.col(v) - center).norm(), 0.5, 1e-15);
    }
    const SurfaceReport report = checkSurface(sphere);
    EXPECT_TRUE(report.isClosedManifold()) << n;
    EXPECT_GT(report.signed_volume, 0) << "triangles must face outward";
    // Every triangle's normal points away from the centre, not just the sum.
    for (int t = 0; t < sphere.numTriangles(); ++t) {
      const Eigen::Vector3d a = sphere.vertices.col(sphere.triangles(0, t));
      const Eigen::Vector3d b = sphere.vertices.col(sphere.triangles(1, t));
      const Eigen::Vector3d c = sphere.vertices.col(sphere.triangles(2, t));
      ASSERT_GT((b - a).cross(c - a).dot(a + b + c - 3 * center), 0) << "triangle " << t;
    }
    const double error = 4.0 / 3.0 * M_PI * 0.125 - report.signed_volume;
    EXPECT_LT(error, previous_error);
    previous_error = error;
  }
  EXPECT_LT(previous_error / (4.0 / 3.0 * M_PI * 0.125), 0.01);
}

TEST(Icosphere, BadArgumentsAreRefused) {
  test::expectInputError([] { makeIcosphere(-1, 1); }, {"makeIcosphere", "radius"});
  test::expectInputError([] { makeIcosphere(1, 9); }, {"makeIcosphere", "subdivisions 9"});
  test::expectInputError([] { makeIcosphere(1, 1, Eigen::Vector3d(NAN, 0, 0)); }, {"centre"});
}

}  // namespace
}  // namespace jawsim::fem
