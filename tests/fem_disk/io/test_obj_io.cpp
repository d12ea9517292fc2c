// OBJ reading (odd syntax, CRLF, bad input) and round trips.
#include <gtest/gtest.h>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/obj_io.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;
using test::writeFile;

TEST(ObjIo, RoundTripIsBitExact) {
  ScratchDirectory dir;
  TriMesh mesh = test::makeUnitCubeSurface();
  mesh.vertices *= 0.1;  // not exactly representable: checks full precision
  mesh.vertices(0, 3) = -1.0 / 3.0;
  writeObj(mesh, dir.file("cube.obj"));
  const TriMesh back = readObj(dir.file("cube.obj"));
  EXPECT_EQ(back.vertices, mesh.vertices);
  EXPECT_EQ(back.triangles, mesh.triangles);
}

TEST(ObjIo, ReadsAllFaceReferenceFormsCrlfAndIgnoredElements) {
  ScratchDirectory dir;
  writeFile(dir.file("odd.obj"),
            "# comment line\r\n"
            "mtllib x.mtl\r\n"
            "o object\r\n"
            "g group\r\n"
            "v 0 0 0\r\n"
            "v 1 0 0   # trailing comment\r\n"
            "v 0 1 0 1.0\r\n"  // optional w
            "v 1 1 0\r\n"
            "vt 0 0\r\n"
            "vn 0 0 1\r\n"
            "usemtl m\r\n"
            "s off\r\n"
            "\r\n"
            "f 1 2 3\r\n"
            "f 2/1 4/1 3/1\r\n"
            "f 1//1 2//1 3//1\r\n"
            "f 1/1/1 2/1/1 3/1/1\r\n"
            "f -4 -3 -2\r\n"  // negative: relative to the 4 vertices so far
            "f 1 2 \\\r\n"
            "  3\r\n");
  const TriMesh mesh = readObj(dir.file("odd.obj"));
  ASSERT_EQ(mesh.numVertices(), 4);
  ASSERT_EQ(mesh.numTriangles(), 6);
  EXPECT_EQ(mesh.vertices.col(3), Eigen::Vector3d(1, 1, 0));
  EXPECT_EQ(mesh.triangles.col(1), Eigen::Vector3i(1, 3, 2));
  for (int t : {0, 2, 3, 4, 5}) EXPECT_EQ(mesh.triangles.col(t), Eigen::Vector3i(0, 1, 2)) << t;
}

TEST(ObjIo, FanTriangulatesPolygons) {
  ScratchDirectory dir;
  writeFile(dir.file("quad.obj"), "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 1.5 0\nf 1 2 3 5 4\n");
  const TriMesh mesh = readObj(dir.file("quad.obj"));
  ASSERT_EQ(mesh.numTriangles(), 3);
  EXPECT_EQ(mesh.triangles.col(0), Eigen::Vector3i(0, 1, 2));
  EXPECT_EQ(mesh.triangles.col(1), Eigen::Vector3i(0, 2, 4));
  EXPECT_EQ(mesh.triangles.col(2), Eigen::Vector3i(0, 4, 3));
}

TEST(ObjIo, MissingFileIsNamed) {
  expectInputError([] { readObj("/nonexistent/dir/mesh.obj"); },
                   {"/nonexistent/dir/mesh.obj", "cannot open"});
}

TEST(ObjIo, MalformedNumberNamesFileAndLine) {
  ScratchDirectory dir;
  const std::string path = dir.file("bad.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1x 0\nf 1 2 3\n");
  expectInputError([&] { readObj(path); }, {path + ":3", "'1x'", "not a finite number"});
}

TEST(ObjIo, NonFiniteCoordinateIsRefused) {
  ScratchDirectory dir;
  const std::string path = dir.file("nan.obj");
  writeFile(path, "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  expectInputError([&] { readObj(path); }, {path + ":2", "'nan'"});
}

TEST(ObjIo, TruncatedVertexLineNamesLine) {
  ScratchDirectory dir;
  const std::string path = dir.file("short.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1");
  expectInputError([&] { readObj(path); }, {path + ":3", "2 coordinates, expected 3"});
}

TEST(ObjIo, IndexOutOfRangeNamesLineAndIndex) {
  ScratchDirectory dir;
  const std::string path = dir.file("range.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  expectInputError([&] { readObj(path); }, {path + ":5", "vertex 7", "3 vertices"});
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n");
  expectInputError([&] { readObj(path); }, {path + ":4", "vertex 0 (1-based)"});
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  expectInputError([&] { readObj(path); }, {path + ":4", "index 0 is invalid"});
}

TEST(ObjIo, ShortFaceUnsupportedElementAndEmptyFileAreRefused) {
  ScratchDirectory dir;
  const std::string path = dir.file("x.obj");
  writeFile(path, "v 0 0 0\nv 1 0 0\nf 1 2\n");
  expectInputError([&] { readObj(path); }, {path + ":3", "at least 3"});
  writeFile(path, "v 0 0 0\nv 1 0 0\nl 1 2\n");
  expectInputError([&] { readObj(path); }, {path + ":3", "unsupported OBJ element 'l'"});
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  expectInputError([&] { readObj(path); }, {path, "no faces"});
  writeFile(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2/ 3/x/1\n");
  expectInputError([&] { readObj(path); }, {path + ":4", "'x'"});
}

}  // namespace
}  // namespace jawsim::fem
