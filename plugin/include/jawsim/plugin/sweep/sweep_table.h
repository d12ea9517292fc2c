#pragma once
/// @file
/// The collected table of a sweep: one row per variant with its status and its parameters'
/// and figures' values, written as OUT/sweep.json, OUT/sweep.csv and OUT/sweep.sto
/// (docs/sweep-format.md#results; `jawsim report` reads this layout).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jawsim/plugin/output/json_writer.h"
#include "jawsim/plugin/output/sto_writer.h"

namespace jawsim::plugin::sweep {

/// One variant's row.
struct SweepRow {
  std::string name;
  std::string dir;                 ///< relative to the output folder: "variants/<name>"
  bool completed = false;          ///< false: failed, with `reason`
  std::string reason;              ///< why it failed ("" when completed)
  double wall_time_s = 0;          ///< the run's wall time [s] (see docs/sweep-format.md#results)
  std::vector<std::optional<std::string>> parameter_values;  ///< one per parameter (text)
  std::vector<std::optional<double>> figures;                ///< one per figure, empty when missing
};

/// The whole table.
struct SweepTable {
  std::string name;                              ///< the sweep's name
  std::filesystem::path sweep_file;              ///< absolute
  std::filesystem::path scenario_file;           ///< the base scenario, absolute
  std::optional<std::filesystem::path> model_file;  ///< the model that replaced the scenario's, if any
  std::optional<std::string> reference;          ///< the reference variant's name
  std::vector<std::string> parameter_names;
  std::vector<std::string> figure_names;
  /// [figures] the summary.json path a figure is read from, "" for a table or disk figure (so a
  /// report can put the paper's value beside e.g. disks.left.peak_von_mises_pa)
  std::vector<std::string> figure_summary_paths;
  std::vector<SweepRow> rows;                    ///< in variant order
};

/// sweep.json: {name, sweep_file, scenario_file, model_file (or null), reference (or null),
/// parameters: [names], figures: [names], figure_summary_paths: {figure name: summary path, for
/// the figures read from summary.json}, variants: [{name, dir, status ("completed" |
/// "failed"), reason (or null), wall_time_s, parameters: {name: number, or the text when it is
/// not a number, or null}, figures: {name: number or null}}]}.
output::JsonValue makeSweepJson(const SweepTable& table);

/// sweep.csv: the header `variant,status,<parameters...>,<figures...>`, then one row per
/// variant; an empty cell for a missing value; figures in shortest round-trip form.
std::string makeSweepCsv(const SweepTable& table);

/// sweep.sto: "time" is the variant's index (0, 1, ...), then the parameters whose values are
/// all numbers (an explicit variant's missing value is nan), then every figure (nan when
/// missing).
output::StoTable makeSweepSto(const SweepTable& table);

/// Writes sweep.json, sweep.csv and sweep.sto into `out_dir`, each atomically (a temporary
/// file renamed when complete), all three made ready before the first replaces its target.
void writeSweepTable(const SweepTable& table, const std::filesystem::path& out_dir);

}  // namespace jawsim::plugin::sweep
