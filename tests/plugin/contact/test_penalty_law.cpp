// PenaltyLaw (Hunt–Crossley): values, clamping, energy, analytic derivatives vs central
// differences.
#include "jawsim/plugin/contact/penalty_law.h"

#include <cmath>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "support/finite_difference.h"

namespace jawsim::plugin::contact {
namespace {

model::PenaltyLaw makeParameters(double k, double e, double c) {
  model::PenaltyLaw p;
  p.stiffness = k;
  p.exponent = e;
  p.dissipation_s_per_m = c;
  return p;
}

TEST(PenaltyLaw, HuntCrossleyValuesAndClamping) {
  const PenaltyLaw law(makeParameters(1e6, 1.5, 0.4));
  EXPECT_EQ(law.calcForce(-1e-4, 0), 0.0);
  EXPECT_EQ(law.calcForce(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(law.calcForce(1e-4, 0.2), 1e6 * std::pow(1e-4, 1.5) * (1 + 1.5 * 0.4 * 0.2));
  // Separating faster than 1/(1.5 c): the force would pull, so it is 0.
  EXPECT_EQ(law.calcForce(1e-4, -2.0), 0.0);
  const PenaltyForce clamped = law.calcForceAndDerivatives(1e-4, -2.0);
  EXPECT_EQ(clamped.dForce_dPenetration_N_per_m, 0.0);
  EXPECT_EQ(clamped.dForce_dRate_Ns_per_m, 0.0);
  EXPECT_DOUBLE_EQ(law.calcPotentialEnergy(1e-4), 1e6 * std::pow(1e-4, 2.5) / 2.5);
  EXPECT_EQ(law.calcPotentialEnergy(-1e-4), 0.0);
}

TEST(PenaltyLaw, DerivativesMatchCentralDifferences) {
  const int checks_before = test::derivativeChecksRun();
  for (const double exponent : {1.0, 1.5, 2.2}) {
    const PenaltyLaw law(makeParameters(2e5, exponent, 0.7));
    for (const double depth : {2e-5, 3e-4}) {
      for (const double rate : {-0.3, 0.0, 0.5}) {
        Eigen::VectorXd x(2);
        x << depth, rate;
        const auto force = [&](const Eigen::VectorXd& y) { return law.calcForce(y[0], y[1]); };
        // Steps relative to the depth (the helper's step is absolute below 1).
        Eigen::VectorXd scaled = x;
        scaled[0] = 1.0;
        const auto scaled_force = [&](const Eigen::VectorXd& y) {
          return force(Eigen::Vector2d(y[0] * depth, y[1]));
        };
        Eigen::VectorXd numeric = test::calcNumericalGradient(scaled_force, scaled, 1e-6);
        numeric[0] /= depth;
        const PenaltyForce analytic = law.calcForceAndDerivatives(depth, rate);
        const Eigen::Vector2d exact(analytic.dForce_dPenetration_N_per_m, analytic.dForce_dRate_Ns_per_m);
        EXPECT_LT(std::abs(exact[0] - numeric[0]), 1e-7 * std::abs(exact[0])) << exponent << " " << depth;
        EXPECT_LT(std::abs(exact[1] - numeric[1]), 1e-7 * std::abs(exact[1]) + 1e-12) << exponent;
        // The elastic force is the derivative of the energy.
        const auto energy = [&](const Eigen::VectorXd& y) { return law.calcPotentialEnergy(y[0] * depth); };
        const double dV = test::calcNumericalGradient(energy, scaled, 1e-6)[0] / depth;
        EXPECT_NEAR(dV, law.calcForce(depth, 0), 1e-7 * law.calcForce(depth, 0));
      }
    }
  }
  EXPECT_EQ(test::derivativeChecksRun() - checks_before, 36);
}

TEST(PenaltyLaw, RefusesBadParameters) {
  EXPECT_THROW(PenaltyLaw(makeParameters(-1, 1, 0)), fem::InputError);
  EXPECT_THROW(PenaltyLaw(makeParameters(1, 0.5, 0)), fem::InputError);
  EXPECT_THROW(PenaltyLaw(makeParameters(1, 1, -0.1)), fem::InputError);
  EXPECT_THROW(PenaltyLaw(makeParameters(INFINITY, 1, 0)), fem::InputError);
}

}  // namespace
}  // namespace jawsim::plugin::contact
