// Surface and tet-mesh checks on hand-built meshes with known defects.
#include <gtest/gtest.h>

#include <cmath>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;

TriMesh withoutTriangles(const TriMesh& mesh, std::vector<int> removed) {
  TriMesh result;
  result.vertices = mesh.vertices;
  result.triangles.resize(3, mesh.numTriangles() - static_cast<int>(removed.size()));
  int kept = 0;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    if (std::find(removed.begin(), removed.end(), t) == removed.end())
      result.triangles.col(kept++) = mesh.triangles.col(t);
  }
  return result;
}

TEST(CheckSurface, CubeIsClosedWithUnitVolumeAndAreaSix) {
  const SurfaceReport report = checkSurface(test::makeUnitCubeSurface());
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_EQ(report.boundary_edges, 0);
  EXPECT_EQ(report.nonmanifold_edges, 0);
  EXPECT_EQ(report.inconsistently_oriented_edges, 0);
  EXPECT_EQ(report.degenerate_triangles, 0);
  EXPECT_EQ(report.components, 1);
  EXPECT_NEAR(report.signed_volume, 1.0, 1e-14);
  EXPECT_NEAR(report.area, 6.0, 1e-14);
  requireClosedManifold(test::makeUnitCubeSurface(), "cube");  // does not throw
}

TEST(CheckSurface, IcosphereIsClosedAndOutward) {
  const double radius = 2.0;
  const TriMesh sphere = makeIcosphere(radius, 3, {10, -5, 3});
  const SurfaceReport report = checkSurface(sphere);
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_EQ(report.components, 1);
  const double exact = 4.0 / 3.0 * M_PI * radius * radius * radius;
  EXPECT_GT(report.signed_volume, 0.97 * exact);  // the inscribed polyhedron: a little less
  EXPECT_LT(report.signed_volume, exact);
}

TEST(CheckSurface, CubeWithOneFaceRemovedHasFourBoundaryEdges) {
  const TriMesh open_cube = withoutTriangles(test::makeUnitCubeSurface(), {0, 1});  // z = 0
  const SurfaceReport report = checkSurface(open_cube);
  EXPECT_FALSE(report.isClosedManifold());
  EXPECT_EQ(report.boundary_edges, 4);
  EXPECT_EQ(report.nonmanifold_edges, 0);
  EXPECT_EQ(report.inconsistently_oriented_edges, 0);
  expectInputError([&] { requireClosedManifold(open_cube, "open.obj"); },
                   {"open.obj", "4 boundary edges", "first boundary edge: vertices 0-1",
                    "used by 1 triangle", "close the holes"});
}

TEST(CheckSurface, FlippedTriangleGivesThreeInconsistentEdges) {
  TriMesh cube = test::makeUnitCubeSurface();
  std::swap(cube.triangles(1, 4), cube.triangles(2, 4));
  const SurfaceReport report = checkSurface(cube);
  EXPECT_FALSE(report.isClosedManifold());
  EXPECT_EQ(report.inconsistently_oriented_edges, 3);
  EXPECT_EQ(report.boundary_edges, 0);
  expectInputError([&] { requireClosedManifold(cube, "flipped.obj"); },
                   {"flipped.obj", "3 inconsistently oriented edges",
                    "first inconsistently oriented edge", "Re-Orient"});
}

TEST(CheckSurface, FanOfThreeTrianglesOnOneEdgeIsNonManifold) {
  TriMesh fan;
  fan.vertices.resize(3, 5);
  fan.vertices << 0, 0, 1, -1, 0,  //
      0, 0, 0, 0, 1,               //
      0, 1, 0, 0, 0;
  fan.triangles.resize(3, 3);
  fan.triangles << 0, 1, 0,  //
      1, 0, 1,               //
      2, 3, 4;
  const SurfaceReport report = checkSurface(fan);
  EXPECT_EQ(report.nonmanifold_edges, 1);
  EXPECT_EQ(report.boundary_edges, 6);
  EXPECT_EQ(report.components, 1);
  expectInputError([&] { requireClosedManifold(fan, "fan"); },
                   {"1 non-manifold edges", "first non-manifold edge: vertices 0-1",
                    "used by 3 triangles (0, 1, 2)"});
}

TEST(CheckSurface, DegenerateTrianglesAndComponentsAreCounted) {
  TriMesh cube = test::makeUnitCubeSurface();
  TriMesh two;
  two.vertices.resize(3, 16);
  two.vertices << cube.vertices, (cube.vertices.array() + 5.0).matrix();
  two.triangles.resize(3, 24);
  two.triangles << cube.triangles, (cube.triangles.array() + 8).matrix();
  SurfaceReport report = checkSurface(two);
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_EQ(report.components, 2);
  EXPECT_NEAR(report.signed_volume, 2.0, 1e-12);

  TriMesh sliver = cube;
  sliver.vertices.col(7) =
      sliver.vertices.col(6) + 1e-9 * (sliver.vertices.col(5) - sliver.vertices.col(6));
  report = checkSurface(sliver);  // x = 1 and y = 1 triangles with vertex 7 squashed flat
  EXPECT_GE(report.degenerate_triangles, 1);
  EXPECT_FALSE(report.isClosedManifold());

  TriMesh repeated = cube;
  repeated.triangles(2, 11) = repeated.triangles(1, 11);
  report = checkSurface(repeated);
  EXPECT_EQ(report.degenerate_triangles, 1);
}

TEST(CheckSurface, IndexOutOfRangeIsAnInputError) {
  TriMesh cube = test::makeUnitCubeSurface();
  cube.triangles(1, 5) = 8;
  expectInputError([&] { checkSurface(cube); }, {"triangle 5", "vertex index 8"});
  expectInputError([&] { requireClosedManifold(TriMesh{}, "empty"); }, {"empty", "no triangles"});
}

TEST(TetChecks, VolumesOfHandBuiltTets) {
  const TetMesh two = test::makeTwoTets();
  EXPECT_NEAR(calcTetSignedVolume(two, 0), 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(calcTetSignedVolume(two, 1), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(calcTetMeshVolume(two), 0.5, 1e-15);
  EXPECT_THROW(calcTetSignedVolume(two, 2), std::logic_error);
  const TetMesh box = makeBoxTetMesh({1, 2, 3}, {1.5, 2.25, 4}, {3, 2, 4});
  EXPECT_NEAR(calcTetMeshVolume(box), 0.5 * 0.25 * 1.0, 1e-14);
  requireValidTets(box, "box");
}

TEST(TetChecks, InvertedTetIsNamedByIndexAndNodes) {
  TetMesh mesh = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  std::swap(mesh.tets(2, 17), mesh.tets(3, 17));
  std::swap(mesh.tets(0, 30), mesh.tets(1, 30));
  const std::string nodes =
      std::to_string(mesh.tets(0, 17)) + ", " + std::to_string(mesh.tets(1, 17)) + ", " +
      std::to_string(mesh.tets(2, 17)) + ", " + std::to_string(mesh.tets(3, 17));
  expectInputError([&] { requireValidTets(mesh, "disk.vtu"); },
                   {"disk.vtu: tet 17", "tet 17 (nodes " + nodes + ") is inverted",
                    "2 inverted and 0 degenerate of 48", "swap two nodes"});
  mesh = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {2, 2, 2});
  for (int e = 0; e < mesh.numTets(); ++e) std::swap(mesh.tets(2, e), mesh.tets(3, e));
  expectInputError([&] { requireValidTets(mesh, "flipped.inp"); },
                   {"flipped.inp: tet 0", "48 inverted", "opposite orientation convention"});
}

TEST(TetChecks, DegenerateTetsAreNamed) {
  TetMesh flat = test::makeTwoTets();
  flat.nodes.col(4) = (flat.nodes.col(1) + flat.nodes.col(2) + flat.nodes.col(3)) / 3.0 +
                      Eigen::Vector3d::Constant(1e-13);  // on face (1, 2, 3) to 1e-13
  expectInputError([&] { requireValidTets(flat, "m"); },
                   {"m: tet 1", "is degenerate", "0 inverted and 1 degenerate"});
  TetMesh repeated = test::makeTwoTets();
  repeated.tets(3, 0) = repeated.tets(1, 0);
  expectInputError([&] { requireValidTets(repeated, "m"); },
                   {"m: tet 0", "nodes 0, 1, 2, 1", "degenerate"});
}

TEST(TetChecks, RangeFinitenessAndEmptinessAreChecked) {
  TetMesh mesh = test::makeTwoTets();
  mesh.tets(2, 1) = 5;
  expectInputError([&] { requireValidTets(mesh, "m"); }, {"m: tet 1", "node index 5", "[0, 5)"});
  mesh = test::makeTwoTets();
  mesh.nodes(1, 3) = std::nan("");
  expectInputError([&] { requireValidTets(mesh, "m"); }, {"m: node 3", "not finite"});
  expectInputError([&] { requireValidTets(TetMesh{}, "m"); }, {"m", "no tets"});
  mesh = test::makeTwoTets();
  mesh.nodes.conservativeResize(3, 7);  // two unreferenced nodes: fine
  mesh.nodes.col(5) << 9, 9, 9;
  mesh.nodes.col(6) << -9, 9, 9;
  requireValidTets(mesh, "m");
}

}  // namespace
}  // namespace jawsim::fem
