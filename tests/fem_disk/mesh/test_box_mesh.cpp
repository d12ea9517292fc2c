// Structured box tet meshes: counts, positive tets, conformity, exact corners, bad input.
#include <gtest/gtest.h>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"

namespace jawsim::fem {
namespace {

TEST(BoxMesh, CountsVolumesAndOrientation) {
  const Eigen::Vector3d lower(0.1, -0.2, 0.3), upper(0.4, 0.5, 0.35);
  const TetMesh mesh = makeBoxTetMesh(lower, upper, {3, 4, 2});
  EXPECT_EQ(mesh.numNodes(), 4 * 5 * 3);
  EXPECT_EQ(mesh.numTets(), 6 * 3 * 4 * 2);
  const double hex_volume = (upper - lower).prod() / 24.0;
  for (int e = 0; e < mesh.numTets(); ++e) {
    EXPECT_NEAR(calcTetSignedVolume(mesh, e), hex_volume / 6.0, 1e-15) << "tet " << e;
  }
  requireValidTets(mesh, "box");
  EXPECT_EQ(mesh.nodes.col(mesh.numNodes() - 1), upper);  // exact, not accumulated
  EXPECT_EQ(mesh.nodes.col(0), lower);
  EXPECT_LT((mesh.nodes.col(1 + 4 * (2 + 5 * 1)) - Eigen::Vector3d(0.2, 0.15, 0.325)).norm(), 1e-15)
      << "node (i, j, k) = (1, 2, 1) is at index i + (nx+1)(j + (ny+1)k)";
}

TEST(BoxMesh, HexesAreSplitConformingly) {
  // A non-conforming split would leave internal faces used once: extra "surface" triangles.
  const TetMesh mesh = makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {3, 3, 3});
  const ExtractedSurface extracted = extractSurface(mesh);
  EXPECT_EQ(extracted.surface.numTriangles(), 6 * 9 * 2);
  EXPECT_TRUE(checkSurface(extracted.surface).isClosedManifold());
}

TEST(BoxMesh, TooManyTetsAreRefusedWithoutOverflow) {
  // 6·1000³ = 6e9 overflows int; 6·2000·2000·2000 wraps to a small positive number in 32 bits.
  for (const Eigen::Vector3i& divisions :
       {Eigen::Vector3i(1000, 1000, 1000), Eigen::Vector3i(2000, 2000, 2000),
        Eigen::Vector3i(1000, 1000, 4), Eigen::Vector3i(2147483647, 2147483647, 2147483647)}) {
    test::expectInputError([&] { makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, divisions); },
                           {"makeBoxTetMesh", "tets, more than the 20000000", "fewer divisions"});
  }
}

TEST(BoxMesh, BadArgumentsAreRefused) {
  test::expectInputError(
      [] {
        makeBoxTetMesh({0, 0, 0}, {1, 0, 1}, {1, 1, 1});
      },
      {"makeBoxTetMesh", "empty", "lower < upper"});
  test::expectInputError(
      [] {
        makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {1, 0, 1});
      },
      {"makeBoxTetMesh", "at least 1"});
  test::expectInputError([] { makeBoxTetMesh({0, 0, 0}, {1, NAN, 1}, {1, 1, 1}); }, {"not finite"});
}

}  // namespace
}  // namespace jawsim::fem
