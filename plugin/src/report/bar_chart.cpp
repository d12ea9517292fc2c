#include "jawsim/plugin/report/bar_chart.h"

#include <algorithm>
#include <cmath>

namespace jawsim::plugin::report {

namespace {

constexpr int kLabelScale = 2;
constexpr int kMaxLabelChars = 18;
constexpr Rgb kLabelColour{40, 40, 40};

std::string shortened(const std::string& label) {
  if (static_cast<int>(label.size()) <= kMaxLabelChars) return label;
  return label.substr(0, kMaxLabelChars - 2) + "..";
}

/// The legend of a chart: the kinds of bars it has, then its reference lines.
std::vector<LegendEntry> calcBarLegend(const BarChart& chart) {
  bool any_failed = false, any_highlighted = false, any_plain = false;
  for (const Bar& bar : chart.bars) {
    if (bar.failed) {
      any_failed = true;
    } else if (std::isfinite(bar.value)) {
      (bar.highlighted ? any_highlighted : any_plain) = true;
    }
  }
  std::vector<LegendEntry> entries;
  if (any_plain) entries.push_back({"variant", kBarColour, false, true});
  if (any_highlighted) entries.push_back({"reference variant", kHighlightedBarColour, false, true});
  if (any_failed) entries.push_back({"failed", kFailedColour, false, true});
  for (const ReferenceLine& line : chart.reference_lines) {
    if (!line.label.empty()) entries.push_back({line.label, line.colour, true, false});
  }
  return entries;
}

}  // namespace

PlotArea drawBarChart(Canvas* canvas, const PixelRect& frame, const BarChart& chart) {
  double lo = 0, hi = 0;
  for (const Bar& bar : chart.bars) {
    if (!std::isfinite(bar.value)) continue;
    lo = std::min(lo, bar.value);
    hi = std::max(hi, bar.value);
  }
  for (const ReferenceLine& line : chart.reference_lines) {
    if (!std::isfinite(line.y)) continue;
    lo = std::min(lo, line.y);
    hi = std::max(hi, line.y);
  }
  if (hi == lo) hi = lo + 1;
  const std::vector<LegendEntry> entries = calcBarLegend(chart);

  AxisTicks y = calcNiceTicks(lo, hi + 0.05 * (hi - lo), 6);
  PixelRect rect = calcPlotRect(frame, chart.text, y);
  const int count = std::max<int>(1, static_cast<int>(chart.bars.size()));
  const double slot = static_cast<double>(rect.getWidth()) / count;
  int widest = 0;
  for (const Bar& bar : chart.bars) widest = std::max(widest, Canvas::getTextWidth(shortened(bar.label), kLabelScale));
  const bool upright_labels = widest > slot - 6;
  if (upright_labels) rect.y1 -= widest - Canvas::getTextHeight(kLabelScale);
  // Head room for the legend in the top right corner: the bars stay below its box.
  const int legend_height =
      entries.empty() ? 0 : calcLegendRect({rect, {}, y}, entries, LegendCorner::kTopRight).getHeight() + 24;
  if (hi > 0 && legend_height < rect.getHeight() / 2) {
    const double fraction = static_cast<double>(rect.getHeight() - legend_height) / rect.getHeight();
    y = calcNiceTicks(lo, lo + (hi - lo) / fraction, 6);
  }

  PlotArea area = drawAxes(canvas, rect, nullptr, y, chart.text);
  area.x.lo = 0;
  area.x.hi = count;
  area.x.step = 1;
  const double zero = area.toPixelY(0);
  for (int k = 0; k < static_cast<int>(chart.bars.size()); ++k) {
    const Bar& bar = chart.bars[static_cast<std::size_t>(k)];
    const double centre = area.toPixelX(k + 0.5);
    const double half = std::max(2.0, 0.35 * slot);
    if (bar.failed) {
      const double size = std::min(half, 14.0);
      canvas->drawLine(centre - size, zero - 2 * size, centre + size, zero, kFailedColour, 3.0);
      canvas->drawLine(centre - size, zero, centre + size, zero - 2 * size, kFailedColour, 3.0);
      canvas->drawTextUp(static_cast<int>(centre),
                         static_cast<int>(zero - 2 * size - 8 - Canvas::getTextWidth("failed", kLabelScale) / 2),
                         "failed", kFailedColour, kLabelScale);
    } else if (!std::isfinite(bar.value)) {
      canvas->drawTextUp(static_cast<int>(centre), static_cast<int>(zero - 8 - Canvas::getTextWidth("n/a", kLabelScale) / 2),
                         "n/a", {110, 110, 110}, kLabelScale);
    } else {
      const int x0 = static_cast<int>(std::lround(centre - half)), x1 = static_cast<int>(std::lround(centre + half));
      const int y_value = static_cast<int>(std::lround(area.toPixelY(bar.value)));
      const int z = static_cast<int>(std::lround(zero));
      canvas->fillRect({x0, std::min(y_value, z), x1, std::max(y_value, z) + (y_value == z ? 1 : 0)},
                       bar.highlighted ? kHighlightedBarColour : kBarColour);
    }
    // The category label under the axis.
    const std::string label = shortened(bar.label);
    const Rgb label_colour = bar.failed ? kFailedColour : kLabelColour;
    if (upright_labels) {
      const int width = Canvas::getTextWidth(label, kLabelScale);
      canvas->drawTextUp(static_cast<int>(centre), rect.y1 + 8 + width / 2, label, label_colour, kLabelScale);
    } else {
      canvas->drawText(static_cast<int>(centre), rect.y1 + 8, label, label_colour, kLabelScale, HAlign::kCenter);
    }
  }
  const int z = static_cast<int>(std::lround(zero));
  canvas->fillRect({rect.x0, z, rect.x1, z + 1}, kLabelColour);
  canvas->setClip(area.rect);
  for (const ReferenceLine& line : chart.reference_lines) {
    const double yy = area.toPixelY(line.y);
    canvas->drawLine(area.rect.x0, yy, area.rect.x1, yy, line.colour, 2.0, 8.0);
  }
  canvas->resetClip();
  drawLegend(canvas, area, entries, LegendCorner::kTopRight);
  return area;
}

Canvas renderBarChart(const BarChart& chart, int width, int height) {
  Canvas canvas(width, height);
  drawBarChart(&canvas, {0, 0, width, height}, chart);
  return canvas;
}

}  // namespace jawsim::plugin::report
