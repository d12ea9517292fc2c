// PointToPointMuscle in Simbody: line geometry, lengthening speed (by finite differences of
// the length along the motion), equal and opposite forces, and static equilibrium of a mass
// hung from the ground by one muscle against the equilibrium computed independently here.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <memory>

#include <Simbody.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/excitation_source.h"
#include "jawsim/plugin/muscle/muscle_activations.h"
#include "jawsim/plugin/muscle/muscle_law.h"
#include "jawsim/plugin/muscle/point_to_point_muscle.h"
#include "support/finite_difference.h"

namespace mus = jawsim::plugin::muscle;
using jawsim::plugin::model::Muscle;
using jawsim::plugin::model::MuscleLaw;
using SimTK::Vec3;

namespace {

Muscle makeMuscle(MuscleLaw law) {
  Muscle m;
  m.name = law == MuscleLaw::kPeck ? "peck_muscle" : "thelen_muscle";
  m.law = law;
  m.max_force_N = 200;
  m.optimal_length_m = 0.04;
  m.tendon_ratio = 0.5;
  m.peck.max_length_m = 0.06;
  return m;
}

SimTK::Body::Rigid makeBody(double mass_kg) {
  return SimTK::Body::Rigid(SimTK::MassProperties(mass_kg, Vec3(0), SimTK::UnitInertia(1e-4)));
}

// ---- Independent static tension (l̇ = 0) for the equilibrium, written from the papers ----

double peckStaticTension(const Muscle& m, double a, double l) {
  const double lt = (l - m.tendon_ratio * m.optimal_length_m) /
                    ((1 - m.tendon_ratio) * m.optimal_length_m);
  const double fa = (lt > 0.5 && lt < 1.5) ? 0.5 * (1 + std::cos(2 * M_PI * lt)) : 0.0;
  double fp = 0;
  if (l > m.optimal_length_m) {
    fp = std::min(1.0, (l - m.optimal_length_m) / (m.peck.max_length_m - m.optimal_length_m));
  }
  return m.max_force_N * (a * fa + m.peck.passive_fraction * fp);
}

double thelenStaticTension(const Muscle& m, double a, double l) {
  const double lt = (l - m.tendon_ratio * m.optimal_length_m) /
                    ((1 - m.tendon_ratio) * m.optimal_length_m);
  const double fl = std::exp(-(lt - 1) * (lt - 1) / m.thelen.fl_shape);
  const double kpe = m.thelen.passive_shape;
  const double fpe = lt > 1 ? (std::exp(kpe * (lt - 1) / m.thelen.passive_strain_at_fmax) - 1) /
                                  (std::exp(kpe) - 1)
                            : 0.0;
  return m.max_force_N * (a * fl + fpe);  // fv(0) = 1
}

// The shortest length at which T(l) rises through `weight_N`: scan for the sign change, then
// bisect to machine precision. Fails the test if there is none in (0, 3·lopt).
double findStableEquilibriumLength(const std::function<double(double)>& tension, double weight_N,
                                   double lopt) {
  double lo = 0, hi = 0;
  const double dl = lopt * 1e-3;
  for (double l = dl; l < 3 * lopt; l += dl) {
    if (tension(l) - weight_N < 0 && tension(l + dl) - weight_N >= 0) {
      lo = l;
      hi = l + dl;
      break;
    }
  }
  EXPECT_GT(hi, 0) << "no equilibrium found";
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (tension(mid) - weight_N < 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A body of mass m on a vertical slider (G's z) below the ground point the muscle hangs from.
// The slider's q is the height of the body origin, so the muscle length is −q.
struct HangingMass {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity;
  SimTK::MobilizedBody::Slider slider;
  mus::MuscleActivations activations;
  mus::PointToPointMuscle muscle;

  HangingMass(const Muscle& m, double mass_kg, double activation)
      : gravity(forces, matter, -SimTK::UnitVec3(SimTK::ZAxis), 9.81),
        // Rotating F and M by −90° about y turns the slider's x axis into G's z.
        slider(matter.Ground(), SimTK::Transform(SimTK::Rotation(-M_PI / 2, SimTK::YAxis)),
               makeBody(mass_kg), SimTK::Transform(SimTK::Rotation(-M_PI / 2, SimTK::YAxis))),
        activations(forces, {m}, std::make_shared<mus::ConstantExcitation>(std::vector<double>{activation}),
                    {activation}),
        muscle(forces, matter.Ground(), slider, m, activations, 0) {}
};

// The state at `time_s` from `initial`, by Runge-Kutta-Merson at a tight accuracy.
SimTK::State integrate(const SimTK::MultibodySystem& system, const SimTK::State& initial,
                       double time_s) {
  SimTK::RungeKuttaMersonIntegrator integrator(system);
  integrator.setAccuracy(1e-10);
  SimTK::TimeStepper stepper(system, integrator);
  stepper.initialize(initial);
  stepper.stepTo(time_s);
  // A copied State keeps its values but not the validity of its cache: realize it again.
  SimTK::State final_state = stepper.getState();
  system.realize(final_state, SimTK::Stage::Acceleration);
  return final_state;
}

struct EquilibriumCase {
  const char* label;
  MuscleLaw law;
  double activation;
  double mass_kg;
  double passive_fraction;  // Peck only
  double damping_Ns_per_m;
};

void checkEquilibrium(const EquilibriumCase& c) {
  SCOPED_TRACE(c.label);
  Muscle m = makeMuscle(c.law);
  m.peck.passive_fraction = c.passive_fraction;
  m.damping_Ns_per_m = c.damping_Ns_per_m;
  const double weight_N = c.mass_kg * 9.81;
  const auto tension = [&](double l) {
    return c.law == MuscleLaw::kPeck ? peckStaticTension(m, c.activation, l)
                                     : thelenStaticTension(m, c.activation, l);
  };
  const double l_eq = findStableEquilibriumLength(tension, weight_N, m.optimal_length_m);

  HangingMass rig(m, c.mass_kg, c.activation);
  SimTK::State state = rig.system.realizeTopology();
  rig.activations.setFrozen(state, true);

  // 1. At the equilibrium, at rest: no acceleration, and it stays there.
  rig.slider.setOneQ(state, 0, -l_eq);
  rig.slider.setOneU(state, 0, 0.0);
  rig.system.realize(state, SimTK::Stage::Acceleration);
  ASSERT_NEAR(rig.muscle.calcLength(state), l_eq, 1e-15);
  EXPECT_NEAR(rig.slider.getBodyOriginLocation(state)[2], -l_eq, 1e-15);  // vertical slider
  EXPECT_NEAR(rig.muscle.calcTension(state), weight_N, 1e-9);
  EXPECT_NEAR(rig.slider.getOneUDot(state, 0), 0.0, 1e-9);
  {
    const SimTK::State later = integrate(rig.system, state, 0.5);
    EXPECT_NEAR(later.getTime(), 0.5, 1e-12);
    EXPECT_NEAR(rig.muscle.calcLength(later), l_eq, 1e-9);
    EXPECT_NEAR(rig.slider.getOneU(later, 0), 0.0, 1e-8);
  }

  // 2. Released 1.5 mm below it: damping (and Thelen's force-velocity curve) bring it back.
  rig.slider.setOneQ(state, 0, -(l_eq + 1.5e-3));
  rig.slider.setOneU(state, 0, 0.0);
  rig.system.realize(state, SimTK::Stage::Acceleration);
  // q is the height, so a stretched muscle pulling the mass up accelerates q positively.
  EXPECT_GT(rig.slider.getOneUDot(state, 0), 0.0);
  const SimTK::State settled = integrate(rig.system, state, 12.0);
  EXPECT_NEAR(rig.muscle.calcLength(settled), l_eq, 1e-8);
  EXPECT_NEAR(rig.slider.getOneU(settled, 0), 0.0, 1e-7);
}

}  // namespace

TEST(PointToPointMuscle, StaticEquilibriumOfAHangingMass) {
  const EquilibriumCase cases[] = {
      {"Peck, ascending active limb", MuscleLaw::kPeck, 0.5, 2.0, 0.015, 200},
      {"Peck, passive ramp", MuscleLaw::kPeck, 0.02, 1.7, 0.3, 100},
      {"Thelen, ascending active limb", MuscleLaw::kThelen, 0.5, 8.0, 0, 5},
      {"Thelen, passive exponential", MuscleLaw::kThelen, 0.05, 1.6, 0, 5},
  };
  for (const EquilibriumCase& c : cases) checkEquilibrium(c);
}

TEST(PointToPointMuscle, GeometryForcesAndSpeedBetweenTwoFreeBodies) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::MobilizedBody::Free body_a(matter.Ground(), makeBody(1.0));
  SimTK::MobilizedBody::Free body_b(matter.Ground(), makeBody(2.0));
  const SimTK::Transform X_GA(SimTK::Rotation(0.3, SimTK::UnitVec3(1, 2, -1)), Vec3(0.01, 0.02, -0.03));
  const SimTK::Transform X_GB(SimTK::Rotation(-0.7, SimTK::UnitVec3(0, 1, 3)), Vec3(0.03, 0.05, 0.01));
  const Vec3 p_AO(0.01, -0.02, 0.005), p_BI(-0.004, 0.003, 0.02);
  // Length from the stations mapped by the poses.
  const Vec3 p_GO = X_GA * p_AO;
  const Vec3 p_GI = X_GB * p_BI;
  const double l = (p_GI - p_GO).norm();
  Muscle m = makeMuscle(MuscleLaw::kThelen);
  m.origin.p_B_m = Eigen::Vector3d(p_AO[0], p_AO[1], p_AO[2]);
  m.insertion.p_B_m = Eigen::Vector3d(p_BI[0], p_BI[1], p_BI[2]);
  m.optimal_length_m = l / 1.1;  // l̃ = 1.2: active and passive parts both matter
  m.damping_Ns_per_m = 4;
  const mus::MuscleActivations activations(
      forces, {m}, std::make_shared<mus::ConstantExcitation>(std::vector<double>{0.6}), {0.6});
  const mus::PointToPointMuscle muscle(forces, body_a, body_b, m, activations, 0);

  SimTK::State state = system.realizeTopology();
  body_a.setQToFitTransform(state, X_GA);
  body_b.setQToFitTransform(state, X_GB);
  body_a.setUToFitVelocity(state, SimTK::SpatialVec(Vec3(0.5, -1, 2), Vec3(0.02, 0.01, -0.03)));
  body_b.setUToFitVelocity(state, SimTK::SpatialVec(Vec3(-1, 0.3, 0.2), Vec3(-0.01, 0.04, 0.02)));
  system.realize(state, SimTK::Stage::Dynamics);

  EXPECT_NEAR(muscle.calcLength(state), l, 1e-15);

  // Lengthening speed = d l/dt along the motion: l(q + s·q̇) differentiated at s = 0.
  const int checks_before = jawsim::test::derivativeChecksRun();
  const SimTK::Vector q0 = state.getQ();
  const SimTK::Vector qdot = state.getQDot();
  SimTK::State moved = state;
  const auto length_along_motion = [&](const Eigen::VectorXd& s) {
    moved.updQ() = q0 + s[0] * qdot;
    system.realize(moved, SimTK::Stage::Position);
    return muscle.calcLength(moved);
  };
  const Eigen::VectorXd dl_ds =
      jawsim::test::calcNumericalGradient(length_along_motion, Eigen::VectorXd::Zero(1), 1e-6);
  EXPECT_EQ(jawsim::test::derivativeChecksRun() - checks_before, 1);
  const double ldot = muscle.calcLengtheningSpeed(state);
  EXPECT_NEAR(ldot, dl_ds[0], 1e-8 * std::max(1.0, std::abs(ldot)));
  EXPECT_GT(std::abs(ldot), 1e-3);  // the motion really changes the length

  // Tension by the muscle's law at (a, l, l̇).
  const double tension = muscle.calcTension(state);
  EXPECT_NEAR(tension, mus::calcMuscleTension(m, 0.6, l, ldot), 1e-12 * tension);
  EXPECT_GT(tension, 50);
  EXPECT_LT(tension, 500);

  // Forces: T·e on the origin (towards the insertion), −T·e on the insertion, applied at the
  // stations, so the moments about each body origin are r × F; both sum to zero.
  const Vec3 e = (p_GI - p_GO) / l;
  const SimTK::Vector_<SimTK::SpatialVec>& body_forces =
      system.getRigidBodyForces(state, SimTK::Stage::Dynamics);
  const SimTK::SpatialVec& on_a = body_forces[body_a.getMobilizedBodyIndex()];
  const SimTK::SpatialVec& on_b = body_forces[body_b.getMobilizedBodyIndex()];
  const Vec3 force_a = tension * e;
  const double tol_N = 1e-12 * tension;
  EXPECT_LT((on_a[1] - force_a).norm(), tol_N);
  EXPECT_LT((on_b[1] + force_a).norm(), tol_N);
  EXPECT_LT((on_a[0] - SimTK::cross(p_GO - X_GA.p(), force_a)).norm(), tol_N * 0.1);
  EXPECT_LT((on_b[0] - SimTK::cross(p_GI - X_GB.p(), -force_a)).norm(), tol_N * 0.1);
  EXPECT_LT((on_a[1] + on_b[1]).norm(), tol_N);
  const Vec3 net_moment_about_G = on_a[0] + SimTK::cross(X_GA.p(), on_a[1]) + on_b[0] +
                                  SimTK::cross(X_GB.p(), on_b[1]);
  EXPECT_LT(net_moment_about_G.norm(), tol_N * 0.1);
  EXPECT_EQ(system.calcPotentialEnergy(state), 0.0);

  // The analytic derivatives are the law's at the same point.
  const mus::TensionDerivatives d = muscle.calcTensionDerivatives(state);
  const mus::TensionDerivatives expected = mus::calcMuscleTensionDerivatives(m, 0.6, l, ldot);
  EXPECT_NEAR(d.dF_dl_N_per_m, expected.dF_dl_N_per_m, 1e-10 * std::abs(expected.dF_dl_N_per_m));
  EXPECT_NEAR(d.dF_dldot_Ns_per_m, expected.dF_dldot_Ns_per_m,
              1e-10 * std::abs(expected.dF_dldot_Ns_per_m));
  EXPECT_NEAR(d.dF_da_N, expected.dF_da_N, 1e-10 * std::abs(expected.dF_da_N));
  EXPECT_EQ(muscle.getMuscle().name, "thelen_muscle");
}

TEST(PointToPointMuscle, RejectsInvalidParametersAndIndices) {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter(system);
  SimTK::GeneralForceSubsystem forces(system);
  SimTK::MobilizedBody::Free body(matter.Ground(), makeBody(1.0));
  Muscle m = makeMuscle(MuscleLaw::kPeck);
  const mus::MuscleActivations activations(
      forces, {m}, std::make_shared<mus::ConstantExcitation>(std::vector<double>{0}));
  EXPECT_THROW(mus::PointToPointMuscle(forces, matter.Ground(), body, m, activations, 1),
               jawsim::fem::InputError);
  m.peck.max_length_m = 0.03;  // below lopt
  try {
    mus::PointToPointMuscle bad(forces, matter.Ground(), body, m, activations, 0);
    FAIL() << "expected InputError";
  } catch (const jawsim::fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("peck_muscle"), std::string::npos) << e.what();
  }
}
