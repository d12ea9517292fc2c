#include "jawsim/plugin/model/jaw_model.h"

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::model {
namespace {

template <typename Items>
int findByName(const Items& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i) {
    if (items[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

int JawModel::findBody(const std::string& wanted) const { return findByName(bodies, wanted); }
int JawModel::findMuscle(const std::string& wanted) const { return findByName(muscles, wanted); }
int JawModel::findMuscleGroup(const std::string& wanted) const {
  return findByName(muscle_groups, wanted);
}
int JawModel::findMarker(const std::string& wanted) const { return findByName(markers, wanted); }

void calcInitialBodyPose(const JawModel& model, int body, Eigen::Matrix3d* R_GB,
                         Eigen::Vector3d* p_GB_m) {
  JAWSIM_ASSERT(body >= 0 && body < static_cast<int>(model.bodies.size()));
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  // Compose from the body up to the root: X_GB = X_GP · X_PB.
  for (int b = body, depth = 0; b >= 0; b = model.bodies[b].parent, ++depth) {
    JAWSIM_ASSERT(depth <= static_cast<int>(model.bodies.size()));
    const Body& link = model.bodies[b];
    p = link.R_PB * p + link.p_PB_m;
    R = link.R_PB * R;
  }
  *R_GB = R;
  *p_GB_m = p;
}

Eigen::Vector3d calcInitialPointInWorld(const JawModel& model, const BodyPoint& point) {
  Eigen::Matrix3d R_GB;
  Eigen::Vector3d p_GB;
  calcInitialBodyPose(model, point.body, &R_GB, &p_GB);
  return R_GB * point.p_B_m + p_GB;
}

}  // namespace jawsim::plugin::model
