// Peck et al. (2000) muscle law: curve values at hand-computed points, the tension formula,
// and its analytic derivatives against central differences.

#include <gtest/gtest.h>

#include <cmath>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/muscle_law.h"
#include "jawsim/plugin/muscle/peck_muscle_law.h"
#include "support/finite_difference.h"

namespace mus = jawsim::plugin::muscle;
using jawsim::plugin::model::Muscle;
using jawsim::plugin::model::MuscleLaw;

namespace {

// lopt = 40 mm, r = 0.5: the fibre's optimal length is 20 mm and l̃ = (l − 0.02)/0.02.
Muscle makePeckMuscle() {
  Muscle m;
  m.name = "test_masseter";
  m.law = MuscleLaw::kPeck;
  m.max_force_N = 200;
  m.optimal_length_m = 0.04;
  m.tendon_ratio = 0.5;
  m.damping_Ns_per_m = 3;
  m.peck.max_length_m = 0.06;
  m.peck.passive_fraction = 0.1;
  return m;
}

// l for a given l̃ with the muscle above.
double lengthAt(double normalized_fibre_length) { return 0.02 + 0.02 * normalized_fibre_length; }

}  // namespace

TEST(PeckMuscleLaw, NormalizedFibreLength) {
  const Muscle m = makePeckMuscle();
  EXPECT_NEAR(mus::calcPeckNormalizedFibreLength(m, 0.04), 1.0, 1e-15);
  EXPECT_NEAR(mus::calcPeckNormalizedFibreLength(m, 0.03), 0.5, 1e-15);
  EXPECT_NEAR(mus::calcPeckNormalizedFibreLength(m, 0.05), 1.5, 1e-15);
}

TEST(PeckMuscleLaw, ActiveCurveAtTabulatedPoints) {
  // fa = ½(1 + cos 2πl̃): cos(2π·0.75) = 0, cos(2π·7/6) = ½, cos(2π·7/8) = √2/2.
  struct Point {
    double lt, fa;
  };
  const Point table[] = {{1.0, 1.0},   {0.75, 0.5},  {1.25, 0.5},
                         {7.0 / 6, 0.75}, {7.0 / 8, 0.5 + std::sqrt(2.0) / 4},
                         {0.5, 0.0},   {1.5, 0.0},   {0.3, 0.0},  {1.8, 0.0}, {-2.0, 0.0}};
  for (const Point& p : table) {
    EXPECT_NEAR(mus::calcPeckActiveForceLength(p.lt), p.fa, 1e-14) << "l̃ = " << p.lt;
  }
  // The slope −π·sin 2πl̃: π at l̃ = 0.75, −π at 1.25, 0 at the peak and outside.
  EXPECT_NEAR(mus::calcPeckActiveForceLengthSlope(0.75), M_PI, 1e-13);
  EXPECT_NEAR(mus::calcPeckActiveForceLengthSlope(1.25), -M_PI, 1e-13);
  EXPECT_NEAR(mus::calcPeckActiveForceLengthSlope(1.0), 0.0, 1e-13);
  EXPECT_EQ(mus::calcPeckActiveForceLengthSlope(1.6), 0.0);
}

TEST(PeckMuscleLaw, PassiveRampOfThePathLength) {
  const double lopt = 0.04, lmax = 0.06;
  EXPECT_EQ(mus::calcPeckPassiveForceLength(0.03, lopt, lmax), 0.0);
  EXPECT_EQ(mus::calcPeckPassiveForceLength(0.04, lopt, lmax), 0.0);
  EXPECT_NEAR(mus::calcPeckPassiveForceLength(0.045, lopt, lmax), 0.25, 1e-14);
  EXPECT_NEAR(mus::calcPeckPassiveForceLength(0.05, lopt, lmax), 0.5, 1e-14);
  EXPECT_EQ(mus::calcPeckPassiveForceLength(0.06, lopt, lmax), 1.0);
  EXPECT_EQ(mus::calcPeckPassiveForceLength(0.09, lopt, lmax), 1.0);
  EXPECT_NEAR(mus::calcPeckPassiveForceLengthSlope(0.05, lopt, lmax), 50.0, 1e-12);
  EXPECT_EQ(mus::calcPeckPassiveForceLengthSlope(0.07, lopt, lmax), 0.0);
  EXPECT_EQ(mus::calcPeckPassiveForceLengthSlope(0.03, lopt, lmax), 0.0);
}

TEST(PeckMuscleLaw, TensionCombinesActivePassiveAndDamping) {
  const Muscle m = makePeckMuscle();
  // l̃ = 0.75 (fa = ½), below lopt (fp = 0): F = 200·0.4·½ + 3·(−0.1) = 39.7 N.
  EXPECT_NEAR(mus::calcPeckTension(m, 0.4, lengthAt(0.75), -0.1), 39.7, 1e-12);
  // l̃ = 1.25 (fa = ½) is l = 45 mm: fp = 0.25; F = 200·(0.4·½ + 0.1·0.25) + 3·0.2 = 45.6 N.
  EXPECT_NEAR(mus::calcPeckTension(m, 0.4, 0.045, 0.2), 45.6, 1e-12);
  // Beyond both curves: l = 80 mm, l̃ = 3: only the saturated passive part, 200·0.1 = 20 N.
  EXPECT_NEAR(mus::calcPeckTension(m, 1.0, 0.08, 0.0), 20.0, 1e-12);
  // Inactive and slack: only damping, which may push (not clamped, as in the lineage).
  EXPECT_NEAR(mus::calcPeckTension(m, 0.0, 0.03, -2.0), -6.0, 1e-12);
  // The dispatcher picks Peck.
  EXPECT_EQ(mus::calcMuscleTension(m, 0.4, 0.045, 0.2), mus::calcPeckTension(m, 0.4, 0.045, 0.2));
}

TEST(PeckMuscleLaw, DerivativesMatchFiniteDifferences) {
  const Muscle m = makePeckMuscle();
  const int checks_before = jawsim::test::derivativeChecksRun();
  // Points away from the kinks at l̃ = 0.5, 1.5 (l = 30, 50 mm), l = lopt = 40 mm and lmax.
  const double lengths[] = {0.032, 0.037, 0.0395, 0.043, 0.0475, 0.055, 0.065};
  const double activations[] = {0.0, 0.3, 1.0};
  for (double l : lengths) {
    for (double a : activations) {
      const double ldot = 0.07;
      const mus::TensionDerivatives d = mus::calcMuscleTensionDerivatives(m, a, l, ldot);
      Eigen::VectorXd x(3);
      x << l, ldot, a;
      const Eigen::VectorXd g = jawsim::test::calcNumericalGradient(
          [&](const Eigen::VectorXd& y) { return mus::calcPeckTension(m, y[2], y[0], y[1]); }, x,
          1e-7);
      Eigen::VectorXd analytic(3);
      analytic << d.dF_dl_N_per_m, d.dF_dldot_Ns_per_m, d.dF_da_N;
      EXPECT_LT(jawsim::test::relativeError(analytic, g, 1.0), 1e-6)
          << "l = " << l << ", a = " << a << "\nanalytic " << analytic.transpose()
          << "\nnumeric  " << g.transpose();
    }
  }
  EXPECT_EQ(jawsim::test::derivativeChecksRun() - checks_before, 21);
}

TEST(PeckMuscleLaw, ValidationNamesTheMuscleAndParameter) {
  Muscle m = makePeckMuscle();
  EXPECT_NO_THROW(mus::validateMuscleLaw(m));
  m.peck.max_length_m = 0.04;  // = lopt: the passive ramp would divide by zero
  try {
    mus::validateMuscleLaw(m);
    FAIL() << "expected InputError";
  } catch (const jawsim::fem::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test_masseter"), std::string::npos) << what;
    EXPECT_NE(what.find("max_length_m"), std::string::npos) << what;
  }
  m = makePeckMuscle();
  m.tendon_ratio = 1.0;
  EXPECT_THROW(mus::validateMuscleLaw(m), jawsim::fem::InputError);
  m = makePeckMuscle();
  m.optimal_length_m = std::nan("");
  EXPECT_THROW(mus::validateMuscleLaw(m), jawsim::fem::InputError);
}
