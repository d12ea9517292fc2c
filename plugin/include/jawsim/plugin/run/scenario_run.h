#pragma once
/// @file
/// Running a scenario (`jawsim run`): load the model with the scenario's overrides, build the
/// JawSystem, optionally settle, integrate for the scenario's duration while sampling the
/// result tables, and write them with summary.json into one folder. Every file is written
/// atomically; a run that fails part-way still writes its (complete) tables up to the failure
/// and a summary whose "status" is "failed" with the reason.

#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::run {

struct RunOptions {
  std::filesystem::path out_dir;                     ///< created when missing
  std::optional<std::filesystem::path> model_file;   ///< replaces the scenario's model
  bool strict_model = false;                         ///< unknown model elements are errors
  std::ostream* progress = nullptr;                  ///< progress and warnings; null: silent
  bool interactive_progress = false;                 ///< a redrawn bar instead of lines
  bool write_files = true;                           ///< false: compute only (benchmarks)
};

struct RunResult {
  bool completed = false;
  output::JsonValue summary;          ///< what summary.json holds
};

/// Runs `scenario`. Throws InputError for a bad model or scenario (before anything is
/// written); a failure during integration gives completed = false and a "failed" summary.
RunResult runScenario(const scenario::Scenario& scenario, const RunOptions& options);

}  // namespace jawsim::plugin::run
