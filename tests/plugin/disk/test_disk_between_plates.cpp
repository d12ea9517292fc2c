// The coupled rigid–FEM step on a disk between two elastic-foundation plates: static equilibrium
// under the mandible's weight (the load equals the summed contact force, on both faces), and a
// free-floating disk that conserves its linear momentum exactly.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "../../support/disk_test_models.h"
#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::integrate::BackwardEulerSettings;
using jawsim::plugin::integrate::BackwardEulerStepper;
using jawsim::plugin::system::JawSystem;

std::shared_ptr<const jawsim::plugin::muscle::ExcitationSource> noExcitation() {
  return std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{});
}

/// The disk alone (no plates, no ligaments, no gravity, no mass damping), floating.
std::shared_ptr<const jawsim::plugin::model::JawModel> makeFreeDisk() {
  jaw_test::DiskBetweenPlatesOptions options;
  options.gap_m = 5e-3;             // the mandible's plate far above
  options.rayleigh_mass_per_s = 0;  // mass-proportional damping would brake the disk
  options.side_ligaments = false;   // anchored in the world
  jawsim::plugin::model::JawModel model = jaw_test::makeDiskBetweenPlates(options);
  model.disk_contacts.clear();
  return std::make_shared<const jawsim::plugin::model::JawModel>(model);
}

jawsim::plugin::system::SystemOptions noGravity() {
  jawsim::plugin::system::SystemOptions options;
  options.gravity = false;
  return options;
}

/// Sets the disk's node velocities to v + ω × x + (0, 0, squeeze·z) in `state`; returns them.
Eigen::VectorXd setRigidAndSqueezingVelocity(const jawsim::plugin::disk::DiskForces& disks, const Eigen::Vector3d& v,
                                             const Eigen::Vector3d& omega, double squeeze_per_s, SimTK::State* state) {
  const Eigen::VectorXd& x0 = disks.getNodePositions(*state, 0);
  Eigen::VectorXd velocities(x0.size());
  for (int n = 0; n < x0.size() / 3; ++n) {
    const Eigen::Vector3d x = x0.segment<3>(3 * n);
    velocities.segment<3>(3 * n) = v + omega.cross(x) + Eigen::Vector3d(0, 0, squeeze_per_s * x.z());
  }
  disks.setNodeVelocities(*state, 0, velocities);
  return velocities;
}

/// Σ m_i v_i [kg·m/s] of the disk's lumped masses.
Eigen::Vector3d calcMomentum(const jawsim::plugin::disk::DiskForces& disks, const Eigen::VectorXd& velocities) {
  const Eigen::VectorXd& mass = disks.getDiskSet().getDisks()[0].fem->getLumpedMass();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int n = 0; n < mass.size(); ++n) p += mass[n] * velocities.segment<3>(3 * n);
  return p;
}

TEST(DiskBetweenPlates, TheMandiblesWeightIsCarriedEquallyThroughBothFaces) {
  auto model = std::make_shared<const jawsim::plugin::model::JawModel>(jaw_test::makeDiskBetweenPlates());
  JawSystem jaw(model, noExcitation());
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  BackwardEulerSettings settings;
  BackwardEulerStepper stepper(jaw.getSystem(), settings, &disks);
  stepper.initialize(jaw.makeInitialState());
  stepper.stepTo(0.3);
  const SimTK::State& state = stepper.getState();
  EXPECT_EQ(stepper.getStats().step_cuts, 0);
  const jawsim::plugin::disk::DiskEvaluation& evaluation = disks.getEvaluation(state);
  const double g = 9.81;
  const double load = model->bodies[1].mass_kg * g;
  const double disk_weight = model->disks[0].mass_kg * g;
  // The disk pushes the mandible up by its weight, and the skull down by the weight and its own.
  const SimTK::Vec3 on_skull = evaluation.contact_body_force_G[0][1];
  const SimTK::Vec3 on_mandible = evaluation.contact_body_force_G[1][1];
  EXPECT_NEAR(on_mandible[2], load, 1e-4 * load);
  // The side ligaments tilt as the disk is squeezed and take a little of the vertical load.
  double ligaments_up = 0;
  for (const auto& ligament : evaluation.ligaments) ligaments_up += ligament.point_force.z();
  EXPECT_NEAR(-on_skull[2] + ligaments_up, load + disk_weight, 1e-4 * load);
  EXPECT_NEAR(evaluation.contacts[0].total_normal_force_n + ligaments_up, load + disk_weight, 1e-4 * load);
  EXPECT_NEAR(evaluation.contacts[1].total_normal_force_n, load, 1e-4 * load);
  // At rest: the mandible and the nodes have stopped (to the damping's slow creep).
  EXPECT_LT(state.getU().normRMS(), 1e-4);
  EXPECT_LT(disks.getNodeVelocities(state, 0).lpNorm<Eigen::Infinity>(), 1e-4);
  // Both faces are in contact, and penetration stays well inside the layer.
  EXPECT_GT(evaluation.contacts[0].num_contacts, 10);
  EXPECT_GT(evaluation.contacts[1].num_contacts, 10);
  EXPECT_LT(evaluation.contacts[0].max_penetration_m, 0.5 * model->cartilages[0].law.thickness_m);
}

TEST(DiskBetweenPlates, AFreeFloatingDiskConservesItsLinearMomentum) {
  JawSystem jaw(makeFreeDisk(), noExcitation(), noGravity());
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  SimTK::State state = jaw.makeInitialState();
  const Eigen::VectorXd x0 = disks.getNodePositions(state, 0);
  const Eigen::VectorXd v =
      setRigidAndSqueezingVelocity(disks, Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.3, -0.1, 0.2), -0.5, &state);
  const Eigen::Vector3d p0 = calcMomentum(disks, v);
  BackwardEulerStepper stepper(jaw.getSystem(), BackwardEulerSettings{}, &disks);
  stepper.initialize(state);
  stepper.stepTo(0.05);
  EXPECT_LT((calcMomentum(disks, disks.getNodeVelocities(stepper.getState(), 0)) - p0).norm(), 1e-9 * p0.norm());
  // The disk moved as a whole: its centre of mass travelled p/m · t.
  const Eigen::VectorXd& mass = disks.getDiskSet().getDisks()[0].fem->getLumpedMass();
  const Eigen::VectorXd& x_end = disks.getNodePositions(stepper.getState(), 0);
  Eigen::Vector3d travel = Eigen::Vector3d::Zero();
  for (int n = 0; n < mass.size(); ++n) travel += mass[n] * (x_end - x0).segment<3>(3 * n);
  EXPECT_LT((travel - p0 * 0.05).norm() / mass.sum(), 1e-9);
}

}  // namespace

namespace {

// The linearised step (one Newton update per step) conserves the free disk's momentum too: the
// internal forces and their tangent sum to zero over the nodes, so any linear update does.
TEST(DiskBetweenPlates, LinearizedStepsTakeOneUpdateAndConserveMomentum) {
  JawSystem jaw(makeFreeDisk(), noExcitation(), noGravity());
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  SimTK::State state = jaw.makeInitialState();
  const Eigen::VectorXd v =
      setRigidAndSqueezingVelocity(disks, Eigen::Vector3d(0.01, 0, 0), Eigen::Vector3d(0, 0, 0.2), -0.1, &state);
  BackwardEulerSettings settings;
  settings.newton = jawsim::plugin::integrate::NewtonMode::kLinearized;
  BackwardEulerStepper stepper(jaw.getSystem(), settings, &disks);
  stepper.initialize(state);
  stepper.stepTo(0.02);
  EXPECT_EQ(stepper.getStats().step_cuts, 0);
  EXPECT_EQ(stepper.getStats().newton_iterations, stepper.getStats().steps);
  EXPECT_EQ(stepper.getStats().steps, 20);
  EXPECT_LT((calcMomentum(disks, disks.getNodeVelocities(stepper.getState(), 0)) - calcMomentum(disks, v)).norm(),
            1e-9 * calcMomentum(disks, v).norm());
}

TEST(DiskBetweenPlates, AnInitialOverlapIsMovedOutOfTheLayerAndTheFrozenBonesStayPut) {
  jaw_test::DiskBetweenPlatesOptions options;
  options.gap_m = -0.06e-3;  // the mandible's plate starts 0.06 mm inside the disk's top face
  auto model = std::make_shared<const jawsim::plugin::model::JawModel>(jaw_test::makeDiskBetweenPlates(options));
  JawSystem jaw(model, noExcitation());
  const jawsim::plugin::disk::DiskForces& disks = *jaw.getDiskForces();
  const jawsim::plugin::disk::DiskBody& body = disks.getDiskSet().getDisks()[0];
  const int top_face_nodes = (options.divisions + 1) * (options.divisions + 1);
  EXPECT_EQ(body.initial_overlap_nodes, top_face_nodes);
  EXPECT_NEAR(body.initial_overlap_m, 0.06e-3, 1e-12);
  SimTK::State state = jaw.makeInitialState();
  jaw.getSystem().realize(state, SimTK::Stage::Velocity);
  EXPECT_LT(disks.getEvaluation(state).contacts[1].max_penetration_m, 1e-12);
  // Frozen bones: the disk settles under its weight, the mandible does not move.
  BackwardEulerStepper stepper(jaw.getSystem(), BackwardEulerSettings{}, &disks);
  stepper.setRigidFrozen(true);
  stepper.initialize(state);
  stepper.stepTo(0.02);
  EXPECT_EQ(stepper.getState().getU().normInf(), 0.0);
  EXPECT_EQ((stepper.getState().getQ() - state.getQ()).normInf(), 0.0);
  EXPECT_GT((disks.getNodePositions(stepper.getState(), 0) - disks.getNodePositions(state, 0)).norm(), 0.0);
}

}  // namespace
