// The process pool: exit codes, signals, a program that cannot start, logs, environment
// defaults, and never more than max_parallel jobs at once.

#include <sys/wait.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "jawsim/plugin/sweep/process_pool.h"
#include "../model/model_test_support.h"

namespace {

namespace fs = std::filesystem;
namespace test = jawsim::plugin::model::test;
using namespace jawsim::plugin::sweep;

[[maybe_unused]] ::testing::Environment* const kCleanup =
    ::testing::AddGlobalTestEnvironment(new test::RemoveScratchFolder);

ProcessJob shell(const std::string& script, const std::string& log) {
  ProcessJob job;
  job.argv = {"/bin/sh", "-c", script};
  job.log_file = test::scratchFolder() / log;
  return job;
}

TEST(ProcessPool, ReportsEveryJobOnceWithItsExitCodeSignalOrStartError) {
  std::vector<ProcessJob> jobs = {shell("echo out; echo err >&2; exit 0", "a.log"), shell("exit 3", "b.log"),
                                  shell("kill -KILL $$", "c.log"), shell("exit 0", "d.log")};
  jobs[3].argv = {(test::scratchFolder() / "no_such_program").string()};
  std::vector<ProcessOutcome> outcomes(jobs.size());
  std::vector<int> seen(jobs.size(), 0);
  runProcessPool(jobs, 2, [&](const ProcessOutcome& outcome, const PoolState& state) {
    ASSERT_GE(outcome.job, 0);
    ASSERT_LT(outcome.job, static_cast<int>(jobs.size()));
    ++seen[outcome.job];
    outcomes[outcome.job] = outcome;
    EXPECT_LE(state.running, 2);
    EXPECT_GE(state.waiting, 0);
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 1, 1, 1}));
  EXPECT_TRUE(outcomes[0].started && outcomes[0].exited);
  EXPECT_EQ(outcomes[0].exit_code, 0);
  EXPECT_EQ(test::readText(jobs[0].log_file), "out\nerr\n") << "stdout and stderr in the log";
  EXPECT_TRUE(outcomes[1].exited);
  EXPECT_EQ(outcomes[1].exit_code, 3);
  EXPECT_FALSE(outcomes[2].exited);
  EXPECT_EQ(outcomes[2].signal, SIGKILL);
  EXPECT_EQ(signalName(outcomes[2].signal), "SIGKILL");
  EXPECT_FALSE(outcomes[3].started);
  EXPECT_NE(outcomes[3].start_error.find("no_such_program"), std::string::npos) << outcomes[3].start_error;
}

TEST(ProcessPool, RunsAtMostMaxParallelJobsAtOnce) {
  // Each job holds a marker file while it runs and records how many markers it saw; with one
  // job at a time a job never sees another's marker. (Counting only: no timing.)
  const fs::path markers = test::scratchFolder() / "markers";
  fs::create_directories(markers);
  std::vector<ProcessJob> jobs;
  for (int i = 0; i < 4; ++i) {
    const std::string me = (markers / std::to_string(i)).string();
    jobs.push_back(shell("touch " + me + "; sleep 0.05; ls " + markers.string() + " | wc -l; rm " + me,
                         "serial" + std::to_string(i) + ".log"));
  }
  runProcessPool(jobs, 1, [](const ProcessOutcome& outcome, const PoolState& state) {
    EXPECT_EQ(outcome.exit_code, 0);
    EXPECT_EQ(state.running, 0);
  });
  for (const ProcessJob& job : jobs) EXPECT_EQ(std::stoi(test::readText(job.log_file)), 1) << job.log_file;
}

TEST(ProcessPool, EnvironmentDefaultsDoNotReplaceTheCallersSettings) {
  ASSERT_EQ(::setenv("JAWSIM_POOL_TEST_SET", "mine", 1), 0);
  ::unsetenv("JAWSIM_POOL_TEST_UNSET");
  ProcessJob job = shell("echo \"$JAWSIM_POOL_TEST_SET $JAWSIM_POOL_TEST_UNSET $HOME\"", "env.log");
  job.environment_defaults = {{"JAWSIM_POOL_TEST_SET", "default"}, {"JAWSIM_POOL_TEST_UNSET", "default"}};
  runProcessPool({job}, 3, [](const ProcessOutcome& outcome, const PoolState&) { EXPECT_EQ(outcome.exit_code, 0); });
  const char* home = std::getenv("HOME");
  EXPECT_EQ(test::readText(job.log_file), std::string("mine default ") + (home ? home : "") + "\n");
}

}  // namespace

namespace {

TEST(ProcessPool, AThrowingCallbackStopsAndReapsTheJobsStillRunning) {
  const std::vector<ProcessJob> jobs = {shell("exit 0", "quick.log"), shell("sleep 30", "slow1.log"),
                                        shell("sleep 30", "slow2.log")};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(runProcessPool(jobs, 3,
                              [](const ProcessOutcome&, const PoolState&) { throw std::runtime_error("stop"); }),
               std::runtime_error);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0)
      << "the sleeping jobs were stopped, not waited for";
  int status = 0;
  EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1) << "no child is left unreaped";
  EXPECT_EQ(errno, ECHILD);
}

}  // namespace
