#pragma once
/// @file
/// Canvas: an 8-bit RGB raster with the few drawing operations the report's charts need
/// (rectangles, anti-aliased lines, discs, 5×7 bitmap text horizontal and rotated), and its
/// PNG output. Pixel (x, y) covers [x, x+1) × [y, y+1), y pointing down; pixel centres are
/// at (x + 0.5, y + 0.5).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace jawsim::plugin::report {

/// An sRGB colour, 8 bits per channel.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& other) const { return r == other.r && g == other.g && b == other.b; }
  bool operator!=(const Rgb& other) const { return !(*this == other); }
};

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kBlack{0, 0, 0};

/// A pixel rectangle [x0, x1) × [y0, y1).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int getWidth() const { return x1 - x0; }
  int getHeight() const { return y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBottom };

class Canvas {
 public:
  /// A width × height canvas filled with `background`. Throws std::invalid_argument for a
  /// non-positive size.
  Canvas(int width, int height, Rgb background = kWhite);

  int getWidth() const { return width_; }
  int getHeight() const { return height_; }
  /// The colour of pixel (x, y); throws std::out_of_range outside the canvas.
  Rgb getPixel(int x, int y) const;
  /// Sets pixel (x, y); does nothing outside the canvas or the clip rectangle.
  void setPixel(int x, int y, Rgb colour);
  /// Mixes `colour` into pixel (x, y) with weight `coverage` in [0, 1] (clamped), as setPixel.
  void blendPixel(int x, int y, Rgb colour, double coverage);

  /// Restricts every later drawing to `clip` (intersected with the canvas).
  void setClip(const PixelRect& clip);
  /// Lifts the restriction of setClip.
  void resetClip();

  void fillRect(const PixelRect& rect, Rgb colour);
  /// The outline of `rect`, `thickness` pixels wide, inside the rectangle.
  void strokeRect(const PixelRect& rect, Rgb colour, int thickness = 1);
  /// An anti-aliased straight line from (x0, y0) to (x1, y1) [px, continuous coordinates],
  /// `width_px` wide with round caps: each pixel is covered by clamp(w/2 + 1/2 − d, 0, 1), d the
  /// distance of its centre from the segment. `dash_px` > 0 draws dashes and gaps of that length.
  void drawLine(double x0, double y0, double x1, double y1, Rgb colour, double width_px = 1.0, double dash_px = 0);
  /// An anti-aliased polyline through (xs[i], ys[i]) [px] as drawLine, the dash pattern running
  /// on along the whole line (not restarting at every vertex); a non-finite point breaks it.
  void drawPolyline(const std::vector<double>& xs, const std::vector<double>& ys, Rgb colour, double width_px = 1.0,
                    double dash_px = 0);
  /// A filled, anti-aliased disc.
  void fillCircle(double cx, double cy, double radius_px, Rgb colour);

  /// Draws `text` in the 5×7 font, each font pixel a `scale` × `scale` block, anchored at
  /// (x, y) by the alignments (kLeft: x is the left edge; kTop: y is the top edge).
  void drawText(int x, int y, const std::string& text, Rgb colour, int scale = 2, HAlign h = HAlign::kLeft,
                VAlign v = VAlign::kTop);
  /// Draws `text` rotated 90° counter-clockwise (reading upwards), centred on (x, y).
  void drawTextUp(int x, int y, const std::string& text, Rgb colour, int scale = 2);
  /// The width [px] of `text` at `scale` (no trailing spacing column).
  static int getTextWidth(const std::string& text, int scale);
  /// The height [px] of a line of text at `scale`.
  static int getTextHeight(int scale);

  /// The pixels, 3 bytes (R, G, B) each, row by row from the top.
  const std::vector<std::uint8_t>& getPixels() const { return pixels_; }
  /// Writes the canvas as a PNG file atomically (see writePngFile).
  void writePng(const std::filesystem::path& path) const;

 private:
  /// One solid dash of drawLine.
  void drawSegment(double x0, double y0, double x1, double y1, Rgb colour, double width_px);

  int width_, height_;
  std::vector<std::uint8_t> pixels_;
  PixelRect clip_;
};

}  // namespace jawsim::plugin::report
