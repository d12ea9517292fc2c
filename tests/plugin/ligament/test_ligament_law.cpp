// LigamentLaw: slack, linear, toe region (values and C¹ continuity), damping only while taut,
// tension-only clamping, energy and analytic derivatives against central differences.
#include "jawsim/plugin/ligament/ligament_law.h"

#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "support/finite_difference.h"

namespace jawsim::plugin::ligament {
namespace {

constexpr double kK = 2000;    // N/m
constexpr double kL0 = 0.03;   // m
constexpr double kC = 5;       // N·s/m

TEST(LigamentLaw, NoForceWhileSlackEvenWhenLengthening) {
  const LigamentLaw law(kK, kL0, kC, 0.0);
  EXPECT_EQ(law.calcTension(0.02, 0.0), 0.0);
  EXPECT_EQ(law.calcTension(kL0, 0.0), 0.0);
  EXPECT_EQ(law.calcTension(0.029, 10.0), 0.0);  // damping does not act while slack
  EXPECT_EQ(law.calcPotentialEnergy(0.02), 0.0);
  const LigamentTension t = law.calcTensionAndDerivatives(0.029, 10.0);
  EXPECT_EQ(t.dTension_dLength_N_per_m, 0.0);
  EXPECT_EQ(t.dTension_dSpeed_Ns_per_m, 0.0);
}

TEST(LigamentLaw, LinearWhenTaut) {
  const LigamentLaw law(kK, kL0, 0.0, 0.0);
  for (const double stretch : {1e-6, 1e-3, 4e-3}) {
    // (l0 + Δ) − l0 rounds by up to an ulp of l0 (~1e-17 m).
    const double stretch_rounding = 1e-16;
    EXPECT_NEAR(law.calcTension(kL0 + stretch, 0.0), kK * stretch, kK * stretch_rounding);
    EXPECT_NEAR(law.calcPotentialEnergy(kL0 + stretch), 0.5 * kK * stretch * stretch,
                kK * stretch * stretch_rounding);
  }
}

TEST(LigamentLaw, ToeRegionValuesAndC1Continuity) {
  const double toe_strain = 0.03;
  const LigamentLaw law(kK, kL0, 0.0, toe_strain);
  const double dt = toe_strain * kL0;
  EXPECT_DOUBLE_EQ(law.getToeStretch(), dt);
  // Inside the toe: k Δ²/(2Δt); beyond: k (Δ − Δt/2).
  EXPECT_NEAR(law.calcTension(kL0 + 0.5 * dt, 0.0), kK * 0.25 * dt * dt / (2 * dt), 1e-12 * kK * dt);
  EXPECT_NEAR(law.calcTension(kL0 + 3 * dt, 0.0), kK * 2.5 * dt, 1e-12 * kK * dt);
  // Continuity of value and slope at Δ = Δt and at Δ = 0.
  const double eps = 1e-9 * dt;
  const double below = law.calcTension(kL0 + dt - eps, 0.0), above = law.calcTension(kL0 + dt + eps, 0.0);
  // Both sides within the slope times the step (k·ε) of the common value k·Δt/2.
  EXPECT_NEAR(below, kK * dt / 2, 2 * kK * eps);
  EXPECT_NEAR(above, kK * dt / 2, 2 * kK * eps);
  const double slope_below = law.calcTensionAndDerivatives(kL0 + dt - eps, 0.0).dTension_dLength_N_per_m;
  const double slope_above = law.calcTensionAndDerivatives(kL0 + dt + eps, 0.0).dTension_dLength_N_per_m;
  EXPECT_NEAR(slope_below, kK, 1e-6 * kK);
  EXPECT_NEAR(slope_above, kK, 1e-12 * kK);
  EXPECT_NEAR(law.calcTensionAndDerivatives(kL0 + eps, 0.0).dTension_dLength_N_per_m, 0.0, 1e-6 * kK);
  // The linear part is offset by k Δt/2 from the linear law: the toe makes it softer.
  const LigamentLaw linear(kK, kL0, 0.0, 0.0);
  EXPECT_NEAR(linear.calcTension(kL0 + 3 * dt, 0) - law.calcTension(kL0 + 3 * dt, 0), kK * dt / 2,
              1e-12 * kK * dt);
}

TEST(LigamentLaw, DampingActsOnlyWhileTautAndNeverPushes) {
  const LigamentLaw law(kK, kL0, kC, 0.0);
  const double stretch = 1e-3, elastic = kK * stretch;
  EXPECT_NEAR(law.calcTension(kL0 + stretch, 0.1), elastic + kC * 0.1, 1e-12 * elastic);
  EXPECT_NEAR(law.calcTension(kL0 + stretch, -0.1), elastic - kC * 0.1, 1e-12 * elastic);
  // Fast shortening: k Δ + c l̇ < 0 → clamped at 0 (tension-only).
  const double fast = -2 * elastic / kC;
  EXPECT_EQ(law.calcTension(kL0 + stretch, fast), 0.0);
  const LigamentTension clamped = law.calcTensionAndDerivatives(kL0 + stretch, fast);
  EXPECT_EQ(clamped.dTension_dLength_N_per_m, 0.0);
  EXPECT_EQ(clamped.dTension_dSpeed_Ns_per_m, 0.0);
}

TEST(LigamentLaw, DerivativesAndEnergyMatchCentralDifferences) {
  const int checks_before = test::derivativeChecksRun();
  const double toe_strain = 0.04;
  const LigamentLaw law(kK, kL0, kC, toe_strain);
  const double dt = toe_strain * kL0;
  // Points in the toe region, beyond it, lengthening and shortening (but unclamped).
  for (const double stretch : {0.3 * dt, 0.8 * dt, 1.7 * dt, 5 * dt}) {
    for (const double speed : {-0.01, 0.0, 0.02}) {
      Eigen::VectorXd x(2);
      x << kL0 + stretch, speed;
      const auto tension = [&](const Eigen::VectorXd& y) { return law.calcTension(y[0], y[1]); };
      const Eigen::VectorXd numeric = test::calcNumericalGradient(tension, x, 1e-9);
      const LigamentTension analytic = law.calcTensionAndDerivatives(x[0], x[1]);
      Eigen::VectorXd exact(2);
      exact << analytic.dTension_dLength_N_per_m, analytic.dTension_dSpeed_Ns_per_m;
      EXPECT_LT(test::relativeError(exact, numeric), 1e-6) << "stretch " << stretch << " speed " << speed;
      // The energy's derivative is the elastic tension.
      const auto energy = [&](const Eigen::VectorXd& y) { return law.calcPotentialEnergy(y[0]); };
      const double dV = test::calcNumericalGradient(energy, x, 1e-9)[0];
      EXPECT_NEAR(dV, law.calcElasticTension(x[0]), 1e-6 * law.calcElasticTension(x[0]));
    }
  }
  EXPECT_EQ(test::derivativeChecksRun() - checks_before, 24);
}

TEST(LigamentLaw, EnergyIsContinuousAtTheEndOfTheToe) {
  const LigamentLaw law(kK, kL0, 0.0, 0.05);
  const double dt = law.getToeStretch(), eps = 1e-12;
  // Within the force times the step (F·ε, F = k·Δt/2) of the common value k·Δt²/6.
  const double tolerance = 2 * kK * dt / 2 * eps;
  EXPECT_NEAR(law.calcPotentialEnergy(kL0 + dt - eps), kK * dt * dt / 6, tolerance);
  EXPECT_NEAR(law.calcPotentialEnergy(kL0 + dt + eps), kK * dt * dt / 6, tolerance);
}

TEST(LigamentLaw, RefusesBadParameters) {
  EXPECT_THROW(LigamentLaw(-1, kL0, 0, 0), fem::InputError);
  EXPECT_THROW(LigamentLaw(kK, 0, 0, 0), fem::InputError);
  EXPECT_THROW(LigamentLaw(kK, kL0, -1, 0), fem::InputError);
  EXPECT_THROW(LigamentLaw(kK, kL0, 0, std::nan("")), fem::InputError);
  try {
    model::Ligament ligament;
    ligament.name = "tml";
    ligament.stiffness_N_per_m = kK;
    ligament.rest_length_m = -0.01;
    LigamentLaw::fromModel(ligament);
    FAIL() << "expected InputError";
  } catch (const fem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ligament 'tml'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace jawsim::plugin::ligament
