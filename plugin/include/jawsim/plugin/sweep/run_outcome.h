#pragma once
/// @file
/// How one variant's `jawsim run` ended, from its folder (summary.json, run.log) and, for a run
/// the sweep started, how its process ended (docs/sweep-format.md#results).

#include <filesystem>
#include <optional>
#include <string>

#include "jawsim/plugin/sweep/process_pool.h"

namespace jawsim::plugin::sweep {

/// A variant's status.
struct RunRecord {
  bool completed = false;
  std::string reason;                  ///< why it failed ("" when completed)
  std::optional<double> wall_time_s;   ///< summary.json's wall_time_s [s], when it gives one
};

/// What the run folder `dir` holds when its summary.json is readable and has a final "status"
/// ("completed", or "failed" with the summary's "error" as the reason); nullopt otherwise (no
/// summary: the run never started, was killed, or refused its input).
std::optional<RunRecord> readFinishedRun(const std::filesystem::path& dir);

/// The status of a run the sweep started, whose process ended as `outcome`: completed when it
/// exited with 0 and left a completed summary. Otherwise failed, with the reason: a failed
/// summary's error (exit code 1: the integration failed); else "jawsim run exited with N" or
/// "jawsim run was killed by SIGNAL", followed by the last line of dir/run.log (its error
/// line, without the "jawsim: error: " prefix); or why the process could not start. The wall
/// time is the summary's, else the process's (outcome.wall_time_s).
RunRecord describeEndedRun(const ProcessOutcome& outcome, const std::filesystem::path& dir);

}  // namespace jawsim::plugin::sweep
