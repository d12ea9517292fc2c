#include "jawsim/fem_disk/mesh/sphere_surface.h"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {
constexpr int kMaxSubdivisions = 8;  // 655 362 vertices; more is never needed for a test
}  // namespace

TriMesh makeIcosphere(double radius, int subdivisions, const Eigen::Vector3d& center) {
  JAWSIM_THROW_UNLESS(std::isfinite(radius) && radius > 0, "makeIcosphere",
                      "radius " + std::to_string(radius) + " is not positive and finite",
                      "give a radius > 0");
  JAWSIM_THROW_UNLESS(center.allFinite(), "makeIcosphere", "the centre is not finite",
                      "give a finite centre");
  JAWSIM_THROW_UNLESS(subdivisions >= 0 && subdivisions <= kMaxSubdivisions, "makeIcosphere",
                      "subdivisions " + std::to_string(subdivisions) + " is outside [0, " +
                          std::to_string(kMaxSubdivisions) + "]",
                      "give 0 to 8 subdivisions");
  // The icosahedron's 12 vertices: the cyclic permutations of (0, ±1, ±φ).
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> unit = {
      {-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
      {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (Eigen::Vector3d& p : unit) p.normalize();
  std::vector<Eigen::Vector3i> triangles = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < subdivisions; ++level) {
    // One midpoint per edge, shared by the edge's two triangles.
    std::unordered_map<std::uint64_t, int> midpoint_of_edge;
    auto midpoint = [&](int a, int b) {
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) |
                                static_cast<std::uint32_t>(std::max(a, b));
      const auto [it, inserted] = midpoint_of_edge.try_emplace(key, static_cast<int>(unit.size()));
      if (inserted) unit.push_back((unit[a] + unit[b]).normalized());
      return it->second;
    };
    std::vector<Eigen::Vector3i> refined;
    refined.reserve(4 * triangles.size());
    for (const Eigen::Vector3i& t : triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      refined.emplace_back(t[0], ab, ca);
      refined.emplace_back(t[1], bc, ab);
      refined.emplace_back(t[2], ca, bc);
      refined.emplace_back(ab, bc, ca);
    }
    triangles = std::move(refined);
  }
  TriMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(unit.size()));
  for (std::size_t v = 0; v < unit.size(); ++v) {
    mesh.vertices.col(static_cast<Eigen::Index>(v)) = center + radius * unit[v];
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    mesh.triangles.col(static_cast<Eigen::Index>(t)) = triangles[t];
  }
  return mesh;
}

}  // namespace jawsim::fem
