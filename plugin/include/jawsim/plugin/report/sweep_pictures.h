#pragma once
/// @file
/// The pictures `jawsim report` draws of a sweep: each figure against the variants (bars,
/// failed variants marked, the reference variant highlighted, the paper's value as a line where
/// it has one) and the inter-incisal gap of every variant that has a run.

#include <filesystem>
#include <string>
#include <vector>

#include "jawsim/plugin/report/bar_chart.h"
#include "jawsim/plugin/report/line_chart.h"
#include "jawsim/plugin/report/run_pictures.h"
#include "jawsim/plugin/report/sweep_folder.h"

namespace jawsim::plugin::report {

/// The task of a sweep: the scenario name of its reference variant's run, else of the first
/// variant with a run; empty when no variant has one.
std::string getSweepTask(const SweepFolder& sweep);

/// Figure `index` of `sweep` against its variants, in display units (display_units.h).
BarChart makeSweepFigureChart(const SweepFolder& sweep, std::size_t index);

/// The gap over time of every variant with a run (the reference dashed).
LineChart makeSweepGapChart(const SweepFolder& sweep);

/// Writes the sweep's pictures into `report_dir / folder` and returns them.
std::vector<Picture> writeSweepPictures(const SweepFolder& sweep, const std::filesystem::path& report_dir,
                                        const std::string& folder, const PictureSize& size = {});

/// `name` made safe as a file name: letters, digits, '-', '_' and '.' kept, others '_'.
std::string makeFileName(const std::string& name);

}  // namespace jawsim::plugin::report
