// BackwardEulerStepper against closed forms: the exact discrete recurrence of backward Euler
// on a harmonic oscillator, first-order convergence to the exact solution, free fall, unit
// quaternions on a tumbling body, and step cutting.

#include "jawsim/plugin/integrate/backward_euler_stepper.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Simbody.h>

namespace {

using jawsim::plugin::integrate::BackwardEulerSettings;
using jawsim::plugin::integrate::BackwardEulerStepper;

/// A 2 kg block on a slider along x, tied to the origin by a linear spring k = 800 N/m
/// (ω = 20 rad/s), no gravity.
struct Oscillator {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Slider block;
  static constexpr double kMass = 2.0, kStiffness = 800.0;
  Oscillator() {
    const SimTK::Body::Rigid body(SimTK::MassProperties(kMass, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    block = SimTK::MobilizedBody::Slider(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Force::MobilityLinearSpring(forces, block, SimTK::MobilizerQIndex(0), kStiffness, 0.0);
    system.realizeTopology();
  }
};

TEST(BackwardEulerStepper, ReproducesTheDiscreteRecurrenceOnAHarmonicOscillator) {
  Oscillator osc;
  SimTK::State state = osc.system.getDefaultState();
  osc.block.setOneQ(state, 0, 0.01);
  BackwardEulerSettings settings;
  settings.step_s = 1e-3;
  BackwardEulerStepper stepper(osc.system, settings);
  stepper.initialize(state);
  stepper.stepTo(0.5);

  // Backward Euler: (x, v)_{n+1} solves v' = v − h ω² x', x' = x + h v', i.e.
  // x' = (x + h v)/(1 + h²ω²), v' = (v − h ω² x)/(1 + h²ω²).
  const double w2 = Oscillator::kStiffness / Oscillator::kMass, h = settings.step_s;
  double x = 0.01, v = 0;
  for (int n = 0; n < 500; ++n) {
    const double x1 = (x + h * v) / (1 + h * h * w2);
    v = (v - h * w2 * x) / (1 + h * h * w2);
    x = x1;
  }
  EXPECT_NEAR(stepper.getState().getTime(), 0.5, 1e-12);
  EXPECT_NEAR(osc.block.getOneQ(stepper.getState(), 0), x, 1e-11);
  EXPECT_NEAR(osc.block.getOneU(stepper.getState(), 0), v, 1e-9);
  EXPECT_EQ(stepper.getStats().steps, 500);
  EXPECT_EQ(stepper.getStats().step_cuts, 0);
}

TEST(BackwardEulerStepper, ConvergesAtFirstOrderToTheExactSolution) {
  double errors[2];
  for (int level = 0; level < 2; ++level) {
    Oscillator osc;
    SimTK::State state = osc.system.getDefaultState();
    osc.block.setOneQ(state, 0, 0.01);
    BackwardEulerSettings settings;
    settings.step_s = level == 0 ? 2e-4 : 1e-4;
    BackwardEulerStepper stepper(osc.system, settings);
    stepper.initialize(state);
    stepper.stepTo(0.3);
    const double exact = 0.01 * std::cos(20.0 * 0.3);
    errors[level] = std::abs(osc.block.getOneQ(stepper.getState(), 0) - exact);
  }
  EXPECT_NEAR(errors[0] / errors[1], 2.0, 0.1);
}

TEST(BackwardEulerStepper, FreeFallIsExactlyTheBackwardEulerParabola) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::Force::Gravity(forces, matter, SimTK::Vec3(0, 0, -9.81));
  const SimTK::Body::Rigid body(SimTK::MassProperties(0.2, SimTK::Vec3(0), SimTK::UnitInertia(1e-3)));
  SimTK::MobilizedBody::Free jaw(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
  system.realizeTopology();
  BackwardEulerSettings settings;
  settings.step_s = 1e-3;
  BackwardEulerStepper stepper(system, settings);
  stepper.initialize(system.getDefaultState());
  stepper.stepTo(0.2);
  // v_n = −g n h and z_n = −g h² n(n+1)/2: ½gt² plus the method's O(h) term ½ g h t.
  const int n = 200;
  const double h = 1e-3, g = 9.81;
  const SimTK::Vec3 p = jaw.getBodyOriginLocation(stepper.getState());
  EXPECT_NEAR(p[2], -g * h * h * n * (n + 1) / 2, 1e-12);
  EXPECT_NEAR(p[2], -0.5 * g * 0.2 * 0.2, 0.5 * g * h * 0.2 + 1e-12);
  EXPECT_NEAR(p[0], 0, 1e-15);
}

/// Tumbles an asymmetric, torque-free body (spun off its principal axes) for 1 s with step h;
/// returns the relative kinetic-energy change and checks the quaternion stays unit.
double tumble(double h) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Body::Rigid body(
      SimTK::MassProperties(0.2, SimTK::Vec3(0), SimTK::UnitInertia(1e-3, 2e-3, 3e-3)));
  SimTK::MobilizedBody::Free jaw(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
  system.realizeTopology();
  SimTK::State state = system.getDefaultState();
  jaw.setUToFitAngularVelocity(state, SimTK::Vec3(3, 0.2, 5));
  BackwardEulerSettings settings;
  settings.step_s = h;
  BackwardEulerStepper stepper(system, settings);
  stepper.initialize(state);
  stepper.stepTo(1.0);
  const SimTK::Vector& q = stepper.getState().getQ();
  EXPECT_NEAR(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-14);
  system.realize(state, SimTK::Stage::Velocity);
  const double energy_0 = system.calcKineticEnergy(state);
  return (system.calcKineticEnergy(stepper.getState()) - energy_0) / energy_0;
}

TEST(BackwardEulerStepper, KeepsQuaternionsUnitAndConservesEnergyToFirstOrderWhenTumbling) {
  const double drift_coarse = tumble(1e-3), drift_fine = tumble(5e-4);
  EXPECT_LT(std::abs(drift_coarse), 1e-2);
  EXPECT_NEAR(drift_coarse / drift_fine, 2.0, 0.3);  // a first-order method
}

/// A force that is non-finite whenever the slider coordinate exceeds 1 mm: a step that lands
/// there must be cut, and one that cannot avoid it must fail with a clear error.
class WallOfNaN : public SimTK::Force::Custom::Implementation {
 public:
  explicit WallOfNaN(const SimTK::MobilizedBody::Slider& body) : body_(body) {}
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    const double x = body_.getOneQ(state, 0);
    body_.applyOneMobilityForce(state, 0, x > 1e-3 ? NAN : 1.0, mobility_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  SimTK::MobilizedBody::Slider body_;
};

TEST(BackwardEulerStepper, ANonFiniteForceCutsTheStepAndFailsClearlyWhenItCannot) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
  SimTK::MobilizedBody::Slider block(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
  SimTK::Force::Custom(forces, new WallOfNaN(block));
  system.realizeTopology();
  BackwardEulerSettings settings;
  settings.step_s = 1e-2;
  BackwardEulerStepper stepper(system, settings);
  stepper.initialize(system.getDefaultState());
  // Pushed by 1 N from rest, the block reaches 1 mm after about 45 ms.
  try {
    stepper.stepTo(1.0);
    FAIL() << "the stepper went through a non-finite force";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("backward Euler failed at t = 0.04"), std::string::npos)
        << e.what();
  }
  EXPECT_GT(stepper.getStats().step_cuts, 5);
  EXPECT_LE(block.getOneQ(stepper.getState(), 0), 1e-3);
}

}  // namespace
