// Abaqus .inp: C3D4 meshes with arbitrary ids, keywords, continuation lines and bad input.
#include <gtest/gtest.h>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/abaqus_io.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;
using test::writeFile;

TEST(AbaqusIo, RoundTripIsBitExact) {
  ScratchDirectory dir;
  const TetMesh mesh = makeBoxTetMesh({-0.1, 0, 0.2}, {0.3, 0.7, 1.1}, {2, 1, 3});
  writeAbaqusInp(mesh, dir.file("box.inp"));
  const TetMesh back = readAbaqusInp(dir.file("box.inp"));
  EXPECT_EQ(back.nodes, mesh.nodes);
  EXPECT_EQ(back.tets, mesh.tets);
}

TEST(AbaqusIo, RemapsArbitraryIdsAndHandlesKeywordsCaseAndContinuations) {
  ScratchDirectory dir;
  writeFile(dir.file("m.inp"),
            "*Heading\r\n"
            " hand-written test mesh, with a comma, in the heading\r\n"
            "** a comment\r\n"
            "*Part, name=disk\r\n"
            "*Element, type=c3d4,\r\n"
            "  elset=early\r\n"
            "7, 100, 20, 30,\r\n"
            "   40\r\n"
            "*node, nset=all\r\n"
            "100, 0., 0., 0.\r\n"
            "20, 1.0, 0, 0\r\n"
            "30, 0, 1.0e0, 0\r\n"
            "40, 0, 0, +1\r\n"
            "55, 1, 1, 1\r\n"
            "*NSET, NSET=fixed\r\n"
            "100, 20\r\n"
            "*ELEMENT, TYPE=C3D4H\r\n"
            "9, 20, 55, 30, 40,\r\n"
            "*Material, name=x\r\n"
            "*End Part\r\n");
  const TetMesh mesh = readAbaqusInp(dir.file("m.inp"));
  ASSERT_EQ(mesh.numNodes(), 5);
  ASSERT_EQ(mesh.numTets(), 2);
  EXPECT_EQ(mesh.nodes.col(0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(mesh.nodes.col(3), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(mesh.tets.col(0), Eigen::Vector4i(0, 1, 2, 3));
  EXPECT_EQ(mesh.tets.col(1), Eigen::Vector4i(1, 4, 2, 3));
}

TEST(AbaqusIo, OtherElementTypeIsNamedWithItsLine) {
  ScratchDirectory dir;
  const std::string path = dir.file("hex.inp");
  writeFile(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D8R, ELSET=e\n1, 1, 1, 1, 1, 1, 1, 1, 1\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":3", "C3D8R", "not supported", "C3D4"});
  writeFile(path, "*NODE\n1, 0, 0, 0\n*ELEMENT\n1, 1, 1, 1, 1\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":3", "without TYPE"});
}

TEST(AbaqusIo, BadNodesAndElementsAreNamed) {
  ScratchDirectory dir;
  const std::string path = dir.file("bad.inp");
  writeFile(path, "*NODE\n1, 0, 0, 0\n2, 1, 0\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":3", "id, x, y, z"});
  writeFile(path, "*NODE\n1, 0, 0, 0\n2, 1, 0, zero\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":3", "'zero'"});
  writeFile(path, "*NODE\n1, 0, 0, 0\n1, 1, 0, 0\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":3", "node id 1 is defined twice"});
  writeFile(path,
            "*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n3, 0, 1, 0\n4, 0, 0, 1\n*ELEMENT, TYPE=C3D4\n"
            "1, 1, 2, 3, 9\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":7", "element 1", "node 9"});
  writeFile(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D4\n1, 1, 2, 3, 4, 5\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":4", "6 fields"});
  writeFile(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D4\n1, 1, 1, 1, 1\n1, 1, 1, 1, 1\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":5", "element id 1", "line 4"});
}

TEST(AbaqusIo, TruncatedEmptyAndIncludeAreRefused) {
  ScratchDirectory dir;
  const std::string path = dir.file("t.inp");
  writeFile(path, "*NODE\n1, 0, 0, 0\n*ELEMENT, TYPE=C3D4\n1, 1, 1,\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":4", "ends inside an element"});
  writeFile(path, "*HEADING\nonly a heading\n*NODE\n1, 0, 0, 0\n");
  expectInputError([&] { readAbaqusInp(path); }, {path, "no C3D4 elements"});
  writeFile(path, "*INCLUDE, INPUT=mesh.inp\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":1", "*INCLUDE"});
  writeFile(path, "1, 0, 0, 0\n");
  expectInputError([&] { readAbaqusInp(path); }, {path + ":1", "before any keyword"});
  expectInputError([&] { readAbaqusInp(dir.file("missing.inp")); }, {"missing.inp", "cannot open"});
}

}  // namespace
}  // namespace jawsim::fem
