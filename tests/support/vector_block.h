#pragma once
/// @file
/// A scalar SPD matrix expanded to 3 coupled unknowns per row, like an elastic body's: large
/// enough grids then get a supernodal CHOLMOD factor (the single-precision solve needs one).

#include <vector>

#include <Eigen/Sparse>

namespace jawsim::test {

/// Each entry a of the upper-triangular `scalar` becomes the 3×3 block a·[1 on the diagonal,
/// 0.2 off it] (positive definite when `scalar` is); upper triangle, compressed.
inline Eigen::SparseMatrix<double> expandToThreeDofs(const Eigen::SparseMatrix<double>& scalar) {
  std::vector<Eigen::Triplet<double>> entries;
  for (int c = 0; c < scalar.outerSize(); ++c) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(scalar, c); it; ++it) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          const Eigen::Index row = 3 * it.row() + i, col = 3 * c + j;
          if (row <= col) entries.emplace_back(row, col, (i == j ? 1.0 : 0.2) * it.value());
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(3 * scalar.rows(), 3 * scalar.cols());
  A.setFromTriplets(entries.begin(), entries.end());
  A.makeCompressed();
  return A;
}

}  // namespace jawsim::test
