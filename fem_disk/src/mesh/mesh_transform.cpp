#include "jawsim/fem_disk/mesh/mesh_transform.h"

#include <cmath>
#include <sstream>

#include <Eigen/LU>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

constexpr double kRotationTolerance = 1e-6;  // data files give rotations to ~9 digits

void requirePositiveFactor(double factor) {
  JAWSIM_THROW_UNLESS(std::isfinite(factor) && factor > 0, "scaleInPlace",
                      "scale factor " + std::to_string(factor) + " is not positive and finite",
                      "give a factor > 0 (e.g. 0.001 for mm to m); mirror a mesh explicitly");
}

void requireRotation(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  std::ostringstream matrix;
  matrix << R;
  JAWSIM_THROW_UNLESS(R.allFinite() && t.allFinite(), "transformInPlace",
                      "the rotation or the translation is not finite", "give finite values");
  const double orthogonality_error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
  JAWSIM_THROW_UNLESS(orthogonality_error <= kRotationTolerance && R.determinant() > 0,
                      "transformInPlace",
                      "R is not a proper rotation (|RᵀR − I| = " + std::to_string(orthogonality_error) +
                          ", det R = " + std::to_string(R.determinant()) + "):\n" + matrix.str(),
                      "give an orthonormal matrix with determinant +1; scale with scaleInPlace");
}

}  // namespace

void scaleInPlace(TriMesh& mesh, double factor) {
  requirePositiveFactor(factor);
  mesh.vertices *= factor;
}

void scaleInPlace(TetMesh& mesh, double factor) {
  requirePositiveFactor(factor);
  mesh.nodes *= factor;
}

void transformInPlace(TriMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  requireRotation(R, t);
  mesh.vertices = (R * mesh.vertices).colwise() + t;
}

void transformInPlace(TetMesh& mesh, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  requireRotation(R, t);
  mesh.nodes = (R * mesh.nodes).colwise() + t;
}

}  // namespace jawsim::fem
