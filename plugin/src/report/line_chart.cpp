#include "jawsim/plugin/report/line_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jawsim::plugin::report {

namespace {

struct Bounds {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -std::numeric_limits<double>::infinity();
  double y_lo = std::numeric_limits<double>::infinity(), y_hi = -std::numeric_limits<double>::infinity();
};

Bounds calcBounds(const LineChart& chart) {
  Bounds b;
  for (const LineSeries& s : chart.series) {
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      b.x_lo = std::min(b.x_lo, s.x[i]);
      b.x_hi = std::max(b.x_hi, s.x[i]);
      b.y_lo = std::min(b.y_lo, s.y[i]);
      b.y_hi = std::max(b.y_hi, s.y[i]);
    }
  }
  for (const ReferenceLine& line : chart.reference_lines) {
    if (!std::isfinite(line.y)) continue;
    b.y_lo = std::min(b.y_lo, line.y);
    b.y_hi = std::max(b.y_hi, line.y);
  }
  if (chart.y_from_zero) {
    b.y_lo = std::min(b.y_lo, 0.0);
    b.y_hi = std::max(b.y_hi, 0.0);
  }
  return b;
}

std::vector<LegendEntry> legendEntries(const LineChart& chart) {
  std::vector<LegendEntry> entries;
  for (const LineSeries& s : chart.series) {
    if (!s.label.empty()) entries.push_back({s.label, s.colour, s.dashed, false});
  }
  for (const ReferenceLine& line : chart.reference_lines) {
    if (!line.label.empty()) entries.push_back({line.label, line.colour, true, false});
  }
  return entries;
}

/// The ranges of an equal-aspect plot of `b` in `rect`: the tighter axis sets the scale.
void equaliseRanges(const Bounds& b, const PixelRect& rect, double* x_lo, double* x_hi, double* y_lo, double* y_hi) {
  double x_span = std::max(b.x_hi - b.x_lo, 1e-12), y_span = std::max(b.y_hi - b.y_lo, 1e-12);
  x_span = std::max(x_span, 0.05 * y_span);  // a vertical path still gets some width
  y_span = std::max(y_span, 0.05 * x_span);
  const double units_per_px = 1.1 * std::max(x_span / rect.getWidth(), y_span / rect.getHeight());
  const double x_mid = 0.5 * (b.x_lo + b.x_hi), y_mid = 0.5 * (b.y_lo + b.y_hi);
  *x_lo = x_mid - 0.5 * units_per_px * rect.getWidth();
  *x_hi = x_mid + 0.5 * units_per_px * rect.getWidth();
  *y_lo = y_mid - 0.5 * units_per_px * rect.getHeight();
  *y_hi = y_mid + 0.5 * units_per_px * rect.getHeight();
}

}  // namespace

PlotArea calcLineChartArea(const LineChart& chart, const PixelRect& frame) {
  Bounds b = calcBounds(chart);
  if (!(b.x_lo <= b.x_hi)) b = {0, 1, 0, 1};
  PlotArea area;
  if (!chart.equal_aspect) {
    area.x = calcNiceTicks(b.x_lo, b.x_hi, 8);
    // A little air above and below the data, but not across zero (a gap starting at 0).
    const double margin = 0.04 * (b.y_hi - b.y_lo);
    const double y_lo = b.y_lo >= 0 && b.y_lo - margin < 0 ? 0.0 : b.y_lo - margin;
    const double y_hi = b.y_hi <= 0 && b.y_hi + margin > 0 ? 0.0 : b.y_hi + margin;
    area.y = calcNiceTicks(y_lo, y_hi, 6);
    area.rect = calcPlotRect(frame, chart.text, area.y);
    return area;
  }
  // Equal scales: lay out with provisional y ticks, fit the ranges, redo once with the real ticks.
  area.y = calcNiceTicks(b.y_lo, b.y_hi, 6);
  for (int pass = 0; pass < 2; ++pass) {
    area.rect = calcPlotRect(frame, chart.text, area.y);
    double x_lo, x_hi, y_lo, y_hi;
    equaliseRanges(b, area.rect, &x_lo, &x_hi, &y_lo, &y_hi);
    const int x_count = std::max(3, area.rect.getWidth() / 90);
    const int y_count = std::max(3, area.rect.getHeight() / 70);
    area.x = calcNiceTicks(x_lo, x_hi, x_count, false);
    area.y = calcNiceTicks(y_lo, y_hi, y_count, false);
  }
  return area;
}

PlotArea drawLineChart(Canvas* canvas, const PixelRect& frame, const LineChart& chart) {
  const PlotArea layout = calcLineChartArea(chart, frame);
  const PlotArea area = drawAxes(canvas, layout.rect, &layout.x, layout.y, chart.text);
  canvas->setClip(area.rect);
  for (const ReferenceLine& line : chart.reference_lines) {
    const double y = area.toPixelY(line.y);
    canvas->drawLine(area.rect.x0, y, area.rect.x1, y, line.colour, 2.0, 8.0);
  }
  for (const LineSeries& s : chart.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    std::vector<double> xs(n), ys(n);
    for (std::size_t i = 0; i < n; ++i) {
      xs[i] = area.toPixelX(s.x[i]);
      ys[i] = area.toPixelY(s.y[i]);
    }
    canvas->drawPolyline(xs, ys, s.colour, s.width_px, s.dashed ? 9.0 : 0.0);
    if (s.mark_start && n > 0 && std::isfinite(s.x[0]) && std::isfinite(s.y[0])) {
      canvas->fillCircle(area.toPixelX(s.x[0]), area.toPixelY(s.y[0]), 5.0, s.colour);
    }
  }
  canvas->resetClip();
  // The legend goes where it hides the fewest data points.
  const std::vector<LegendEntry> entries = legendEntries(chart);
  LegendCorner best = LegendCorner::kTopRight;
  long best_count = std::numeric_limits<long>::max();
  for (LegendCorner corner :
       {LegendCorner::kTopRight, LegendCorner::kTopLeft, LegendCorner::kBottomRight, LegendCorner::kBottomLeft}) {
    const PixelRect box = calcLegendRect(area, entries, corner);
    long count = 0;  // points every ~4 px along the lines that fall in the box
    auto inside = [&](double px, double py) {
      return px >= box.x0 - 4 && px < box.x1 + 4 && py >= box.y0 - 4 && py < box.y1 + 4;
    };
    for (const LineSeries& s : chart.series) {
      const std::size_t n = std::min(s.x.size(), s.y.size());
      for (std::size_t i = 0; i < n; ++i) {
        const double x0 = area.toPixelX(s.x[i]), y0 = area.toPixelY(s.y[i]);
        count += inside(x0, y0);
        if (i + 1 == n) continue;
        const double x1 = area.toPixelX(s.x[i + 1]), y1 = area.toPixelY(s.y[i + 1]);
        const double length = std::hypot(x1 - x0, y1 - y0);
        if (!std::isfinite(length)) continue;
        const int steps = std::min(2000, static_cast<int>(length / 4));
        for (int k = 1; k < steps; ++k) {
          const double f = static_cast<double>(k) / steps;
          count += inside(x0 + f * (x1 - x0), y0 + f * (y1 - y0));
        }
      }
    }
    for (const ReferenceLine& line : chart.reference_lines) {
      const double py = area.toPixelY(line.y);
      if (py >= box.y0 - 4 && py < box.y1 + 4) count += 20;
    }
    if (count < best_count) {
      best_count = count;
      best = corner;
    }
  }
  drawLegend(canvas, area, entries, best);
  return area;
}

Canvas renderLineChart(const LineChart& chart, int width, int height) {
  Canvas canvas(width, height);
  drawLineChart(&canvas, {0, 0, width, height}, chart);
  return canvas;
}

}  // namespace jawsim::plugin::report
