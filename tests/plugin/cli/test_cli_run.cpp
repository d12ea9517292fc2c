// `jawsim run` end to end through the executable, on the example model of
// docs/model-format.md (so it needs no shared data): exit codes, the files written, the
// summary's keys, and errors for a bad scenario.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/sto_reader.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// Writes the documented example model and a short opening scenario for it.
fs::path writeExample(const std::string& integrator) {
  const std::string doc = test::readText(fs::path(JAWSIM_SOURCE_DIR) / "docs/model-format.md");
  test::writeText("example/example_jaw.urdf", test::extractFencedBlock(doc, "xml model-example"));
  test::writeText("example/fossa_left.obj", test::extractFencedBlock(doc, "obj model-example-mesh"));
  return test::writeText("example/open_" + integrator + ".xml", R"(<?xml version="1.0"?>
<scenario version="1" name="example_open">
  <model file="example_jaw.urdf"/>
  <time duration_s="0.1" step_s="0.001"/>
  <integrator type=")" + integrator + R"("/>
  <excitations>
    <excitation target="digastric_left" interpolation="smooth-step">0 0; 0.05 1</excitation>
    <excitation target="closers">0 0.01</excitation>
  </excitations>
  <outputs sampling_hz="100"/>
</scenario>
)");
}

TEST(CliRun, RunsTheDocumentedExampleAndWritesEveryTable) {
  for (const std::string integrator : {"backward-euler", "rk-merson"}) {
    const fs::path scenario = writeExample(integrator);
    const fs::path out = test::scratchFolder() / ("run_" + integrator);
    const test::JawsimCommand result = test::runJawsimCommand("run " + scenario.string() + " --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output();
    EXPECT_NE(result.output().find("\"status\": \"completed\""), std::string::npos) << result.output();
    EXPECT_NE(result.output().find("progress 100%"), std::string::npos) << "no progress lines:\n" << result.output();
    for (const char* table : {"states", "muscles", "ligaments", "contact"}) {
      const auto sto = jawsim::plugin::output::readStoFile(out / (std::string(table) + ".sto"));
      EXPECT_EQ(sto.numRows(), 11) << table;
    }
    const std::string summary = test::readText(out / "summary.json");
    for (const char* key : {"\"simulated_time_s\": 0.1", "\"wall_time_s\"", "\"steps\"", "\"max_interincisal_gap_m\"",
                            "\"final_interincisal_gap_m\"", "\"max_bite_force_n\"", "\"max_tmj_reaction_n\"",
                            "\"left\"", "\"right\"", "\"model\": \"example_jaw\"", "\"scenario\": \"example_open\""}) {
      EXPECT_NE(summary.find(key), std::string::npos) << key << " missing in\n" << summary;
    }
    // The opener opens the jaw: the incisors part.
    const auto states = jawsim::plugin::output::readStoFile(out / "states.sto");
    const int gap = states.findColumn("interincisal_gap_m");
    ASSERT_GE(gap, 0);
    EXPECT_GT(states.rows.back()[gap], states.rows.front()[gap] + 1e-4) << integrator;
  }
}

TEST(CliRun, ABadScenarioIsAnInputErrorThatNamesTheLineAndWritesNothing) {
  const fs::path good = writeExample("backward-euler");
  std::string text = test::readText(good);
  text = test::replaced(text, "target=\"closers\"", "target=\"chewers\"");
  const fs::path bad = test::writeText("example/bad.xml", text);
  const fs::path out = test::scratchFolder() / "run_bad";
  const test::JawsimCommand result = test::runJawsimCommand("run " + bad.string() + " --out " + out.string());
  EXPECT_EQ(result.exit_code, 2) << result.output();
  EXPECT_NE(result.output().find("bad.xml:8"), std::string::npos) << result.output();
  EXPECT_NE(result.output().find("chewers"), std::string::npos) << result.output();
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

TEST(CliRun, UsageErrorsAndHelp) {
  EXPECT_EQ(test::runJawsimCommand("run").exit_code, 2);
  const test::JawsimCommand help = test::runJawsimCommand("run --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output().find("usage: jawsim run SCENARIO.xml"), std::string::npos);
  EXPECT_NE(test::runJawsimCommand("--help").output().find("run SCENARIO.xml"), std::string::npos);
}

}  // namespace
