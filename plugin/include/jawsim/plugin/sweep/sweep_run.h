#pragma once
/// @file
/// Running a sweep (`jawsim sweep`): every variant runs as its own `jawsim run` child process
/// in OUT/variants/<variant>/ (its scenario.xml, run.log and results), at most `jobs` at a
/// time; a variant whose folder already holds the same scenario.xml and a summary.json is not
/// run again. A failed variant is recorded with its reason and the others go on. At the end
/// the figures are collected into OUT/sweep.json, sweep.csv and sweep.sto
/// (docs/sweep-format.md, docs/cli.md#jawsim-sweep).

#include <filesystem>
#include <optional>
#include <ostream>

#include "jawsim/plugin/sweep/sweep.h"
#include "jawsim/plugin/sweep/sweep_table.h"

namespace jawsim::plugin::sweep {

struct SweepOptions {
  std::filesystem::path out_dir;                    ///< created when missing
  int jobs = 1;                                     ///< child processes at a time, ≥ 1
  std::optional<std::filesystem::path> model_file;  ///< replaces the sweep's and the scenario's model
  /// The jawsim program the variants run with; empty: this process's own (/proc/self/exe).
  std::filesystem::path executable;
  std::ostream* progress = nullptr;  ///< one line per finished variant; null: silent
  std::ostream* warnings = nullptr;  ///< figures that could not be collected; null: silent
};

struct SweepResult {
  SweepTable table;
  int num_completed = 0;
  int num_failed = 0;
  int num_reused = 0;  ///< variants not rerun (their earlier results were taken)
};

/// Runs `sweep` (see the file comment). Throws fem::InputError, before anything is written,
/// for a model file that does not exist or a base scenario that cannot be read; failures of
/// variants are rows of the table, not exceptions.
SweepResult runSweep(const Sweep& sweep, const SweepOptions& options);

}  // namespace jawsim::plugin::sweep
