#pragma once
/// @file
/// Triangle surface mesh: flat arrays, as MuJoCo stores meshes.

#include <Eigen/Core>

namespace jawsim::fem {

/// A triangle surface. Orientation convention: a closed surface has its triangles
/// counter-clockwise seen from outside (normals point outward, signed volume > 0).
/// Units are whatever the source used until the caller scales it (jawsim works in m).
struct TriMesh {
  Eigen::Matrix3Xd vertices;   ///< 3×V vertex positions.
  Eigen::Matrix3Xi triangles;  ///< 3×T 0-based vertex indices.

  int numVertices() const { return static_cast<int>(vertices.cols()); }
  int numTriangles() const { return static_cast<int>(triangles.cols()); }
};

}  // namespace jawsim::fem
