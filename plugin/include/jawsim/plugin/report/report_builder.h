#pragma once
/// @file
/// `jawsim report`: reads run and sweep folders and writes REPORT_DIR/report.md with PNG
/// pictures beside it (docs/cli.md, "jawsim report"): a table of jawsim's figures beside those
/// of Sagl et al. (2019), then a section per run (key figures, gap, paths, muscle forces, disk
/// stress and contact pressure maps) and per sweep (variants table, each figure against the
/// variants, the variants' gaps).

#include <filesystem>
#include <string>
#include <vector>

#include "jawsim/plugin/report/run_pictures.h"

namespace jawsim::plugin::report {

struct ReportOptions {
  std::vector<std::filesystem::path> inputs;  ///< run or sweep folders, in the report's order
  std::filesystem::path out_dir;              ///< created if absent
  PictureSize picture_size;
};

struct ReportResult {
  std::filesystem::path report_file;              ///< out_dir / "report.md"
  std::vector<std::filesystem::path> pictures;    ///< every PNG written (absolute paths)
  int num_runs = 0, num_sweeps = 0;
};

/// Reads every input first: a folder with sweep.json is a sweep, one with summary.json a run;
/// anything else (missing, not a folder, neither) is a fem::InputError naming the folder and
/// the fix, thrown before anything is written (as is any malformed file in them). Then draws
/// the pictures (each written atomically) and writes report.md last, atomically.
ReportResult writeReport(const ReportOptions& options);

}  // namespace jawsim::plugin::report
