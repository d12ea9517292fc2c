// Closest point on a triangle (Ericson 2004, §5.1.5) against two independent references:
// dense sampling of the triangle, and an exact "projection or nearest edge" formula.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/geometry/closest_point_triangle.h"

namespace jawsim::fem {
namespace {

// A triangle in general position: the planar (a, b, c) below, rotated and moved.
struct PlacedTriangle {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d offset;
  Eigen::Vector3d place(const Eigen::Vector3d& local) const { return rotation * local + offset; }
};

PlacedTriangle makePlacement() {
  return {Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix(),
          Eigen::Vector3d(0.3, -1.2, 2.5)};
}

// Smallest distance from p to points of a barycentric grid with `n` divisions per edge, and
// the grid's resolution (no point of the triangle is farther than that from a grid point).
struct SampledDistance {
  double distance;
  double resolution;
};
SampledDistance calcSampledDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                    const Eigen::Vector3d& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const Eigen::Vector3d x = a + (static_cast<double>(i) / n) * (b - a) + (static_cast<double>(j) / n) * (c - a);
      best = std::min(best, (p - x).norm());
    }
  }
  const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
  return {best, longest / n};
}

// Exact reference written differently from Ericson's region tests: the projection onto the
// plane when it falls inside (barycentrics from the 2×2 normal equations), else the nearest
// of the three segment projections.
Eigen::Vector3d calcReferenceClosestPoint(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  Eigen::Matrix2d gram;
  gram << e1.dot(e1), e1.dot(e2), e1.dot(e2), e2.dot(e2);
  const Eigen::Vector2d st = gram.inverse() * Eigen::Vector2d(e1.dot(p - a), e2.dot(p - a));
  if (st[0] >= 0 && st[1] >= 0 && st[0] + st[1] <= 1) return a + st[0] * e1 + st[1] * e2;
  auto on_segment = [&](const Eigen::Vector3d& s, const Eigen::Vector3d& t) {
    const double u = std::clamp((p - s).dot(t - s) / (t - s).squaredNorm(), 0.0, 1.0);
    return Eigen::Vector3d(s + u * (t - s));
  };
  Eigen::Vector3d best = on_segment(a, b);
  for (const Eigen::Vector3d& candidate : {on_segment(b, c), on_segment(c, a)}) {
    if ((p - candidate).norm() < (p - best).norm()) best = candidate;
  }
  return best;
}

void expectConsistent(const TriangleClosestPoint& r, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
  EXPECT_NEAR(r.barycentric.sum(), 1.0, 1e-14);
  EXPECT_GE(r.barycentric.minCoeff(), -1e-14);
  const Eigen::Vector3d from_barycentric = r.barycentric[0] * a + r.barycentric[1] * b + r.barycentric[2] * c;
  EXPECT_LT((from_barycentric - r.point).norm(), 1e-13);
}

TEST(ClosestPointTriangle, EachOfTheSevenVoronoiRegionsMatchesDenseSampling) {
  const PlacedTriangle placement = makePlacement();
  const Eigen::Vector3d a = placement.place({0, 0, 0});
  const Eigen::Vector3d b = placement.place({2, 0, 0});
  const Eigen::Vector3d c = placement.place({0.5, 1.5, 0});
  struct Case {
    Eigen::Vector3d local_query;
    TriangleFeature feature;
  };
  // Local coordinates: the triangle is in z = 0; each query is offset off the plane too.
  const Case cases[] = {
      {{-0.3, -0.4, 0.5}, TriangleFeature::kVertexA},
      {{2.5, -0.2, -0.3}, TriangleFeature::kVertexB},
      {{0.4, 2.1, 0.2}, TriangleFeature::kVertexC},
      {{1.0, -0.5, 0.3}, TriangleFeature::kEdgeAB},
      {{1.25 + 0.3, 0.75 + 0.3, -0.4}, TriangleFeature::kEdgeBC},
      {{0.25 - 0.3, 0.75 + 0.1, 0.2}, TriangleFeature::kEdgeCA},
      {{0.8, 0.5, 0.7}, TriangleFeature::kFace},
  };
  int checked = 0;
  for (const Case& test_case : cases) {
    const Eigen::Vector3d p = placement.place(test_case.local_query);
    const TriangleClosestPoint result = calcClosestPointOnTriangle(p, a, b, c);
    EXPECT_EQ(result.feature, test_case.feature) << "query " << test_case.local_query.transpose();
    expectConsistent(result, a, b, c);
    const double distance = (p - result.point).norm();
    const SampledDistance sampled = calcSampledDistance(p, a, b, c, 600);
    // Exact ≤ any sample's distance; and a sample lies within one grid resolution of the point.
    EXPECT_LE(distance, sampled.distance + 1e-12);
    EXPECT_GE(distance, sampled.distance - sampled.resolution);
    EXPECT_NEAR(distance, (p - calcReferenceClosestPoint(p, a, b, c)).norm(), 1e-13);
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST(ClosestPointTriangle, VertexAndEdgeRegionsGiveExactCornersAndEdgeParameters) {
  const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  const TriangleClosestPoint at_b = calcClosestPointOnTriangle({3, -1, 5}, a, b, c);
  EXPECT_EQ(at_b.feature, TriangleFeature::kVertexB);
  EXPECT_EQ(at_b.point, b);
  EXPECT_EQ(at_b.barycentric, Eigen::Vector3d(0, 1, 0));
  const TriangleClosestPoint on_bc = calcClosestPointOnTriangle({1.5, 1.5, -2}, a, b, c);
  EXPECT_EQ(on_bc.feature, TriangleFeature::kEdgeBC);
  EXPECT_NEAR((on_bc.point - Eigen::Vector3d(1, 1, 0)).norm(), 0, 1e-15);
  EXPECT_NEAR((on_bc.barycentric - Eigen::Vector3d(0, 0.5, 0.5)).norm(), 0, 1e-15);
  const TriangleClosestPoint inside = calcClosestPointOnTriangle({0.5, 0.25, 3}, a, b, c);
  EXPECT_EQ(inside.feature, TriangleFeature::kFace);
  EXPECT_NEAR((inside.barycentric - Eigen::Vector3d(0.625, 0.25, 0.125)).norm(), 0, 1e-15);
}

TEST(ClosestPointTriangle, RandomQueriesAgreeWithTheIndependentReference) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> normal(0.0, 1.0);
  auto random_point = [&](double scale) -> Eigen::Vector3d { return Eigen::Vector3d(normal(rng), normal(rng), normal(rng)) * scale; };
  int face = 0, edge = 0, vertex = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Eigen::Vector3d a = random_point(1), b = random_point(1), c = random_point(1);
    const Eigen::Vector3d p = random_point(1.5);
    const TriangleClosestPoint result = calcClosestPointOnTriangle(p, a, b, c);
    expectConsistent(result, a, b, c);
    const Eigen::Vector3d reference = calcReferenceClosestPoint(p, a, b, c);
    const double scale = 1.0 + (p - a).norm();
    EXPECT_NEAR((p - result.point).norm(), (p - reference).norm(), 1e-12 * scale);
    EXPECT_LT((result.point - reference).norm(), 1e-8 * scale);
    switch (result.feature) {
      case TriangleFeature::kFace: ++face; break;
      case TriangleFeature::kEdgeAB: case TriangleFeature::kEdgeBC: case TriangleFeature::kEdgeCA: ++edge; break;
      default: ++vertex;
    }
  }
  // Every kind of region was exercised, not only the easy one.
  EXPECT_GT(face, 200);
  EXPECT_GT(edge, 200);
  EXPECT_GT(vertex, 200);
}

TEST(ClosestPointTriangle, DegenerateTrianglesFallBackToTheirEdges) {
  // Collinear: c between a and b. The closest point lies on the segment [a, b].
  const Eigen::Vector3d a(0, 0, 0), b(4, 0, 0), c(1, 0, 0);
  const Eigen::Vector3d p(2.5, 1.0, 1.0);
  const TriangleClosestPoint collinear = calcClosestPointOnTriangle(p, a, b, c);
  ASSERT_TRUE(collinear.point.allFinite());
  EXPECT_NEAR((collinear.point - Eigen::Vector3d(2.5, 0, 0)).norm(), 0, 1e-14);
  expectConsistent(collinear, a, b, c);
  // All three corners coincide.
  const Eigen::Vector3d q(1, 2, 3);
  const TriangleClosestPoint point = calcClosestPointOnTriangle(p, q, q, q);
  ASSERT_TRUE(point.point.allFinite());
  EXPECT_EQ(point.point, q);
  EXPECT_NEAR(point.barycentric.sum(), 1.0, 1e-15);
  // Nearly collinear (the angle at a is 1e-10 rad, where a plane projection is meaningless):
  // the triangle is within 1e-10 of the segment [a, b], whose distance from p is √2.
  const Eigen::Vector3d c_near(1, 1e-10, 0);
  const TriangleClosestPoint near = calcClosestPointOnTriangle(p, a, b, c_near);
  EXPECT_NEAR((p - near.point).norm(), std::sqrt(2.0), 1e-9);
  expectConsistent(near, a, b, c_near);
}

}  // namespace
}  // namespace jawsim::fem
