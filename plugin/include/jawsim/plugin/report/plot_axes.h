#pragma once
/// @file
/// The axes of the report's charts: "nice" tick values (P. S. Heckbert, "Nice numbers for graph
/// labels", Graphics Gems, 1990: steps of 1, 2 or 5 × 10^k), the frame with grid lines, ticks,
/// numeric tick labels, axis titles and a chart title, and the legend box.

#include <string>
#include <vector>

#include "jawsim/plugin/report/canvas.h"

namespace jawsim::plugin::report {

/// An axis range [lo, hi] and its tick values (multiples of `step` inside the range).
struct AxisTicks {
  double lo = 0, hi = 1;
  double step = 0.2;
  std::vector<double> values;
};

/// Nice ticks for data in [data_min, data_max], about `target_count` of them. With
/// `expand_to_ticks` the range grows to the enclosing multiples of the step (the usual chart
/// axis); without it the range is kept and the ticks are the multiples of the step inside it.
/// A range of zero width is widened by 1 (or 10 % of |value|) each way; non-finite limits give
/// [0, 1].
AxisTicks calcNiceTicks(double data_min, double data_max, int target_count = 6, bool expand_to_ticks = true);

/// A tick label with the decimals the step needs (step 0.5 → "2.5", step 20 → "40"); "0" for a
/// value within round-off of zero.
std::string formatTickLabel(double value, double step);

/// The plotting rectangle of a chart and its axes, mapping data to pixels.
struct PlotArea {
  PixelRect rect;
  AxisTicks x, y;
  double toPixelX(double x) const;  ///< continuous pixel coordinate of data x
  double toPixelY(double y) const;  ///< continuous pixel coordinate of data y (up on screen)
};

/// The text around a chart.
struct AxesText {
  std::string title;    ///< above the plot
  std::string x_title;  ///< below the x tick labels, with the unit: "time [s]"
  std::string y_title;  ///< left of the y tick labels, reading upwards
};

/// The plotting rectangle left inside `frame` for the titles of `text` and the tick labels of
/// `y_ticks` (their widest label sets the left margin).
PixelRect calcPlotRect(const PixelRect& frame, const AxesText& text, const AxisTicks& y_ticks);

/// Draws the grid, the frame, the ticks with their labels (x ticks only when `x_ticks` is not
/// null; a categorical axis labels itself) and the titles; returns the area that maps the data.
PlotArea drawAxes(Canvas* canvas, const PixelRect& plot_rect, const AxisTicks* x_ticks, const AxisTicks& y_ticks,
                  const AxesText& text);

/// One line of a legend.
struct LegendEntry {
  std::string label;
  Rgb colour;
  bool dashed = false;  ///< draw the sample line dashed
  bool filled_box = false;  ///< a filled square instead of a line (bars)
};

/// Where a legend sits inside the plot.
enum class LegendCorner { kTopRight, kTopLeft, kBottomRight, kBottomLeft };

/// The pixel box a legend of `entries` takes in `corner` of `area`.
PixelRect calcLegendRect(const PlotArea& area, const std::vector<LegendEntry>& entries, LegendCorner corner);

/// Draws a legend box (white, framed) with a sample and a label per entry.
void drawLegend(Canvas* canvas, const PlotArea& area, const std::vector<LegendEntry>& entries, LegendCorner corner);

/// The colour of series k in the charts (a qualitative palette of 8 distinguishable colours,
/// Okabe and Ito 2008, repeating).
Rgb getSeriesColour(int k);

}  // namespace jawsim::plugin::report
