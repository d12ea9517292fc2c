// DiskForces keeps a contact's data when neither the disk's nodes nor the layer's body moved
// since the last evaluation in the same state (the skull's contacts while the stepper perturbs
// the mandible's mobilities): the kept data must be the data a fresh evaluation computes, and any
// change of the nodes or of the body must be computed afresh.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../../support/disk_test_models.h"
#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::disk::DiskEvaluation;
using jawsim::plugin::disk::DiskForces;
using jawsim::plugin::system::JawSystem;

void expectSameContacts(const DiskEvaluation& a, const DiskEvaluation& b) {
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (size_t c = 0; c < a.contacts.size(); ++c) {
    SCOPED_TRACE("contact " + std::to_string(c));
    EXPECT_EQ(a.contacts[c].num_contacts, b.contacts[c].num_contacts);
    EXPECT_EQ(a.contacts[c].force, b.contacts[c].force);
    EXPECT_EQ(a.contacts[c].node_stiffness, b.contacts[c].node_stiffness);
    EXPECT_EQ(a.contacts[c].body_force, b.contacts[c].body_force);
  }
  ASSERT_EQ(a.node_force_N.size(), b.node_force_N.size());
  for (size_t d = 0; d < a.node_force_N.size(); ++d) EXPECT_EQ(a.node_force_N[d], b.node_force_N[d]);
}

TEST(DiskForcesReuse, AContactIsKeptExactlyWhenItsNodesAndBodyAreUnchanged) {
  auto model = std::make_shared<const jawsim::plugin::model::JawModel>(jaw_test::makeDiskBetweenPlates());
  JawSystem jaw(model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{}));
  const DiskForces& disks = *jaw.getDiskForces();
  jawsim::plugin::integrate::BackwardEulerStepper stepper(jaw.getSystem(), {}, &disks);
  stepper.initialize(jaw.makeInitialState());
  stepper.stepTo(0.05);  // both faces in contact, the disk squeezed
  SimTK::State state = stepper.getState();
  const SimTK::MultibodySystem& system = jaw.getSystem();
  // Contact 0: the disk on the skull's plate (Ground); contact 1: on the mandible's.
  ASSERT_EQ(model->disk_contacts.size(), 2u);
  system.realize(state, SimTK::Stage::Velocity);
  const DiskEvaluation first = disks.getEvaluation(state);
  ASSERT_GT(first.contacts[0].num_contacts, 0);
  ASSERT_GT(first.contacts[1].num_contacts, 0);
  EXPECT_EQ(first.contact_reused, (std::vector<bool>{true, true}))
      << "the stepper's last evaluation in this state had the same inputs";

  // Only the mandible moves (as in a finite-difference column over u): the skull's contact is
  // kept, the mandible's computed, and both equal a fresh evaluation of the same state.
  state.updU()[state.getNU() - 1] += 1e-3;
  system.realize(state, SimTK::Stage::Velocity);
  const DiskEvaluation moved = disks.getEvaluation(state);
  EXPECT_EQ(moved.contact_reused, (std::vector<bool>{true, false}));
  SimTK::State fresh = jaw.makeInitialState();
  fresh.updQ() = state.getQ();
  fresh.updU() = state.getU();
  for (int d = 0; d < disks.getDiskSet().numDisks(); ++d) {
    disks.setNodePositions(fresh, d, disks.getNodePositions(state, d));
    disks.setNodeVelocities(fresh, d, disks.getNodeVelocities(state, d));
  }
  system.realize(fresh, SimTK::Stage::Velocity);
  expectSameContacts(moved, disks.getEvaluation(fresh));
  EXPECT_NE(moved.contacts[1].force, first.contacts[1].force) << "the mandible's contact did change";

  // One node moves: every contact of its disk is computed afresh.
  Eigen::VectorXd x = disks.getNodePositions(state, 0);
  x[2] -= 1e-6;
  disks.setNodePositions(state, 0, x);
  system.realize(state, SimTK::Stage::Velocity);
  EXPECT_EQ(disks.getEvaluation(state).contact_reused, (std::vector<bool>{false, false}));

  // A node velocity alone changes the damping force: computed afresh too.
  Eigen::VectorXd v = disks.getNodeVelocities(state, 0);
  v[2] += 1e-3;
  disks.setNodeVelocities(state, 0, v);
  system.realize(state, SimTK::Stage::Velocity);
  EXPECT_EQ(disks.getEvaluation(state).contact_reused, (std::vector<bool>{false, false}));
}

}  // namespace
