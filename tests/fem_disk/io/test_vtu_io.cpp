// VTU: round trips with fields, hand-written ASCII and inline-binary files, and bad input.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <sstream>

#include "fem_disk/io/mesh_test_support.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/sphere_surface.h"

namespace jawsim::fem {
namespace {

using test::expectInputError;
using test::ScratchDirectory;
using test::writeFile;

// An independent base64 encoder (RFC 4648), so the reader is not tested against itself.
std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const unsigned n = (bytes[i] << 16) | ((i + 1 < bytes.size() ? bytes[i + 1] : 0) << 8) |
                       (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += alphabet[(n >> 18) & 63];
    out += alphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? alphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? alphabet[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::vector<unsigned char> rawBytes(const std::vector<T>& values) {
  std::vector<unsigned char> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());  // this machine is little-endian
  return bytes;
}

template <typename Header>
std::vector<unsigned char> headerBytes(std::size_t size) {
  const Header header = static_cast<Header>(size);
  std::vector<unsigned char> bytes(sizeof header);
  std::memcpy(bytes.data(), &header, sizeof header);
  return bytes;
}

// VTK's inline binary: a size header and the data; `split` encodes them as two padded blocks.
template <typename Header, typename T>
std::string binaryArray(const std::vector<T>& values, bool split) {
  std::vector<unsigned char> data = rawBytes(values);
  std::vector<unsigned char> header = headerBytes<Header>(data.size());
  if (split) return base64(header) + base64(data);
  header.insert(header.end(), data.begin(), data.end());
  return base64(header);
}

// The two-tet mesh as a VTU file with the given arrays' text and attributes.
std::string twoTetFile(const std::string& root_attributes, const std::string& points_array,
                       const std::string& connectivity_array, const std::string& offsets_array,
                       const std::string& types_array, const std::string& point_data = "") {
  return "<?xml version=\"1.0\"?>\n<!-- hand-written -->\n<VTKFile type=\"UnstructuredGrid\" " +
         root_attributes +
         ">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">\n" + point_data +
         "<Points>\n" + points_array + "</Points>\n<Cells>\n" + connectivity_array + offsets_array +
         types_array + "</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
}

const std::string kAsciiPoints =
    "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1 "
    "1 1 1</DataArray>\n";
const std::string kAsciiConnectivity =
    "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3\n 1 4 2 "
    "3</DataArray>\n";
const std::string kAsciiOffsets =
    "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 8</DataArray>\n";
const std::string kAsciiTypes =
    "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10 10</DataArray>\n";

TEST(VtuIo, TetRoundTripWithFieldsIsBitExact) {
  ScratchDirectory dir;
  TetMesh mesh = makeBoxTetMesh({0, 0, 0}, {0.1, 0.2, 0.3}, {2, 2, 1});
  VtuFields fields;
  FieldData displacement{"displacement_m", 3, {}};
  for (int k = 0; k < 3 * mesh.numNodes(); ++k) displacement.values.push_back(k / 7.0 - 1e-300);
  fields.point_data.push_back(displacement);
  FieldData von_mises{"von_mises_Pa", 1, {}};
  for (int e = 0; e < mesh.numTets(); ++e) von_mises.values.push_back(1e5 / (e + 3.0));
  fields.cell_data.push_back(von_mises);
  fields.cell_data.push_back(
      {"stress <tensor> & \"more\"", 9, std::vector<double>(9 * mesh.numTets(), -0.25)});
  writeVtu(dir.file("m.vtu"), mesh, fields);

  VtuFields back_fields;
  const TetMesh back = readVtu(dir.file("m.vtu"), &back_fields);
  EXPECT_EQ(back.nodes, mesh.nodes);
  EXPECT_EQ(back.tets, mesh.tets);
  ASSERT_EQ(back_fields.point_data.size(), 1u);
  ASSERT_EQ(back_fields.cell_data.size(), 2u);
  EXPECT_EQ(back_fields.point_data[0].name, "displacement_m");
  EXPECT_EQ(back_fields.point_data[0].num_components, 3);
  EXPECT_EQ(back_fields.point_data[0].values, displacement.values);
  EXPECT_EQ(back_fields.cell_data[0].values, von_mises.values);
  EXPECT_EQ(back_fields.cell_data[1].name, "stress <tensor> & \"more\"");
  EXPECT_EQ(back_fields.cell_data[1].num_components, 9);
  EXPECT_EQ(readVtu(dir.file("m.vtu")).tets, mesh.tets);  // fields are optional
}

TEST(VtuIo, SurfaceIsWrittenAsTrianglesAndRefusedAsTetMesh) {
  ScratchDirectory dir;
  const TriMesh sphere = makeIcosphere(1.0, 1);
  writeVtu(dir.file("s.vtu"), sphere,
           {{{"height", 1,
              std::vector<double>(sphere.vertices.row(2).begin(), sphere.vertices.row(2).end())}},
            {}});
  const std::string text = test::readFile(dir.file("s.vtu"));
  EXPECT_NE(text.find("NumberOfCells=\"80\""), std::string::npos);
  EXPECT_NE(text.find(" 5 5 5"), std::string::npos);
  expectInputError(
      [&] { readVtu(dir.file("s.vtu")); },
      {dir.file("s.vtu"), "cell 0", "cell type 5 (triangle)", "VTK_TETRA = 10", "Fix:"});
}

TEST(VtuIo, SurfaceRoundTripWithFieldsIsBitExactAndATetMeshIsRefusedAsSurface) {
  ScratchDirectory dir;
  const TriMesh sphere = makeIcosphere(0.003, 1);
  std::vector<double> pressure(sphere.vertices.row(0).begin(), sphere.vertices.row(0).end());
  std::vector<double> area(static_cast<std::size_t>(sphere.numTriangles()));
  for (std::size_t t = 0; t < area.size(); ++t) area[t] = 0.1 * static_cast<double>(t) + 1.0 / 3.0;
  writeVtu(dir.file("s.vtu"), sphere, {{{"contact_pressure_pa", 1, pressure}}, {{"area", 1, area}}});
  VtuFields back;
  const TriMesh read = readSurfaceVtu(dir.file("s.vtu"), &back);
  EXPECT_EQ(read.vertices, sphere.vertices);  // %.17g: bit exact
  EXPECT_EQ(read.triangles, sphere.triangles);
  ASSERT_EQ(back.point_data.size(), 1u);
  EXPECT_EQ(back.point_data[0].name, "contact_pressure_pa");
  EXPECT_EQ(back.point_data[0].values, pressure);
  ASSERT_EQ(back.cell_data.size(), 1u);
  EXPECT_EQ(back.cell_data[0].values, area);

  writeVtu(dir.file("t.vtu"), makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones(), Eigen::Vector3i::Ones()));
  expectInputError([&] { readSurfaceVtu(dir.file("t.vtu")); },
                   {dir.file("t.vtu"), "cell 0", "cell type 10 (tetra)", "VTK_TRIANGLE = 5", "Fix:"});
}

TEST(VtuIo, ReadsHandWrittenAsciiFile) {
  ScratchDirectory dir;
  writeFile(dir.file("a.vtu"),
            twoTetFile("version=\"0.1\" byte_order=\"LittleEndian\"", kAsciiPoints,
                       kAsciiConnectivity, kAsciiOffsets, kAsciiTypes,
                       "<PointData Scalars=\"t\"><DataArray type=\"Float64\" Name=\"t\">1 2 3 4 5"
                       "</DataArray></PointData>\n"));
  VtuFields fields;
  const TetMesh mesh = readVtu(dir.file("a.vtu"), &fields);
  ASSERT_EQ(mesh.numTets(), 2);
  EXPECT_EQ(mesh.tets.col(1), Eigen::Vector4i(1, 4, 2, 3));
  EXPECT_EQ(mesh.nodes.col(4), Eigen::Vector3d(1, 1, 1));
  ASSERT_EQ(fields.point_data.size(), 1u);
  EXPECT_EQ(fields.point_data[0].values, (std::vector<double>{1, 2, 3, 4, 5}));
}

class VtuBinary : public ::testing::TestWithParam<std::tuple<bool, bool>> {};

TEST_P(VtuBinary, ReadsInlineBase64WithEitherHeaderType) {
  const auto [uint64_header, split_blocks] = GetParam();
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1.0 / 3.0};
  const std::vector<std::int64_t> connectivity = {0, 1, 2, 3, 1, 4, 2, 3};
  const std::vector<std::int32_t> offsets = {4, 8};
  const std::vector<std::uint8_t> types = {10, 10};
  const std::vector<float> temperature = {1.5f, 2.5f, 3.5f, 4.5f, 5.5f};
  auto encode = [&](const auto& values) {
    return uint64_header ? binaryArray<std::uint64_t>(values, split_blocks)
                         : binaryArray<std::uint32_t>(values, split_blocks);
  };
  const std::string file =
      twoTetFile(std::string("version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"") +
                     (uint64_header ? "UInt64" : "UInt32") + "\"",
                 "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"binary\">\n  " +
                     encode(points) + "\n</DataArray>\n",
                 "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"binary\">" +
                     encode(connectivity) + "</DataArray>\n",
                 "<DataArray type=\"Int32\" Name=\"offsets\" format=\"binary\">" + encode(offsets) +
                     "</DataArray>\n",
                 "<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">" + encode(types) +
                     "</DataArray>\n",
                 "<PointData><DataArray type=\"Float32\" Name=\"T\" format=\"binary\">" +
                     encode(temperature) + "</DataArray></PointData>\n");
  ScratchDirectory dir;
  writeFile(dir.file("b.vtu"), file);
  VtuFields fields;
  const TetMesh mesh = readVtu(dir.file("b.vtu"), &fields);
  ASSERT_EQ(mesh.numNodes(), 5);
  EXPECT_EQ(mesh.nodes(2, 4), 1.0 / 3.0);
  EXPECT_EQ(mesh.tets.col(1), Eigen::Vector4i(1, 4, 2, 3));
  ASSERT_EQ(fields.point_data.size(), 1u);
  EXPECT_EQ(fields.point_data[0].values, (std::vector<double>{1.5, 2.5, 3.5, 4.5, 5.5}));
}

INSTANTIATE_TEST_SUITE_P(HeaderAndBlocks, VtuBinary,
                         ::testing::Combine(::testing::Bool(), ::testing::Bool()));

TEST(VtuIo, CompressedAndAppendedDataAreRefusedWithReexportAdvice) {
  ScratchDirectory dir;
  writeFile(dir.file("z.vtu"), twoTetFile("compressor=\"vtkZLibDataCompressor\"", kAsciiPoints,
                                          kAsciiConnectivity, kAsciiOffsets, kAsciiTypes));
  expectInputError(
      [&] { readVtu(dir.file("z.vtu")); },
      {dir.file("z.vtu") + ":3", "compressed", "vtkZLibDataCompressor", "Compressor Type 'None'"});
  writeFile(dir.file("p.vtu"),
            "<VTKFile type=\"UnstructuredGrid\">\n<UnstructuredGrid>\n<Piece NumberOfPoints=\"5\" "
            "NumberOfCells=\"2\">\n<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" "
            "format=\"appended\" offset=\"0\"/></Points>\n</Piece>\n</UnstructuredGrid>\n"
            "<AppendedData encoding=\"raw\">\n_\x01\x3c\x02</AppendedData>\n</VTKFile>\n");
  expectInputError([&] { readVtu(dir.file("p.vtu")); },
                   {dir.file("p.vtu") + ":7", "appended data", "Data Mode 'Ascii'"});
}

TEST(VtuIo, UnsupportedCellTypeIsNamedWithTheCell) {
  ScratchDirectory dir;
  writeFile(
      dir.file("q.vtu"),
      twoTetFile("", kAsciiPoints, kAsciiConnectivity, kAsciiOffsets,
                 "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10 24</DataArray>\n"));
  expectInputError([&] { readVtu(dir.file("q.vtu")); },
                   {dir.file("q.vtu") + ":13", "cell 1", "cell type 24 (quadratic tetra)"});
}

TEST(VtuIo, NonIntegralOrHugeCellTypesAreRefusedNotCast) {
  ScratchDirectory dir;
  for (const std::string bad : {"nan", "inf", "-inf", "1e30", "-1", "10.5", "256"}) {
    writeFile(dir.file("t.vtu"),
              twoTetFile("", kAsciiPoints, kAsciiConnectivity, kAsciiOffsets,
                         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10 " + bad +
                             "</DataArray>\n"));
    expectInputError([&] { readVtu(dir.file("t.vtu")); },
                     {dir.file("t.vtu") + ":13", "cell 1", "is not a VTK cell type"});
  }
}

TEST(VtuIo, InconsistentArraysAreNamed) {
  ScratchDirectory dir;
  const std::string path = dir.file("bad.vtu");
  writeFile(path, twoTetFile("", kAsciiPoints,
                             "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 "
                             "2 3 1 5 2 3</DataArray>\n",
                             kAsciiOffsets, kAsciiTypes));
  expectInputError([&] { readVtu(path); },
                   {path + ":10", "connectivity", "cell 1", "node index 5"});
  writeFile(
      path,
      twoTetFile("", kAsciiPoints, kAsciiConnectivity,
                 "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 9</DataArray>\n",
                 kAsciiTypes));
  expectInputError([&] { readVtu(path); }, {path + ":12", "offsets", "cell 1"});
  writeFile(path, twoTetFile("",
                             "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                             "format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1 1 1</DataArray>\n",
                             kAsciiConnectivity, kAsciiOffsets, kAsciiTypes));
  expectInputError([&] { readVtu(path); }, {path + ":7", "14 coordinates for 5 points"});
  writeFile(path, twoTetFile("",
                             "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                             "format=\"ascii\">0 0 0 1 0 0 0 one 0 0 0 1 1 1 1</DataArray>\n",
                             kAsciiConnectivity, kAsciiOffsets, kAsciiTypes));
  expectInputError([&] { readVtu(path); }, {path + ":7", "value 7 ('one')"});
  writeFile(path,
            twoTetFile(
                "", kAsciiPoints, kAsciiConnectivity, kAsciiOffsets, kAsciiTypes,
                "<CellData><DataArray type=\"Float64\" Name=\"s\">1 2 3</DataArray></CellData>\n"));
  expectInputError(
      [&] {
        VtuFields f;
        readVtu(path, &f);
      },
      {path + ":6", "'s'", "3 values"});
  writeFile(path,
            twoTetFile("header_type=\"UInt32\"", kAsciiPoints, kAsciiConnectivity, kAsciiOffsets,
                       "<DataArray type=\"UInt8\" Name=\"types\" format=\"binary\">" +
                           base64({200, 0, 0, 0, 10, 10}) + "</DataArray>\n"));
  expectInputError([&] { readVtu(path); }, {path + ":13", "announces 200 bytes", "only 2"});
}

TEST(VtuIo, MalformedAndTruncatedXmlIsNamedWithTheLine) {
  ScratchDirectory dir;
  const std::string path = dir.file("x.vtu");
  const std::string whole =
      twoTetFile("", kAsciiPoints, kAsciiConnectivity, kAsciiOffsets, kAsciiTypes);
  writeFile(path, whole.substr(0, whole.size() / 2));
  expectInputError([&] { readVtu(path); }, {path + ":", "malformed XML", "truncated"});
  std::string mismatched = whole;
  mismatched.replace(mismatched.find("</Points>"), 9, "</Pointz>");
  writeFile(path, mismatched);
  expectInputError([&] { readVtu(path); }, {path + ":8", "</Pointz> closes <Points>"});
  writeFile(path, "<VTKFile type=\"PolyData\"><PolyData/></VTKFile>");
  expectInputError([&] { readVtu(path); }, {path + ":1", "PolyData", "not an UnstructuredGrid"});
  expectInputError([&] { readVtu(dir.file("missing.vtu")); }, {"missing.vtu", "cannot open"});
}

TEST(VtuIo, WriterRefusesInconsistentFields) {
  ScratchDirectory dir;
  const TetMesh mesh = test::makeTwoTets();
  expectInputError(
      [&] {
        writeVtu(dir.file("f.vtu"), mesh, {{{"u", 3, std::vector<double>(14)}}, {}});
      },
      {dir.file("f.vtu"), "point data 'u'", "14 values", "5 × 3 = 15"});
  expectInputError(
      [&] {
        writeVtu(dir.file("f.vtu"), mesh, {{}, {{"a", 1, {1, 2}}, {"a", 1, {1, 2}}}});
      },
      {"cell data 'a'", "used twice"});
  EXPECT_TRUE(dir.listing().empty());
}

}  // namespace
}  // namespace jawsim::fem
