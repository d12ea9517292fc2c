// The disk ligament law: closed-form values in the three regimes, C¹ continuity at both ends of
// the toe window, derivatives by finite differences, tension-only damping, parameter checks.
#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/coupling/ligament_tension.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

LigamentTensionParameters lineage() {
  LigamentTensionParameters p;  // 250 N/mm, 50 N s/m, anterior_left L0 = 8.9199 mm
  p.rest_length_m = 8.9199e-3;
  return p;
}

TEST(LigamentTension, ClosedFormsInEachRegime) {
  const LigamentTensionParameters p = lineage();
  const double L0 = p.rest_length_m, w = 0.01 * L0, k = p.stiffness_N_per_m;
  EXPECT_EQ(calcLigamentTension(p, L0 - 0.6 * w, 0.1).tension_n, 0.0);  // slack: no force, no damping
  EXPECT_FALSE(calcLigamentTension(p, L0 - 0.6 * w, 0.1).taut);
  const LigamentTension linear = calcLigamentTension(p, L0 + 1e-3, 0.0);
  EXPECT_NEAR(linear.tension_n, k * 1e-3, 1e-9);
  EXPECT_NEAR(calcLigamentTension(p, L0 + 1e-3, 0.02).tension_n, k * 1e-3 + 50 * 0.02, 1e-9);
  // Toe: quadratic k w s²/2, s = (l − L0 + w/2)/w; at l = L0 it is k w/8, never negative.
  EXPECT_NEAR(calcLigamentTension(p, L0, 0.0).tension_n, k * w / 8, 1e-12);
  EXPECT_NEAR(calcLigamentTension(p, L0, 0.0).damping_fraction, 0.5, 1e-12);
  // Tension only: fast shortening cannot push.
  const LigamentTension pushing = calcLigamentTension(p, L0 + 1e-4, -10.0);
  EXPECT_EQ(pushing.tension_n, 0.0);
  EXPECT_TRUE(pushing.clamped);
  EXPECT_EQ(pushing.dTension_dSpeed, 0.0);
  // Sharp law without a window.
  LigamentTensionParameters sharp = p;
  sharp.blend_fraction = 0;
  EXPECT_EQ(calcLigamentTension(sharp, L0 - 1e-9, 0.1).tension_n, 0.0);
  EXPECT_NEAR(calcLigamentTension(sharp, L0 + 1e-4, 0.1).tension_n, k * 1e-4 + 5.0, 1e-9);
}

TEST(LigamentTension, IsC1AcrossTheToeWindow) {
  const LigamentTensionParameters p = lineage();
  const double L0 = p.rest_length_m, w = 0.01 * L0;
  for (const double edge : {L0 - 0.5 * w, L0 + 0.5 * w}) {
    const double eps = 1e-12;
    const LigamentTension below = calcLigamentTension(p, edge - eps, 0.01);
    const LigamentTension above = calcLigamentTension(p, edge + eps, 0.01);
    EXPECT_NEAR(below.tension_n, above.tension_n, 1e-6);
    EXPECT_NEAR(below.dTension_dLength, above.dTension_dLength, 1e-3 * p.stiffness_N_per_m);
    EXPECT_NEAR(below.dTension_dSpeed, above.dTension_dSpeed, 1e-6);
  }
}

TEST(LigamentTension, DerivativesMatchFiniteDifferences) {
  const LigamentTensionParameters p = lineage();
  const double L0 = p.rest_length_m, w = 0.01 * L0;
  const int before = test::derivativeChecksRun();
  for (const double length : {L0 - 0.3 * w, L0 + 0.2 * w, L0 + 0.45 * w, L0 + 2e-3}) {
    for (const double speed : {0.0, 0.03, -0.01}) {
      const LigamentTension t = calcLigamentTension(p, length, speed);
      ASSERT_FALSE(t.clamped);
      Eigen::VectorXd q(2);
      q << length, speed;
      // Lengths are < 1 m, so the helper's step is 1e-8 m: ~1e-4 of the ~90 µm toe window.
      const auto f = [&](const Eigen::VectorXd& z) { return calcLigamentTension(p, z[0], z[1]).tension_n; };
      const Eigen::VectorXd grad = test::calcNumericalGradient(f, q, 1e-8);
      EXPECT_NEAR(grad[0], t.dTension_dLength, 1e-6 * p.stiffness_N_per_m) << length << " " << speed;
      EXPECT_NEAR(grad[1], t.dTension_dSpeed, 1e-6) << length << " " << speed;
      const auto fe = [&](const Eigen::VectorXd& z) { return calcLigamentTension(p, z[0], 0).elastic_n; };
      EXPECT_NEAR(test::calcNumericalGradient(fe, q, 1e-8)[0], t.dElastic_dLength, 1e-6 * p.stiffness_N_per_m);
    }
  }
  EXPECT_EQ(test::derivativeChecksRun() - before, 24);
}

TEST(LigamentTension, RejectsBadParameters) {
  LigamentTensionParameters p = lineage();
  p.rest_length_m = 0;
  EXPECT_THROW(validateLigamentTensionParameters(p, "lig"), InputError);
  p = lineage();
  p.stiffness_N_per_m = std::nan("");
  EXPECT_THROW(validateLigamentTensionParameters(p, "lig"), InputError);
  p = lineage();
  p.damping_Ns_per_m = -1;
  EXPECT_THROW(validateLigamentTensionParameters(p, "lig"), InputError);
  p = lineage();
  p.blend_fraction = 1;
  EXPECT_THROW(validateLigamentTensionParameters(p, "lig"), InputError);
  EXPECT_NO_THROW(validateLigamentTensionParameters(lineage(), "lig"));
}

}  // namespace
}  // namespace jawsim::fem
