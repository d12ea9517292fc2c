// Maximum opening in rigid-TMJ mode on the anatomical model (issue 3): the inter-incisal gap
// exceeds 20 mm (the paper's model reaches 30 mm; in vivo 44–51 mm) and both condyles
// translate anteriorly (−y in the lineage frame) over the eminence. Also: the outputs are
// complete Storage tables that read back to the recorded values.

#include <gtest/gtest.h>

#include "jawsim/plugin/output/sto_reader.h"
#include "scenario_test_support.h"

namespace {

using scenario_test::number;

TEST(OpenRigid, OpensMoreThan20mmWithTheCondylesGlidingForward) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  const auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("open"));
  const jawsim::plugin::run::RunResult result = scenario_test::runStarter(scenario, "open");
  ASSERT_TRUE(result.completed) << result.summary.dump();
  EXPECT_LT(number(result.summary, "step_cuts"), 20) << "the implicit steps should converge";
  const double gap = number(result.summary, "max_interincisal_gap_m");
  EXPECT_GT(gap, 0.020);
  EXPECT_LT(gap, 0.060) << "beyond any physiological opening";
  const auto* displacement = result.summary.find("final_condyle_displacement_m");
  ASSERT_NE(displacement, nullptr);
  for (const char* side : {"left", "right"}) {
    const double dy = displacement->find(side)->items()[1].asNumber();
    EXPECT_LT(dy, -0.002) << side << " condyle did not translate anteriorly";
  }
  const auto* tmj = result.summary.find("max_tmj_reaction_n");
  ASSERT_NE(tmj, nullptr);
  EXPECT_GT(tmj->find("left")->asNumber(), 0) << "no left TMJ contact force at all";
  EXPECT_GT(tmj->find("right")->asNumber(), 0) << "no right TMJ contact force at all";
}

TEST(OpenRigid, WritesStorageTablesThatReadBack) {
  SKIP_WITHOUT_CONVERTED_MODEL();
  auto scenario = jawsim::plugin::scenario::readScenario(scenario_test::scenarioFile("open"));
  scenario.duration_s = 0.05;
  const jawsim::plugin::run::RunResult result = scenario_test::runStarter(scenario, "open-short");
  ASSERT_TRUE(result.completed);
  const auto dir = std::filesystem::path(JAWSIM_BINARY_DIR) / "test-output/scenarios/open-short";
  for (const char* table : {"states", "muscles", "ligaments", "contact"}) {
    const auto sto = jawsim::plugin::output::readStoFile(dir / (std::string(table) + ".sto"));
    EXPECT_EQ(sto.numRows(), 11) << table;  // 0 to 50 ms at 200 Hz
    EXPECT_NEAR(sto.times_s.back(), 0.05, 1e-12) << table;
  }
  const auto states = jawsim::plugin::output::readStoFile(dir / "states.sto");
  const int gap = states.findColumn("interincisal_gap_m");
  ASSERT_GE(gap, 0);
  double max_gap = 0;
  for (const auto& row : states.rows) max_gap = std::max(max_gap, row[gap]);
  // The summary's extreme is the table's, to the last bit (shortest round-trip numbers).
  EXPECT_EQ(max_gap, number(result.summary, "max_interincisal_gap_m"));
  const auto muscles = jawsim::plugin::output::readStoFile(dir / "muscles.sto");
  EXPECT_EQ(muscles.column_labels.size(), 24u * 5u);
  EXPECT_GE(muscles.findColumn("lip_force_N"), 0);
}

}  // namespace
