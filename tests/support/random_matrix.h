#pragma once
/// @file
/// Reproducible random dense matrices for solver tests.

#include <random>

#include <Eigen/Core>

namespace jawsim::test {

/// A rows × cols matrix of independent normal samples times `scale`, from the generator seeded
/// with `seed` (the same seed gives the same matrix).
inline Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = scale * normal(rng);
  return M;
}

}  // namespace jawsim::test
