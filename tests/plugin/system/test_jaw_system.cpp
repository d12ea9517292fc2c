// JawSystem, the Simbody system built from a JawModel: free fall (½gt²), energy conservation
// of a mandible on springs with damping and activation off, the initial pose at q = 0, and the
// marker and gap measurements.

#include "jawsim/plugin/system/jaw_system.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "jawsim/plugin/integrate/backward_euler_stepper.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "support/jaw_test_models.h"

namespace {

using jawsim::plugin::model::JawModel;
using jawsim::plugin::system::JawSystem;

/// Integrates to `t`: Simbody's stepTo also returns early, at the start of the continuous
/// interval and at events.
void advanceTo(SimTK::Integrator& integrator, double t) {
  while (integrator.getTime() < t) integrator.stepTo(t);
}

std::shared_ptr<const jawsim::plugin::muscle::ExcitationSource> noExcitation(const JawModel& model) {
  return std::make_shared<jawsim::plugin::muscle::ConstantExcitation>(
      std::vector<double>(model.muscles.size(), 0.0));
}

TEST(JawSystem, AMandibleWithNoForcesFallsAsHalfGTSquared) {
  auto model = std::make_shared<JawModel>(jaw_test::makeSkullAndMandible());
  JawSystem jaw(model, noExcitation(*model));
  SimTK::RungeKuttaMersonIntegrator integrator(jaw.getSystem());
  integrator.setAccuracy(1e-10);
  integrator.initialize(jaw.makeInitialState());
  const SimTK::MobilizedBody& mandible = jaw.getMobilizedBody(model->mandible);
  const SimTK::Vec3 com_0 = mandible.findMassCenterLocationInGround(integrator.getState());
  for (double t : {0.1, 0.3, 0.5}) {
    advanceTo(integrator, t);
    const SimTK::Vec3 com = mandible.findMassCenterLocationInGround(integrator.getState());
    EXPECT_NEAR(com[2] - com_0[2], -0.5 * 9.81 * t * t, 1e-10) << "t = " << t;
    EXPECT_NEAR(com[0] - com_0[0], 0, 1e-12);
    EXPECT_NEAR(com[1] - com_0[1], 0, 1e-12);
  }
}

TEST(JawSystem, QZeroIsTheModelsInitialPose) {
  JawModel base = jaw_test::makeSkullAndMandible(Eigen::Vector3d(0.004, -0.049, -0.047));
  base.bodies[1].R_PB = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  base.markers.push_back({"lower_incisor", {1, Eigen::Vector3d(0.001, -0.045, 0.006)}});
  base.markers.push_back({"upper_incisor", {0, Eigen::Vector3d(0.003, -0.095, -0.040)}});
  base.lower_incisor_marker = 0;
  base.upper_incisor_marker = 1;
  auto model = std::make_shared<JawModel>(base);
  JawSystem jaw(model, noExcitation(*model));
  const SimTK::State state = jaw.makeInitialState();
  const Eigen::Vector3d expected = calcInitialPointInWorld(*model, model->markers[0].point);
  const SimTK::Vec3 p = jaw.findMarkerLocationInGround(state, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(p[i], expected[i], 1e-15);
  const Eigen::Vector3d upper(0.003, -0.095, -0.040);
  EXPECT_NEAR(jaw.calcInterincisalGap(state), (expected - upper).norm(), 1e-15);
}

/// The mandible hung on four taut, damping-free linear ligaments under gravity. With no
/// dissipation, kinetic + gravitational + elastic energy is constant; an error-controlled
/// integrator at tight accuracy keeps it to 1e-6 relative over 1 s.
TEST(JawSystem, ConservesEnergyOfAMandibleOnSpringsWithoutDamping) {
  // Six springs in opposing pairs along the axes, each stretched 20 mm: they stay taut for
  // the small oscillation the initial velocity starts.
  const Eigen::Vector3d origin(0, -0.05, -0.05);
  JawModel base = jaw_test::makeSkullAndMandible(origin);
  const Eigen::Vector3d offsets[6] = {{0.01, 0, 0}, {-0.01, 0, 0}, {0, 0.01, 0.002},
                                      {0, -0.01, 0.002}, {0.003, 0, 0.01}, {0, 0.003, -0.01}};
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d attachment = origin + offsets[i];
    const Eigen::Vector3d anchor = attachment + 5.0 * offsets[i].normalized() * 0.01;
    base.ligaments.push_back(jaw_test::makeTautLigament(base, "spring" + std::to_string(i), anchor,
                                                        attachment, 400.0 + 50 * i, 0.02));
  }
  auto model = std::make_shared<JawModel>(base);
  JawSystem jaw(model, noExcitation(*model));
  SimTK::State state = jaw.makeInitialState();
  // Start moving, so every spring and the rotation take part.
  jaw.getMobilizedBody(model->mandible).setUToFitLinearVelocity(state, SimTK::Vec3(0.05, -0.02, 0.1));
  jaw.getMobilizedBody(model->mandible).setUToFitAngularVelocity(state, SimTK::Vec3(1, -2, 0.5));
  SimTK::RungeKuttaMersonIntegrator integrator(jaw.getSystem());
  integrator.setAccuracy(1e-10);
  integrator.initialize(state);
  jaw.getSystem().realize(integrator.getState(), SimTK::Stage::Dynamics);
  const double energy_0 = jaw.getSystem().calcEnergy(integrator.getState());
  const double kinetic_0 = jaw.getSystem().calcKineticEnergy(integrator.getState());
  double max_relative_error = 0, min_tension = 1e9;
  for (int k = 1; k <= 100; ++k) {
    advanceTo(integrator, 0.01 * k);
    const SimTK::State& s = integrator.getState();
    jaw.getSystem().realize(s, SimTK::Stage::Dynamics);
    max_relative_error =
        std::max(max_relative_error, std::abs(jaw.getSystem().calcEnergy(s) - energy_0) / std::abs(energy_0));
    for (int l = 0; l < 6; ++l) min_tension = std::min(min_tension, jaw.calcLigamentSample(s, l).tension_N);
  }
  EXPECT_LT(max_relative_error, 1e-6);
  EXPECT_GT(min_tension, 0.0) << "a spring went slack: the test would not exercise the law";
  EXPECT_GT(kinetic_0, 1e-4);
}

TEST(JawSystem, BackwardEulerAndRungeKuttaAgreeOnAMandibleOnSpringsToFirstOrder) {
  JawModel base = jaw_test::makeSkullAndMandible(Eigen::Vector3d(0, -0.05, -0.05));
  base.ligaments.push_back(jaw_test::makeTautLigament(base, "a", {0.05, -0.02, 0.02}, {0.04, -0.03, -0.04}, 500, 0.01));
  base.ligaments.push_back(jaw_test::makeTautLigament(base, "b", {-0.05, -0.02, 0.02}, {-0.04, -0.03, -0.045}, 500, 0.01));
  base.ligaments.push_back(jaw_test::makeTautLigament(base, "c", {0.0, -0.09, 0.0}, {0.0, -0.08, -0.05}, 500, 0.01));
  base.bodies[1].linear_damping_Ns_per_m = 2.0;
  base.bodies[1].angular_damping_Nms_per_rad = 1e-3;
  auto model = std::make_shared<JawModel>(base);
  JawSystem jaw(model, noExcitation(*model));
  const SimTK::MobilizedBody& mandible = jaw.getMobilizedBody(model->mandible);

  SimTK::RungeKuttaMersonIntegrator reference(jaw.getSystem());
  reference.setAccuracy(1e-10);
  reference.initialize(jaw.makeInitialState());
  advanceTo(reference, 0.2);
  const SimTK::Vec3 p_exact = mandible.getBodyOriginLocation(reference.getState());

  double errors[2];
  for (int level = 0; level < 2; ++level) {
    jawsim::plugin::integrate::BackwardEulerSettings settings;
    settings.step_s = level == 0 ? 1e-3 : 5e-4;
    jawsim::plugin::integrate::BackwardEulerStepper stepper(jaw.getSystem(), settings);
    stepper.initialize(jaw.makeInitialState());
    stepper.stepTo(0.2);
    errors[level] = (mandible.getBodyOriginLocation(stepper.getState()) - p_exact).norm();
  }
  EXPECT_LT(errors[0], 3e-3);
  EXPECT_NEAR(errors[0] / errors[1], 2.0, 0.3);
}

}  // namespace
