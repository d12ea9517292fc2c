#pragma once
/// @file
/// Bar charts of the report: one figure of a sweep against its variants, failed variants and
/// missing values marked, the reference variant highlighted, a paper's figure as a line.

#include <limits>
#include <string>
#include <vector>

#include "jawsim/plugin/report/canvas.h"
#include "jawsim/plugin/report/line_chart.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {

/// One category.
struct Bar {
  std::string label;
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no value (drawn as "n/a")
  bool failed = false;        ///< the variant failed: a red cross and "failed", whatever the value
  bool highlighted = false;   ///< the reference variant
};

struct BarChart {
  AxesText text;
  std::vector<Bar> bars;
  std::vector<ReferenceLine> reference_lines;
};

/// The colours of the bars (normal, highlighted) and of the failure marks.
constexpr Rgb kBarColour{0x00, 0x72, 0xB2};
constexpr Rgb kHighlightedBarColour{0xE6, 0x9F, 0x00};
constexpr Rgb kFailedColour{0xC0, 0x10, 0x10};

/// Draws `chart` into `frame` of `canvas`: bars from 0, category labels under the axis (turned
/// upwards when they do not fit side by side), a legend; returns the plot area (its x axis
/// runs from 0 to the number of bars, bar k centred on k + 0.5).
PlotArea drawBarChart(Canvas* canvas, const PixelRect& frame, const BarChart& chart);

/// A width × height white canvas holding `chart`.
Canvas renderBarChart(const BarChart& chart, int width = 900, int height = 600);

}  // namespace jawsim::plugin::report
