#pragma once
/// @file
/// Line charts of the report: time series (gap, muscle forces) and paths in a plane (incisor,
/// condyles, with equal scales on both axes), with a legend and optional reference lines
/// (a paper's figure).

#include <string>
#include <vector>

#include "jawsim/plugin/report/canvas.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {

/// One polyline; a NaN in x or y breaks it.
struct LineSeries {
  std::string label;  ///< legend text; empty: not in the legend
  std::vector<double> x, y;
  Rgb colour;
  bool dashed = false;
  bool mark_start = false;  ///< a disc at the first point (where a path starts)
  double width_px = 2.5;
};

/// A horizontal dashed line at data value y across the plot.
struct ReferenceLine {
  double y = 0;
  std::string label;  ///< legend text
  Rgb colour{120, 120, 120};
};

struct LineChart {
  AxesText text;
  std::vector<LineSeries> series;
  std::vector<ReferenceLine> reference_lines;
  bool equal_aspect = false;  ///< one data unit spans as many pixels on x as on y (paths)
  bool y_from_zero = false;   ///< the y range includes 0
};

/// The plot area `chart` is drawn into inside `frame` (the axes' ranges and ticks included).
PlotArea calcLineChartArea(const LineChart& chart, const PixelRect& frame);

/// Draws `chart` (axes, series clipped to the plot, reference lines, legend in the corner with
/// the fewest data points) into `frame` of `canvas`; returns its plot area.
PlotArea drawLineChart(Canvas* canvas, const PixelRect& frame, const LineChart& chart);

/// A width × height white canvas holding `chart`.
Canvas renderLineChart(const LineChart& chart, int width = 900, int height = 600);

}  // namespace jawsim::plugin::report
