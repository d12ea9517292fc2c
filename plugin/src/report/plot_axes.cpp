#include "jawsim/plugin/report/plot_axes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace jawsim::plugin::report {

namespace {

constexpr int kLabelScale = 2;  // tick labels, axis titles, legend
constexpr int kPad = 8;         // [px]
constexpr Rgb kAxisColour{40, 40, 40};
constexpr Rgb kGridColour{225, 225, 225};

/// Heckbert's nice number: the smallest of 1, 2, 5, 10 × 10^k not below x (round: nearest).
double niceNumber(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice;
  if (round) {
    nice = fraction < 1.5 ? 1 : fraction < 3 ? 2 : fraction < 7 ? 5 : 10;
  } else {
    nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  }
  return nice * std::pow(10.0, exponent);
}

int titleScale(const std::string& title, int width) {
  return Canvas::getTextWidth(title, 3) <= width ? 3 : 2;
}

}  // namespace

AxisTicks calcNiceTicks(double data_min, double data_max, int target_count, bool expand_to_ticks) {
  if (!std::isfinite(data_min) || !std::isfinite(data_max)) {
    data_min = 0;
    data_max = 1;
  }
  if (data_min > data_max) std::swap(data_min, data_max);
  if (data_max - data_min <= 1e-12 * std::max(std::abs(data_min), std::abs(data_max))) {
    const double widen = data_min == 0 ? 1.0 : 0.1 * std::abs(data_min);
    data_min -= widen;
    data_max += widen;
  }
  const int count = std::max(target_count, 2);
  const double range = niceNumber(data_max - data_min, false);
  const double step = niceNumber(range / (count - 1), true);
  AxisTicks ticks;
  ticks.step = step;
  if (expand_to_ticks) {
    ticks.lo = std::floor(data_min / step) * step;
    ticks.hi = std::ceil(data_max / step) * step;
  } else {
    ticks.lo = data_min;
    ticks.hi = data_max;
  }
  const double tolerance = 1e-9 * step;
  for (double k = std::ceil((ticks.lo - tolerance) / step); k * step <= ticks.hi + tolerance; k += 1) {
    ticks.values.push_back(k * step);
  }
  return ticks;
}

std::string formatTickLabel(double value, double step) {
  if (std::abs(value) < 1e-9 * std::abs(step)) return "0";
  char text[64];
  if (std::abs(value) >= 1e7 || std::abs(step) < 1e-5) {
    std::snprintf(text, sizeof text, "%.3g", value);
    return text;
  }
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

double PlotArea::toPixelX(double value) const {
  return rect.x0 + (value - x.lo) / (x.hi - x.lo) * rect.getWidth();
}

double PlotArea::toPixelY(double value) const {
  return rect.y1 - (value - y.lo) / (y.hi - y.lo) * rect.getHeight();
}

PixelRect calcPlotRect(const PixelRect& frame, const AxesText& text, const AxisTicks& y_ticks) {
  int label_width = 0;
  for (double value : y_ticks.values) {
    label_width = std::max(label_width, Canvas::getTextWidth(formatTickLabel(value, y_ticks.step), kLabelScale));
  }
  const int text_height = Canvas::getTextHeight(kLabelScale);
  const int title_height = text.title.empty() ? 0 : Canvas::getTextHeight(titleScale(text.title, frame.getWidth())) + kPad;
  PixelRect rect;
  rect.x0 = frame.x0 + kPad + (text.y_title.empty() ? 0 : text_height + kPad) + label_width + kPad;
  rect.x1 = frame.x1 - 2 * kPad - 8;
  rect.y0 = frame.y0 + kPad + title_height + kPad;
  rect.y1 = frame.y1 - kPad - (text.x_title.empty() ? 0 : text_height + kPad) - text_height - kPad;
  return rect;
}

PlotArea drawAxes(Canvas* canvas, const PixelRect& plot_rect, const AxisTicks* x_ticks, const AxisTicks& y_ticks,
                  const AxesText& text) {
  PlotArea area;
  area.rect = plot_rect;
  area.y = y_ticks;
  if (x_ticks != nullptr) area.x = *x_ticks;
  const PixelRect& r = plot_rect;
  // Grid lines at the ticks, then the frame over them.
  for (double value : y_ticks.values) {
    const int y = static_cast<int>(std::lround(area.toPixelY(value)));
    canvas->fillRect({r.x0, y, r.x1, y + 1}, kGridColour);
    canvas->fillRect({r.x0 - 6, y, r.x0, y + 1}, kAxisColour);
    canvas->drawText(r.x0 - 6 - kPad / 2, y, formatTickLabel(value, y_ticks.step), kAxisColour, kLabelScale,
                     HAlign::kRight, VAlign::kMiddle);
  }
  if (x_ticks != nullptr) {
    for (double value : x_ticks->values) {
      const int x = static_cast<int>(std::lround(area.toPixelX(value)));
      canvas->fillRect({x, r.y0, x + 1, r.y1}, kGridColour);
      canvas->fillRect({x, r.y1, x + 1, r.y1 + 6}, kAxisColour);
      canvas->drawText(x, r.y1 + 6 + kPad / 2, formatTickLabel(value, x_ticks->step), kAxisColour, kLabelScale,
                       HAlign::kCenter, VAlign::kTop);
    }
  }
  canvas->strokeRect({r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y1 + 1}, kAxisColour, 1);
  const int text_height = Canvas::getTextHeight(kLabelScale);
  if (!text.title.empty()) {
    // Centred over the plot, in the room that leaves on the narrower side.
    const int centre = (r.x0 + r.x1) / 2;
    const int room = 2 * std::min(centre, canvas->getWidth() - centre) - 2 * kPad;
    canvas->drawText(centre, r.y0 - kPad - 2, text.title, kBlack, titleScale(text.title, room), HAlign::kCenter,
                     VAlign::kBottom);
  }
  if (!text.x_title.empty()) {
    canvas->drawText((r.x0 + r.x1) / 2, r.y1 + 6 + kPad / 2 + text_height + kPad, text.x_title, kBlack, kLabelScale,
                     HAlign::kCenter, VAlign::kTop);
  }
  if (!text.y_title.empty()) {
    int label_width = 0;
    for (double value : y_ticks.values) {
      label_width = std::max(label_width, Canvas::getTextWidth(formatTickLabel(value, y_ticks.step), kLabelScale));
    }
    const int x = r.x0 - 6 - kPad / 2 - label_width - kPad - text_height / 2;
    canvas->drawTextUp(x, (r.y0 + r.y1) / 2, text.y_title, kBlack, kLabelScale);
  }
  return area;
}

PixelRect calcLegendRect(const PlotArea& area, const std::vector<LegendEntry>& entries, LegendCorner corner) {
  int label_width = 0;
  for (const LegendEntry& entry : entries) {
    label_width = std::max(label_width, Canvas::getTextWidth(entry.label, kLabelScale));
  }
  const int line_height = Canvas::getTextHeight(kLabelScale) + 6;
  const int width = kPad + 30 + kPad + label_width + kPad;
  const int height = kPad + static_cast<int>(entries.size()) * line_height - 6 + kPad;
  const PixelRect& r = area.rect;
  const bool right = corner == LegendCorner::kTopRight || corner == LegendCorner::kBottomRight;
  const bool top = corner == LegendCorner::kTopRight || corner == LegendCorner::kTopLeft;
  const int x0 = right ? r.x1 - kPad - width : r.x0 + kPad;
  const int y0 = top ? r.y0 + kPad : r.y1 - kPad - height;
  return {x0, y0, x0 + width, y0 + height};
}

void drawLegend(Canvas* canvas, const PlotArea& area, const std::vector<LegendEntry>& entries, LegendCorner corner) {
  if (entries.empty()) return;
  const PixelRect box = calcLegendRect(area, entries, corner);
  canvas->fillRect(box, kWhite);
  canvas->strokeRect(box, {150, 150, 150}, 1);
  const int line_height = Canvas::getTextHeight(kLabelScale) + 6;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& entry = entries[i];
    const int top = box.y0 + kPad + static_cast<int>(i) * line_height;
    const double middle = top + Canvas::getTextHeight(kLabelScale) / 2.0;
    if (entry.filled_box) {
      canvas->fillRect({box.x0 + kPad + 8, top, box.x0 + kPad + 22, top + Canvas::getTextHeight(kLabelScale)},
                       entry.colour);
    } else {
      canvas->drawLine(box.x0 + kPad, middle, box.x0 + kPad + 30, middle, entry.colour, 3.0, entry.dashed ? 6.0 : 0.0);
    }
    canvas->drawText(box.x0 + kPad + 30 + kPad, top, entry.label, kBlack, kLabelScale);
  }
}

Rgb getSeriesColour(int k) {
  static constexpr std::array<Rgb, 8> kPalette = {{{0x00, 0x72, 0xB2},
                                                   {0xD5, 0x5E, 0x00},
                                                   {0x00, 0x9E, 0x73},
                                                   {0xCC, 0x79, 0xA7},
                                                   {0xE6, 0x9F, 0x00},
                                                   {0x56, 0xB4, 0xE9},
                                                   {0x00, 0x00, 0x00},
                                                   {0xB8, 0xA8, 0x00}}};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<std::size_t>(((k % n) + n) % n)];
}

}  // namespace jawsim::plugin::report
