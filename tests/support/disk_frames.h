#pragma once
// Reading the disk fields a run writes (`<disk>.pvd` frames), for the scenario tests.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <Eigen/Core>

#include "jawsim/fem_disk/io/vtu_io.h"

namespace jaw_test {

/// The mean of a .vtu frame's point field `displacement_m` [m] (a failure, and NaN, without it).
inline Eigen::Vector3d calcMeanDisplacement(const std::filesystem::path& vtu) {
  jawsim::fem::VtuFields fields;
  jawsim::fem::readVtu(vtu.string(), &fields);
  for (const jawsim::fem::FieldData& field : fields.point_data) {
    if (field.name != "displacement_m") continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    const size_t n = field.values.size() / 3;
    for (size_t i = 0; i < n; ++i) sum += Eigen::Vector3d(field.values[3 * i], field.values[3 * i + 1], field.values[3 * i + 2]);
    return sum / static_cast<double>(n);
  }
  ADD_FAILURE() << vtu << " has no displacement_m";
  return Eigen::Vector3d::Constant(NAN);
}

}  // namespace jaw_test
