// Postural rest and protrusion in rigid-TMJ mode on the anatomical model (issue 3's starter
// scenarios): at rest the jaw hangs on its passive muscles to a small, steady inter-incisal gap
// (the paper reports 5 mm); in protrusion the lateral pterygoids bring the incisor forward.

#include <gtest/gtest.h>

#include "jawsim/plugin/output/sto_reader.h"
#include "scenario_test_support.h"

namespace {

using scenario_test::number;

TEST(RestRigid, HangsToASmallSteadyGap) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  const auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("rest"));
  const auto result = scenario_test::runStarter(scenario, "rest");
  ASSERT_TRUE(result.completed) << result.summary.dump();
  const double gap = number(result.summary, "final_interincisal_gap_m");
  EXPECT_GT(gap, 0.5e-3) << "the teeth should part at rest";
  EXPECT_LT(gap, 15e-3) << "rest is a small opening, not a gape";
  // Steady: over the last 0.2 s (of 2 s) the gap changes by less than 2 % of itself.
  const auto states = jawsim::plugin::output::readStoFile(
      std::filesystem::path(JAWSIM_BINARY_DIR) / "test-output/scenarios/rest/states.sto");
  const int column = states.findColumn("interincisal_gap_m");
  const double at_1_8 = states.rows[states.numRows() - 21][column];
  EXPECT_NEAR(gap, at_1_8, 0.02 * gap);
}

TEST(ProtrusionRigid, BringsTheIncisorForward) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  const auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("protrude"));
  const auto result = scenario_test::runStarter(scenario, "protrude");
  ASSERT_TRUE(result.completed) << result.summary.dump();
  // The implicit steps converge: hardly any step is cut (a stalled Newton once cut 1372).
  EXPECT_LT(number(result.summary, "step_cuts"), 20);
  const auto states = jawsim::plugin::output::readStoFile(
      std::filesystem::path(JAWSIM_BINARY_DIR) / "test-output/scenarios/protrude/states.sto");
  const int y = states.findColumn("incisor_y_m");
  ASSERT_GE(y, 0);
  const double forward_m = states.rows.front()[y] - states.rows.back()[y];  // anterior is −y
  EXPECT_GT(forward_m, 2e-3);
  EXPECT_LT(forward_m, 15e-3);
  const auto* displacement = result.summary.find("final_condyle_displacement_m");
  ASSERT_NE(displacement, nullptr);
  for (const char* side : {"left", "right"}) {
    EXPECT_LT(displacement->find(side)->items()[1].asNumber(), -1e-3) << side;
  }
}

}  // namespace
