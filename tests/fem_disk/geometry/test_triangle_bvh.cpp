// TriangleBvh: the closest point it finds is the brute-force closest over all triangles, with
// and without a hint, with max_distance, on smooth surfaces, triangle soups and degenerate
// distributions; findTrianglesWithin returns exactly the brute-force set of triangles within a
// radius, in ascending order, without reallocating a vector that has capacity.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "fem_disk/geometry/surface_builders.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/geometry/triangle_bvh.h"

namespace jawsim::fem {
namespace {

// The closest distance over every triangle, with the same per-triangle routine.
double calcBruteForceDistance(const TriMesh& mesh, const Eigen::Vector3d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const TriangleClosestPoint r =
        calcClosestPointOnTriangle(p, mesh.vertices.col(mesh.triangles(0, t)), mesh.vertices.col(mesh.triangles(1, t)),
                                   mesh.vertices.col(mesh.triangles(2, t)));
    best = std::min(best, (p - r.point).norm());
  }
  return best;
}

// The answer describes a real point of its triangle at the stated distance.
void expectSelfConsistent(const TriMesh& mesh, const TriangleBvh::ClosestPoint& r, const Eigen::Vector3d& p) {
  ASSERT_GE(r.triangle, 0);
  ASSERT_LT(r.triangle, mesh.numTriangles());
  Eigen::Vector3d from_barycentric = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) from_barycentric += r.barycentric[k] * mesh.vertices.col(mesh.triangles(k, r.triangle));
  EXPECT_LT((from_barycentric - r.point).norm(), 1e-12);
  EXPECT_NEAR((p - r.point).norm(), r.distance, 1e-14);
}

TriMesh makeBumpySphere(int levels, std::mt19937& rng) {
  TriMesh mesh = test::makeIcosphere(1.0, levels);
  std::uniform_real_distribution<double> bump(-0.02, 0.02);
  for (int v = 0; v < mesh.numVertices(); ++v) mesh.vertices.col(v) *= 1.0 + bump(rng);
  return mesh;
}

// Queries near the surface (the contact use) and far from it.
Eigen::Vector3d makeQuery(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d direction = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)).normalized();
  const double radius = i % 3 == 0 ? 3.0 * (unit(rng) + 1.0) : 1.0 + 0.1 * unit(rng);
  return radius * direction;
}

TEST(TriangleBvh, MatchesBruteForceOnASurfaceWithAndWithoutHints) {
  std::mt19937 rng(7);
  const TriMesh mesh = makeBumpySphere(4, rng);  // 5120 triangles
  const TriangleBvh bvh(mesh);
  EXPECT_EQ(bvh.numTriangles(), mesh.numTriangles());
  EXPECT_LE(bvh.getDepth(), TriangleBvh::kMaxDepth);
  std::uniform_int_distribution<int> any_triangle(0, mesh.numTriangles() - 1);
  int previous = -1, checked = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p = makeQuery(rng, i);
    const double expected = calcBruteForceDistance(mesh, p);
    const TriangleBvh::ClosestPoint plain = bvh.findClosestPoint(p);
    const TriangleBvh::ClosestPoint random_hint = bvh.findClosestPoint(p, any_triangle(rng));
    const TriangleBvh::ClosestPoint warm = bvh.findClosestPoint(p, previous);
    EXPECT_DOUBLE_EQ(plain.distance, expected) << "query " << p.transpose();
    EXPECT_DOUBLE_EQ(random_hint.distance, expected) << "query " << p.transpose();
    EXPECT_DOUBLE_EQ(warm.distance, expected) << "query " << p.transpose();
    expectSelfConsistent(mesh, plain, p);
    expectSelfConsistent(mesh, random_hint, p);
    previous = warm.triangle;
    ++checked;
  }
  EXPECT_EQ(checked, 3000);
}

TEST(TriangleBvh, MaxDistanceReturnsTheClosestWithinItOrNothing) {
  std::mt19937 rng(11);
  const TriMesh mesh = makeBumpySphere(3, rng);
  const TriangleBvh bvh(mesh);
  std::uniform_real_distribution<double> limit(0.0, 0.3);
  int found = 0, not_found = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p = makeQuery(rng, i);
    const double expected = calcBruteForceDistance(mesh, p);
    const double max_distance = limit(rng);
    const TriangleBvh::ClosestPoint r = bvh.findClosestPoint(p, i % 2 == 0 ? -1 : i % mesh.numTriangles(), max_distance);
    if (expected <= max_distance) {
      ASSERT_GE(r.triangle, 0) << "query " << p.transpose() << " max " << max_distance;
      EXPECT_DOUBLE_EQ(r.distance, expected);
      ++found;
    } else {
      EXPECT_EQ(r.triangle, -1) << "query " << p.transpose() << " max " << max_distance;
      EXPECT_TRUE(std::isinf(r.distance));
      EXPECT_TRUE(r.point.hasNaN());
      ++not_found;
    }
  }
  EXPECT_GT(found, 300);
  EXPECT_GT(not_found, 300);
  // A triangle exactly at max_distance counts; max_distance 0 finds points on the surface.
  const Eigen::Vector3d vertex = mesh.vertices.col(0);
  EXPECT_GE(bvh.findClosestPoint(vertex, -1, 0.0).triangle, 0);
}

TEST(TriangleBvh, MatchesBruteForceOnATriangleSoupWithSlivers) {
  std::mt19937 rng(3);
  const TriMesh soup = test::makeTriangleSoup(2000, 0.2, rng);
  const TriangleBvh bvh(soup);
  std::uniform_real_distribution<double> unit(-0.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(unit(rng), unit(rng), unit(rng));
    const TriangleBvh::ClosestPoint r = bvh.findClosestPoint(p, i % 5 == 0 ? i : -1);
    EXPECT_DOUBLE_EQ(r.distance, calcBruteForceDistance(soup, p));
    expectSelfConsistent(soup, r, p);
  }
}

TEST(TriangleBvh, StaysShallowAndCorrectOnDegenerateDistributions) {
  // (1) 4000 copies of one triangle: every centroid coincides, so no split separates them.
  TriMesh copies;
  copies.vertices = (Eigen::Matrix3Xd(3, 3) << 0, 1, 0, 0, 0, 1, 0, 0, 0).finished();
  copies.triangles = Eigen::Matrix3Xi::Zero(3, 4000);
  copies.triangles.row(1).setConstant(1);
  copies.triangles.row(2).setConstant(2);
  const TriangleBvh copies_bvh(copies);
  EXPECT_LE(copies_bvh.getDepth(), 16);
  EXPECT_NEAR(copies_bvh.findClosestPoint({0.25, 0.25, 2}).distance, 2.0, 1e-15);

  // (2) Triangles at geometrically shrinking positions x = 0.97^i: a SAH would peel one
  // triangle per level; the median fallback must bound the depth.
  const int count = 3000;
  TriMesh geometric;
  geometric.vertices.resize(3, 3 * count);
  geometric.triangles.resize(3, count);
  for (int i = 0; i < count; ++i) {
    const double x = std::pow(0.97, i), size = 0.01 * x;
    geometric.vertices.col(3 * i) = Eigen::Vector3d(x, 0, 0);
    geometric.vertices.col(3 * i + 1) = Eigen::Vector3d(x + size, 0, 0);
    geometric.vertices.col(3 * i + 2) = Eigen::Vector3d(x, size, 0);
    geometric.triangles.col(i) = Eigen::Vector3i(3 * i, 3 * i + 1, 3 * i + 2);
  }
  const TriangleBvh geometric_bvh(geometric);
  EXPECT_LE(geometric_bvh.getDepth(), TriangleBvh::kMaxDepth);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-0.1, 1.1);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(unit(rng), unit(rng) * 0.1, unit(rng) * 0.1);
    EXPECT_DOUBLE_EQ(geometric_bvh.findClosestPoint(p).distance, calcBruteForceDistance(geometric, p));
  }
}

TEST(TriangleBvh, ASingleTriangleAndTheBounds) {
  TriMesh one;
  one.vertices = (Eigen::Matrix3Xd(3, 3) << 0, 2, 0, 0, 0, 2, 1, 1, 1).finished();
  one.triangles = Eigen::Matrix3Xi(3, 1);
  one.triangles << 0, 1, 2;
  const TriangleBvh bvh(one);
  EXPECT_EQ(bvh.numNodes(), 1);
  EXPECT_EQ(bvh.getDepth(), 1);
  EXPECT_EQ(bvh.getBoundsMin(), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(bvh.getBoundsMax(), Eigen::Vector3d(2, 2, 1));
  const TriangleBvh::ClosestPoint r = bvh.findClosestPoint({0.5, 0.5, -2});
  EXPECT_EQ(r.triangle, 0);
  EXPECT_EQ(r.feature, TriangleFeature::kFace);
  EXPECT_NEAR(r.distance, 3.0, 1e-15);
  EXPECT_NEAR((r.barycentric - Eigen::Vector3d(0.5, 0.25, 0.25)).norm(), 0.0, 1e-15);
}

TEST(TriangleBvh, BadInputIsAnInputError) {
  EXPECT_THROW(TriangleBvh(TriMesh{}), InputError);
  TriMesh mesh = test::makeIcosphere(1.0, 1);
  TriMesh bad_index = mesh;
  bad_index.triangles(1, 7) = mesh.numVertices();
  EXPECT_THROW(TriangleBvh{bad_index}, InputError);
  TriMesh non_finite = mesh;
  const int bad_vertex = mesh.triangles(0, 3);
  non_finite.vertices(2, bad_vertex) = std::numeric_limits<double>::quiet_NaN();
  try {
    TriangleBvh{non_finite};
    ADD_FAILURE() << "a NaN vertex was accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("vertex " + std::to_string(bad_vertex)), std::string::npos) << error.what();
  }
  const TriangleBvh bvh(mesh);
  EXPECT_THROW(bvh.findClosestPoint({0, 0, std::numeric_limits<double>::infinity()}), InputError);
  EXPECT_THROW(bvh.findClosestPoint({0, 0, 0}, mesh.numTriangles()), InputError);
  EXPECT_THROW(bvh.findClosestPoint({0, 0, 0}, -2), InputError);
  EXPECT_THROW(bvh.findClosestPoint({0, 0, 0}, -1, -1.0), InputError);
  EXPECT_THROW(bvh.findClosestPoint({0, 0, 0}, -1, std::numeric_limits<double>::quiet_NaN()), InputError);
}

// Every triangle at distance ≤ radius from p, by brute force, in ascending order.
std::vector<int> calcBruteForceWithin(const TriMesh& mesh, const Eigen::Vector3d& p, double radius) {
  std::vector<int> within;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const TriangleClosestPoint r =
        calcClosestPointOnTriangle(p, mesh.vertices.col(mesh.triangles(0, t)), mesh.vertices.col(mesh.triangles(1, t)),
                                   mesh.vertices.col(mesh.triangles(2, t)));
    if ((p - r.point).squaredNorm() <= radius * radius) within.push_back(t);
  }
  return within;
}

TEST(TriangleBvh, FindTrianglesWithinMatchesBruteForce) {
  std::mt19937 rng(17);
  const TriMesh mesh = makeBumpySphere(4, rng);  // 5120 triangles
  const TriangleBvh bvh(mesh);
  std::uniform_real_distribution<double> radius_of(0.0, 0.6);
  std::vector<int> found;
  int total = 0, empty = 0;
  for (int i = 0; i < 1500; ++i) {
    const Eigen::Vector3d p = makeQuery(rng, i);
    const double radius = radius_of(rng);
    bvh.findTrianglesWithin(p, radius, &found);
    const std::vector<int> expected = calcBruteForceWithin(mesh, p, radius);
    ASSERT_EQ(found, expected) << "query " << p.transpose() << " radius " << radius;
    total += static_cast<int>(found.size());
    if (found.empty()) ++empty;
  }
  EXPECT_GT(total, 20000);  // many non-trivial answers …
  EXPECT_GT(empty, 100);    // … and many empty ones (far queries)
  // +∞ returns the whole mesh; radius 0 at a vertex returns the triangles sharing it.
  bvh.findTrianglesWithin(Eigen::Vector3d(5, -3, 2), std::numeric_limits<double>::infinity(), &found);
  EXPECT_EQ(static_cast<int>(found.size()), mesh.numTriangles());
  const Eigen::Vector3d vertex = mesh.vertices.col(0);
  bvh.findTrianglesWithin(vertex, 0.0, &found);
  EXPECT_EQ(found, calcBruteForceWithin(mesh, vertex, 0.0));
  EXPECT_EQ(found.size(), 5u);  // an icosahedron vertex: valence 5
}

TEST(TriangleBvh, FindTrianglesWithinOnATriangleSoupAndWithoutReallocation) {
  std::mt19937 rng(23);
  const TriMesh soup = test::makeTriangleSoup(2000, 0.2, rng);
  const TriangleBvh bvh(soup);
  std::uniform_real_distribution<double> unit(-0.5, 1.5);
  std::vector<int> found;
  found.reserve(static_cast<size_t>(soup.numTriangles()));
  const int* const storage = found.data();
  found.push_back(-7);  // stale content must be cleared
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d p(unit(rng), unit(rng), unit(rng));
    const double radius = 0.3 * (unit(rng) + 0.5);
    bvh.findTrianglesWithin(p, radius, &found);
    ASSERT_EQ(found, calcBruteForceWithin(soup, p, radius)) << "query " << p.transpose();
  }
  EXPECT_EQ(found.data(), storage);  // the reserved storage was reused, never reallocated
  EXPECT_THROW(bvh.findTrianglesWithin({0, 0, std::numeric_limits<double>::quiet_NaN()}, 1.0, &found), InputError);
  EXPECT_THROW(bvh.findTrianglesWithin({0, 0, 0}, -1.0, &found), InputError);
  EXPECT_THROW(bvh.findTrianglesWithin({0, 0, 0}, std::numeric_limits<double>::quiet_NaN(), &found), InputError);
  EXPECT_THROW(bvh.findTrianglesWithin({0, 0, 0}, 1.0, nullptr), InputError);
}

}  // namespace
}  // namespace jawsim::fem
