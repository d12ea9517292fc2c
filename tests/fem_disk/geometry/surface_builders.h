#pragma once
/// @file
/// Tiny test surfaces built in code (the tests must not depend on mesh readers): an icosphere
/// and a rectangular grid, plus a random triangle soup.

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::test {

/// Icosahedron subdivided `levels` times (each triangle into 4), vertices projected onto the
/// sphere of `radius` about `center`. 20·4^levels triangles, counter-clockwise from outside.
inline fem::TriMesh makeIcosphere(double radius, int levels,
                                  const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  const double phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> vertices = {
      {-1, phi, 0}, {1, phi, 0}, {-1, -phi, 0}, {1, -phi, 0}, {0, -1, phi}, {0, 1, phi},
      {0, -1, -phi}, {0, 1, -phi}, {phi, 0, -1}, {phi, 0, 1}, {-phi, 0, -1}, {-phi, 0, 1}};
  for (auto& v : vertices) v.normalize();
  std::vector<Eigen::Vector3i> triangles = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
      {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int p, int q) {
      const auto key = std::make_pair(std::min(p, q), std::max(p, q));
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      vertices.push_back((vertices[static_cast<size_t>(p)] + vertices[static_cast<size_t>(q)]).normalized());
      const int index = static_cast<int>(vertices.size()) - 1;
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<Eigen::Vector3i> refined;
    for (const auto& t : triangles) {
      const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
      refined.push_back({t[0], ab, ca});
      refined.push_back({t[1], bc, ab});
      refined.push_back({t[2], ca, bc});
      refined.push_back({ab, bc, ca});
    }
    triangles = std::move(refined);
  }
  fem::TriMesh mesh;
  mesh.vertices.resize(3, static_cast<Eigen::Index>(vertices.size()));
  for (size_t i = 0; i < vertices.size(); ++i) {
    mesh.vertices.col(static_cast<Eigen::Index>(i)) = center + radius * vertices[i];
  }
  mesh.triangles.resize(3, static_cast<Eigen::Index>(triangles.size()));
  for (size_t i = 0; i < triangles.size(); ++i) mesh.triangles.col(static_cast<Eigen::Index>(i)) = triangles[i];
  return mesh;
}

/// A planar grid z = height over [x0, x1] × [y0, y1] with nx × ny cells, two triangles each.
/// `grade_x` maps the uniform parameter s ∈ [0, 1] to the x parameter (identity: uniform), so
/// a test can make the cells unequal in size.
inline fem::TriMesh makeGrid(int nx, int ny, double x0, double x1, double y0, double y1, double height,
                             const std::function<double(double)>& grade_x = [](double s) { return s; }) {
  fem::TriMesh mesh;
  mesh.vertices.resize(3, (nx + 1) * (ny + 1));
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double s = grade_x(static_cast<double>(i) / nx);
      mesh.vertices.col(j * (nx + 1) + i) =
          Eigen::Vector3d(x0 + s * (x1 - x0), y0 + (y1 - y0) * j / ny, height);
    }
  }
  mesh.triangles.resize(3, 2 * nx * ny);
  int t = 0;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      mesh.triangles.col(t++) = Eigen::Vector3i(v00, v10, v11);
      mesh.triangles.col(t++) = Eigen::Vector3i(v00, v11, v01);
    }
  }
  return mesh;
}

/// `count` independent random triangles with corners in the unit cube (sizes up to `size`),
/// including some slivers: a soup with overlapping boxes, the hard case for a BVH.
inline fem::TriMesh makeTriangleSoup(int count, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  fem::TriMesh mesh;
  mesh.vertices.resize(3, 3 * count);
  mesh.triangles.resize(3, count);
  for (int t = 0; t < count; ++t) {
    const Eigen::Vector3d base(unit(rng), unit(rng), unit(rng));
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d corner = base + size * Eigen::Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
      if (t % 17 == 0 && k == 2) {  // a near-degenerate sliver: third corner almost on ab
        corner = 0.5 * (mesh.vertices.col(3 * t) + mesh.vertices.col(3 * t + 1)) +
                 1e-9 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      }
      mesh.vertices.col(3 * t + k) = corner;
    }
    mesh.triangles.col(t) = Eigen::Vector3i(3 * t, 3 * t + 1, 3 * t + 2);
  }
  return mesh;
}

}  // namespace jawsim::test
