// A variant's status from its folder and its process's end: every way a `jawsim run` ends
// (completed, integration failure with a failed summary, bad input, a signal, no start), with
// the reason the sweep records.

#include <csignal>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/sweep/run_outcome.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;
using jawsim::plugin::output::JsonValue;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

/// A run folder with a summary of `status` (none when empty) and a run.log.
fs::path makeRunFolder(const std::string& name, const std::string& status, const std::string& log) {
  const fs::path dir = test::scratchFolder() / name;
  fs::create_directories(dir);
  test::writeText(name + "/run.log", log);
  if (!status.empty()) {
    JsonValue summary = JsonValue::object();
    summary.set("status", status).set("wall_time_s", 12.5);
    if (status == "failed") summary.set("error", "disk 'disk_left': tet 1859 inverted (J <= 0)");
    jawsim::plugin::output::writeJsonFile(dir / "summary.json", summary);
  }
  return dir;
}

ProcessOutcome exited(int code) {
  ProcessOutcome outcome;
  outcome.job = 0;
  outcome.started = true;
  outcome.exited = true;
  outcome.exit_code = code;
  outcome.wall_time_s = 3.25;
  return outcome;
}

TEST(RunOutcome, ACompletedRunTakesItsSummarysWallTime) {
  const fs::path dir = makeRunFolder("completed", "completed", "");
  const RunRecord run = describeEndedRun(exited(0), dir);
  EXPECT_TRUE(run.completed);
  EXPECT_EQ(run.reason, "");
  EXPECT_EQ(run.wall_time_s, 12.5);
  const std::optional<RunRecord> earlier = readFinishedRun(dir);
  ASSERT_TRUE(earlier.has_value());
  EXPECT_TRUE(earlier->completed);
}

TEST(RunOutcome, AnIntegrationFailureGivesTheSummarysError) {
  const fs::path dir = makeRunFolder("integration", "failed", "{ ...the summary... }\nresults: x\n");
  const RunRecord run = describeEndedRun(exited(1), dir);
  EXPECT_FALSE(run.completed);
  EXPECT_EQ(run.reason, "disk 'disk_left': tet 1859 inverted (J <= 0)");
  EXPECT_EQ(run.wall_time_s, 12.5);
  const std::optional<RunRecord> earlier = readFinishedRun(dir);
  ASSERT_TRUE(earlier.has_value()) << "a failed run is not rerun";
  EXPECT_EQ(earlier->reason, run.reason);
}

TEST(RunOutcome, BadInputASignalOrNoStartGiveTheLogsLastLineOrTheCause) {
  const fs::path bad = makeRunFolder("bad_input", "", "warning: x\njawsim: error: m.urdf:3 <muscle>: bad. Fix: y\n\n");
  const RunRecord input = describeEndedRun(exited(2), bad);
  EXPECT_FALSE(input.completed);
  EXPECT_EQ(input.reason, "jawsim run exited with 2: m.urdf:3 <muscle>: bad. Fix: y");
  EXPECT_EQ(input.wall_time_s, 3.25) << "no summary: the process's time";
  EXPECT_FALSE(readFinishedRun(bad).has_value()) << "bad input leaves no summary and runs again";

  ProcessOutcome killed = exited(-1);
  killed.exited = false;
  killed.signal = SIGKILL;
  const RunRecord signal = describeEndedRun(killed, makeRunFolder("killed", "", "progress 10%\n"));
  EXPECT_FALSE(signal.completed);
  EXPECT_EQ(signal.reason, "jawsim run was killed by SIGKILL: progress 10%");

  ProcessOutcome unstarted;
  unstarted.job = 0;
  unstarted.start_error = "cannot start /x/jawsim: No such file or directory";
  const RunRecord start = describeEndedRun(unstarted, makeRunFolder("unstarted", "", ""));
  EXPECT_FALSE(start.completed);
  EXPECT_EQ(start.reason, unstarted.start_error);

  const RunRecord silent = describeEndedRun(exited(0), makeRunFolder("silent", "", ""));
  EXPECT_FALSE(silent.completed) << "exit 0 without a summary is no completed run";
}

TEST(RunOutcome, AnUnreadableOrUnfinishedSummaryIsNoFinishedRun) {
  const fs::path broken = makeRunFolder("broken", "", "");
  test::writeText("broken/summary.json", "{\"status\": \"completed\"");
  EXPECT_FALSE(readFinishedRun(broken).has_value());
  const fs::path running = makeRunFolder("running", "running", "");
  EXPECT_FALSE(readFinishedRun(running).has_value());
}

}  // namespace
