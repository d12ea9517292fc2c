#pragma once
/// @file
/// Conversions between the Eigen types of the model (model::JawModel, fem_disk) and the SimTK
/// types of Simbody. Element-wise copies: no frame or unit change (both sides SI, same frame).

#include <Eigen/Core>
#include <Simbody.h>

namespace jawsim::plugin {

/// The Simbody copy of an Eigen 3-vector (same frame, same units).
inline SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

/// The Eigen copy of a Simbody 3-vector (same frame, same units).
inline Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// A Simbody rotation (or any 3×3) as an Eigen matrix.
inline Eigen::Matrix3d toEigen(const SimTK::Mat33& m) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  }
  return out;
}

/// The Simbody copy of an Eigen 3×3 matrix (a rotation R_PB or an inertia), entry by entry.
inline SimTK::Mat33 toMat33(const Eigen::Matrix3d& m) {
  SimTK::Mat33 out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m(i, j);
  }
  return out;
}

}  // namespace jawsim::plugin
