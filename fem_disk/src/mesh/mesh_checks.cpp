#include "jawsim/fem_disk/mesh/mesh_checks.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

constexpr double kDegenerateTriangleRelativeArea = 1e-12;

// One directed use of an edge by a triangle.
struct EdgeUse {
  int low, high;  // the edge's vertices, low < high
  int from;       // the vertex the triangle traverses the edge from
  int triangle;
};

enum class EdgeDefect { kNone, kBoundary, kNonManifold, kInconsistent };

// The edge uses grouped by edge, with each group's defect.
struct EdgeTable {
  std::vector<EdgeUse> uses;                     // sorted by (low, high)
  std::vector<std::pair<std::size_t, std::size_t>> groups;  // [begin, end) into uses
  std::vector<EdgeDefect> defects;               // one per group
};

void requireIndicesInRange(const TriMesh& surface) {
  const int num_vertices = surface.numVertices();
  for (int t = 0; t < surface.numTriangles(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int v = surface.triangles(c, t);
      if (v < 0 || v >= num_vertices) {
        throw InputError("surface: triangle " + std::to_string(t),
                         "vertex index " + std::to_string(v) + " is outside [0, " +
                             std::to_string(num_vertices) + ")",
                         "correct the triangle indices");
      }
    }
  }
}

EdgeTable buildEdgeTable(const TriMesh& surface) {
  EdgeTable table;
  table.uses.reserve(3 * static_cast<std::size_t>(surface.numTriangles()));
  for (int t = 0; t < surface.numTriangles(); ++t) {
    for (int c = 0; c < 3; ++c) {
      const int from = surface.triangles(c, t);
      const int to = surface.triangles((c + 1) % 3, t);
      if (from == to) continue;  // a collapsed edge of a degenerate triangle
      table.uses.push_back({std::min(from, to), std::max(from, to), from, t});
    }
  }
  std::sort(table.uses.begin(), table.uses.end(), [](const EdgeUse& a, const EdgeUse& b) {
    return a.low != b.low ? a.low < b.low : a.high != b.high ? a.high < b.high : a.triangle < b.triangle;
  });
  for (std::size_t begin = 0; begin < table.uses.size();) {
    std::size_t end = begin + 1;
    while (end < table.uses.size() && table.uses[end].low == table.uses[begin].low &&
           table.uses[end].high == table.uses[begin].high) {
      ++end;
    }
    EdgeDefect defect = EdgeDefect::kNone;
    if (end - begin == 1) defect = EdgeDefect::kBoundary;
    else if (end - begin > 2) defect = EdgeDefect::kNonManifold;
    else if (table.uses[begin].from == table.uses[begin + 1].from) defect = EdgeDefect::kInconsistent;
    table.groups.emplace_back(begin, end);
    table.defects.push_back(defect);
    begin = end;
  }
  return table;
}

bool isDegenerateTriangle(const TriMesh& surface, int t) {
  const int a = surface.triangles(0, t), b = surface.triangles(1, t), c = surface.triangles(2, t);
  if (a == b || b == c || a == c) return true;
  const Eigen::Vector3d pa = surface.vertices.col(a);
  const Eigen::Vector3d pb = surface.vertices.col(b);
  const Eigen::Vector3d pc = surface.vertices.col(c);
  const double twice_area = (pb - pa).cross(pc - pa).norm();
  const double longest_squared =
      std::max({(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
  return 0.5 * twice_area <= kDegenerateTriangleRelativeArea * longest_squared;
}

int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

int countComponents(const TriMesh& surface, const EdgeTable& table) {
  std::vector<int> parent(static_cast<std::size_t>(surface.numTriangles()));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& [begin, end] : table.groups) {
    for (std::size_t k = begin + 1; k < end; ++k) {
      const int a = findRoot(parent, table.uses[begin].triangle);
      const int b = findRoot(parent, table.uses[k].triangle);
      if (a != b) parent[a] = b;
    }
  }
  int components = 0;
  for (int t = 0; t < surface.numTriangles(); ++t) components += findRoot(parent, t) == t;
  return components;
}

}  // namespace

bool SurfaceReport::isClosedManifold() const {
  return components > 0 && boundary_edges == 0 && nonmanifold_edges == 0 &&
         inconsistently_oriented_edges == 0 && degenerate_triangles == 0;
}

double calcSignedVolume(const TriMesh& surface) {
  if (surface.numVertices() == 0) return 0.0;
  const Eigen::Vector3d reference = surface.vertices.rowwise().mean();
  double six_volume = 0;
  for (int t = 0; t < surface.numTriangles(); ++t) {
    const Eigen::Vector3d a = surface.vertices.col(surface.triangles(0, t)) - reference;
    const Eigen::Vector3d b = surface.vertices.col(surface.triangles(1, t)) - reference;
    const Eigen::Vector3d c = surface.vertices.col(surface.triangles(2, t)) - reference;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

double calcSurfaceArea(const TriMesh& surface) {
  double twice_area = 0;
  for (int t = 0; t < surface.numTriangles(); ++t) {
    const Eigen::Vector3d a = surface.vertices.col(surface.triangles(0, t));
    const Eigen::Vector3d b = surface.vertices.col(surface.triangles(1, t));
    const Eigen::Vector3d c = surface.vertices.col(surface.triangles(2, t));
    twice_area += (b - a).cross(c - a).norm();
  }
  return 0.5 * twice_area;
}

SurfaceReport checkSurface(const TriMesh& surface) {
  requireIndicesInRange(surface);
  const EdgeTable table = buildEdgeTable(surface);
  SurfaceReport report;
  for (EdgeDefect defect : table.defects) {
    report.boundary_edges += defect == EdgeDefect::kBoundary;
    report.nonmanifold_edges += defect == EdgeDefect::kNonManifold;
    report.inconsistently_oriented_edges += defect == EdgeDefect::kInconsistent;
  }
  for (int t = 0; t < surface.numTriangles(); ++t) {
    report.degenerate_triangles += isDegenerateTriangle(surface, t);
  }
  report.components = countComponents(surface, table);
  report.signed_volume = calcSignedVolume(surface);
  report.area = calcSurfaceArea(surface);
  return report;
}

void requireClosedManifold(const TriMesh& surface, const std::string& where) {
  JAWSIM_THROW_UNLESS(surface.numTriangles() > 0, where, "the surface has no triangles",
                      "give a closed triangle surface");
  const SurfaceReport report = checkSurface(surface);
  if (report.isClosedManifold()) return;

  std::ostringstream problem;
  problem << "the surface is not a closed, consistently oriented manifold (" << report.boundary_edges
          << " boundary edges, " << report.nonmanifold_edges << " non-manifold edges, "
          << report.inconsistently_oriented_edges << " inconsistently oriented edges, "
          << report.degenerate_triangles << " degenerate triangles)";
  std::string fix;
  // Name the first offending edge in (low, high) vertex order: deterministic and findable.
  const EdgeTable table = buildEdgeTable(surface);
  for (std::size_t g = 0; g < table.groups.size(); ++g) {
    if (table.defects[g] == EdgeDefect::kNone) continue;
    const auto [begin, end] = table.groups[g];
    problem << "; first ";
    switch (table.defects[g]) {
      case EdgeDefect::kBoundary:
        problem << "boundary";
        fix = "close the holes (e.g. MeshLab: Filters > Remeshing > Close Holes)";
        break;
      case EdgeDefect::kNonManifold:
        problem << "non-manifold";
        fix = "remove the extra triangles so that every edge joins exactly two (e.g. MeshLab: "
              "Filters > Cleaning and Repairing > Repair non Manifold Edges)";
        break;
      default:
        problem << "inconsistently oriented";
        fix = "orient the triangles consistently (e.g. MeshLab: Filters > Normals > Re-Orient "
              "all faces coherently)";
    }
    problem << " edge: vertices " << table.uses[begin].low << "-" << table.uses[begin].high
            << ", used by " << end - begin << " triangle" << (end - begin > 1 ? "s" : "") << " (";
    for (std::size_t k = begin; k < end; ++k) problem << (k > begin ? ", " : "") << table.uses[k].triangle;
    problem << ")";
    break;
  }
  if (fix.empty()) {
    for (int t = 0; t < surface.numTriangles(); ++t) {
      if (!isDegenerateTriangle(surface, t)) continue;
      problem << "; first degenerate triangle: " << t << " (vertices " << surface.triangles(0, t)
              << ", " << surface.triangles(1, t) << ", " << surface.triangles(2, t) << ")";
      fix = "remove zero-area triangles and merge duplicate vertices (e.g. MeshLab: Filters > "
            "Cleaning and Repairing)";
      break;
    }
  }
  throw InputError(where, problem.str(), fix);
}

double calcTetSignedVolume(const TetMesh& mesh, int tet) {
  JAWSIM_ASSERT(tet >= 0 && tet < mesh.numTets());
  const int a = mesh.tets(0, tet), b = mesh.tets(1, tet), c = mesh.tets(2, tet), d = mesh.tets(3, tet);
  JAWSIM_ASSERT(std::min({a, b, c, d}) >= 0 && std::max({a, b, c, d}) < mesh.numNodes());
  const Eigen::Vector3d pa = mesh.nodes.col(a);
  return (mesh.nodes.col(b) - pa).dot((mesh.nodes.col(c) - pa).cross(mesh.nodes.col(d) - pa)) / 6.0;
}

double calcTetMeshVolume(const TetMesh& mesh) {
  double volume = 0;
  for (int e = 0; e < mesh.numTets(); ++e) volume += calcTetSignedVolume(mesh, e);
  return volume;
}

namespace {

double longestEdgeCubed(const TetMesh& mesh, int tet) {
  double longest_squared = 0;
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      longest_squared = std::max(
          longest_squared, (mesh.nodes.col(mesh.tets(i, tet)) - mesh.nodes.col(mesh.tets(j, tet))).squaredNorm());
    }
  }
  return longest_squared * std::sqrt(longest_squared);
}

std::string nodeList(const TetMesh& mesh, int tet) {
  return std::to_string(mesh.tets(0, tet)) + ", " + std::to_string(mesh.tets(1, tet)) + ", " +
         std::to_string(mesh.tets(2, tet)) + ", " + std::to_string(mesh.tets(3, tet));
}

}  // namespace

void requireValidTets(const TetMesh& mesh, const std::string& where) {
  JAWSIM_THROW_UNLESS(mesh.numTets() > 0, where, "the mesh has no tets", "give a tetrahedral mesh");
  for (int k = 0; k < mesh.numNodes(); ++k) {
    JAWSIM_THROW_UNLESS(mesh.nodes.col(k).allFinite(), where + ": node " + std::to_string(k),
                        "a coordinate is not finite", "repair the mesh");
  }
  const int num_nodes = mesh.numNodes();
  for (int e = 0; e < mesh.numTets(); ++e) {
    for (int c = 0; c < 4; ++c) {
      const int node = mesh.tets(c, e);
      JAWSIM_THROW_UNLESS(node >= 0 && node < num_nodes, where + ": tet " + std::to_string(e),
                          "node index " + std::to_string(node) + " is outside [0, " +
                              std::to_string(num_nodes) + ")",
                          "correct the connectivity (indices are 0-based)");
    }
  }
  int inverted = 0, degenerate = 0, first_inverted = -1, first_degenerate = -1;
  for (int e = 0; e < mesh.numTets(); ++e) {
    const double volume = calcTetSignedVolume(mesh, e);
    bool repeated = false;
    for (int i = 0; i < 4; ++i) {
      for (int j = i + 1; j < 4; ++j) repeated |= mesh.tets(i, e) == mesh.tets(j, e);
    }
    if (repeated || std::abs(volume) <= kDegenerateTetRelativeVolume * longestEdgeCubed(mesh, e)) {
      if (degenerate++ == 0) first_degenerate = e;
    } else if (volume < 0) {
      if (inverted++ == 0) first_inverted = e;
    }
  }
  if (inverted == 0 && degenerate == 0) return;
  const std::string counts = std::to_string(inverted) + " inverted and " + std::to_string(degenerate) +
                             " degenerate of " + std::to_string(mesh.numTets()) + " tets";
  const int first = first_inverted >= 0 && (first_degenerate < 0 || first_inverted < first_degenerate)
                        ? first_inverted
                        : first_degenerate;
  std::ostringstream problem;
  problem.precision(6);
  problem << "tet " << first << " (nodes " << nodeList(mesh, first) << ") is "
          << (first == first_inverted ? "inverted" : "degenerate") << ": signed volume "
          << calcTetSignedVolume(mesh, first) << ", longest edge³ " << longestEdgeCubed(mesh, first)
          << " (" << counts << ")";
  std::string fix;
  if (first == first_inverted) {
    fix = inverted == mesh.numTets()
              ? "every tet is inverted: the file uses the opposite orientation convention; swap "
                "two nodes (e.g. the last two) of every tet"
              : "swap two nodes of each inverted tet, or remesh";
  } else {
    fix = "remesh the region (zero-volume tets cannot be used for FEM), e.g. with a quality bound "
          "(TetGen -q)";
  }
  throw InputError(where + ": tet " + std::to_string(first), problem.str(), fix);
}

}  // namespace jawsim::fem
