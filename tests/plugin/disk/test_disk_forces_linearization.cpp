// DiskForces' linearised evaluations (the stepper's Jacobian columns over the rigid mobilities):
// the first-order expansion of the last full evaluation in the mandible's motion against central
// differences of full evaluations, for every mobility, in the node forces and in the wrenches on
// the mandible, over its pose and over its twist; and a linearised evaluation is refused (a full
// one is made) once the disk's nodes have moved.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../../support/disk_test_models.h"
#include "../../support/finite_difference.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::disk::DiskEvaluation;
using jawsim::plugin::disk::DiskForces;
using jawsim::plugin::system::JawSystem;

/// The disk's node forces, then every contact's and ligament's wrench on its body (moment; force).
Eigen::VectorXd collectForces(const DiskEvaluation& e) {
  Eigen::VectorXd out(e.node_force_N[0].size() + 6 * (e.contact_body_force_G.size() + e.ligament_body_force_G.size()));
  out.head(e.node_force_N[0].size()) = e.node_force_N[0];
  Eigen::Index k = e.node_force_N[0].size();
  for (const auto* wrenches : {&e.contact_body_force_G, &e.ligament_body_force_G}) {
    for (const SimTK::SpatialVec& w : *wrenches) {
      for (int i = 0; i < 6; ++i) out[k++] = w[i / 3][i % 3];
    }
  }
  return out;
}

/// The disk between plates, its first side ligament anchored on the mandible (as the anatomical
/// disks' anterior, lateral and medial ligaments are on the condyle) and stretched.
std::shared_ptr<const jawsim::plugin::model::JawModel> makeModel() {
  jawsim::plugin::model::JawModel model = jaw_test::makeDiskBetweenPlates();
  jawsim::plugin::model::DiskLigament& ligament = model.disk_ligaments.at(0);
  ligament.anchor.p_B_m -= model.bodies[1].p_PB_m;  // the same point in the mandible's frame
  ligament.anchor.body = 1;
  ligament.rest_length_m *= 0.98;
  return std::make_shared<const jawsim::plugin::model::JawModel>(model);
}

struct Fixture {
  std::shared_ptr<const jawsim::plugin::model::JawModel> model = makeModel();
  JawSystem jaw{model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{})};
  const DiskForces& disks = *jaw.getDiskForces();
  SimTK::State state;

  Fixture() {
    // The disk stretched 0.02 mm into each plate, at rest: both faces in contact, the mandible's
    // ligament taut. (At rest the damping forces' variation with position, which the expansion
    // leaves out as the coupled matrix does, vanishes; their variation with the twist is checked.)
    state = jaw.makeInitialState();
    Eigen::VectorXd x = disks.getNodePositions(state, 0);
    const double thickness_m = jaw_test::DiskBetweenPlatesOptions{}.disk_thickness_m;
    for (int n = 0; n < x.size() / 3; ++n) x[3 * n + 2] = (1 + 0.04e-3 / thickness_m) * x[3 * n + 2] - 0.02e-3;
    disks.setNodePositions(state, 0, x);
    jaw.getSystem().realize(state, SimTK::Stage::Velocity);
  }

  /// Moves `trial` in place (as the stepper moves its trial state) to the base state moved along
  /// mobility j: q by ε N e_j (the pose) or u by ε e_j (the twist); realizes it to Velocity.
  void move(int j, double epsilon, bool pose, SimTK::State* trial) const {
    SimTK::Vector du(state.getNU(), 0.0);
    du[j] = epsilon;
    SimTK::Vector dq(state.getNQ(), 0.0);
    if (pose) jaw.getMatter().multiplyByN(state, false, du, dq);
    trial->updQ() = state.getQ() + dq;
    trial->updU() = state.getU() + (pose ? SimTK::Vector(state.getNU(), 0.0) : du);
    jaw.getSystem().realize(*trial, SimTK::Stage::Velocity);
  }
};

TEST(DiskForcesLinearization, ExpandsTheLastEvaluationLikeDifferencesOfFullOnes) {
  Fixture f;
  const DiskEvaluation base = f.disks.getEvaluation(f.state);
  ASSERT_FALSE(base.linearized);
  ASSERT_GT(base.contacts[1].num_contacts, 10);  // the mandible's plate
  ASSERT_GT(base.ligaments[0].tension.tension_n, 0);  // the mandible's ligament
  const Eigen::VectorXd forces0 = collectForces(base);
  const int checks_before = jawsim::test::derivativeChecksRun();
  const int nu = f.state.getNU();
  SimTK::State trial = f.state;
  for (const bool pose : {true, false}) {
    const double epsilon = pose ? 1e-8 : 1e-5;  // m or rad; m/s or rad/s
    for (int j = 0; j < nu; ++j) {
      SCOPED_TRACE((pose ? "pose, mobility " : "twist, mobility ") + std::to_string(j));
      // Full evaluations either side...
      f.move(j, epsilon, pose, &trial);
      const Eigen::VectorXd plus = collectForces(f.disks.getEvaluation(trial));
      f.move(j, -epsilon, pose, &trial);
      const Eigen::VectorXd minus = collectForces(f.disks.getEvaluation(trial));
      const Eigen::VectorXd central = (plus - minus) / (2 * epsilon);
      // ...and the expansion of the base evaluation, made in the same state object.
      f.move(j, 0, pose, &trial);
      ASSERT_FALSE(f.disks.getEvaluation(trial).linearized);
      f.disks.setLinearized(trial, true);
      f.move(j, epsilon, pose, &trial);
      const DiskEvaluation& expanded = f.disks.getEvaluation(trial);
      ASSERT_TRUE(expanded.linearized);
      const Eigen::VectorXd predicted = (collectForces(expanded) - forces0) / epsilon;
      f.disks.setLinearized(trial, false);
      ++jawsim::test::derivativeChecksRun();
      EXPECT_LT((predicted - central).norm(), 1e-4 * std::max(central.norm(), 1e-6 * forces0.norm()))
          << "largest difference " << (predicted - central).lpNorm<Eigen::Infinity>() << " of "
          << central.lpNorm<Eigen::Infinity>();
    }
  }
  EXPECT_EQ(jawsim::test::derivativeChecksRun() - checks_before, 2 * nu);
}

TEST(DiskForcesLinearization, MovedNodesGetAFullEvaluation) {
  Fixture f;
  SimTK::State trial = f.state;
  f.move(0, 0, true, &trial);
  f.disks.getEvaluation(trial);
  f.disks.setLinearized(trial, true);
  Eigen::VectorXd x = f.disks.getNodePositions(trial, 0);
  x[2] += 1e-6;
  f.disks.setNodePositions(trial, 0, x);
  f.jaw.getSystem().realize(trial, SimTK::Stage::Velocity);
  EXPECT_FALSE(f.disks.getEvaluation(trial).linearized);
  EXPECT_TRUE(f.disks.isLinearized(trial));
  // The mandible moved next, the nodes where that full evaluation had them: expanded.
  f.move(0, 1e-8, true, &trial);
  EXPECT_TRUE(f.disks.getEvaluation(trial).linearized);
}

}  // namespace
