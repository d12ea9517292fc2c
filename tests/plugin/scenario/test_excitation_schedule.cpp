// Knot curves (linear and smooth step, against hand-computed values) and the excitation
// schedule (targets resolved to muscles, contributions summed, then clamped to [0, 1]).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/scenario/excitation_schedule.h"
#include "jawsim/plugin/scenario/knot_curve.h"

namespace sc = jawsim::plugin::scenario;
using jawsim::fem::InputError;

namespace {

sc::ExcitationSpec makeSpec(const std::string& target, sc::Interpolation interpolation,
                            std::vector<sc::Knot> knots) {
  sc::ExcitationSpec spec;
  spec.target = target;
  spec.interpolation = interpolation;
  spec.knots = std::move(knots);
  spec.source = "unit.xml:7 <excitation>";
  return spec;
}

/// Muscles 0..3; "openers" = {0, 1}; "rad" = {0}; "twice" lists muscle 2 twice.
sc::TargetResolver makeResolver() {
  return [](const std::string& name) -> std::vector<int> {
    static const std::map<std::string, std::vector<int>> groups = {
        {"openers", {0, 1}}, {"rad", {0}}, {"lad", {1}}, {"twice", {2, 2}}, {"closer", {3}}};
    const auto found = groups.find(name);
    if (found == groups.end()) throw std::out_of_range("no muscle or group '" + name + "'");
    return found->second;
  };
}

}  // namespace

TEST(KnotCurve, LinearValuesBetweenAndOutsideKnots) {
  const sc::KnotCurve curve(
      makeSpec("m", sc::Interpolation::kLinear, {{0.0, 0.0}, {1.0, 1.0}, {3.0, 0.0}}));
  EXPECT_DOUBLE_EQ(curve.calcValue(0.25), 0.25);
  EXPECT_DOUBLE_EQ(curve.calcValue(1.0), 1.0);
  EXPECT_DOUBLE_EQ(curve.calcValue(2.0), 0.5);   // halfway down from 1 to 0 over [1, 3]
  EXPECT_DOUBLE_EQ(curve.calcValue(2.5), 0.25);
  EXPECT_DOUBLE_EQ(curve.calcValue(-1.0), 0.0);  // constant before the first knot
  EXPECT_DOUBLE_EQ(curve.calcValue(5.0), 0.0);   // constant after the last knot
}

TEST(KnotCurve, SmoothStepMatchesHandComputedValues) {
  // (0, 0) → (0.5, 1): u = 3s² − 2s³ with s = t/0.5.
  const sc::KnotCurve curve(
      makeSpec("m", sc::Interpolation::kSmoothStep, {{0.0, 0.0}, {0.5, 1.0}}));
  EXPECT_DOUBLE_EQ(curve.calcValue(0.125), 0.15625);  // s = 1/4: 3/16 − 2/64
  EXPECT_DOUBLE_EQ(curve.calcValue(0.25), 0.5);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.375), 0.84375);  // s = 3/4: 27/16 − 54/64
  EXPECT_DOUBLE_EQ(curve.calcValue(0.5), 1.0);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.7), 1.0);

  // A descending segment (0.2, 0.8) → (0.6, 0.4) at s = 1/4: 0.8 − 0.4·0.15625.
  const sc::KnotCurve down(
      makeSpec("m", sc::Interpolation::kSmoothStep, {{0.2, 0.8}, {0.6, 0.4}}));
  EXPECT_DOUBLE_EQ(down.calcValue(0.3), 0.8 - 0.4 * 0.15625);

  // Zero slope at the knots: the value moves by O(δ²) next to them, whereas linear moves by δ.
  const double delta = 1e-4;
  EXPECT_LT(curve.calcValue(delta) - curve.calcValue(0.0), 4 * delta * delta / 0.25);
  EXPECT_LT(curve.calcValue(0.5) - curve.calcValue(0.5 - delta), 4 * delta * delta / 0.25);
}

TEST(KnotCurve, SmoothStepWeightIsClampedCubic) {
  EXPECT_DOUBLE_EQ(sc::calcSmoothStepWeight(-0.5), 0.0);
  EXPECT_DOUBLE_EQ(sc::calcSmoothStepWeight(0.5), 0.5);
  EXPECT_DOUBLE_EQ(sc::calcSmoothStepWeight(0.1), 3 * 0.01 - 2 * 0.001);
  EXPECT_DOUBLE_EQ(sc::calcSmoothStepWeight(1.5), 1.0);
}

TEST(KnotCurve, SingleKnotIsConstant) {
  const sc::KnotCurve curve(makeSpec("m", sc::Interpolation::kSmoothStep, {{0.3, 0.4}}));
  EXPECT_DOUBLE_EQ(curve.calcValue(-2.0), 0.4);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.3), 0.4);
  EXPECT_DOUBLE_EQ(curve.calcValue(7.0), 0.4);
  EXPECT_EQ(curve.getBreakTimes(), std::vector<double>({0.3}));
}

TEST(KnotCurve, HoldFreezesTheValueAndIsABreak) {
  sc::ExcitationSpec spec = makeSpec("m", sc::Interpolation::kLinear, {{0.0, 0.0}, {1.0, 1.0}});
  spec.hold_from_s = 0.5;
  const sc::KnotCurve curve(spec);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.25), 0.25);
  EXPECT_DOUBLE_EQ(curve.calcValue(0.75), 0.5);
  EXPECT_DOUBLE_EQ(curve.calcValue(2.0), 0.5);
  EXPECT_EQ(curve.getBreakTimes(), std::vector<double>({0.0, 0.5}));

  spec.hold_from_s = 1.0;  // on the last knot: no extra break
  EXPECT_EQ(sc::KnotCurve(spec).getBreakTimes(), std::vector<double>({0.0, 1.0}));
}

TEST(KnotCurve, RejectsBadKnotsFromCode) {
  EXPECT_THROW(sc::KnotCurve(makeSpec("m", sc::Interpolation::kLinear, {})),
               std::invalid_argument);
  EXPECT_THROW(sc::KnotCurve(makeSpec("m", sc::Interpolation::kLinear, {{1, 0}, {1, 1}})),
               std::invalid_argument);
  EXPECT_THROW(sc::KnotCurve(makeSpec("m", sc::Interpolation::kLinear,
                                      {{0, std::numeric_limits<double>::quiet_NaN()}})),
               std::invalid_argument);
}

TEST(ExcitationSchedule, GroupContributionsAddAndAreClamped) {
  const std::vector<sc::ExcitationSpec> specs = {
      makeSpec("openers", sc::Interpolation::kLinear, {{0.0, 0.6}}),
      makeSpec("rad", sc::Interpolation::kLinear, {{0.0, 0.7}}),
      makeSpec("twice", sc::Interpolation::kLinear, {{0.0, 0.3}}),
  };
  const sc::ExcitationSchedule schedule(specs, 4, makeResolver());
  std::vector<double> u;
  schedule.calcExcitations(0.5, &u);
  ASSERT_EQ(u.size(), 4u);
  EXPECT_DOUBLE_EQ(u[0], 1.0);  // 0.6 + 0.7 = 1.3, clamped
  EXPECT_DOUBLE_EQ(u[1], 0.6);  // openers only
  EXPECT_DOUBLE_EQ(u[2], 0.3);  // listed twice in its group, counted once
  EXPECT_DOUBLE_EQ(u[3], 0.0);  // driven by nothing
}

TEST(ExcitationSchedule, TimeVaryingSumsBelowOneAreExact) {
  const std::vector<sc::ExcitationSpec> specs = {
      makeSpec("openers", sc::Interpolation::kLinear, {{0.0, 0.0}, {1.0, 0.4}}),
      makeSpec("rad", sc::Interpolation::kSmoothStep, {{0.0, 0.0}, {0.5, 0.5}}),
      makeSpec("closer", sc::Interpolation::kLinear, {{0.2, 0.1}, {0.4, 0.3}}),
  };
  const sc::ExcitationSchedule schedule(specs, 4, makeResolver());
  std::vector<double> u;
  schedule.calcExcitations(0.125, &u);
  EXPECT_DOUBLE_EQ(u[0], 0.05 + 0.5 * 0.15625);
  EXPECT_DOUBLE_EQ(u[1], 0.05);
  EXPECT_DOUBLE_EQ(u[2], 0.0);
  EXPECT_DOUBLE_EQ(u[3], 0.1);
  schedule.calcExcitations(0.3, &u);
  EXPECT_NEAR(u[3], 0.2, 1e-15);
  EXPECT_EQ(schedule.getBreakTimes(), std::vector<double>({0.0, 0.2, 0.4, 0.5, 1.0}));
}

TEST(ExcitationSchedule, EvaluationReusesTheOutputVector) {
  const sc::ExcitationSchedule schedule(
      {makeSpec("openers", sc::Interpolation::kLinear, {{0.0, 0.0}, {1.0, 1.0}})}, 4,
      makeResolver());
  std::vector<double> u(4, 0.9);
  const double* data = u.data();
  for (double t = 0; t <= 1.0; t += 0.125) {
    schedule.calcExcitations(t, &u);
    EXPECT_EQ(u.data(), data);
    EXPECT_DOUBLE_EQ(u[1], t);
    EXPECT_DOUBLE_EQ(u[2], 0.0);  // stale values are cleared
  }
  EXPECT_EQ(schedule.getNumMuscles(), 4);
}

TEST(ExcitationSchedule, NoCurvesGiveZeroExcitation) {
  const sc::ExcitationSchedule schedule({}, 3, makeResolver());
  std::vector<double> u;
  schedule.calcExcitations(0.1, &u);
  EXPECT_EQ(u, std::vector<double>(3, 0.0));
  EXPECT_TRUE(schedule.getBreakTimes().empty());
}

TEST(ExcitationSchedule, UnknownTargetNamesTheSourceLine) {
  try {
    sc::ExcitationSchedule schedule({makeSpec("jaw_closers", sc::Interpolation::kLinear, {{0, 1}})},
                                    4, makeResolver());
    FAIL() << "no InputError for an unknown target";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("unit.xml:7 <excitation>"), std::string::npos) << message;
    EXPECT_NE(message.find("'jaw_closers'"), std::string::npos) << message;
    EXPECT_FALSE(error.fix().empty());
  }
}

TEST(ExcitationSchedule, ResolverIndexOutOfRangeIsABug) {
  const sc::TargetResolver bad = [](const std::string&) { return std::vector<int>{4}; };
  EXPECT_THROW(sc::ExcitationSchedule({makeSpec("m", sc::Interpolation::kLinear, {{0, 1}})}, 4,
                                      bad),
               std::logic_error);
}
