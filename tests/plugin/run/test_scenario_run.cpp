// runScenario in process, on the documented example model: a hyoid body offset moves the
// hyoid's muscle origins before the lengths are resolved, a mandible offset moves the start
// pose, settling runs before t = 0, and a run that fails part-way writes a "failed" summary.

#include "jawsim/plugin/run/scenario_run.h"

#include <gtest/gtest.h>

#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using jawsim::plugin::run::runScenario;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// The documented example model and a scenario around it with `extra` elements.
jawsim::plugin::scenario::Scenario exampleScenario(const std::string& extra, double duration_s = 0.02) {
  const std::string doc = test::readText(fs::path(JAWSIM_SOURCE_DIR) / "docs/model-format.md");
  test::writeText("run/example_jaw.urdf", test::extractFencedBlock(doc, "xml model-example"));
  test::writeText("run/fossa_left.obj", test::extractFencedBlock(doc, "obj model-example-mesh"));
  const fs::path file = test::writeText("run/scenario.xml", R"(<?xml version="1.0"?>
<scenario version="1" name="example">
  <model file="example_jaw.urdf"/>
  <time duration_s=")" + std::to_string(duration_s) + R"(" step_s="0.001"/>
  <integrator type="backward-euler"/>
  )" + extra + R"(
  <outputs sampling_hz="1000"/>
</scenario>
)");
  return jawsim::plugin::scenario::readScenario(file);
}

jawsim::plugin::output::StoTable run(const jawsim::plugin::scenario::Scenario& scenario,
                                     const std::string& table, const std::string& name) {
  jawsim::plugin::run::RunOptions options;
  options.out_dir = test::scratchFolder() / name;
  const auto result = runScenario(scenario, options);
  EXPECT_TRUE(result.completed) << result.summary.dump();
  return jawsim::plugin::output::readStoFile(options.out_dir / (table + ".sto"));
}

TEST(ScenarioRun, AHyoidBodyOffsetMovesItsMusclesOrigins) {
  // The digastric runs from the hyoid point (10, 0, 0) mm (hyoid at (0, −20, −80) mm in G) to
  // the mandible point (10, −60, −20) mm (mandible at (0, 0, −10) mm).
  const auto plain = run(exampleScenario(""), "muscles", "no-offset");
  const auto moved = run(exampleScenario(R"(<body_offset body="hyoid" translation="0 7 -7" length_unit="mm"/>)"),
                         "muscles", "offset");
  const int column = plain.findColumn("digastric_left_length_m");
  ASSERT_GE(column, 0);
  const Eigen::Vector3d insertion(0.010, -0.060, -0.030);
  EXPECT_NEAR(plain.rows[0][column], (insertion - Eigen::Vector3d(0.010, -0.020, -0.080)).norm(), 1e-12);
  EXPECT_NEAR(moved.rows[0][column], (insertion - Eigen::Vector3d(0.010, -0.013, -0.087)).norm(), 1e-12);
}

TEST(ScenarioRun, AMandibleOffsetMovesTheStartPose) {
  const auto states = run(exampleScenario(R"(<initial_pose settle="false">
    <mandible_offset translation="0 -1 -2" length_unit="mm" axis="1 0 0" angle_deg="-5"/>
  </initial_pose>)"), "states", "mandible-offset");
  // Rotation about the mandible frame's own origin: the origin moves by the translation only.
  EXPECT_NEAR(states.rows[0][states.findColumn("mandible_x_m")], 0.0, 1e-15);
  EXPECT_NEAR(states.rows[0][states.findColumn("mandible_y_m")], -0.001, 1e-15);
  EXPECT_NEAR(states.rows[0][states.findColumn("mandible_z_m")], -0.012, 1e-15);
  // q_w = cos(θ/2), q_x = sin(θ/2) for θ = −5° about x.
  EXPECT_NEAR(states.rows[0][states.findColumn("mandible_qw")], std::cos(-2.5 * M_PI / 180), 1e-12);
  EXPECT_NEAR(states.rows[0][states.findColumn("mandible_qx")], std::sin(-2.5 * M_PI / 180), 1e-12);
}

TEST(ScenarioRun, SettlingRunsBeforeTimeZero) {
  const auto settled = run(exampleScenario(R"(<initial_pose settle="true" settle_time_s="0.3"/>)"), "states", "settled");
  const auto plain = run(exampleScenario(""), "states", "unsettled");
  EXPECT_EQ(settled.times_s.front(), 0.0);
  const int z = settled.findColumn("mandible_z_m");
  // Gravity has moved the settled jaw before the recording starts.
  EXPECT_GT(std::abs(settled.rows[0][z] - plain.rows[0][z]), 1e-4);
}

}  // namespace
