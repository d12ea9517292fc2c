// Meshing through the tetgen program: validity, volume, surface and vertex-order preservation,
// refusals. Skipped when the program is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"

namespace jawsim::fem {
namespace {

class TetgenMesher : public ::testing::Test {
 protected:
  void SetUp() override {
    executable_ = JAWSIM_TETGEN_EXECUTABLE;
    if (executable_.empty() || !std::filesystem::exists(executable_)) {
      GTEST_SKIP()
          << "the tetgen program was not found at configure time (Debian: apt-get install tetgen)";
    }
  }
  TetgenOptions options() const {
    TetgenOptions o;
    o.executable = executable_;
    return o;
  }
  std::string executable_;
};

TEST_F(TetgenMesher, IcosphereGivesAValidMeshWithTheSurfacePreservedExactly) {
  const TriMesh sphere = makeIcosphere(1.7, 3, {0.3, -0.2, 5.0});
  TetgenOptions o = options();
  o.min_radius_edge_ratio = 1.5;
  o.max_volume = 0.01;
  TetgenRun run;
  const TetMesh mesh = meshWithTetgen(sphere, o, "icosphere", &run);
  RecordProperty("tets", mesh.numTets());
  EXPECT_NE(run.command_line.find(" -pq1.5a0.01YzFQ "), std::string::npos) << run.command_line;
  EXPECT_EQ(run.num_surface_vertices, sphere.numVertices());
  EXPECT_EQ(run.num_added_nodes, mesh.numNodes() - sphere.numVertices());
  EXPECT_GT(run.num_added_nodes, 0) << "the volume bound must have refined the interior";
  requireValidTets(mesh, "tetgen result");
  EXPECT_NEAR(calcTetMeshVolume(mesh), calcSignedVolume(sphere), 1e-12 * calcSignedVolume(sphere));
  // -Y forbids splitting boundary triangles, so only tets away from the surface must obey the
  // volume bound.
  int interior_tets = 0;
  for (int e = 0; e < mesh.numTets(); ++e) {
    if (mesh.tets.col(e).minCoeff() < sphere.numVertices()) continue;
    ++interior_tets;
    ASSERT_LE(calcTetSignedVolume(mesh, e), 0.01 * (1 + 1e-9)) << "tet " << e;
  }
  EXPECT_GT(interior_tets, 0);

  // Node k is input vertex k, bit for bit.
  EXPECT_EQ(mesh.nodes.leftCols(sphere.numVertices()), sphere.vertices);
  // The boundary is the input surface: same vertices in the same order, same triangles.
  const ExtractedSurface extracted = extractSurface(mesh);
  EXPECT_TRUE(checkSurface(extracted.surface).isClosedManifold());
  ASSERT_EQ(extracted.surface.numVertices(), sphere.numVertices());
  EXPECT_EQ(extracted.surface.vertices, sphere.vertices);
  EXPECT_EQ(test::canonicalTriangles(extracted.surface.triangles),
            test::canonicalTriangles(sphere.triangles));
}

TEST_F(TetgenMesher, DefaultOptionsAndNoRefinement) {
  const TriMesh sphere = makeIcosphere(1.0, 2);
  TetgenRun run;
  const TetMesh quality = meshWithTetgen(sphere, TetgenOptions{}, "sphere", &run);
  EXPECT_EQ(run.command_line.rfind(executable_ + " -pq2YzFQ ", 0), 0u)
      << "an empty executable must run the tetgen found at configure time: " << run.command_line;
  TetgenOptions plain = options();
  plain.min_radius_edge_ratio = 0;
  plain.preserve_surface = false;
  const TetMesh coarse = meshWithTetgen(sphere, plain, "sphere", &run);
  EXPECT_NE(run.command_line.find(" -pzFQ "), std::string::npos) << run.command_line;
  EXPECT_EQ(coarse.numNodes(), sphere.numVertices())
      << "-p alone adds no points to a convex surface";
  for (const TetMesh* mesh : {&quality, &coarse}) {
    requireValidTets(*mesh, "sphere");
    EXPECT_NEAR(calcTetMeshVolume(*mesh), calcSignedVolume(sphere), 1e-12);
    EXPECT_EQ(mesh->nodes.leftCols(sphere.numVertices()), sphere.vertices);
  }
}

TEST_F(TetgenMesher, OpenSurfaceIsRefusedBeforeRunningTetgen) {
  TriMesh open_cube = test::makeUnitCubeSurface();
  open_cube.triangles.conservativeResize(3, 11);
  TetgenOptions o = options();
  o.executable = "/nonexistent/tetgen";  // proves the check comes first
  test::expectInputError(
      [&] { meshWithTetgen(open_cube, o, "cube.obj"); },
      {"cube.obj", "not a closed", "3 boundary edges", "first boundary edge", "close the holes"});
}

TEST_F(TetgenMesher, UnusedVerticesAndBadOptionsAreRefused) {
  TriMesh cube = test::makeUnitCubeSurface();
  cube.vertices.conservativeResize(3, 9);
  cube.vertices.col(8) << 0.5, 0.5, 0.5;
  test::expectInputError([&] { meshWithTetgen(cube, options(), "cube.obj"); },
                         {"cube.obj", "surface vertex 8 is used by no triangle"});
  TetgenOptions o = options();
  o.min_radius_edge_ratio = 0.8;
  test::expectInputError([&] { meshWithTetgen(test::makeUnitCubeSurface(), o, "cube.obj"); },
                         {"cube.obj: min_radius_edge_ratio", "below 1"});
  o = options();
  o.max_volume = NAN;
  test::expectInputError([&] { meshWithTetgen(test::makeUnitCubeSurface(), o, "cube.obj"); },
                         {"max_volume", "not finite"});
}

TEST_F(TetgenMesher, MissingOrFailingProgramIsReported) {
  TetgenOptions o = options();
  o.executable = "/nonexistent/bin/tetgen";
  test::expectInputError([&] { meshWithTetgen(test::makeUnitCubeSurface(), o, "cube.obj"); },
                         {"cube.obj", "cannot run the TetGen program '/nonexistent/bin/tetgen'",
                          "apt-get install tetgen"});
  o.executable = "false";  // runs, exits with status 1, writes nothing
  test::expectInputError([&] { meshWithTetgen(test::makeUnitCubeSurface(), o, "cube.obj"); },
                         {"cube.obj", "TetGen failed", "exited with status 1"});
}

TEST_F(TetgenMesher, SelfIntersectingSurfaceGivesTetgensOwnMessage) {
  // Two overlapping closed cubes in one surface: closed and manifold edge-wise, but the facets
  // intersect, which only TetGen detects.
  const TriMesh cube = test::makeUnitCubeSurface();
  TriMesh two;
  two.vertices.resize(3, 16);
  two.vertices << cube.vertices, (cube.vertices.array() + 0.5).matrix();
  two.triangles.resize(3, 24);
  two.triangles << cube.triangles, (cube.triangles.array() + 8).matrix();
  const std::string message = test::expectInputError(
      [&] { meshWithTetgen(two, options(), "overlap.obj"); }, {"overlap.obj", "TetGen failed"});
  EXPECT_NE(message.find("its output ends"), std::string::npos);
}

TEST_F(TetgenMesher, TemporaryFilesAreRemovedAndTmpdirIsHonoured) {
  test::ScratchDirectory tmp;
  const char* previous = std::getenv("TMPDIR");
  const std::string saved = previous != nullptr ? previous : "";
  ::setenv("TMPDIR", tmp.path().c_str(), 1);
  meshWithTetgen(makeIcosphere(1.0, 1), options(), "sphere");
  TetgenOptions failing = options();
  failing.executable = "false";
  EXPECT_THROW(meshWithTetgen(test::makeUnitCubeSurface(), failing, "cube"), InputError);
  if (previous != nullptr) {
    ::setenv("TMPDIR", saved.c_str(), 1);
  } else {
    ::unsetenv("TMPDIR");
  }
  EXPECT_TRUE(tmp.listing().empty()) << "left behind: " << tmp.listing().front();
}

}  // namespace
}  // namespace jawsim::fem
