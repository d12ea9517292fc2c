#include "jawsim/plugin/report/canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "jawsim/plugin/report/bitmap_font.h"
#include "jawsim/plugin/report/png_writer.h"

namespace jawsim::plugin::report {

Canvas::Canvas(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("Canvas: size " + std::to_string(width) + " x " + std::to_string(height) +
                                " must be positive");
  }
  pixels_.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  for (std::size_t i = 0; i < pixels_.size(); i += 3) {
    pixels_[i] = background.r;
    pixels_[i + 1] = background.g;
    pixels_[i + 2] = background.b;
  }
  resetClip();
}

Rgb Canvas::getPixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) {
    throw std::out_of_range("Canvas::getPixel(" + std::to_string(x) + ", " + std::to_string(y) + ") is outside");
  }
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
  return {pixels_[i], pixels_[i + 1], pixels_[i + 2]};
}

void Canvas::setPixel(int x, int y, Rgb colour) {
  if (!clip_.contains(x, y)) return;
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
  pixels_[i] = colour.r;
  pixels_[i + 1] = colour.g;
  pixels_[i + 2] = colour.b;
}

void Canvas::blendPixel(int x, int y, Rgb colour, double coverage) {
  if (!clip_.contains(x, y) || !(coverage > 0)) return;
  const double a = std::min(coverage, 1.0);
  const Rgb old = getPixel(x, y);
  auto mix = [a](std::uint8_t from, std::uint8_t to) {
    return static_cast<std::uint8_t>(std::lround(from + a * (static_cast<double>(to) - from)));
  };
  setPixel(x, y, {mix(old.r, colour.r), mix(old.g, colour.g), mix(old.b, colour.b)});
}

void Canvas::setClip(const PixelRect& clip) {
  clip_ = {std::max(clip.x0, 0), std::max(clip.y0, 0), std::min(clip.x1, width_), std::min(clip.y1, height_)};
}

void Canvas::resetClip() { clip_ = {0, 0, width_, height_}; }

void Canvas::fillRect(const PixelRect& rect, Rgb colour) {
  const int x0 = std::max(rect.x0, clip_.x0), x1 = std::min(rect.x1, clip_.x1);
  const int y0 = std::max(rect.y0, clip_.y0), y1 = std::min(rect.y1, clip_.y1);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) setPixel(x, y, colour);
  }
}

void Canvas::strokeRect(const PixelRect& rect, Rgb colour, int thickness) {
  fillRect({rect.x0, rect.y0, rect.x1, rect.y0 + thickness}, colour);
  fillRect({rect.x0, rect.y1 - thickness, rect.x1, rect.y1}, colour);
  fillRect({rect.x0, rect.y0, rect.x0 + thickness, rect.y1}, colour);
  fillRect({rect.x1 - thickness, rect.y0, rect.x1, rect.y1}, colour);
}

void Canvas::drawSegment(double x0, double y0, double x1, double y1, Rgb colour, double width_px) {
  const double half = 0.5 * width_px;
  const double reach = half + 1.0;
  const int ix0 = static_cast<int>(std::floor(std::min(x0, x1) - reach));
  const int ix1 = static_cast<int>(std::ceil(std::max(x0, x1) + reach));
  const int iy0 = static_cast<int>(std::floor(std::min(y0, y1) - reach));
  const int iy1 = static_cast<int>(std::ceil(std::max(y0, y1) + reach));
  const double dx = x1 - x0, dy = y1 - y0;
  const double length2 = dx * dx + dy * dy;
  for (int y = std::max(iy0, clip_.y0); y < std::min(iy1, clip_.y1); ++y) {
    for (int x = std::max(ix0, clip_.x0); x < std::min(ix1, clip_.x1); ++x) {
      const double px = x + 0.5 - x0, py = y + 0.5 - y0;
      const double t = length2 > 0 ? std::clamp((px * dx + py * dy) / length2, 0.0, 1.0) : 0.0;
      const double d = std::hypot(px - t * dx, py - t * dy);
      blendPixel(x, y, colour, half + 0.5 - d);
    }
  }
}

void Canvas::drawLine(double x0, double y0, double x1, double y1, Rgb colour, double width_px, double dash_px) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  // Far outside the canvas (a value off the axis range): clamp the work, not the geometry.
  if (std::max(std::abs(x0), std::abs(x1)) > 1e6 || std::max(std::abs(y0), std::abs(y1)) > 1e6) return;
  if (!(dash_px > 0)) {
    drawSegment(x0, y0, x1, y1, colour, width_px);
    return;
  }
  const double length = std::hypot(x1 - x0, y1 - y0);
  for (double s = 0; s < length; s += 2 * dash_px) {
    const double e = std::min(s + dash_px, length);
    drawSegment(x0 + (x1 - x0) * s / length, y0 + (y1 - y0) * s / length, x0 + (x1 - x0) * e / length,
                y0 + (y1 - y0) * e / length, colour, width_px);
  }
}

void Canvas::drawPolyline(const std::vector<double>& xs, const std::vector<double>& ys, Rgb colour, double width_px,
                          double dash_px) {
  const std::size_t n = std::min(xs.size(), ys.size());
  double phase = 0;  // arc length since the start of the current dash period [px]
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double x0 = xs[i], y0 = ys[i], x1 = xs[i + 1], y1 = ys[i + 1];
    if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) {
      phase = 0;
      continue;
    }
    if (!(dash_px > 0)) {
      drawLine(x0, y0, x1, y1, colour, width_px);
      continue;
    }
    const double length = std::hypot(x1 - x0, y1 - y0);
    double s = 0;
    while (s < length) {
      const bool on = phase < dash_px;
      const double run = std::min(length - s, (on ? dash_px : 2 * dash_px) - phase);
      if (on) {
        drawLine(x0 + (x1 - x0) * s / length, y0 + (y1 - y0) * s / length, x0 + (x1 - x0) * (s + run) / length,
                 y0 + (y1 - y0) * (s + run) / length, colour, width_px);
      }
      s += run;
      phase += run;
      if (phase >= 2 * dash_px) phase = 0;
    }
  }
}

void Canvas::fillCircle(double cx, double cy, double radius_px, Rgb colour) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !(radius_px >= 0 && radius_px < 1e4)) return;
  if (std::abs(cx) > 1e6 || std::abs(cy) > 1e6) return;  // far off the canvas, as drawLine
  const int x_lo = static_cast<int>(std::floor(cx - radius_px - 1)), x_hi = static_cast<int>(std::ceil(cx + radius_px + 1));
  const int y_lo = static_cast<int>(std::floor(cy - radius_px - 1)), y_hi = static_cast<int>(std::ceil(cy + radius_px + 1));
  for (int y = y_lo; y < y_hi; ++y) {
    for (int x = x_lo; x < x_hi; ++x) {
      blendPixel(x, y, colour, radius_px + 0.5 - std::hypot(x + 0.5 - cx, y + 0.5 - cy));
    }
  }
}

int Canvas::getTextWidth(const std::string& text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

int Canvas::getTextHeight(int scale) { return kGlyphHeight * scale; }

void Canvas::drawText(int x, int y, const std::string& text, Rgb colour, int scale, HAlign h, VAlign v) {
  const int width = getTextWidth(text, scale), height = getTextHeight(scale);
  const int left = h == HAlign::kLeft ? x : h == HAlign::kCenter ? x - width / 2 : x - width;
  const int top = v == VAlign::kTop ? y : v == VAlign::kMiddle ? y - height / 2 : y - height;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto& glyph = getGlyph(text[i]);
    const int glyph_left = left + static_cast<int>(i) * kGlyphAdvance * scale;
    for (int column = 0; column < kGlyphWidth; ++column) {
      for (int row = 0; row < kGlyphHeight; ++row) {
        if (((glyph[static_cast<std::size_t>(column)] >> row) & 1) == 0) continue;
        fillRect({glyph_left + column * scale, top + row * scale, glyph_left + (column + 1) * scale,
                  top + (row + 1) * scale},
                 colour);
      }
    }
  }
}

void Canvas::drawTextUp(int x, int y, const std::string& text, Rgb colour, int scale) {
  // Text space (u right along the text, v down) turned 90° counter-clockwise: (u, v) → (v, −u).
  const int width = getTextWidth(text, scale), height = getTextHeight(scale);
  const int u0 = -width / 2, v0 = -height / 2;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto& glyph = getGlyph(text[i]);
    for (int column = 0; column < kGlyphWidth; ++column) {
      for (int row = 0; row < kGlyphHeight; ++row) {
        if (((glyph[static_cast<std::size_t>(column)] >> row) & 1) == 0) continue;
        const int u = u0 + (static_cast<int>(i) * kGlyphAdvance + column) * scale;
        const int v = v0 + row * scale;
        // The block [u, u+scale) × [v, v+scale) goes to [x+v, x+v+scale) × (y−u−scale, y−u].
        fillRect({x + v, y - u - scale, x + v + scale, y - u}, colour);
      }
    }
  }
}

void Canvas::writePng(const std::filesystem::path& path) const { writePngFile(path, width_, height_, pixels_); }

}  // namespace jawsim::plugin::report
