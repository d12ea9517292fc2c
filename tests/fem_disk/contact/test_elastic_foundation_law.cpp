// The EF pressure law (Bei & Fregly 2004) with its C¹ clamp, compliance and parameter checks.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/core/error.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

ElasticFoundationParameters tmjParameters() {
  ElasticFoundationParameters p;  // Sagl et al. 2019: E = 2.7 MPa, ν = 0.49, h = 0.4 mm
  return p;
}

TEST(ElasticFoundationLaw, FoundationModulusIsTheConstrainedModulus) {
  // K = (1−ν)E/((1+ν)(1−2ν)); for ν = 0.49 and E = 2.7 MPa: 46.208 MPa (ArtiSynth: 46208.0537 kPa).
  EXPECT_NEAR(calcFoundationModulus(2.7e6, 0.49), 46208053.7, 1.0);
  EXPECT_NEAR(calcFoundationModulus(10.0, 0.4), 0.6 * 10 / (1.4 * 0.2), 1e-12);
  EXPECT_NEAR(calcFoundationModulus(10.0, 0.0), 10.0, 1e-14);  // ν = 0: K = E
  const ElasticFoundationLaw law(tmjParameters());
  EXPECT_DOUBLE_EQ(law.getFoundationModulus(), calcFoundationModulus(2.7e6, 0.49));
}

TEST(ElasticFoundationLaw, PressureIsTheLogLawBelowTheClampAndZeroOutside) {
  const ElasticFoundationLaw law(tmjParameters());
  const double K = law.getFoundationModulus(), h = 0.4e-3;
  EXPECT_EQ(law.calcPressure(-1e-4), 0.0);
  EXPECT_EQ(law.calcPressure(0.0), 0.0);
  EXPECT_EQ(law.calcPressureSlope(-1e-4), 0.0);
  for (double t : {1e-6, 0.1, 0.5, 0.9, 0.98, 0.99}) {
    EXPECT_NEAR(law.calcPressure(t * h), -K * std::log(1 - t), 1e-9 * K * (1 - std::log(1 - t))) << t;
    EXPECT_NEAR(law.calcPressureSlope(t * h), K / (h - t * h), 1e-9 * K / (h - t * h)) << t;
  }
  // Small penetrations: linear spring K/h per unit area.
  EXPECT_NEAR(law.calcPressure(1e-9) / 1e-9, K / h, 1e-5 * K / h);
}

TEST(ElasticFoundationLaw, SlopeMatchesFiniteDifferencesAndEnergyDerivativeIsPressure) {
  const ElasticFoundationLaw law(tmjParameters());
  const double h = law.getThickness();
  const int before = test::derivativeChecksRun();
  for (double t : {0.01, 0.2, 0.5, 0.8, 0.95, 0.985, 1.0, 1.5}) {  // both branches of the clamp
    const Eigen::VectorXd d = Eigen::VectorXd::Constant(1, t * h);
    const Eigen::VectorXd slope = test::calcNumericalGradient(
        [&](const Eigen::VectorXd& s) { return law.calcPressure(s[0]); }, d, 1e-10);
    EXPECT_NEAR(slope[0], law.calcPressureSlope(t * h), 1e-5 * law.calcPressureSlope(t * h)) << t;
    const Eigen::VectorXd pressure = test::calcNumericalGradient(
        [&](const Eigen::VectorXd& s) { return law.calcEnergyDensity(s[0]); }, d, 1e-10);
    EXPECT_NEAR(pressure[0], law.calcPressure(t * h), 1e-5 * law.calcPressure(t * h)) << t;
  }
  EXPECT_EQ(test::derivativeChecksRun() - before, 16);
}

TEST(ElasticFoundationLaw, ClampContinuesTheLawLinearlyWithC1Continuity) {
  ElasticFoundationParameters parameters = tmjParameters();
  parameters.clamp_epsilon = 0.02;
  const ElasticFoundationLaw law(parameters);
  const double K = law.getFoundationModulus(), h = parameters.thickness_m;
  const double dc = law.getClampPenetration();
  EXPECT_DOUBLE_EQ(dc, 0.98 * h);
  const double below = law.calcPressure(dc * (1 - 1e-12)), above = law.calcPressure(dc * (1 + 1e-12));
  EXPECT_NEAR(below, above, 1e-9 * below);
  EXPECT_NEAR(law.calcPressureSlope(dc * (1 - 1e-12)), law.calcPressureSlope(dc * (1 + 1e-12)), 1e-6 * K / h / 0.02);
  // Beyond the clamp: finite and linear, also at and past d = h.
  EXPECT_NEAR(law.calcPressure(h), -K * std::log(0.02) + K / (0.02 * h) * (0.02 * h), 1e-6 * K);
  EXPECT_TRUE(std::isfinite(law.calcPressure(3 * h)));
  EXPECT_DOUBLE_EQ(law.calcPressureSlope(2 * h), K / (0.02 * h));
  EXPECT_TRUE(law.calcResponse(1.1 * h, 1e-7).clamped);
  EXPECT_FALSE(law.calcResponse(0.5 * h, 1e-7).clamped);
}

TEST(ElasticFoundationLaw, ResponseGivesForceStiffnessAndServinCompliance) {
  const ElasticFoundationLaw law(tmjParameters());
  const double d = 0.1e-3, A = 2e-7;
  const ElasticFoundationResponse r = law.calcResponse(d, A);
  EXPECT_DOUBLE_EQ(r.force_n, A * law.calcPressure(d));
  EXPECT_DOUBLE_EQ(r.stiffness_n_per_m, A * law.calcPressureSlope(d));
  EXPECT_DOUBLE_EQ(r.compliance_m_per_n, 1.0 / (A * law.calcPressureSlope(d)));
  // ArtiSynth's fres[1] = −(h + dist)/(K A) with dist = −d: the same compliance.
  EXPECT_NEAR(r.compliance_m_per_n, (0.4e-3 - d) / (law.getFoundationModulus() * A), 1e-12 * r.compliance_m_per_n);
  const ElasticFoundationResponse none = law.calcResponse(-1e-5, A);
  EXPECT_EQ(none.force_n, 0.0);
  EXPECT_TRUE(std::isinf(none.compliance_m_per_n));
  EXPECT_DOUBLE_EQ(law.getDamping(), 175.0);  // N·s/m per contact node (= the lineage's 175 kg/s)
}

TEST(ElasticFoundationLaw, RejectsInvalidParameters) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto with = [](auto change) {
    ElasticFoundationParameters p;
    change(p);
    return p;
  };
  const ElasticFoundationParameters bad[] = {
      with([](auto& p) { p.youngs_modulus_pa = 0; }),    with([&](auto& p) { p.youngs_modulus_pa = nan; }),
      with([&](auto& p) { p.youngs_modulus_pa = inf; }), with([](auto& p) { p.poissons_ratio = 0.5; }),
      with([](auto& p) { p.poissons_ratio = -1; }),       with([&](auto& p) { p.poissons_ratio = nan; }),
      with([](auto& p) { p.thickness_m = 0; }),           with([&](auto& p) { p.thickness_m = -1e-3; }),
      with([&](auto& p) { p.thickness_m = nan; }),        with([](auto& p) { p.damping_n_s_per_m = -1; }),
      with([&](auto& p) { p.damping_n_s_per_m = inf; }),  with([](auto& p) { p.clamp_epsilon = 0; }),
      with([](auto& p) { p.clamp_epsilon = 1; }),         with([&](auto& p) { p.clamp_epsilon = nan; }),
  };
  for (const auto& p : bad) {
    EXPECT_THROW(ElasticFoundationLaw(p, "layer 'x'"), InputError);
  }
  try {
    ElasticFoundationLaw(with([&](auto& p) { p.thickness_m = nan; }), "layer 'condyle'");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("layer 'condyle': thickness"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calcFoundationModulus(nan, 0.3), InputError);
  EXPECT_THROW(calcFoundationModulus(1.0, 0.5), InputError);
}

}  // namespace
}  // namespace jawsim::fem
