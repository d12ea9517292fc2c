#include "jawsim/fem_disk/io/stl_io.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"

namespace jawsim::fem {

namespace {

constexpr std::size_t kBinaryHeaderBytes = 84;    // 80-byte header + uint32 triangle count
constexpr std::size_t kBinaryTriangleBytes = 50;  // normal, 3 corners (12 float32) + uint16

std::uint32_t readLittleEndianUint32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8) |
         (static_cast<std::uint32_t>(bytes[2]) << 16) | (static_cast<std::uint32_t>(bytes[3]) << 24);
}

float readLittleEndianFloat(const unsigned char* bytes) {
  const std::uint32_t bits = readLittleEndianUint32(bytes);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

void writeLittleEndianUint32(std::ostream& out, std::uint32_t value) {
  const char bytes[4] = {static_cast<char>(value & 0xff), static_cast<char>((value >> 8) & 0xff),
                         static_cast<char>((value >> 16) & 0xff),
                         static_cast<char>((value >> 24) & 0xff)};
  out.write(bytes, 4);
}

void writeLittleEndianFloat(std::ostream& out, float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  writeLittleEndianUint32(out, bits);
}

// Merges corners with bit-identical coordinates into vertices, in order of first appearance.
class VertexWelder {
 public:
  int add(const Eigen::Vector3d& corner) {
    Key key;
    for (int axis = 0; axis < 3; ++axis) {
      const double value = corner[axis] + 0.0;  // −0 + 0 = +0: one vertex for both zeros
      std::memcpy(&key.bits[axis], &value, sizeof(double));
    }
    const auto [it, inserted] = index_.emplace(key, static_cast<int>(vertices_.size()));
    if (inserted) vertices_.push_back(corner);
    return it->second;
  }
  Eigen::Matrix3Xd vertices() const {
    Eigen::Matrix3Xd result(3, static_cast<Eigen::Index>(vertices_.size()));
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      result.col(static_cast<Eigen::Index>(v)) = vertices_[v];
    }
    return result;
  }

 private:
  struct Key {
    std::uint64_t bits[3];
    bool operator==(const Key& other) const {
      return bits[0] == other.bits[0] && bits[1] == other.bits[1] && bits[2] == other.bits[2];
    }
  };
  struct KeyHash {
    std::size_t operator()(const Key& key) const {
      std::uint64_t h = 0x9e3779b97f4a7c15ULL;
      for (std::uint64_t b : key.bits) {
        h ^= b + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
      }
      return static_cast<std::size_t>(h);
    }
  };
  std::unordered_map<Key, int, KeyHash> index_;
  std::vector<Eigen::Vector3d> vertices_;
};

TriMesh finish(VertexWelder& welder, std::vector<int>& corner_vertices) {
  TriMesh mesh;
  mesh.vertices = welder.vertices();
  mesh.triangles = Eigen::Map<const Eigen::Matrix3Xi>(
      corner_vertices.data(), 3, static_cast<Eigen::Index>(corner_vertices.size() / 3));
  return mesh;
}

TriMesh readBinaryStl(const std::string& path, const std::string& bytes, std::uint32_t count) {
  VertexWelder welder;
  std::vector<int> corner_vertices;
  corner_vertices.reserve(3 * static_cast<std::size_t>(count));
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  for (std::uint32_t t = 0; t < count; ++t) {
    const unsigned char* record = data + kBinaryHeaderBytes + kBinaryTriangleBytes * t;
    for (int corner = 0; corner < 3; ++corner) {
      Eigen::Vector3d position;
      for (int axis = 0; axis < 3; ++axis) {
        position[axis] = readLittleEndianFloat(record + 12 + 12 * corner + 4 * axis);
      }
      if (!position.allFinite()) {
        throw InputError(path + ": triangle " + std::to_string(t),
                         "corner " + std::to_string(corner) + " has a non-finite coordinate",
                         "repair or re-export the mesh");
      }
      corner_vertices.push_back(welder.add(position));
    }
  }
  JAWSIM_THROW_UNLESS(count > 0, path, "the binary STL file has no triangles",
                      "export the surface with its triangles");
  return finish(welder, corner_vertices);
}

TriMesh readAsciiStl(const std::string& path, const std::string& text) {
  io_detail::LineCursor cursor(path, text);
  VertexWelder welder;
  std::vector<int> corner_vertices;
  std::string_view line;
  bool seen_solid = false;
  bool in_loop = false;
  int loop_vertices = 0;
  int loop_line = 0;
  while (cursor.next(line)) {
    const std::vector<std::string_view> tokens = io_detail::splitWhitespace(line);
    if (tokens.empty()) continue;
    const std::string keyword = io_detail::toLower(tokens[0]);
    if (!seen_solid) {
      if (keyword != "solid") {
        throw InputError(cursor.where(),
                         "not an STL file: an ASCII STL starts with 'solid' and the size (" +
                             std::to_string(text.size()) +
                             " bytes) is not that of a binary STL (84 + 50·n)",
                         "check the file; a truncated binary STL must be re-exported");
      }
      seen_solid = true;
    } else if (keyword == "facet" || keyword == "endfacet" || keyword == "endsolid" ||
               keyword == "solid") {
      if (in_loop) {
        throw InputError(cursor.where(), "'" + std::string(tokens[0]) +
                                             "' inside the loop begun at line " +
                                             std::to_string(loop_line),
                         "close each 'outer loop' with 'endloop'");
      }
    } else if (keyword == "outer") {
      if (in_loop) {
        throw InputError(cursor.where(), "nested 'outer loop'", "close each loop with 'endloop'");
      }
      in_loop = true;
      loop_vertices = 0;
      loop_line = cursor.lineNumber();
    } else if (keyword == "vertex") {
      if (!in_loop) {
        throw InputError(cursor.where(), "'vertex' outside an 'outer loop'",
                         "put the 3 vertices of each facet inside 'outer loop' … 'endloop'");
      }
      if (tokens.size() != 4) {
        throw InputError(cursor.where(), "vertex line has " + std::to_string(tokens.size() - 1) +
                                             " coordinates, expected 3",
                         "write 'vertex x y z'");
      }
      if (++loop_vertices > 3) {
        throw InputError(cursor.where(), "facet loop has more than 3 vertices",
                         "STL facets are triangles; triangulate the surface");
      }
      Eigen::Vector3d position;
      for (int axis = 0; axis < 3; ++axis) {
        position[axis] = io_detail::parseReal(tokens[1 + axis], cursor.where(), "coordinate");
      }
      corner_vertices.push_back(welder.add(position));
    } else if (keyword == "endloop") {
      if (!in_loop || loop_vertices != 3) {
        throw InputError(cursor.where(),
                         in_loop ? "facet loop has " + std::to_string(loop_vertices) +
                                       " vertices, expected 3"
                                 : std::string("'endloop' without 'outer loop'"),
                         "STL facets are triangles with 3 vertices");
      }
      in_loop = false;
    } else {
      throw InputError(cursor.where(), "unexpected '" + std::string(tokens[0]) + "' in ASCII STL",
                       "check the file; expected facet/outer loop/vertex/endloop/endfacet");
    }
  }
  if (in_loop) {
    throw InputError(path + ":" + std::to_string(cursor.lineNumber()),
                     "the file ends inside the facet loop begun at line " +
                         std::to_string(loop_line) + " (truncated?)",
                     "re-export the complete file");
  }
  JAWSIM_THROW_UNLESS(!corner_vertices.empty(), path, "the STL file has no facets",
                      "export the surface with its triangles");
  return finish(welder, corner_vertices);
}

}  // namespace

TriMesh readStl(const std::string& path) {
  const std::string bytes = io_detail::readWholeFile(path);
  std::string size_problem = "its size, " + std::to_string(bytes.size()) + " bytes, is not 84 + 50·n";
  if (bytes.size() >= kBinaryHeaderBytes) {
    const std::uint32_t count =
        readLittleEndianUint32(reinterpret_cast<const unsigned char*>(bytes.data()) + 80);
    const std::size_t expected = kBinaryHeaderBytes + kBinaryTriangleBytes * std::size_t{count};
    if (bytes.size() == expected) return readBinaryStl(path, bytes, count);
    size_problem += " for the triangle count n = " + std::to_string(count) +
                    " stored at byte 80 (that needs " + std::to_string(expected) + " bytes)";
  }
  // Text never holds NUL bytes; binary STL nearly always does (attribute words, small floats),
  // so a binary file with a header starting with "solid" is still recognised as truncated.
  const bool looks_like_text = bytes.find('\0') == std::string::npos;
  const std::string_view leading = io_detail::trim(std::string_view(bytes).substr(0, 512));
  if (!looks_like_text || io_detail::toLower(leading.substr(0, 5)) != "solid") {
    throw InputError(path,
                     "not a readable STL file: " + std::string(looks_like_text ? "it does not start with 'solid' (ASCII STL) and " : "it holds binary data, but ") +
                         size_problem + " (binary STL); the file is truncated or not STL",
                     "re-export the mesh as STL");
  }
  return readAsciiStl(path, bytes);
}

void writeStl(const TriMesh& mesh, const std::string& path, StlEncoding encoding) {
  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  auto normalOf = [&mesh](int t) -> Eigen::Vector3d {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t));
    const Eigen::Vector3d b = mesh.vertices.col(mesh.triangles(1, t));
    const Eigen::Vector3d c = mesh.vertices.col(mesh.triangles(2, t));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    return length > 0 ? Eigen::Vector3d(n / length) : Eigen::Vector3d::Zero();
  };
  if (encoding == StlEncoding::kBinary) {
    char header[80] = {};
    std::strncpy(header, "jawsim binary STL (little-endian float32)", sizeof header - 1);
    out.write(header, sizeof header);
    writeLittleEndianUint32(out, static_cast<std::uint32_t>(mesh.numTriangles()));
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      const Eigen::Vector3d n = normalOf(t);
      for (int axis = 0; axis < 3; ++axis) writeLittleEndianFloat(out, static_cast<float>(n[axis]));
      for (int corner = 0; corner < 3; ++corner) {
        for (int axis = 0; axis < 3; ++axis) {
          writeLittleEndianFloat(out,
                                 static_cast<float>(mesh.vertices(axis, mesh.triangles(corner, t))));
        }
      }
      out.write("\0\0", 2);  // attribute byte count
    }
  } else {
    out << "solid jawsim\n" << std::setprecision(17);
    for (int t = 0; t < mesh.numTriangles(); ++t) {
      const Eigen::Vector3d n = normalOf(t);
      out << "  facet normal " << n[0] << ' ' << n[1] << ' ' << n[2] << "\n    outer loop\n";
      for (int corner = 0; corner < 3; ++corner) {
        const int v = mesh.triangles(corner, t);
        out << "      vertex " << mesh.vertices(0, v) << ' ' << mesh.vertices(1, v) << ' '
            << mesh.vertices(2, v) << '\n';
      }
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid jawsim\n";
  }
  writer.commit();
}

}  // namespace jawsim::fem
