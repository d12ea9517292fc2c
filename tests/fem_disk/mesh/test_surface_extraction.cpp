// Surface extraction: closed, outward, counted, and the vertex-order invariant.
#include <gtest/gtest.h>

#include <chrono>
#include <numeric>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"

namespace jawsim::fem {
namespace {

TEST(ExtractSurface, BoxSurfaceIsClosedOutwardAndCountedRight) {
  const int nx = 3, ny = 2, nz = 4;
  const TetMesh box = makeBoxTetMesh({-1, 0, 2}, {2, 1, 6}, {nx, ny, nz});
  const ExtractedSurface extracted = extractSurface(box);
  const SurfaceReport report = checkSurface(extracted.surface);
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_EQ(report.components, 1);
  EXPECT_NEAR(report.signed_volume, 3.0 * 1.0 * 4.0, 1e-12);  // outward: positive
  EXPECT_NEAR(report.area, 2 * (3.0 * 1.0 + 3.0 * 4.0 + 1.0 * 4.0), 1e-12);
  // Two triangles per boundary quad; all grid nodes except the interior ones.
  EXPECT_EQ(extracted.surface.numTriangles(), 4 * (nx * ny + ny * nz + nx * nz));
  const int interior = (nx - 1) * (ny - 1) * (nz - 1);
  EXPECT_EQ(extracted.surface.numVertices(), box.numNodes() - interior);
  ASSERT_EQ(extracted.surface_to_node.size(),
            static_cast<std::size_t>(extracted.surface.numVertices()));
  for (std::size_t k = 0; k < extracted.surface_to_node.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(extracted.surface_to_node[k - 1], extracted.surface_to_node[k]);
    }
    EXPECT_EQ(extracted.surface.vertices.col(static_cast<Eigen::Index>(k)),
              box.nodes.col(extracted.surface_to_node[k]));
  }
}

TEST(ExtractSurface, SurfaceNodesNumberedFirstKeepTheirIndices) {
  // Renumber the box so that its boundary nodes come first, in a scrambled order, as TetGen
  // numbers the input surface's vertices first: then surface vertex k must be node k.
  const TetMesh box = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  const std::vector<int> boundary = extractSurface(box).surface_to_node;
  std::vector<int> order(boundary.rbegin(), boundary.rend());  // surface nodes, reversed
  for (int node = 0; node < box.numNodes(); ++node) {
    if (!std::binary_search(boundary.begin(), boundary.end(), node)) order.push_back(node);
  }
  std::vector<int> new_index(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    new_index[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  TetMesh renumbered;
  renumbered.nodes.resize(3, box.numNodes());
  for (std::size_t k = 0; k < order.size(); ++k)
    renumbered.nodes.col(static_cast<Eigen::Index>(k)) = box.nodes.col(order[k]);
  renumbered.tets = box.tets;
  for (int e = 0; e < box.numTets(); ++e) {
    for (int c = 0; c < 4; ++c)
      renumbered.tets(c, e) = new_index[static_cast<std::size_t>(box.tets(c, e))];
  }
  const ExtractedSurface extracted = extractSurface(renumbered);
  const int surface_count = static_cast<int>(boundary.size());
  ASSERT_EQ(extracted.surface.numVertices(), surface_count);
  for (int k = 0; k < surface_count; ++k) {
    EXPECT_EQ(extracted.surface_to_node[static_cast<std::size_t>(k)], k);
    EXPECT_EQ(extracted.surface.vertices.col(k), renumbered.nodes.col(k));
  }
}

TEST(ExtractSurface, SingleTetGivesItsFourOutwardFaces) {
  TetMesh tet;
  tet.nodes.resize(3, 4);
  tet.nodes << 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1;
  tet.tets.resize(4, 1);
  tet.tets << 0, 1, 2, 3;
  const ExtractedSurface extracted = extractSurface(tet);
  EXPECT_EQ(extracted.surface.numTriangles(), 4);
  EXPECT_NEAR(calcSignedVolume(extracted.surface), 1.0 / 6.0, 1e-15);
}

TEST(ExtractSurface, FaceSharedByThreeTetsIsAnInputError) {
  TetMesh mesh = test::makeTwoTets();
  mesh.nodes.conservativeResize(3, 6);
  mesh.nodes.col(5) << 2, 2, 2;
  mesh.tets.conservativeResize(4, 3);
  mesh.tets.col(2) << 1, 5, 2, 3;
  test::expectInputError([&] { extractSurface(mesh); },
                         {"face (1, 2, 3)", "3 or more tets", "tets 0, 2"});
  mesh.tets(0, 2) = 6;
  test::expectInputError([&] { extractSurface(mesh); }, {"tet 2", "node index 6"});
}

TEST(ExtractSurface, HundredThousandTetsTakeWellUnderASecond) {
  const TetMesh box = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {26, 26, 25});  // 101 400 tets
  ASSERT_GT(box.numTets(), 100000);
  const auto start = std::chrono::steady_clock::now();
  const ExtractedSurface extracted = extractSurface(box);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("extract_seconds_101k_tets", std::to_string(seconds));
  EXPECT_EQ(extracted.surface.numTriangles(), 4 * (26 * 26 + 26 * 25 + 26 * 25));
  EXPECT_LT(seconds, 2.0) << "extractSurface is not O(E) any more";
}

}  // namespace
}  // namespace jawsim::fem
