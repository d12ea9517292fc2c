#pragma once
/// @file
/// A sweep folder as `jawsim sweep` writes it, read back for `jawsim report`: sweep.json =
/// {"name", "sweep_file", "scenario_file", "model_file" (or null), "reference" (a variant's
/// name or null), "parameters": [names], "figures": [names], "variants": [{"name", "dir"
/// (relative to the sweep folder: "variants/<name>"), "status" ("completed" | "failed"),
/// "reason" (string or null), "wall_time_s", "parameters": {name: number or string},
/// "figures": {name: number or null}}]}, beside sweep.csv and the variants' run folders.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "jawsim/plugin/report/run_folder.h"

namespace jawsim::plugin::report {

struct SweepVariant {
  std::string name;
  std::filesystem::path dir;  ///< the variant's run folder (sweep folder / "dir")
  std::string status;         ///< "completed" or "failed"
  std::string reason;         ///< why it failed; empty when none was given
  double wall_time_s = 0;     ///< NaN when null
  /// Parameter values in the file's order, as text (numbers in shortest round-trip form).
  std::vector<std::pair<std::string, std::string>> parameters;
  /// Figure values in the sweep's "figures" order; NaN for null or missing.
  std::vector<double> figures;
  /// The variant's run, read without its fields (the reference variant's with them); absent when the folder has no summary.json,
  /// or when a failed variant's folder cannot be read (run_problem says why).
  std::optional<RunFolder> run;
  std::string run_problem;
  bool isCompleted() const { return status == "completed"; }
};

struct SweepFolder {
  std::filesystem::path dir;
  std::string name, sweep_file, scenario_file, model_file, reference;
  std::vector<std::string> parameters, figures;
  /// [figures] the summary.json path of a figure (sweep.json's optional figure_summary_paths),
  /// "" when unknown; the paper comparison matches figures by it.
  std::vector<std::string> figure_summary_paths;
  std::vector<SweepVariant> variants;
};

/// What figure `f` of `sweep` is, for the paper comparison: its summary.json path when sweep.json
/// gives it (e.g. disks.left.peak_von_mises_pa), otherwise its name.
inline const std::string& getFigureSource(const SweepFolder& sweep, std::size_t f) {
  return f < sweep.figure_summary_paths.size() && !sweep.figure_summary_paths[f].empty() ? sweep.figure_summary_paths[f]
                                                                                          : sweep.figures.at(f);
}

/// Whether `dir` holds a sweep.json.
bool looksLikeSweepFolder(const std::filesystem::path& dir);

/// Reads the sweep in `dir` and its variants' runs (without fields, except the reference's). Throws fem::InputError
/// naming sweep.json and the key ("variants[2].status") for a malformed file (a missing key, a
/// wrong type, an unknown status, a reference that names no variant), and for a completed
/// variant whose run folder is missing or unreadable.
SweepFolder readSweepFolder(const std::filesystem::path& dir);

}  // namespace jawsim::plugin::report
