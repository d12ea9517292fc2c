// The predicted contacts in the disk block's first matrix of a step (DiskBlock::
// kAnticipatedContactFraction) read the clear nodes' signed distances, which a warm-started
// contact evaluation culls and bounds: the matrix must not depend on it. A disk below the
// mandible's plate moves towards it, away from it and tilts over warm-started evaluations; at
// each, the matrix with predicted contacts equals the one from a cold (unculled) evaluation of the
// same positions, in both area modes, while the warm evaluations culled the nodes beyond the
// search distance.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "../../support/disk_test_models.h"
#include "jawsim/plugin/integrate/disk_block.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::integrate::internal::DiskBlock;
using jawsim::plugin::system::JawSystem;

constexpr double kStep = 1e-3;

Eigen::MatrixXd formMatrix(const JawSystem& jaw, DiskBlock* block, SimTK::State* state) {
  jaw.getSystem().realize(*state, SimTK::Stage::Velocity);
  block->evaluateContacts(*state);
  block->beginMatrix(*state, kStep, true);
  return Eigen::MatrixXd(block->getMatrixA(0));
}

class DiskBlockAnticipation : public ::testing::TestWithParam<jawsim::fem::EfAreaMode> {};

TEST_P(DiskBlockAnticipation, PredictedContactsDoNotDependOnMotionCulling) {
  jaw_test::DiskBetweenPlatesOptions options;
  options.gap_m = 0.12e-3;  // the top face starts 0.12 mm below the mandible's plate
  jawsim::plugin::model::JawModel model = jaw_test::makeDiskBetweenPlates(options);
  for (auto& contact : model.disk_contacts) contact.area_mode = GetParam();
  auto shared_model = std::make_shared<const jawsim::plugin::model::JawModel>(model);
  JawSystem jaw(shared_model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{}));
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  const double h_layer = model.cartilages[1].law.thickness_m;
  const double anticipation_m = DiskBlock::kAnticipatedContactFraction * h_layer;
  const int top_contact = 1;  // disk_mandible_plate
  ASSERT_EQ(disks.getDiskSet().getContacts()[top_contact].body, 1);

  SimTK::State warm = jaw.makeInitialState();
  const Eigen::VectorXd x0 = disks.getNodePositions(warm, 0);
  DiskBlock warm_block(jaw.getSystem(), disks), cold_block(jaw.getSystem(), disks);
  // The disk's vertical offset [m] and tilt about x [rad] per evaluation: up 0.05 mm (nearer the
  // plate, within the predicted band while still bounded by the first query), down 0.1 mm (out of
  // the band, its bound still inside), then tilting and creeping back.
  const std::vector<std::pair<double, double>> motion = {
      {0, 0}, {0.05e-3, 0}, {-0.05e-3, 0}, {-0.02e-3, 0.01}, {0.02e-3, 0.015}, {0.04e-3, -0.01}, {0.07e-3, 0}};
  int culled = 0, predicted = 0;
  for (size_t s = 0; s < motion.size(); ++s) {
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(motion[s].second, Eigen::Vector3d::UnitX()).toRotationMatrix();
    Eigen::VectorXd x = x0;
    for (Eigen::Index n = 0; n < x.size() / 3; ++n) {
      x.segment<3>(3 * n) = tilt * x0.segment<3>(3 * n) + Eigen::Vector3d(0, 0, motion[s].first);
    }
    disks.setNodePositions(warm, 0, x);
    const Eigen::MatrixXd A_warm = formMatrix(jaw, &warm_block, &warm);
    SimTK::State cold = jaw.makeInitialState();  // a fresh cache: a cold, unculled evaluation
    disks.setNodePositions(cold, 0, x);
    const Eigen::MatrixXd A_cold = formMatrix(jaw, &cold_block, &cold);
    ASSERT_EQ(A_warm, A_cold) << "evaluation " << s;

    const jawsim::fem::EfContactData& w = disks.getEvaluation(warm).contacts[top_contact];
    const jawsim::fem::EfContactData& c = disks.getEvaluation(cold).contacts[top_contact];
    ASSERT_EQ(w.force, c.force) << "evaluation " << s;
    for (size_t k = 0; k < w.in_contact.size(); ++k) {
      if (c.in_contact[k]) continue;
      const bool inside = c.penetration_m[k] > -anticipation_m;
      predicted += inside;
      if (w.queried[k]) continue;
      ++culled;
      EXPECT_FALSE(inside) << "evaluation " << s << ": node " << k << " in the band was culled";
      EXPECT_LE(w.penetration_m[k], -anticipation_m) << "evaluation " << s << ": node " << k;
    }
  }
  EXPECT_GT(predicted, 20);
  EXPECT_GT(culled, 20) << "the warm evaluations culled nothing: the test does not test";
}

INSTANTIATE_TEST_SUITE_P(AreaModes, DiskBlockAnticipation,
                         ::testing::Values(jawsim::fem::EfAreaMode::kTributary,
                                           jawsim::fem::EfAreaMode::kSharedPenetrating),
                         [](const ::testing::TestParamInfo<jawsim::fem::EfAreaMode>& param) {
                           return std::string(param.param == jawsim::fem::EfAreaMode::kTributary ? "Tributary"
                                                                                                 : "Shared");
                         });

}  // namespace
