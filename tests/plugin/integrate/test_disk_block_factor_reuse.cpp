// The coupled step with its factorisation kept across steps (GMRES preconditioned by an earlier
// matrix's factors) against the same steps with every matrix factorised: the mandible settling
// onto a disk between two elastic-foundation plates, linearised (the mandible falling from 0.05 mm
// above) and full Newton (the mandible placed on the disk: the full Newton of this model does not
// get past the impact with either solver). The trajectories agree to the GMRES tolerance's order.
// The same for the lagged elastic tangent (a kept factorisation's matrix takes h²K from the last
// tangent assembled) against a tangent assembled for every matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "../../support/disk_test_models.h"
#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/integrate/disk_block.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/system/jaw_system.h"

namespace {

using jawsim::plugin::integrate::BackwardEulerSettings;
using jawsim::plugin::integrate::BackwardEulerStats;
using jawsim::plugin::integrate::BackwardEulerStepper;
using jawsim::plugin::integrate::NewtonMode;
using jawsim::plugin::system::JawSystem;

struct Outcome {
  Eigen::VectorXd x;  ///< the disk's node positions [m]
  SimTK::Vector u;    ///< the mandible's mobilities
  BackwardEulerStats stats;
};

Outcome run(NewtonMode newton, bool reuse, bool lag_tangent = false, double rayleigh_stiffness_s = 10) {
  jaw_test::DiskBetweenPlatesOptions options;
  options.gap_m = newton == NewtonMode::kFull ? 0.0 : 0.05e-3;
  options.rayleigh_stiffness_s = rayleigh_stiffness_s;
  auto model = std::make_shared<const jawsim::plugin::model::JawModel>(jaw_test::makeDiskBetweenPlates(options));
  JawSystem jaw(model, std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(std::vector<double>{}));
  BackwardEulerSettings settings;
  settings.newton = newton;
  settings.reuse_factorization = reuse;
  settings.lag_disk_tangent = lag_tangent;
  BackwardEulerStepper stepper(jaw.getSystem(), settings, jaw.getDiskForces());
  stepper.initialize(jaw.makeInitialState());
  stepper.stepTo(0.06);
  return {jaw.getDiskForces()->getNodePositions(stepper.getState(), 0), stepper.getState().getU(),
          stepper.getStats()};
}

class DiskBlockFactorReuse : public testing::TestWithParam<NewtonMode> {};

TEST_P(DiskBlockFactorReuse, MatchesFactorisingEveryMatrix) {
  const Outcome direct = run(GetParam(), false);
  const Outcome reused = run(GetParam(), true);
  EXPECT_EQ(direct.stats.step_cuts, 0);
  EXPECT_EQ(reused.stats.step_cuts, 0);
  EXPECT_EQ(direct.stats.gmres_solves, 0);
  EXPECT_LE(reused.stats.gmres_iterations,
            reused.stats.gmres_solves * jawsim::plugin::integrate::internal::DiskBlock::kGmresMaxIterations);
  if (GetParam() == NewtonMode::kLinearized) {
    // One solve per matrix: most are GMRES's, and most factorisations are saved.
    EXPECT_GT(reused.stats.gmres_solves, reused.stats.steps / 2);
    EXPECT_LT(reused.stats.factorizations, direct.stats.factorizations / 2);
  } else {
    // A modified Newton keeps its matrix over many solves: that matrix is factorised as before.
    EXPECT_LE(reused.stats.factorizations, direct.stats.factorizations);
  }
  // The same motion, to a thousandth of the 0.05 mm the mandible falls and of its speed.
  const double fall_m = 0.05e-3, speed_m_per_s = std::sqrt(2 * 9.81 * fall_m);
  EXPECT_LT((reused.x - direct.x).lpNorm<Eigen::Infinity>(), 1e-3 * fall_m);
  EXPECT_LT((reused.u - direct.u).normInf(), 1e-3 * speed_m_per_s);
}

TEST_P(DiskBlockFactorReuse, TheLaggedTangentMatchesTheExactOne) {
  const Outcome exact = run(GetParam(), true, false);
  const Outcome lagged = run(GetParam(), true, true);
  EXPECT_EQ(exact.stats.lagged_tangents, 0);
  EXPECT_EQ(lagged.stats.step_cuts, 0);
  // β = 10 s ≫ h = 1 ms: the kept factorisations' matrices took the lagged tangent (the check ran).
  EXPECT_GT(lagged.stats.lagged_tangents, exact.stats.gmres_solves / 2);
  // h²ΔK is a relative 10⁻⁴ of the matrix times K's change: the same motion to 10⁻⁵ of the fall
  // (measured: 3e-13 m, 8e-10 m/s linearised; 7e-18 m full Newton, which converges to the step).
  const double fall_m = 0.05e-3, speed_m_per_s = std::sqrt(2 * 9.81 * fall_m);
  EXPECT_LT((lagged.x - exact.x).lpNorm<Eigen::Infinity>(), 1e-5 * fall_m);
  EXPECT_LT((lagged.u - exact.u).normInf(), 1e-5 * speed_m_per_s);
}

// Without stiffness damping h²K is the matrix's whole elastic term: it is never lagged.
TEST(DiskBlockLaggedTangent, IsNotTakenWithoutStiffnessDamping) {
  const Outcome undamped = run(NewtonMode::kLinearized, true, true, 0.0);
  EXPECT_GT(undamped.stats.gmres_solves, 0);
  EXPECT_EQ(undamped.stats.lagged_tangents, 0);
}

INSTANTIATE_TEST_SUITE_P(Newton, DiskBlockFactorReuse, testing::Values(NewtonMode::kLinearized, NewtonMode::kFull),
                         [](const testing::TestParamInfo<NewtonMode>& param) {
                           return param.param == NewtonMode::kLinearized ? std::string("Linearized")
                                                                         : std::string("Full");
                         });

}  // namespace
