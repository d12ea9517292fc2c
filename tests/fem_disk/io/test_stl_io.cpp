// STL, both encodings: detection, vertex merging, round trips and bad input.
#include <gtest/gtest.h>

#include <cstring>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/stl_io.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;
using test::writeFile;

// The triangles' corner coordinates, triangle by triangle: the geometry independent of how the
// vertices are numbered.
Eigen::MatrixXd cornerCoordinates(const TriMesh& mesh) {
  Eigen::MatrixXd corners(9, mesh.numTriangles());
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    for (int c = 0; c < 3; ++c)
      corners.block<3, 1>(3 * c, t) = mesh.vertices.col(mesh.triangles(c, t));
  }
  return corners;
}

TEST(StlIo, AsciiRoundTripIsExactAndMergesVertices) {
  ScratchDirectory dir;
  TriMesh mesh = makeIcosphere(1.0 / 3.0, 2);
  writeStl(mesh, dir.file("s.stl"), StlEncoding::kAscii);
  EXPECT_EQ(test::readFile(dir.file("s.stl")).substr(0, 5), "solid");
  const TriMesh back = readStl(dir.file("s.stl"));
  EXPECT_EQ(back.numVertices(), mesh.numVertices());
  EXPECT_EQ(back.numTriangles(), mesh.numTriangles());
  EXPECT_EQ(cornerCoordinates(back), cornerCoordinates(mesh));
}

TEST(StlIo, BinaryRoundTripKeepsFloatCoordinates) {
  ScratchDirectory dir;
  TriMesh mesh = makeIcosphere(2.0, 2);
  mesh.vertices = mesh.vertices.cast<float>().cast<double>();  // representable in the file
  writeStl(mesh, dir.file("s.stl"), StlEncoding::kBinary);
  EXPECT_EQ(test::readFile(dir.file("s.stl")).size(), 84u + 50u * mesh.numTriangles());
  const TriMesh back = readStl(dir.file("s.stl"));
  EXPECT_EQ(back.numVertices(), mesh.numVertices());
  EXPECT_EQ(cornerCoordinates(back), cornerCoordinates(mesh));
}

TEST(StlIo, BinaryWhoseHeaderStartsWithSolidIsReadAsBinary) {
  ScratchDirectory dir;
  TriMesh mesh = test::makeUnitCubeSurface();
  writeStl(mesh, dir.file("c.stl"), StlEncoding::kBinary);
  std::string bytes = test::readFile(dir.file("c.stl"));
  std::memcpy(bytes.data(), "solid cube exported by a careless tool", 38);
  writeFile(dir.file("c.stl"), bytes);
  const TriMesh back = readStl(dir.file("c.stl"));
  EXPECT_EQ(back.numVertices(), 8);
  EXPECT_EQ(cornerCoordinates(back), cornerCoordinates(mesh));
}

TEST(StlIo, ReadsHandWrittenAsciiWithCrlfAndMixedCase) {
  ScratchDirectory dir;
  writeFile(dir.file("t.stl"),
            "solid two\r\n"
            " facet normal 0 0 1\r\n  outer loop\r\n   vertex 0 0 0\r\n   vertex 1 0 0\r\n"
            "   vertex 0 1 0\r\n  endloop\r\n endfacet\r\n"
            " FACET NORMAL 0 0 1\r\n  OUTER LOOP\r\n   VERTEX 1 0 0\r\n   VERTEX 1 1 0\r\n"
            "   VERTEX 0 1 0\r\n  ENDLOOP\r\n ENDFACET\r\n"
            "endsolid two\r\n");
  const TriMesh mesh = readStl(dir.file("t.stl"));
  ASSERT_EQ(mesh.numVertices(), 4);
  ASSERT_EQ(mesh.numTriangles(), 2);
  EXPECT_EQ(mesh.triangles.col(1), Eigen::Vector3i(1, 3, 2));
}

TEST(StlIo, TruncatedBinaryIsRefusedWithSizes) {
  ScratchDirectory dir;
  writeStl(test::makeUnitCubeSurface(), dir.file("c.stl"), StlEncoding::kBinary);
  const std::string bytes = test::readFile(dir.file("c.stl"));
  writeFile(dir.file("cut.stl"), bytes.substr(0, bytes.size() - 7));
  expectInputError([&] { readStl(dir.file("cut.stl")); },
                   {dir.file("cut.stl"), "n = 12", "684 bytes", "truncated"});
}

TEST(StlIo, TruncatedAsciiNamesTheLoop) {
  ScratchDirectory dir;
  const std::string path = dir.file("cut.stl");
  writeFile(path, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n");
  expectInputError([&] { readStl(path); }, {path + ":5", "line 3", "truncated"});
}

TEST(StlIo, MalformedAsciiNamesFileAndLine) {
  ScratchDirectory dir;
  const std::string path = dir.file("bad.stl");
  writeFile(path, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 zero 0\n");
  expectInputError([&] { readStl(path); }, {path + ":5", "'zero'"});
  writeFile(path,
            "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
            "endfacet\nendsolid\n");
  expectInputError([&] { readStl(path); }, {path + ":6", "2 vertices, expected 3"});
  writeFile(path, "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nwibble\n");
  expectInputError([&] { readStl(path); }, {path + ":5", "unexpected 'wibble'"});
}

TEST(StlIo, NeitherEncodingAndMissingFileAreRefused) {
  ScratchDirectory dir;
  const std::string path = dir.file("junk.stl");
  writeFile(path, "this is not a mesh\n");
  expectInputError([&] { readStl(path); }, {path, "not a readable STL"});
  expectInputError([&] { readStl(dir.file("missing.stl")); }, {"missing.stl", "cannot open"});
}

TEST(StlIo, NonFiniteBinaryCoordinateNamesTheTriangle) {
  ScratchDirectory dir;
  writeStl(test::makeUnitCubeSurface(), dir.file("c.stl"), StlEncoding::kBinary);
  std::string bytes = test::readFile(dir.file("c.stl"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(bytes.data() + 84 + 50 * 5 + 12 + 4, &nan, 4);  // triangle 5, corner 0, y
  writeFile(dir.file("c.stl"), bytes);
  expectInputError([&] { readStl(dir.file("c.stl")); }, {"triangle 5", "non-finite"});
}

}  // namespace
}  // namespace jawsim::fem
