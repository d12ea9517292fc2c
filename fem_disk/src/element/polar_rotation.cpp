#include "jawsim/fem_disk/element/polar_rotation.h"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace jawsim::fem {

Eigen::Matrix3d calcPolarRotation(const Eigen::Matrix3d& F) {
  if (!F.allFinite() || !(F.determinant() > 0)) {
    throw std::invalid_argument("calcPolarRotation: F must be finite with det F > 0");
  }
  // The determinant scaling keeps the iteration quadratic from the start; near convergence
  // (det X → 1) it is switched off, as Higham advises, so the last steps are pure Newton.
  Eigen::Matrix3d X = F;
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double det = X.determinant();
    const double gamma = std::abs(det - 1) > 1e-2 ? std::cbrt(1 / det) : 1.0;
    const Eigen::Matrix3d next = 0.5 * (gamma * X + X.inverse().transpose() / gamma);
    const double change = (next - X).norm();
    X = next;
    if (change <= 1e-14 * X.norm()) break;
  }
  return X;
}

}  // namespace jawsim::fem
