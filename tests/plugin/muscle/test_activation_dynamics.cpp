// Excitation → activation dynamics: the rate law itself, and MuscleActivations' Z states
// integrated by Simbody against the closed-form step responses.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>

#include <Simbody.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/activation_dynamics.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/muscle/muscle_activations.h"

namespace mus = jawsim::plugin::muscle;
using jawsim::plugin::model::Muscle;

namespace {

constexpr double kTauAct = 0.015;
constexpr double kTauDeact = 0.050;

Muscle makeMuscle(const std::string& name, double tau_act = kTauAct, double tau_deact = kTauDeact) {
  Muscle m;
  m.name = name;
  m.activation_time_s = tau_act;
  m.deactivation_time_s = tau_deact;
  return m;
}

// A system with no bodies: only the activation states evolve.
struct ActivationSystem {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  mus::MuscleActivations activations;

  ActivationSystem(const std::vector<Muscle>& muscles, std::vector<double> excitations,
                   const std::vector<double>& initial)
      : activations(forces, muscles,
                    std::make_shared<mus::ConstantExcitation>(std::move(excitations)), initial) {}
};

// u(t) = t/(1 s): shows that the excitation is taken at the state's time.
class RampExcitation final : public mus::ExcitationSource {
 public:
  void calcExcitations(double time_s, std::vector<double>* excitations) const override {
    excitations->assign(1, time_s);
  }
};

}  // namespace

TEST(ActivationDynamics, RateLawValues) {
  // u = 1: (1 − a)/τ_act; u = 0: −a/τ_deact; u = ½, a = ¼: ¼·(½/τa + ½/τd).
  EXPECT_NEAR(mus::calcActivationRate(1, 0.25, 0.01, 0.04), 75.0, 1e-12);
  EXPECT_NEAR(mus::calcActivationRate(0, 0.25, 0.01, 0.04), -6.25, 1e-12);
  EXPECT_NEAR(mus::calcActivationRate(0.5, 0.25, 0.01, 0.04), 0.25 * (50 + 12.5), 1e-12);
  // Excitations are clamped to [0, 1].
  EXPECT_EQ(mus::calcActivationRate(1.7, 0.25, 0.01, 0.04), mus::calcActivationRate(1, 0.25, 0.01, 0.04));
  EXPECT_EQ(mus::calcActivationRate(-3, 0.25, 0.01, 0.04), mus::calcActivationRate(0, 0.25, 0.01, 0.04));
  EXPECT_TRUE(std::isnan(mus::clampExcitation(std::numeric_limits<double>::quiet_NaN())));
  // The slope ∂ȧ/∂a is exact for a rate linear in a.
  const double h = 1e-3;
  const double fd = (mus::calcActivationRate(0.3, 0.5 + h, 0.01, 0.04) -
                     mus::calcActivationRate(0.3, 0.5 - h, 0.01, 0.04)) / (2 * h);
  EXPECT_NEAR(mus::calcActivationRateSlope(0.3, 0.01, 0.04), fd, 1e-9);
  EXPECT_NEAR(mus::calcActivationRateSlope(0.3, 0.01, 0.04), -(30 + 17.5), 1e-12);
}

TEST(MuscleActivations, StepResponsesAreExponentialWithTheirTimeConstants) {
  // Muscle 0: 0 → 1 (rise with τ_act); muscle 1: 1 → 0 (fall with τ_deact);
  // muscle 2: 0 → ½, ȧ = (½ − a)(½/τa + ½/τd), so a = ½(1 − exp(−t·(½/τa + ½/τd))).
  ActivationSystem sys({makeMuscle("rise"), makeMuscle("fall"), makeMuscle("half")}, {1, 0, 0.5},
                       {0, 1, 0});
  SimTK::State state = sys.system.realizeTopology();
  sys.system.realizeModel(state);
  EXPECT_EQ(state.getNZ(), 3);
  SimTK::RungeKuttaMersonIntegrator integrator(sys.system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(sys.system, integrator);
  stepper.initialize(state);
  const double rate_half = 0.5 / kTauAct + 0.5 / kTauDeact;
  int checked = 0;
  for (double t : {0.005, 0.015, 0.03, 0.05, 0.1, 0.2}) {
    stepper.stepTo(t);
    const SimTK::State& s = stepper.getState();
    ASSERT_NEAR(s.getTime(), t, 1e-12);
    EXPECT_NEAR(sys.activations.getActivation(s, 0), 1 - std::exp(-t / kTauAct), 1e-8) << t;
    EXPECT_NEAR(sys.activations.getActivation(s, 1), std::exp(-t / kTauDeact), 1e-8) << t;
    EXPECT_NEAR(sys.activations.getActivation(s, 2), 0.5 * (1 - std::exp(-t * rate_half)), 1e-8)
        << t;
    ++checked;
  }
  EXPECT_EQ(checked, 6);
  // After one time constant the rise has reached 1 − 1/e and the fall 1/e.
  SimTK::RungeKuttaMersonIntegrator again(sys.system);
  again.setAccuracy(1e-10);
  SimTK::TimeStepper again_stepper(sys.system, again);
  again_stepper.initialize(state);
  again_stepper.stepTo(kTauAct);
  EXPECT_NEAR(sys.activations.getActivation(again_stepper.getState(), 0), 1 - 1 / M_E, 1e-8);
  again_stepper.stepTo(kTauDeact);
  EXPECT_NEAR(sys.activations.getActivation(again_stepper.getState(), 1), 1 / M_E, 1e-8);
}

TEST(MuscleActivations, StatesAndRatesAreReadableAndSettable) {
  ActivationSystem sys({makeMuscle("a"), makeMuscle("b", 0.02, 0.08)}, {1.5, -0.2}, {});
  SimTK::State state = sys.system.realizeTopology();
  sys.system.realizeModel(state);
  EXPECT_EQ(sys.activations.getNumMuscles(), 2);
  EXPECT_EQ(sys.activations.getActivation(state, 0), 0.0);  // default initial value
  sys.activations.setActivation(state, 1, 0.6);
  EXPECT_EQ(sys.activations.getActivation(state, 1), 0.6);
  EXPECT_EQ(state.getZ()[sys.activations.getSystemZIndex(state, 1)], 0.6);
  sys.system.realize(state, SimTK::Stage::Acceleration);
  // Excitations are reported clamped: 1.5 → 1, −0.2 → 0.
  EXPECT_EQ(sys.activations.getExcitation(state, 0), 1.0);
  EXPECT_EQ(sys.activations.getExcitation(state, 1), 0.0);
  EXPECT_NEAR(sys.activations.getActivationRate(state, 0), 1 / kTauAct, 1e-12);
  EXPECT_NEAR(sys.activations.getActivationRate(state, 1), -0.6 / 0.08, 1e-12);
  EXPECT_EQ(state.getZDot()[sys.activations.getSystemZIndex(state, 1)], -0.6 / 0.08);
}

TEST(MuscleActivations, ExcitationIsEvaluatedAtTheStateTime) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const mus::MuscleActivations activations(forces, {makeMuscle("ramp")},
                                           std::make_shared<RampExcitation>(), {0.2});
  SimTK::State state = system.realizeTopology();
  for (double t : {0.0, 0.25, 0.7}) {
    state.setTime(t);
    system.realize(state, SimTK::Stage::Acceleration);
    EXPECT_EQ(activations.getExcitation(state, 0), t);
    EXPECT_NEAR(activations.getActivationRate(state, 0),
                (t - 0.2) * (t / kTauAct + (1 - t) / kTauDeact), 1e-12);
  }
}

TEST(MuscleActivations, FrozenActivationsStayConstant) {
  ActivationSystem sys({makeMuscle("rise"), makeMuscle("fall")}, {1, 0}, {0.3, 0.8});
  SimTK::State state = sys.system.realizeTopology();
  EXPECT_FALSE(sys.activations.isFrozen(state));
  sys.activations.setFrozen(state, true);
  EXPECT_TRUE(sys.activations.isFrozen(state));
  sys.system.realize(state, SimTK::Stage::Acceleration);
  EXPECT_EQ(sys.activations.getActivationRate(state, 0), 0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(sys.system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(sys.system, integrator);
  stepper.initialize(state);
  stepper.stepTo(0.2);
  ASSERT_NEAR(stepper.getState().getTime(), 0.2, 1e-12);
  EXPECT_EQ(sys.activations.getActivation(stepper.getState(), 0), 0.3);
  EXPECT_EQ(sys.activations.getActivation(stepper.getState(), 1), 0.8);
  // Unfrozen, the same state moves again.
  SimTK::State thawed = stepper.getState();
  sys.activations.setFrozen(thawed, false);
  sys.system.realize(thawed, SimTK::Stage::Acceleration);
  EXPECT_NEAR(sys.activations.getActivationRate(thawed, 0), 0.7 / kTauAct, 1e-12);
}

TEST(MuscleActivations, RejectsBadInputWithTheMuscleName) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  auto source = std::make_shared<mus::ConstantExcitation>(std::vector<double>{1});
  try {
    mus::MuscleActivations bad(forces, {makeMuscle("lateral_pterygoid", 0.0)}, source);
    FAIL() << "expected InputError";
  } catch (const jawsim::fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lateral_pterygoid"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mus::MuscleActivations(forces, {makeMuscle("m")}, source, {1.2}),
               jawsim::fem::InputError);
  EXPECT_THROW(mus::MuscleActivations(forces, {makeMuscle("m")}, source, {0.1, 0.2}),
               jawsim::fem::InputError);
  EXPECT_THROW(mus::MuscleActivations(forces, {makeMuscle("m")}, nullptr), jawsim::fem::InputError);
}

TEST(MuscleActivations, NonFiniteExcitationIsAnInputError) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  const mus::MuscleActivations activations(
      forces, {makeMuscle("digastric")},
      std::make_shared<mus::ConstantExcitation>(
          std::vector<double>{std::numeric_limits<double>::quiet_NaN()}));
  SimTK::State state = system.realizeTopology();
  try {
    system.realize(state, SimTK::Stage::Time);
    FAIL() << "expected InputError";
  } catch (const jawsim::fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("digastric"), std::string::npos) << e.what();
  }
}
