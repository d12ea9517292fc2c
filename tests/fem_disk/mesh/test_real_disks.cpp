// The real TMJ disks of ../shared/anatomy/fem_jaw: their surfaces match the data set's README,
// and TetGen meshes them keeping the surface (node k = OBJ vertex k, so ligament attachment
// indices address FEM nodes). Skipped when the shared data or tetgen are absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"
#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"
#include "jawsim/fem_disk/post/mesh_quality.h"

namespace jawsim::fem {
namespace {

struct DiskData {
  const char* file;
  int vertices, triangles;
  double volume_mm3, area_mm2;  // from the data set's README, "Mesh checks"
};

class RealDisk : public ::testing::TestWithParam<DiskData> {
 protected:
  void SetUp() override {
    path_ = std::string(JAWSIM_SHARED_DIR) + "/anatomy/fem_jaw/" + GetParam().file;
    if (!std::filesystem::exists(path_)) {
      GTEST_SKIP() << "shared anatomical data not found at " << path_
                   << " (set -DJAWSIM_SHARED_DIR=... to the folder holding anatomy/fem_jaw)";
    }
  }
  std::string path_;
};

TEST_P(RealDisk, SurfaceIsAClosedManifoldWithTheReadmeFigures) {
  const TriMesh surface = readObj(path_);
  EXPECT_EQ(surface.numVertices(), GetParam().vertices);
  EXPECT_EQ(surface.numTriangles(), GetParam().triangles);
  const SurfaceReport report = checkSurface(surface);
  EXPECT_TRUE(report.isClosedManifold());
  EXPECT_EQ(report.boundary_edges, 0);
  EXPECT_EQ(report.nonmanifold_edges, 0);
  EXPECT_EQ(report.inconsistently_oriented_edges, 0);
  EXPECT_EQ(report.degenerate_triangles, 0);
  EXPECT_EQ(report.components, 1);
  EXPECT_NEAR(report.signed_volume, GetParam().volume_mm3, 1e-3);
  EXPECT_NEAR(report.area, GetParam().area_mm2, 1e-3);
}

TEST_P(RealDisk, TetgenMeshKeepsTheSurfaceAndItsVertexOrder) {
  const std::string tetgen = JAWSIM_TETGEN_EXECUTABLE;
  if (tetgen.empty() || !std::filesystem::exists(tetgen))
    GTEST_SKIP() << "the tetgen program was not found";
  const TriMesh surface = readObj(path_);
  TetgenOptions options;  // -pq (ratio 2.0), no volume bound, -Y
  options.executable = tetgen;
  TetgenRun run;
  const TetMesh mesh = meshWithTetgen(surface, options, path_, &run);
  const double tet_volume = calcTetMeshVolume(mesh);
  RecordProperty("tets", mesh.numTets());
  RecordProperty("nodes", mesh.numNodes());
  RecordProperty("volume_mm3", std::to_string(tet_volume));
  std::cout << GetParam().file << ": '" << run.command_line << "' gave " << mesh.numNodes()
            << " nodes (" << run.num_added_nodes << " added), " << mesh.numTets()
            << " tets, volume " << tet_volume << " mm^3\n";
  requireValidTets(mesh, path_);
  // Quality as the paper reports it (Sagl et al. 2019: mean radius-edge 2.25 / 1.85, mean
  // maximum dihedral 113° / 110.9° for their left / right disks).
  const MeshQualityReport quality = calcMeshQuality(mesh);
  std::cout << GetParam().file << ": radius-edge ratio mean " << quality.radius_edge_ratio.mean << " (max "
            << quality.radius_edge_ratio.max << "), dihedral min " << quality.min_dihedral_deg.min
            << "°, mean max dihedral " << quality.max_dihedral_deg.mean << "° (max " << quality.max_dihedral_deg.max
            << "°)\n";
  RecordProperty("mean_radius_edge_ratio", std::to_string(quality.radius_edge_ratio.mean));
  RecordProperty("mean_max_dihedral_deg", std::to_string(quality.max_dihedral_deg.mean));
  EXPECT_EQ(quality.tets, mesh.numTets());
  EXPECT_EQ(quality.non_positive_volume_tets, 0);
  EXPECT_LT(quality.radius_edge_ratio.mean, 2.0);  // tetgen's -q2 bound (surface tets may exceed it)
  EXPECT_GT(quality.radius_edge_ratio.mean, 0.612);  // no tet beats the regular one (√6/4)
  EXPECT_GT(quality.min_dihedral_deg.min, 0.0);
  EXPECT_LT(quality.max_dihedral_deg.max, 180.0);
  EXPECT_NEAR(quality.volume, tet_volume, 1e-9 * tet_volume);
  EXPECT_GT(mesh.numTets(), surface.numTriangles());
  EXPECT_NEAR(tet_volume, calcSignedVolume(surface), 1e-9 * tet_volume);
  EXPECT_EQ(mesh.nodes.leftCols(surface.numVertices()), surface.vertices)
      << "the first nodes must be the OBJ vertices in file order";
  const ExtractedSurface extracted = extractSurface(mesh);
  ASSERT_EQ(extracted.surface.numVertices(), surface.numVertices());
  EXPECT_EQ(extracted.surface.vertices, surface.vertices);
  EXPECT_EQ(test::canonicalTriangles(extracted.surface.triangles),
            test::canonicalTriangles(surface.triangles));
}

INSTANTIATE_TEST_SUITE_P(FemJaw, RealDisk,
                         ::testing::Values(DiskData{"disc_left.obj", 2713, 5422, 523.183, 612.503},
                                           DiskData{"disc_right_v2.obj", 1816, 3628, 513.775,
                                                    606.144}),
                         [](const auto& param_info) {
                           return std::string(param_info.param.file)
                               .substr(0, std::string(param_info.param.file).find('.'));
                         });

}  // namespace
}  // namespace jawsim::fem
