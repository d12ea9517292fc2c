#include "jawsim/plugin/report/field_map_figure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "jawsim/plugin/report/percentile.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {

namespace {

constexpr int kTitleHeight = 44;
constexpr int kCaptionHeight = 26;
constexpr int kFooterHeight = 26;
constexpr int kBarAreaWidth = 150;
constexpr int kBarWidth = 26;

/// 2, or 1 when the text is wider than `room` at 2.
int fitScale(const std::string& text, int room) { return Canvas::getTextWidth(text, 2) <= room ? 2 : 1; }

std::string formatDisplay(double value) {
  char text[64];
  std::snprintf(text, sizeof text, std::abs(value) >= 100 ? "%.0f" : "%.3g", value);
  return text;
}

}  // namespace

FieldMapLayout calcFieldMapLayout(int num_panels, int columns, int width, int height) {
  FieldMapLayout layout;
  const int cols = std::max(1, std::min(columns, std::max(1, num_panels)));
  const int rows = std::max(1, (num_panels + cols - 1) / cols);
  const int area_x0 = 10, area_x1 = width - kBarAreaWidth;
  const int area_y0 = kTitleHeight, area_y1 = height - kFooterHeight;
  const int cell_w = (area_x1 - area_x0) / cols;
  const int cell_h = (area_y1 - area_y0) / rows;
  for (int k = 0; k < num_panels; ++k) {
    const int r = k / cols, c = k % cols;
    layout.panels.push_back({area_x0 + c * cell_w + 4, area_y0 + r * cell_h + 2, area_x0 + (c + 1) * cell_w - 4,
                             area_y0 + (r + 1) * cell_h - kCaptionHeight});
  }
  const int bar_x0 = width - kBarAreaWidth + 30;
  layout.colour_bar = {bar_x0, kTitleHeight + 40, bar_x0 + kBarWidth, height - kFooterHeight - 50};
  return layout;
}

ColourRange calcFieldRange(const FieldMapFigure& figure) {
  std::vector<double> values;
  for (const FieldMapPanel& panel : figure.panels) {
    for (Eigen::Index k = 0; k < panel.values.size(); ++k) {
      if (std::isfinite(panel.values(k))) values.push_back(panel.values(k));
    }
  }
  if (values.empty()) return {0, 1};
  ColourRange range{std::min(0.0, calcPercentile(values, 0.01)), calcPercentile(values, 0.99)};
  if (!(range.hi > range.lo)) {
    const double peak = *std::max_element(values.begin(), values.end());
    range.hi = peak > range.lo ? peak : range.lo + 1;
  }
  return range;
}

Canvas renderFieldMapFigure(const FieldMapFigure& figure, int width, int height) {
  Canvas canvas(width, height);
  const FieldMapLayout layout = calcFieldMapLayout(static_cast<int>(figure.panels.size()), figure.columns, width, height);
  const ColourRange range = calcFieldRange(figure);
  canvas.drawText(width / 2, 12, figure.title, kBlack, Canvas::getTextWidth(figure.title, 3) < width - 20 ? 3 : 2,
                  HAlign::kCenter);

  // One scale for every panel: the largest that fits each panel's surface into its viewport.
  double px_per_m = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Matrix2d> bounds;
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const FieldMapPanel& panel = figure.panels[k];
    bounds.push_back(panel.fit_bounds_uv.isZero() ? calcScreenBounds(panel.surface_m, getOrthographicView(panel.view))
                                                  : panel.fit_bounds_uv);
    if (panel.surface_m.numVertices() == 0) continue;
    px_per_m = std::min(px_per_m, calcFittingScale(bounds.back().col(1) - bounds.back().col(0), layout.panels[k], 8));
  }
  if (!std::isfinite(px_per_m)) px_per_m = 1;
  DepthBuffer depth(width, height);
  for (std::size_t k = 0; k < figure.panels.size(); ++k) {
    const FieldMapPanel& panel = figure.panels[k];
    const PixelRect& viewport = layout.panels[k];
    canvas.fillRect(viewport, {246, 246, 246});
    if (panel.surface_m.numVertices() > 0) {
      const OrthographicView view = getOrthographicView(panel.view);
      renderSurfaceField(&canvas, &depth, viewport, calcCentredMapping(bounds[k], viewport, px_per_m), view,
                         panel.surface_m, panel.values, range);
    }
    canvas.drawText((viewport.x0 + viewport.x1) / 2, viewport.y1 + 6, panel.caption, kBlack,
                    fitScale(panel.caption, viewport.getWidth()), HAlign::kCenter);
  }
  // A 5 mm scale bar in the lower left of the first panel.
  if (!layout.panels.empty() && px_per_m > 1) {
    const PixelRect& p = layout.panels.front();
    const double bar = 0.005 * px_per_m;
    if (bar < p.getWidth() / 2.0) {
      canvas.fillRect({p.x0 + 10, p.y1 - 14, p.x0 + 10 + static_cast<int>(std::lround(bar)), p.y1 - 10}, {60, 60, 60});
      canvas.drawText(p.x0 + 10, p.y1 - 18, "5 mm", {60, 60, 60}, 2, HAlign::kLeft, VAlign::kBottom);
    }
  }

  // The colour bar: the gradient, nice ticks in display units, the title above, the maximum below.
  const PixelRect& bar = layout.colour_bar;
  for (int y = bar.y0; y < bar.y1; ++y) {
    const double t = static_cast<double>(bar.y1 - 1 - y) / std::max(1, bar.getHeight() - 1);
    canvas.fillRect({bar.x0, y, bar.x1, y + 1}, mapViridis(t));
  }
  canvas.strokeRect({bar.x0 - 1, bar.y0 - 1, bar.x1 + 1, bar.y1 + 1}, {40, 40, 40});
  const double lo = range.lo * figure.display_per_si, hi = range.hi * figure.display_per_si;
  const AxisTicks ticks = calcNiceTicks(lo, hi, 6, false);
  for (double value : ticks.values) {
    const int y = static_cast<int>(std::lround(bar.y1 - (value - lo) / (hi - lo) * bar.getHeight()));
    canvas.fillRect({bar.x1, y, bar.x1 + 6, y + 1}, {40, 40, 40});
    canvas.drawText(bar.x1 + 9, y, formatTickLabel(value, ticks.step), {40, 40, 40}, 2, HAlign::kLeft, VAlign::kMiddle);
  }
  // The bar's title, wrapped at the first space if it is too wide.
  std::string first = figure.bar_title, second;
  if (Canvas::getTextWidth(first, 2) > kBarAreaWidth - 10) {
    const std::size_t space = first.find_last_of(' ');
    if (space != std::string::npos) {
      second = first.substr(space + 1);
      first = first.substr(0, space);
    }
  }
  const int title_x = width - kBarAreaWidth / 2 - 5;
  canvas.drawText(title_x, bar.y0 - 12 - (second.empty() ? 0 : 18), first, kBlack, 2, HAlign::kCenter, VAlign::kBottom);
  if (!second.empty()) canvas.drawText(title_x, bar.y0 - 12, second, kBlack, 2, HAlign::kCenter, VAlign::kBottom);
  double peak = -std::numeric_limits<double>::infinity();
  for (const FieldMapPanel& panel : figure.panels) {
    for (Eigen::Index k = 0; k < panel.values.size(); ++k) {
      if (std::isfinite(panel.values(k))) peak = std::max(peak, panel.values(k));
    }
  }
  if (std::isfinite(peak)) {
    canvas.drawText(title_x, bar.y1 + 12, "max " + formatDisplay(peak * figure.display_per_si), kBlack, 2,
                    HAlign::kCenter);
  }
  canvas.drawText(width / 2 - kBarAreaWidth / 2, height - 8, figure.footer, {70, 70, 70},
                  fitScale(figure.footer, width - kBarAreaWidth - 10), HAlign::kCenter, VAlign::kBottom);
  return canvas;
}

}  // namespace jawsim::plugin::report
