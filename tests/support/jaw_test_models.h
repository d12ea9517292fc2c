#pragma once
// Small JawModels built in code for tests of the Simbody layer: a fixed skull and a free
// mandible (0.2 kg, like the paper's), with parts added per test.

#include <memory>

#include "jawsim/plugin/model/jaw_model.h"

namespace jaw_test {

/// Skull (root) and a floating 0.2 kg mandible whose frame starts at p_G_mandible_m, with its
/// centre of mass offset from the frame origin and an asymmetric inertia, so that tests see
/// the COM/origin distinction. Gravity (0, 0, −9.81).
inline jawsim::plugin::model::JawModel makeSkullAndMandible(
    const Eigen::Vector3d& p_G_mandible_m = Eigen::Vector3d(0, -0.05, -0.05)) {
  using namespace jawsim::plugin::model;
  JawModel model;
  model.name = "test_jaw";
  Body skull;
  skull.name = "skull";
  skull.joint = JointType::kRoot;
  Body mandible;
  mandible.name = "mandible";
  mandible.joint = JointType::kFloating;
  mandible.parent = 0;
  mandible.p_PB_m = p_G_mandible_m;
  mandible.mass_kg = 0.2;
  mandible.p_B_com_m = Eigen::Vector3d(0.002, -0.01, 0.004);
  mandible.inertia_com_B_kgm2 = Eigen::Vector3d(1.8e-4, 0.9e-4, 1.25e-4).asDiagonal();
  model.bodies = {skull, mandible};
  model.mandible = 1;
  return model;
}

/// A straight, damping-free linear ligament between a skull point and a mandible point, both
/// in world coordinates at the initial pose; its rest length is `stretch` shorter than the
/// initial length, so it starts taut.
inline jawsim::plugin::model::Ligament makeTautLigament(
    const jawsim::plugin::model::JawModel& model, const std::string& name,
    const Eigen::Vector3d& p_G_skull_m, const Eigen::Vector3d& p_G_mandible_m,
    double stiffness_N_per_m, double stretch_m) {
  using namespace jawsim::plugin::model;
  Ligament ligament;
  ligament.name = name;
  Eigen::Matrix3d R_GB;
  Eigen::Vector3d p_GB;
  calcInitialBodyPose(model, model.mandible, &R_GB, &p_GB);
  ligament.points = {BodyPoint{0, p_G_skull_m},
                     BodyPoint{model.mandible, R_GB.transpose() * (p_G_mandible_m - p_GB)}};
  ligament.stiffness_N_per_m = stiffness_N_per_m;
  ligament.rest_length_m = (p_G_mandible_m - p_G_skull_m).norm() - stretch_m;
  return ligament;
}

}  // namespace jaw_test
