#include "jawsim/fem_disk/io/vtu_io.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <set>
#include <string_view>

#include "base64.h"
#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"
#include "xml_document.h"

namespace jawsim::fem {

using io_detail::XmlElement;

namespace {

constexpr int kVtkTriangle = 5;
constexpr int kVtkTetra = 10;

const char* kReexportFix =
    "re-export the file uncompressed, with ASCII or inline binary data: in ParaView 'Save Data' "
    "choose Data Mode 'Ascii' (or 'Binary') and Compressor Type 'None'; with meshio use "
    "meshio.write(path, mesh, binary=False); with VTK call SetDataModeToAscii() and "
    "SetCompressorTypeToNone() on the writer";

// ---------------------------------------------------------------- writing

void requireValidFields(const std::string& path, const std::vector<FieldData>& fields,
                        long long count, const char* section) {
  std::set<std::string> names;
  for (const FieldData& field : fields) {
    const std::string where = path + ": " + section + " '" + field.name + "'";
    JAWSIM_THROW_UNLESS(!field.name.empty(), path + ": " + section, "a field has no name",
                        "name every field");
    JAWSIM_THROW_UNLESS(names.insert(field.name).second, where, "the name is used twice",
                        "give every field a unique name");
    JAWSIM_THROW_UNLESS(field.num_components >= 1, where,
                        "num_components = " + std::to_string(field.num_components),
                        "use 1 or more components");
    const long long expected = count * field.num_components;
    JAWSIM_THROW_UNLESS(static_cast<long long>(field.values.size()) == expected, where,
                        "has " + std::to_string(field.values.size()) + " values, expected " +
                            std::to_string(count) + " × " + std::to_string(field.num_components) +
                            " = " + std::to_string(expected),
                        "give one value per component and item");
  }
}

void writeFieldSection(std::ostream& out, const char* tag, const std::vector<FieldData>& fields) {
  if (fields.empty()) return;
  out << "      <" << tag << ">\n";
  for (const FieldData& field : fields) {
    out << "        <DataArray type=\"Float64\" Name=\"" << io_detail::escapeXml(field.name)
        << "\" NumberOfComponents=\"" << field.num_components << "\" format=\"ascii\">\n";
    for (std::size_t i = 0; i < field.values.size(); ++i) {
      out << (i % static_cast<std::size_t>(field.num_components) == 0 ? "          " : " ")
          << field.values[i];
      if ((i + 1) % static_cast<std::size_t>(field.num_components) == 0) out << '\n';
    }
    out << "        </DataArray>\n";
  }
  out << "      </" << tag << ">\n";
}

template <int kCorners>
void writeUnstructuredGrid(const std::string& path, const Eigen::Matrix3Xd& points,
                           const Eigen::Matrix<int, kCorners, Eigen::Dynamic>& cells, int cell_type,
                           const VtuFields& fields) {
  const long long num_points = points.cols();
  const long long num_cells = cells.cols();
  requireValidFields(path, fields.point_data, num_points, "point data");
  requireValidFields(path, fields.cell_data, num_cells, "cell data");

  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  out << std::setprecision(17)
      << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
         "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << num_points << "\" NumberOfCells=\"" << num_cells
      << "\">\n";
  writeFieldSection(out, "PointData", fields.point_data);
  writeFieldSection(out, "CellData", fields.cell_data);
  out << "      <Points>\n"
         "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (long long k = 0; k < num_points; ++k) {
    out << "          " << points(0, k) << ' ' << points(1, k) << ' ' << points(2, k) << '\n';
  }
  out << "        </DataArray>\n"
         "      </Points>\n"
         "      <Cells>\n"
         "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (long long e = 0; e < num_cells; ++e) {
    out << "         ";
    for (int c = 0; c < kCorners; ++c) out << ' ' << cells(c, e);
    out << '\n';
  }
  out << "        </DataArray>\n"
         "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (long long e = 0; e < num_cells; ++e) {
    out << (e % 16 == 0 ? "          " : " ") << kCorners * (e + 1);
    if (e % 16 == 15 || e + 1 == num_cells) out << '\n';
  }
  out << "        </DataArray>\n"
         "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (long long e = 0; e < num_cells; ++e) {
    out << (e % 32 == 0 ? "          " : " ") << cell_type;
    if (e % 32 == 31 || e + 1 == num_cells) out << '\n';
  }
  out << "        </DataArray>\n"
         "      </Cells>\n"
         "    </Piece>\n"
         "  </UnstructuredGrid>\n"
         "</VTKFile>\n";
  writer.commit();
}

// ---------------------------------------------------------------- reading

// A value read from an index array, as it would appear in the file.
std::string formatNumber(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

// How inline binary data are laid out in this file.
struct BinaryLayout {
  int header_bytes = 4;  // VTK's default header_type is UInt32
  bool big_endian = false;
};

struct ScalarType {
  int bytes;
  bool is_float;
  bool is_signed;
};

bool scalarTypeOf(const std::string& name, ScalarType& type) {
  static const std::pair<const char*, ScalarType> kTypes[] = {
      {"Int8", {1, false, true}},    {"UInt8", {1, false, false}},  {"Int16", {2, false, true}},
      {"UInt16", {2, false, false}}, {"Int32", {4, false, true}},   {"UInt32", {4, false, false}},
      {"Int64", {8, false, true}},   {"UInt64", {8, false, false}}, {"Float32", {4, true, true}},
      {"Float64", {8, true, true}}};
  for (const auto& [type_name, scalar] : kTypes) {
    if (name == type_name) {
      type = scalar;
      return true;
    }
  }
  return false;
}

std::uint64_t readUnsigned(const unsigned char* bytes, int size, bool big_endian) {
  std::uint64_t value = 0;
  for (int i = 0; i < size; ++i) {
    const int shift = 8 * (big_endian ? size - 1 - i : i);
    value |= static_cast<std::uint64_t>(bytes[i]) << shift;
  }
  return value;
}

double readScalar(const unsigned char* bytes, const ScalarType& type, bool big_endian) {
  const std::uint64_t raw = readUnsigned(bytes, type.bytes, big_endian);
  if (type.is_float) {
    if (type.bytes == 4) {
      const auto bits = static_cast<std::uint32_t>(raw);
      float value;
      std::memcpy(&value, &bits, sizeof value);
      return value;
    }
    double value;
    std::memcpy(&value, &raw, sizeof value);
    return value;
  }
  if (type.is_signed && type.bytes < 8 && (raw >> (8 * type.bytes - 1)) != 0) {
    return static_cast<double>(
        static_cast<std::int64_t>(raw | (~std::uint64_t{0} << (8 * type.bytes))));
  }
  return type.is_signed ? static_cast<double>(static_cast<std::int64_t>(raw))
                        : static_cast<double>(raw);
}

std::string arrayLabel(const std::string& path, const XmlElement& array) {
  const std::string* name = array.attribute("Name");
  return path + ":" + std::to_string(array.line) + " (DataArray" +
         (name != nullptr ? " '" + *name + "'" : std::string()) + ")";
}

// All values of a DataArray, converted to double.
std::vector<double> readDataArray(const std::string& path, const XmlElement& array,
                                  const BinaryLayout& layout) {
  const std::string where = arrayLabel(path, array);
  const std::string* type_name = array.attribute("type");
  JAWSIM_THROW_UNLESS(type_name != nullptr, where, "the DataArray has no type attribute",
                      kReexportFix);
  ScalarType type{};
  JAWSIM_THROW_UNLESS(scalarTypeOf(*type_name, type), where,
                      "unsupported data type '" + *type_name + "'",
                      "use a numeric type (Int8 … UInt64, Float32, Float64)");
  const std::string* format = array.attribute("format");
  const std::string format_name = format != nullptr ? *format : "ascii";
  std::vector<double> values;
  if (format_name == "ascii") {
    const std::string& text = array.text;
    std::size_t i = 0;
    while (true) {
      while (i < text.size() &&
             (text[i] == ' ' || text[i] == '\n' || text[i] == '\r' || text[i] == '\t')) {
        ++i;
      }
      if (i >= text.size()) break;
      double value = 0;
      const char* begin = text.data() + i + (text[i] == '+' ? 1 : 0);
      const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), value);
      if (ec != std::errc() || (end < text.data() + text.size() && *end != ' ' && *end != '\n' &&
                                *end != '\r' && *end != '\t')) {
        std::size_t stop = i;
        while (stop < text.size() && text[stop] != ' ' && text[stop] != '\n') ++stop;
        throw InputError(where,
                         "value " + std::to_string(values.size()) + " ('" +
                             text.substr(i, std::min<std::size_t>(stop - i, 40)) +
                             "') is not a number",
                         "correct or re-export the file");
      }
      values.push_back(value);
      i = static_cast<std::size_t>(end - text.data());
    }
  } else if (format_name == "binary") {
    const std::vector<unsigned char> bytes = io_detail::decodeBase64(array.text, where);
    const std::size_t header = static_cast<std::size_t>(layout.header_bytes);
    JAWSIM_THROW_UNLESS(bytes.size() >= header, where,
                        "the binary data are shorter than their " + std::to_string(header) +
                            "-byte size header (truncated?)",
                        kReexportFix);
    const std::uint64_t data_bytes =
        readUnsigned(bytes.data(), layout.header_bytes, layout.big_endian);
    JAWSIM_THROW_UNLESS(data_bytes <= bytes.size() - header, where,
                        "the size header announces " + std::to_string(data_bytes) +
                            " bytes, but only " + std::to_string(bytes.size() - header) +
                            " follow (truncated, compressed, or a wrong header_type?)",
                        kReexportFix);
    JAWSIM_THROW_UNLESS(
        data_bytes % static_cast<std::uint64_t>(type.bytes) == 0, where,
        std::to_string(data_bytes) + " bytes is not a whole number of " + *type_name + " values",
        kReexportFix);
    values.resize(static_cast<std::size_t>(data_bytes) / static_cast<std::size_t>(type.bytes));
    for (std::size_t k = 0; k < values.size(); ++k) {
      values[k] = readScalar(bytes.data() + header + k * static_cast<std::size_t>(type.bytes), type,
                             layout.big_endian);
    }
  } else {
    throw InputError(where, "data format '" + format_name + "' is not supported", kReexportFix);
  }
  return values;
}

long long readCountAttribute(const std::string& path, const XmlElement& element, const char* name) {
  const std::string where = path + ":" + std::to_string(element.line);
  const std::string* value = element.attribute(name);
  JAWSIM_THROW_UNLESS(value != nullptr, where, std::string("<") + element.name + "> has no " + name,
                      "re-export the file");
  const long long count = io_detail::parseInteger(*value, where, name);
  JAWSIM_THROW_UNLESS(count >= 0, where, std::string(name) + " is negative", "re-export the file");
  return count;
}

int readComponents(const std::string& path, const XmlElement& array) {
  const std::string* value = array.attribute("NumberOfComponents");
  if (value == nullptr) return 1;
  const long long components =
      io_detail::parseInteger(*value, arrayLabel(path, array), "NumberOfComponents");
  JAWSIM_THROW_UNLESS(components >= 1 && components <= 1024, arrayLabel(path, array),
                      "NumberOfComponents = " + *value, "re-export the file");
  return static_cast<int>(components);
}

const XmlElement& requireChild(const std::string& path, const XmlElement& parent,
                               const char* name) {
  const XmlElement* child = parent.child(name);
  JAWSIM_THROW_UNLESS(child != nullptr, path + ":" + std::to_string(parent.line),
                      "<" + parent.name + "> has no <" + name + ">",
                      "re-export the file as a VTK XML UnstructuredGrid");
  return *child;
}

const XmlElement& requireNamedArray(const std::string& path, const XmlElement& cells,
                                    const char* name) {
  for (const XmlElement* array : cells.childrenNamed("DataArray")) {
    const std::string* array_name = array->attribute("Name");
    if (array_name != nullptr && *array_name == name) return *array;
  }
  throw InputError(path + ":" + std::to_string(cells.line),
                   std::string("<Cells> has no DataArray named '") + name + "'",
                   "re-export the file as a VTK XML UnstructuredGrid");
}

const char* vtkCellTypeName(int type) {
  switch (type) {
    case 1:
      return "vertex";
    case 3:
      return "line";
    case 5:
      return "triangle";
    case 7:
      return "polygon";
    case 9:
      return "quad";
    case 10:
      return "tetra";
    case 12:
      return "hexahedron";
    case 13:
      return "wedge";
    case 14:
      return "pyramid";
    case 22:
      return "quadratic triangle";
    case 24:
      return "quadratic tetra";
    case 25:
      return "quadratic hexahedron";
    default:
      return "unknown";
  }
}

void readFieldSection(const std::string& path, const XmlElement* section, long long count,
                      const BinaryLayout& layout, std::vector<FieldData>& out) {
  if (section == nullptr) return;
  int unnamed = 0;
  for (const XmlElement* array : section->childrenNamed("DataArray")) {
    FieldData field;
    const std::string* name = array->attribute("Name");
    field.name = name != nullptr ? *name : "unnamed_" + std::to_string(unnamed++);
    field.num_components = readComponents(path, *array);
    field.values = readDataArray(path, *array, layout);
    const long long expected = count * field.num_components;
    JAWSIM_THROW_UNLESS(static_cast<long long>(field.values.size()) == expected,
                        arrayLabel(path, *array),
                        "has " + std::to_string(field.values.size()) + " values, expected " +
                            std::to_string(count) + " × " + std::to_string(field.num_components),
                        "re-export the file (the array does not match the mesh)");
    out.push_back(std::move(field));
  }
}

}  // namespace

void writeVtu(const std::string& path, const TetMesh& mesh, const VtuFields& fields) {
  writeUnstructuredGrid<4>(path, mesh.nodes, mesh.tets, kVtkTetra, fields);
}

void writeVtu(const std::string& path, const TriMesh& mesh, const VtuFields& fields) {
  writeUnstructuredGrid<3>(path, mesh.vertices, mesh.triangles, kVtkTriangle, fields);
}

namespace {

/// The cells a reader accepts: one linear VTK type with its corner count and wording.
struct CellKind {
  int vtk_type;
  const char* only_message;  ///< "only linear tetrahedra (VTK_TETRA = 10) are"
  const char* only_fix;
  const char* corner_words;  ///< "4 nodes per tetrahedron"
  const char* plural;        ///< "tetrahedra"
  const char* no_cells_fix;
};

const CellKind kTetKind{kVtkTetra, "only linear tetrahedra (VTK_TETRA = 10) are",
                        "export a mesh of linear tetrahedra only (a surface must first be "
                        "meshed, e.g. with 'jawsim mesh'; quadratic tets must be linear)",
                        "4 nodes per tetrahedron", "tetrahedra",
                        "save the tetrahedral mesh, not just its points"};
const CellKind kTriangleKind{kVtkTriangle, "only linear triangles (VTK_TRIANGLE = 5) are",
                             "export the surface as triangles only (triangulate polygons and "
                             "quads first, e.g. ParaView's Triangulate filter)",
                             "3 nodes per triangle", "triangles",
                             "save the triangle surface, not just its points"};

template <int kCorners>
void readUnstructuredGrid(const std::string& path, const CellKind& kind, VtuFields* fields,
                          Eigen::Matrix3Xd* points_out,
                          Eigen::Matrix<int, kCorners, Eigen::Dynamic>* cells_out) {
  const std::string text = io_detail::readWholeFile(path);
  // Appended raw data may contain '<' bytes, so refuse it before parsing the XML.
  const std::size_t appended = text.find("<AppendedData");
  if (appended != std::string::npos) {
    throw InputError(path + ":" + std::to_string(io_detail::lineOfOffset(text, appended)),
                     "appended data (<AppendedData>) are not supported", kReexportFix);
  }
  const XmlElement root = io_detail::parseXml(path, text);
  const std::string root_where = path + ":" + std::to_string(root.line);
  JAWSIM_THROW_UNLESS(root.name == "VTKFile", root_where,
                      "the root element is <" + root.name + ">, not <VTKFile>",
                      "give a VTK XML (.vtu) file");
  const std::string* type = root.attribute("type");
  JAWSIM_THROW_UNLESS(type != nullptr && *type == "UnstructuredGrid", root_where,
                      "the file holds a " + (type != nullptr ? *type : std::string("(untyped)")) +
                          ", not an UnstructuredGrid",
                      "convert the data set to an unstructured grid of tetrahedra");
  const std::string* compressor = root.attribute("compressor");
  JAWSIM_THROW_UNLESS(
      compressor == nullptr || compressor->empty(), root_where,
      "compressed data (" + (compressor != nullptr ? *compressor : "") + ") are not supported",
      kReexportFix);
  BinaryLayout layout;
  if (const std::string* header_type = root.attribute("header_type")) {
    JAWSIM_THROW_UNLESS(*header_type == "UInt32" || *header_type == "UInt64", root_where,
                        "header_type '" + *header_type + "', expected UInt32 or UInt64",
                        kReexportFix);
    layout.header_bytes = *header_type == "UInt64" ? 8 : 4;
  }
  if (const std::string* byte_order = root.attribute("byte_order")) {
    JAWSIM_THROW_UNLESS(*byte_order == "LittleEndian" || *byte_order == "BigEndian", root_where,
                        "byte_order '" + *byte_order + "'", kReexportFix);
    layout.big_endian = *byte_order == "BigEndian";
  }

  const XmlElement& grid = requireChild(path, root, "UnstructuredGrid");
  const std::vector<const XmlElement*> pieces = grid.childrenNamed("Piece");
  JAWSIM_THROW_UNLESS(pieces.size() == 1, path + ":" + std::to_string(grid.line),
                      "the grid has " + std::to_string(pieces.size()) + " pieces, expected 1",
                      "merge the pieces into one (ParaView: Merge Blocks) and save again");
  const XmlElement& piece = *pieces[0];
  const long long num_points = readCountAttribute(path, piece, "NumberOfPoints");
  const long long num_cells = readCountAttribute(path, piece, "NumberOfCells");
  JAWSIM_THROW_UNLESS(num_cells > 0, path + ":" + std::to_string(piece.line),
                      "the grid has no cells", kind.no_cells_fix);

  {
    const XmlElement& points = requireChild(path, piece, "Points");
    const XmlElement& array = requireChild(path, points, "DataArray");
    JAWSIM_THROW_UNLESS(readComponents(path, array) == 3, arrayLabel(path, array),
                        "points need 3 components", "re-export the file");
    const std::vector<double> coordinates = readDataArray(path, array, layout);
    JAWSIM_THROW_UNLESS(static_cast<long long>(coordinates.size()) == 3 * num_points,
                        arrayLabel(path, array),
                        "has " + std::to_string(coordinates.size()) + " coordinates for " +
                            std::to_string(num_points) + " points",
                        "re-export the file");
    *points_out = Eigen::Map<const Eigen::Matrix3Xd>(coordinates.data(), 3, num_points);
    for (long long k = 0; k < num_points; ++k) {
      JAWSIM_THROW_UNLESS(points_out->col(k).allFinite(),
                          arrayLabel(path, array) + ": point " + std::to_string(k),
                          "a coordinate is not finite", "repair the mesh");
    }
  }
  {
    const XmlElement& cells = requireChild(path, piece, "Cells");
    const XmlElement& types_array = requireNamedArray(path, cells, "types");
    const std::vector<double> types = readDataArray(path, types_array, layout);
    JAWSIM_THROW_UNLESS(static_cast<long long>(types.size()) == num_cells,
                        arrayLabel(path, types_array),
                        "has " + std::to_string(types.size()) + " types for " +
                            std::to_string(num_cells) + " cells",
                        "re-export the file");
    for (long long e = 0; e < num_cells; ++e) {
      const double type_value = types[static_cast<std::size_t>(e)];
      // VTK cell types are small non-negative integers (UInt8); anything else is not a type,
      // and converting it to int would be undefined behaviour (NaN, inf, 1e30).
      if (!(type_value >= 0 && type_value <= 255) || type_value != std::floor(type_value)) {
        throw InputError(arrayLabel(path, types_array) + ": cell " + std::to_string(e),
                         "cell type " + formatNumber(type_value) +
                             " is not a VTK cell type (an integer in [0, 255])",
                         "re-export the file");
      }
      const int cell_type = static_cast<int>(type_value);
      if (cell_type != kind.vtk_type) {
        throw InputError(arrayLabel(path, types_array) + ": cell " + std::to_string(e),
                         "cell type " + std::to_string(cell_type) + " (" +
                             vtkCellTypeName(cell_type) + ") is not supported; " +
                             kind.only_message,
                         kind.only_fix);
      }
    }
    const XmlElement& offsets_array = requireNamedArray(path, cells, "offsets");
    const std::vector<double> offsets = readDataArray(path, offsets_array, layout);
    JAWSIM_THROW_UNLESS(static_cast<long long>(offsets.size()) == num_cells,
                        arrayLabel(path, offsets_array),
                        "has " + std::to_string(offsets.size()) + " offsets for " +
                            std::to_string(num_cells) + " cells",
                        "re-export the file");
    for (long long e = 0; e < num_cells; ++e) {
      JAWSIM_THROW_UNLESS(offsets[static_cast<std::size_t>(e)] == kCorners * static_cast<double>(e + 1),
                          arrayLabel(path, offsets_array) + ": cell " + std::to_string(e),
                          "offset " + formatNumber(offsets[static_cast<std::size_t>(e)]) +
                              " does not match " + kind.corner_words,
                          "re-export the file");
    }
    const XmlElement& connectivity_array = requireNamedArray(path, cells, "connectivity");
    const std::vector<double> connectivity = readDataArray(path, connectivity_array, layout);
    JAWSIM_THROW_UNLESS(static_cast<long long>(connectivity.size()) == kCorners * num_cells,
                        arrayLabel(path, connectivity_array),
                        "has " + std::to_string(connectivity.size()) + " entries for " +
                            std::to_string(num_cells) + " " + kind.plural,
                        "re-export the file");
    cells_out->resize(kCorners, num_cells);
    for (long long e = 0; e < num_cells; ++e) {
      for (int c = 0; c < kCorners; ++c) {
        const double node = connectivity[static_cast<std::size_t>(kCorners * e + c)];
        if (!(node >= 0 && node < static_cast<double>(num_points)) || node != std::floor(node)) {
          throw InputError(arrayLabel(path, connectivity_array) + ": cell " + std::to_string(e),
                           "node index " + formatNumber(node) + " is outside [0, " +
                               std::to_string(num_points) + ")",
                           "re-export the file");
        }
        (*cells_out)(c, e) = static_cast<int>(node);
      }
    }
  }
  if (fields != nullptr) {
    *fields = VtuFields{};
    readFieldSection(path, piece.child("PointData"), num_points, layout, fields->point_data);
    readFieldSection(path, piece.child("CellData"), num_cells, layout, fields->cell_data);
  }
}

}  // namespace

TetMesh readVtu(const std::string& path, VtuFields* fields) {
  TetMesh mesh;
  readUnstructuredGrid<4>(path, kTetKind, fields, &mesh.nodes, &mesh.tets);
  return mesh;
}

TriMesh readSurfaceVtu(const std::string& path, VtuFields* fields) {
  TriMesh mesh;
  readUnstructuredGrid<3>(path, kTriangleKind, fields, &mesh.vertices, &mesh.triangles);
  return mesh;
}

}  // namespace jawsim::fem
