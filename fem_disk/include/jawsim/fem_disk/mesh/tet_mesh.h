#pragma once
/// @file
/// Linear tetrahedral mesh: flat arrays.

#include <Eigen/Core>

namespace jawsim::fem {

/// A first-order tetrahedral mesh. Orientation convention: every tet (a, b, c, d) has
/// positive volume (x_b − x_a)·((x_c − x_a)×(x_d − x_a)) / 6 > 0.
/// Where the mesh was made from a surface by TetGen (`-p`), nodes 0..S−1 are the input
/// surface's vertices in their input order; every mesh operation in jawsim keeps that.
struct TetMesh {
  Eigen::Matrix3Xd nodes;  ///< 3×N node positions.
  Eigen::Matrix4Xi tets;   ///< 4×E 0-based node indices.

  int numNodes() const { return static_cast<int>(nodes.cols()); }
  int numTets() const { return static_cast<int>(tets.cols()); }
};

}  // namespace jawsim::fem
