#pragma once
// Measurements on generated meshes for the parametric-jaw tests: ray casts through triangle
// meshes (Möller & Trumbore 1997), independent of how the generator built the surfaces.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace make_model_test {

/// Distances t ≥ 0 along the ray origin + t·direction at which it crosses `mesh`, sorted.
inline std::vector<double> calcRayHits(const jawsim::fem::TriMesh& mesh, const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction) {
  std::vector<double> hits;
  for (int t = 0; t < mesh.numTriangles(); ++t) {
    const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t)), b = mesh.vertices.col(mesh.triangles(1, t)),
                          c = mesh.vertices.col(mesh.triangles(2, t));
    const Eigen::Vector3d e1 = b - a, e2 = c - a, p = direction.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-14) continue;
    const Eigen::Vector3d s = origin - a;
    const double u = s.dot(p) / det;
    if (u < 0 || u > 1) continue;
    const Eigen::Vector3d q = s.cross(e1);
    const double v = direction.dot(q) / det;
    if (v < 0 || u + v > 1) continue;
    const double hit = e2.dot(q) / det;
    if (hit >= 0) hits.push_back(hit);
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end(), [](double x, double y) { return std::abs(x - y) < 1e-9; }),
             hits.end());
  return hits;
}

/// The unit normal of triangle t (counter-clockwise winding).
inline Eigen::Vector3d calcTriangleNormal(const jawsim::fem::TriMesh& mesh, int t) {
  const Eigen::Vector3d a = mesh.vertices.col(mesh.triangles(0, t)), b = mesh.vertices.col(mesh.triangles(1, t)),
                        c = mesh.vertices.col(mesh.triangles(2, t));
  return (b - a).cross(c - a).normalized();
}

}  // namespace make_model_test
