// Thelen (2003) muscle law with a rigid tendon: curve values at hand-computed points, the
// inverted force-velocity curve against Thelen's own velocity equation, its limits and
// continuity, and the analytic derivatives against central differences.

#include <gtest/gtest.h>

#include <cmath>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/muscle/muscle_law.h"
#include "jawsim/plugin/muscle/thelen_muscle_law.h"
#include "support/finite_difference.h"

namespace mus = jawsim::plugin::muscle;
using jawsim::plugin::model::Muscle;
using jawsim::plugin::model::MuscleLaw;
using jawsim::plugin::model::ThelenParameters;

namespace {

// lopt = 50 mm, r = 0.3: tendon slack 15 mm, optimal fibre length lo = 35 mm; Vmax = 10 lo/s,
// so ṽ = l̇/0.35 m/s. Curve parameters are the model defaults (γ 0.45, kPE 5, ε0 0.6, Af 0.25,
// Flen 1.4).
Muscle makeThelenMuscle() {
  Muscle m;
  m.name = "test_temporalis";
  m.law = MuscleLaw::kThelen;
  m.max_force_N = 300;
  m.optimal_length_m = 0.05;
  m.tendon_ratio = 0.3;
  m.damping_Ns_per_m = 2;
  return m;
}

// Thelen's eq. (6): the normalised fibre velocity ṽ for a normalised active fibre force f̄,
// written out here independently of the library's inverse.
double thelenVelocity(double a, double fl, double f, const ThelenParameters& p) {
  const double afl = a * fl;
  const double b = f <= afl ? afl + f / p.fv_shape_af
                            : (2 + 2 / p.fv_shape_af) * (p.fv_max_lengthening * afl - f) /
                                  (p.fv_max_lengthening - 1);
  return (0.25 + 0.75 * a) * (f - afl) / b;
}

}  // namespace

TEST(ThelenMuscleLaw, NormalizedFibreLengthAndVelocity) {
  const Muscle m = makeThelenMuscle();
  EXPECT_NEAR(mus::calcThelenNormalizedFibreLength(m, 0.05), 1.0, 1e-15);
  EXPECT_NEAR(mus::calcThelenNormalizedFibreLength(m, 0.015 + 0.035 * 1.2), 1.2, 1e-14);
  EXPECT_NEAR(mus::calcThelenNormalizedFibreVelocity(m, -0.35), -1.0, 1e-15);
  EXPECT_NEAR(mus::calcThelenNormalizedFibreVelocity(m, 0.07), 0.2, 1e-15);
}

TEST(ThelenMuscleLaw, ActiveGaussianAtTabulatedPoints) {
  const ThelenParameters p;
  EXPECT_NEAR(mus::calcThelenActiveForceLength(p, 1.0), 1.0, 1e-15);
  // Half force where (l̃ − 1)² = γ·ln 2 = 0.45·0.693147… = 0.311916…
  const double half_width = std::sqrt(0.45 * std::log(2.0));
  EXPECT_NEAR(mus::calcThelenActiveForceLength(p, 1 + half_width), 0.5, 1e-14);
  EXPECT_NEAR(mus::calcThelenActiveForceLength(p, 1 - half_width), 0.5, 1e-14);
  // l̃ = 1.3: exp(−0.09/0.45) = exp(−0.2) = 0.818730753…
  EXPECT_NEAR(mus::calcThelenActiveForceLength(p, 1.3), 0.8187307530779818, 1e-14);
  // Slope −2(l̃−1)/γ·fl: at 1.3, −(0.6/0.45)·0.81873… = −1.0916410041…
  EXPECT_NEAR(mus::calcThelenActiveForceLengthSlope(p, 1.3), -1.0916410041039757, 1e-13);
}

TEST(ThelenMuscleLaw, PassiveExponentialIsZeroBelowOptimalLength) {
  const ThelenParameters p;
  EXPECT_EQ(mus::calcThelenPassiveForceLength(p, 0.7), 0.0);
  EXPECT_EQ(mus::calcThelenPassiveForceLength(p, 1.0), 0.0);
  EXPECT_EQ(mus::calcThelenPassiveForceLengthSlope(p, 0.9), 0.0);
  // Fmax at strain ε0 = 0.6.
  EXPECT_NEAR(mus::calcThelenPassiveForceLength(p, 1.6), 1.0, 1e-14);
  // l̃ = 1.3: (e^{2.5} − 1)/(e^5 − 1) = 11.18249396/147.4131591 = 0.0758581…
  EXPECT_NEAR(mus::calcThelenPassiveForceLength(p, 1.3),
              (12.182493960703473 - 1) / (148.4131591025766 - 1), 1e-14);
  // Slope (kPE/ε0)·e^{2.5}/(e^5 − 1) = 8.3333…·12.18249/147.41316 = 0.688681…
  EXPECT_NEAR(mus::calcThelenPassiveForceLengthSlope(p, 1.3),
              5.0 / 0.6 * 12.182493960703473 / (148.4131591025766 - 1), 1e-13);
}

TEST(ThelenMuscleLaw, ForceVelocityAtTabulatedPoints) {
  const ThelenParameters p;
  // a = 1 (k = 1): shortening f = (1 + ṽ)/(1 − 4ṽ); ṽ = −0.5 → 0.5/3.
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 1.0, -0.5).multiplier, 1.0 / 6, 1e-15);
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 1.0, 0.0).multiplier, 1.0, 1e-15);
  // Lengthening ṽ = 0.1: c = 0.1·10/0.4 = 2.5, fv = (2.5·1.4 + 1)/(1 + 2.5) = 9/7.
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 1.0, 0.1).multiplier, 9.0 / 7, 1e-15);
  // a = 0.2 (k = 0.4): ṽ = −0.2 → (0.2)/(0.4 + 0.8) = 1/6; ṽ = 0.1 → (3.5 + 0.4)/(0.4 + 2.5).
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 0.2, -0.2).multiplier, 1.0 / 6, 1e-15);
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 0.2, 0.1).multiplier, 3.9 / 2.9, 1e-15);
}

TEST(ThelenMuscleLaw, ForceVelocityLimits) {
  const ThelenParameters p;
  // ṽ = −1 at full activation: no force; faster shortening stays at 0 (clamped).
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 1.0, -1.0).multiplier, 0.0, 1e-15);
  EXPECT_EQ(mus::calcThelenForceVelocity(p, 1.0, -1.5).multiplier, 0.0);
  // At a = 0.2 the zero is at ṽ = −k = −0.4.
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 0.2, -0.4).multiplier, 0.0, 1e-15);
  // ṽ → ∞: the lengthening plateau Flen.
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 1.0, 1e9).multiplier, 1.4, 1e-8);
  EXPECT_NEAR(mus::calcThelenForceVelocity(p, 0.3, 1e9).multiplier, 1.4, 1e-8);
  // So the tension at l̃ = 1 tends to Fmax·a·Flen (plus damping).
  const Muscle m = makeThelenMuscle();
  const double ldot = 1e8;
  EXPECT_NEAR(mus::calcThelenTension(m, 0.5, 0.05, ldot) - 2 * ldot, 300 * 0.5 * 1.4, 1e-5);
}

TEST(ThelenMuscleLaw, ForceVelocityIsContinuousAtIsometric) {
  const ThelenParameters p;
  for (double a : {0.0, 0.1, 0.5, 1.0}) {
    const double eps = 1e-9;
    const double below = mus::calcThelenForceVelocity(p, a, -eps).multiplier;
    const double above = mus::calcThelenForceVelocity(p, a, eps).multiplier;
    EXPECT_NEAR(below, 1.0, 1e-7) << "a = " << a;
    EXPECT_NEAR(above, 1.0, 1e-7) << "a = " << a;
    // The slope doubles across ṽ = 0, as Thelen's eq. (6) implies: (1 + 1/Af)/k below,
    // 2(1 + 1/Af)/k above.
    const double k = 0.25 + 0.75 * a;
    EXPECT_NEAR(mus::calcThelenForceVelocity(p, a, -1e-12).d_dv, 5 / k, 1e-8);
    EXPECT_NEAR(mus::calcThelenForceVelocity(p, a, 1e-12).d_dv, 10 / k, 1e-8);
  }
}

TEST(ThelenMuscleLaw, InverseReproducesThelensVelocityEquation) {
  // For each (a, l̃, ṽ): f̄ = a·fl·fv from the library, then Thelen's forward equation must give
  // back ṽ. This checks the closed-form inversion on both branches.
  const ThelenParameters p;
  int checked = 0;
  for (double a : {0.05, 0.3, 0.7, 1.0}) {
    for (double lt : {0.7, 1.0, 1.25}) {
      const double fl = std::exp(-(lt - 1) * (lt - 1) / 0.45);
      const double k = 0.25 + 0.75 * a;
      for (double v : {-0.95 * k, -0.5 * k, -0.1, -1e-3, 1e-3, 0.05, 0.3, 2.0, 20.0}) {
        if (v <= -k) continue;
        const double f = a * fl * mus::calcThelenForceVelocity(p, a, v).multiplier;
        EXPECT_NEAR(thelenVelocity(a, fl, f, p), v, 1e-12 * std::max(1.0, std::abs(v)))
            << "a = " << a << ", l̃ = " << lt << ", ṽ = " << v;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4 * 3 * 9);
}

TEST(ThelenMuscleLaw, TensionAtAHandComputedPoint) {
  const Muscle m = makeThelenMuscle();
  // l̃ = 1.3 (l = 0.015 + 0.0455 = 0.0605 m), l̇ = 0.035 m/s (ṽ = 0.1), a = 0.5 (k = 0.625):
  // fl = e^{−0.2}, fv = (2.5·1.4 + 0.625)/(0.625 + 2.5) = 1.32, fpe as above;
  // F = 300·(0.5·fl·1.32 + fpe) + 2·0.035.
  const double fl = 0.8187307530779818;
  const double fpe = (12.182493960703473 - 1) / (148.4131591025766 - 1);
  const double expected = 300 * (0.5 * fl * 1.32 + fpe) + 0.07;
  EXPECT_NEAR(mus::calcThelenTension(m, 0.5, 0.0605, 0.035), expected, 1e-10);
  EXPECT_EQ(mus::calcMuscleTension(m, 0.5, 0.0605, 0.035),
            mus::calcThelenTension(m, 0.5, 0.0605, 0.035));
}

TEST(ThelenMuscleLaw, DerivativesMatchFiniteDifferences) {
  const Muscle m = makeThelenMuscle();
  const int checks_before = jawsim::test::derivativeChecksRun();
  int points = 0;
  // l̃ on both sides of 1 (the passive curve's kink at l̃ = 1 is avoided), l̇ on both branches
  // of the force-velocity curve and in its clamped region (ṽ < −k), away from ṽ = 0.
  for (double lt : {0.6, 0.9, 1.1, 1.4}) {
    for (double a : {0.02, 0.4, 1.0}) {
      for (double ldot : {-0.5, -0.1, -0.02, 0.01, 0.1, 1.0}) {
        const double l = 0.015 + 0.035 * lt;
        const mus::TensionDerivatives d = mus::calcMuscleTensionDerivatives(m, a, l, ldot);
        Eigen::VectorXd x(3);
        x << l, ldot, a;
        const Eigen::VectorXd g = jawsim::test::calcNumericalGradient(
            [&](const Eigen::VectorXd& y) { return mus::calcThelenTension(m, y[2], y[0], y[1]); },
            x, 1e-7);
        Eigen::VectorXd analytic(3);
        analytic << d.dF_dl_N_per_m, d.dF_dldot_Ns_per_m, d.dF_da_N;
        EXPECT_LT(jawsim::test::relativeError(analytic, g, 1.0), 1e-6)
            << "l̃ = " << lt << ", a = " << a << ", l̇ = " << ldot << "\nanalytic "
            << analytic.transpose() << "\nnumeric  " << g.transpose();
        ++points;
      }
    }
  }
  EXPECT_EQ(points, 72);
  EXPECT_EQ(jawsim::test::derivativeChecksRun() - checks_before, points);
}

TEST(ThelenMuscleLaw, ValidationRejectsAFlatLengtheningPlateau) {
  Muscle m = makeThelenMuscle();
  EXPECT_NO_THROW(mus::validateMuscleLaw(m));
  m.thelen.fv_max_lengthening = 1.0;  // c = ṽ(2 + 2/Af)/(Flen − 1) would divide by zero
  try {
    mus::validateMuscleLaw(m);
    FAIL() << "expected InputError";
  } catch (const jawsim::fem::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("test_temporalis"), std::string::npos) << what;
    EXPECT_NE(what.find("fv_max_lengthening"), std::string::npos) << what;
  }
}
