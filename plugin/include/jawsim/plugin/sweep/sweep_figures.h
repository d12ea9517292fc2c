#pragma once
/// @file
/// The figures of one variant's run (docs/sweep-format.md#figures): a number from its
/// summary.json, or a statistic of a column of one of its .sto tables, possibly against the
/// reference variant's table.

#include <filesystem>
#include <optional>
#include <string>

#include "jawsim/plugin/sweep/sweep.h"

namespace jawsim::plugin::sweep {

/// A figure's value, or why there is none.
struct FigureValue {
  std::optional<double> value;  ///< in the unit of its source (SI)
  std::string problem;          ///< why value is empty ("" for a summary's null: a non-finite number)
};

/// The value of `figure` for the run in `run_dir`.
/// @param reference_dir the reference variant's run folder; needed (non-null) for the
///        *_to_reference statistics, whose rows are matched by time (the tables must have the
///        same times, within 1e-9 s).
/// Never throws for missing or malformed files: they give an empty value with the problem.
FigureValue calcFigure(const FigureSpec& figure, const std::filesystem::path& run_dir,
                       const std::filesystem::path* reference_dir);

}  // namespace jawsim::plugin::sweep
