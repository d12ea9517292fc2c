// Reading and writing meshes by extension.
#include <gtest/gtest.h>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/mesh_files.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_checks.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;

TEST(MeshFiles, TetMeshRoundTripsThroughEveryFormat) {
  ScratchDirectory dir;
  const TetMesh mesh = makeBoxTetMesh({0, 0, 0}, {0.1, 0.2, 0.3}, {2, 1, 2});
  for (const std::string name : {"m.vtu", "m.inp", "m.node", "M2.ELE", "m3.VTU"}) {
    writeTetMesh(mesh, dir.file(name));
    const TetMesh back = readTetMesh(dir.file(name));
    EXPECT_EQ(back.nodes, mesh.nodes) << name;
    EXPECT_EQ(back.tets, mesh.tets) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir.file("m.ele")));  // .node wrote both files
  EXPECT_TRUE(std::filesystem::exists(dir.file("M2.node")));
}

TEST(MeshFiles, SurfaceRoundTripsThroughObjAndStl) {
  ScratchDirectory dir;
  const TriMesh cube = test::makeUnitCubeSurface();
  for (const std::string name : {"c.obj", "c.stl", "c2.OBJ"}) {
    writeSurfaceMesh(cube, dir.file(name));
    const TriMesh back = readSurfaceMesh(dir.file(name));
    EXPECT_EQ(back.numVertices(), 8) << name;
    EXPECT_EQ(test::canonicalTriangles(back.triangles).size(), 12u) << name;
  }
  writeSurfaceMesh(cube, dir.file("c.vtu"));
  EXPECT_TRUE(std::filesystem::exists(dir.file("c.vtu")));
}

TEST(MeshFiles, InvertedTetInAFileIsNamedWithTheFileAndIndex) {
  ScratchDirectory dir;
  const std::string path = dir.file("inverted.inp");
  test::writeFile(path,
                  "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n5, 1, 1, 1\n"
                  "*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4\n2, 2, 3, 5, 4\n");
  const TetMesh mesh = readTetMesh(path);                  // readers take tets as written ...
  expectInputError([&] { requireValidTets(mesh, path); },  // ... the check names them
                   {path + ": tet 1", "nodes 1, 2, 4, 3", "inverted"});
}

TEST(MeshFiles, UnknownExtensionsAreRefusedListingTheSupportedOnes) {
  ScratchDirectory dir;
  expectInputError([&] { readTetMesh(dir.file("m.msh")); },
                   {"m.msh", "unknown tet mesh extension '.msh'", ".vtu", ".inp"});
  expectInputError(
      [&] {
        writeTetMesh(makeBoxTetMesh({0, 0, 0}, {1, 1, 1}, {1, 1, 1}), dir.file("m"));
      },
      {"no extension"});
  expectInputError([&] { readSurfaceMesh(dir.file("s.ply")); }, {"s.ply", "'.ply'", ".obj, .stl"});
  expectInputError([&] { writeSurfaceMesh(test::makeUnitCubeSurface(), dir.file("dir.v1/s")); },
                   {"no extension"});
  EXPECT_TRUE(dir.listing().empty());
}

}  // namespace
}  // namespace jawsim::fem
