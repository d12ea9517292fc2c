// Metro-style sampled surface distances on surfaces whose distances are known in closed form.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "fem_disk/geometry/surface_builders.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/post/surface_distance.h"

namespace jawsim::fem {
namespace {

// Smallest distance from the origin to the plane of any triangle: a polyhedron inscribed in a
// sphere of radius r lies between the spheres of radius minPlaneDistance and r.
double calcMinPlaneDistanceFromOrigin(const TriMesh& mesh) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t));
    const Eigen::Vector3d n =
        (mesh.vertices.col(mesh.triangles(1, t)) - a).cross(mesh.vertices.col(mesh.triangles(2, t)) - a).normalized();
    smallest = std::min(smallest, std::abs(n.dot(a)));
  }
  return smallest;
}

void expectAllWithin(const DistanceStats& stats, double low, double high) {
  for (const double value : {stats.min, stats.max, stats.mean, stats.rms}) {
    EXPECT_GE(value, low - 1e-12);
    EXPECT_LE(value, high + 1e-12);
  }
  EXPECT_LE(stats.min, stats.mean);
  EXPECT_LE(stats.mean, stats.rms + 1e-15);  // Jensen
  EXPECT_LE(stats.rms, stats.max);
}

TEST(SurfaceDistance, ConcentricSpheresAreTwoTenthsApartInBothDirections) {
  // Both icospheres are inscribed polyhedra: the inner one lies between radii ρ_in (its
  // smallest face-plane distance) and 1, the outer one between ρ_out and 1.2. For a sample p of
  // either surface, the distance to the other lies in [ρ_out − 1, 1.2 − ρ_in]: from inside the
  // convex outer polyhedron the distance is the smallest face-plane distance, ≥ ρ_out − |p|; from
  // outside the inner one it is ≥ |p| − 1; and the ray through p meets the other surface within
  // 1.2 − |p| resp. |p| − ρ_in. At 5 subdivisions (20480 faces) the largest sagitta 1 − ρ is
  // ≈ 3e-4·r, so the interval is 0.2 ± 4e-4: that is the discretisation tolerance, not a fudge.
  const TriMesh inner = test::makeIcosphere(1.0, 5);
  const TriMesh outer = test::makeIcosphere(1.2, 5);
  const double rho_in = calcMinPlaneDistanceFromOrigin(inner), rho_out = calcMinPlaneDistanceFromOrigin(outer);
  const double low = rho_out - 1.0, high = 1.2 - rho_in;
  ASSERT_LT(high - low, 8e-4);
  // Spacing of about half an edge (4 samples per face) keeps the test quick; the bounds above
  // hold for every sample, whatever the spacing.
  SurfaceSamplingOptions options;
  options.target_spacing = 0.02;
  const HausdorffReport report = calcHausdorffDistance(inner, outer, options);
  expectAllWithin(report.a_to_b, low, high);
  expectAllWithin(report.b_to_a, low, high);
  for (const double value : {report.a_to_b.min, report.a_to_b.max, report.a_to_b.mean, report.b_to_a.min,
                             report.b_to_a.max, report.b_to_a.mean, report.hausdorff}) {
    EXPECT_NEAR(value, 0.2, 8e-4);
  }
  EXPECT_EQ(report.hausdorff, std::max(report.a_to_b.max, report.b_to_a.max));
  EXPECT_GT(report.a_to_b.samples, inner.numTriangles() * 4);
}

TEST(SurfaceDistance, ParallelPlanesAreTheirOffsetApart) {
  const double offset = 0.37;
  const TriMesh lower = test::makeGrid(10, 10, 0, 1, 0, 1, 0.0);
  const TriMesh upper = test::makeGrid(7, 13, 0, 1, 0, 1, offset);  // other cells, same square
  const HausdorffReport report = calcHausdorffDistance(lower, upper);
  for (const DistanceStats& stats : {report.a_to_b, report.b_to_a}) {
    EXPECT_NEAR(stats.min, offset, 1e-14);
    EXPECT_NEAR(stats.max, offset, 1e-14);
    EXPECT_NEAR(stats.mean, offset, 1e-14);
    EXPECT_NEAR(stats.rms, offset, 1e-14);
  }
  EXPECT_NEAR(report.hausdorff, offset, 1e-14);
}

TEST(SurfaceDistance, AMeshIsAtZeroDistanceFromItself) {
  const TriMesh sphere = test::makeIcosphere(1.0, 3);
  const HausdorffReport report = calcHausdorffDistance(sphere, sphere);
  EXPECT_LT(report.hausdorff, 1e-14);
  EXPECT_LT(report.a_to_b.rms, 1e-14);
}

TEST(SurfaceDistance, MeansAreAreaWeightedAndExactForALinearDistance) {
  // Samples on a strongly graded unit square (x = s³: thin cells near x = 0), distances to the
  // tilted plane z = 1 + x/2, which are d(x) = (1 + x/2)/√1.25, linear in x. The sub-triangle
  // midpoint rule is exact for linear functions, so the area-weighted mean is exactly
  // ∫ d dA = 1.25/√1.25 = √1.25, and min / max are d(0) and d(1) (at vertices). A plain average
  // over the samples would lean towards the many samples near x = 0 and miss this.
  const TriMesh graded = test::makeGrid(12, 5, 0, 1, 0, 1, 0.0, [](double s) { return s * s * s; });
  TriMesh tilted = test::makeGrid(10, 10, -2, 3, -2, 3, 0.0);
  for (int v = 0; v < tilted.numVertices(); ++v) tilted.vertices(2, v) = 1.0 + 0.5 * tilted.vertices(0, v);
  const DistanceStats stats = calcOneSidedDistance(graded, tilted);
  const double root = std::sqrt(1.25);
  EXPECT_NEAR(stats.min, 1.0 / root, 1e-14);
  EXPECT_NEAR(stats.max, 1.5 / root, 1e-14);
  EXPECT_NEAR(stats.mean, root, 1e-13);
  // ∫ d² dA = (1 + 1/2 + 1/12) / 1.25; the midpoint rule errs by O(spacing²) for a quadratic.
  EXPECT_NEAR(stats.rms, std::sqrt((1.0 + 0.5 + 1.0 / 12.0) / 1.25), 1e-4);
  // Without face samples the plain average over the graded vertices and edges is far off.
  SurfaceSamplingOptions no_faces;
  no_faces.faces = false;
  EXPECT_GT(std::abs(calcOneSidedDistance(graded, tilted, no_faces).mean - root), 0.05);
}

TEST(SurfaceDistance, ASmallPatchIsOnALargePlaneButNotTheOtherWayRound) {
  // Patch [0.4, 0.6]² inside the plane [0, 1]², both at z = 0. patch → plane is 0 everywhere;
  // plane → patch is the planar distance to the square, largest at the plane's corners: 0.4√2.
  const TriMesh patch = test::makeGrid(4, 4, 0.4, 0.6, 0.4, 0.6, 0.0);
  const TriMesh plane = test::makeGrid(20, 20, 0, 1, 0, 1, 0.0, [](double s) { return s * s; });
  const HausdorffReport report = calcHausdorffDistance(patch, plane);
  EXPECT_LT(report.a_to_b.max, 1e-14);
  EXPECT_LT(report.a_to_b.mean, 1e-14);
  EXPECT_NEAR(report.b_to_a.max, 0.4 * std::sqrt(2.0), 1e-14);
  EXPECT_LT(report.b_to_a.min, 1e-14);
  EXPECT_NEAR(report.hausdorff, 0.4 * std::sqrt(2.0), 1e-14);
  // Reference surface means of the distance to the patch by a fine independent midpoint rule.
  const int n = 2000;
  double sum = 0.0, sum_squares = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + 0.5) / n, y = (j + 0.5) / n;
      const double dx = std::max({0.4 - x, 0.0, x - 0.6}), dy = std::max({0.4 - y, 0.0, y - 0.6});
      const double d = std::hypot(dx, dy);
      sum += d;
      sum_squares += d * d;
    }
  }
  EXPECT_NEAR(report.b_to_a.mean, sum / (n * n), 5e-4);
  EXPECT_NEAR(report.b_to_a.rms, std::sqrt(sum_squares / (n * n)), 5e-4);
}

TEST(SurfaceDistance, SampleCountsFollowTheDocumentedScheme) {
  // One unit square cell: 4 vertices; edges 1, 1, 1, 1 and √2. Spacing 0.25: each side gets
  // ⌈1/0.25⌉ − 1 = 3 interior points, the diagonal ⌈√2/0.25⌉ − 1 = 5; each face ⌈√2/0.25⌉² = 36.
  const TriMesh square = test::makeGrid(1, 1, 0, 1, 0, 1, 0.0);
  SurfaceSamplingOptions options;
  options.target_spacing = 0.25;
  EXPECT_EQ(calcOneSidedDistance(square, square, options).samples, 4 + 17 + 72);
  options.edges = options.faces = false;
  EXPECT_EQ(calcOneSidedDistance(square, square, options).samples, 4);
  options.vertices = false;
  options.faces = true;
  EXPECT_EQ(calcOneSidedDistance(square, square, options).samples, 72);
  // Unused vertices are not on the surface and are not sampled.
  TriMesh with_stray = square;
  with_stray.vertices.conservativeResize(3, 5);
  with_stray.vertices.col(4) << 50, 50, 50;
  options.vertices = true;
  options.faces = false;
  const DistanceStats stray = calcOneSidedDistance(with_stray, square, options);
  EXPECT_EQ(stray.samples, 4);
  EXPECT_EQ(stray.max, 0.0);
}

TEST(SurfaceDistance, BadInputIsAnInputError) {
  const TriMesh square = test::makeGrid(2, 2, 0, 1, 0, 1, 0.0);
  EXPECT_THROW(calcOneSidedDistance(TriMesh{}, square), InputError);
  EXPECT_THROW(calcOneSidedDistance(square, TriMesh{}), InputError);
  EXPECT_THROW(calcHausdorffDistance(square, TriMesh{}), InputError);
  SurfaceSamplingOptions nothing;
  nothing.vertices = nothing.edges = nothing.faces = false;
  EXPECT_THROW(calcOneSidedDistance(square, square, nothing), InputError);
  SurfaceSamplingOptions nan_spacing;
  nan_spacing.target_spacing = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(calcOneSidedDistance(square, square, nan_spacing), InputError);
  SurfaceSamplingOptions too_fine;
  too_fine.target_spacing = 1e-7;
  EXPECT_THROW(calcOneSidedDistance(square, square, too_fine), InputError);
  TriMesh bad = square;
  bad.vertices(0, 3) = std::numeric_limits<double>::infinity();
  try {
    calcOneSidedDistance(square, bad);
    ADD_FAILURE() << "an infinite vertex was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("target ('to') mesh"), std::string::npos) << error.what();
  }
  EXPECT_THROW(calcOneSidedDistance(bad, square), InputError);
  bad = square;
  bad.triangles(2, 1) = -1;
  EXPECT_THROW(calcHausdorffDistance(bad, square), InputError);
}

}  // namespace
}  // namespace jawsim::fem
