#include "jawsim/fem_disk/io/obj_io.h"

#include <iomanip>
#include <string_view>
#include <vector>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "text_input.h"

namespace jawsim::fem {

using io_detail::LineCursor;
using io_detail::parseInteger;
using io_detail::parseReal;

namespace {

bool isIgnoredKeyword(std::string_view keyword) {
  static constexpr std::string_view kIgnored[] = {"vn", "vt", "vp", "g", "o", "s", "usemtl",
                                                  "mtllib"};
  for (std::string_view ignored : kIgnored) {
    if (keyword == ignored) return true;
  }
  return false;
}

// The vertex index of one face reference ("a", "a/b", "a//c", "a/b/c"), 0-based.
long long parseFaceVertex(std::string_view reference, long long vertices_so_far,
                          const std::string& where) {
  const std::string_view index_text = reference.substr(0, reference.find('/'));
  const long long index = parseInteger(index_text, where, "face vertex index");
  if (index == 0) {
    throw InputError(where, "face vertex index 0 is invalid (OBJ indices are 1-based)",
                     "number the vertices from 1, or use negative (relative) indices");
  }
  return index > 0 ? index - 1 : vertices_so_far + index;
}

struct PendingTriangle {
  long long a, b, c;
  int line;
};

}  // namespace

TriMesh readObj(const std::string& path) {
  const std::string text = io_detail::readWholeFile(path);
  LineCursor cursor(path, text);
  std::vector<double> coordinates;
  std::vector<PendingTriangle> triangles;
  std::string_view physical;
  std::string logical;  // one logical line: physical lines joined where they end in '\\'
  while (cursor.next(physical)) {
    const int first_line = cursor.lineNumber();
    logical.assign(io_detail::stripComment(physical, '#'));
    while (!io_detail::trim(logical).empty() && io_detail::trim(logical).back() == '\\' &&
           cursor.next(physical)) {
      logical.resize(logical.rfind('\\'));
      logical.push_back(' ');
      logical.append(io_detail::stripComment(physical, '#'));
    }
    std::string_view line = logical;
    if (!io_detail::trim(line).empty() && io_detail::trim(line).back() == '\\') {
      line = line.substr(0, line.rfind('\\'));  // a continuation at the end of the file
    }
    const std::string where = path + ":" + std::to_string(first_line);
    const std::vector<std::string_view> tokens = io_detail::splitWhitespace(line);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      if (tokens.size() < 4) {
        throw InputError(where, "vertex line has " + std::to_string(tokens.size() - 1) +
                                    " coordinates, expected 3",
                         "write 'v x y z'");
      }
      for (int axis = 0; axis < 3; ++axis) {
        coordinates.push_back(parseReal(tokens[1 + axis], where, "vertex coordinate"));
      }
    } else if (keyword == "f") {
      if (tokens.size() < 4) {
        throw InputError(where, "face has " + std::to_string(tokens.size() - 1) +
                                    " vertices, a face needs at least 3",
                         "remove the line or complete the face");
      }
      const long long vertices_so_far = static_cast<long long>(coordinates.size() / 3);
      std::vector<long long> polygon;
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        polygon.push_back(parseFaceVertex(tokens[i], vertices_so_far, where));
      }
      for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
        triangles.push_back({polygon[0], polygon[i], polygon[i + 1], first_line});
      }
    } else if (!isIgnoredKeyword(keyword)) {
      throw InputError(where, "unsupported OBJ element '" + std::string(keyword) + "'",
                       "export the surface as vertices ('v') and polygonal faces ('f') only");
    }
  }

  const long long num_vertices = static_cast<long long>(coordinates.size() / 3);
  JAWSIM_THROW_UNLESS(!triangles.empty(), path, "the file has no faces ('f' lines)",
                      "export the surface with its faces");
  TriMesh mesh;
  mesh.vertices = Eigen::Map<const Eigen::Matrix3Xd>(coordinates.data(), 3, num_vertices);
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const long long corners[3] = {triangles[t].a, triangles[t].b, triangles[t].c};
    for (int k = 0; k < 3; ++k) {
      if (corners[k] < 0 || corners[k] >= num_vertices) {
        throw InputError(path + ":" + std::to_string(triangles[t].line),
                         "face refers to vertex " + std::to_string(corners[k] + 1) +
                             " (1-based), but the file has " + std::to_string(num_vertices) +
                             " vertices",
                         "correct the face indices");
      }
      mesh.triangles(k, static_cast<Eigen::Index>(t)) = static_cast<int>(corners[k]);
    }
  }
  return mesh;
}

void writeObj(const TriMesh& mesh, const std::string& path) {
  AtomicFileWriter writer(path);
  std::ostream& out = writer.stream();
  out << "# jawsim surface mesh: " << mesh.numVertices() << " vertices, " << mesh.numTriangles()
      << " triangles\n"
      << std::setprecision(17);
  for (int v = 0; v < mesh.numVertices(); ++v) {
    out << "v " << mesh.vertices(0, v) << ' ' << mesh.vertices(1, v) << ' ' << mesh.vertices(2, v)
        << '\n';
  }
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    out << "f " << mesh.triangles(0, t) + 1 << ' ' << mesh.triangles(1, t) + 1 << ' '
        << mesh.triangles(2, t) + 1 << '\n';
  }
  writer.commit();
}

}  // namespace jawsim::fem
