// The canvas and its font: glyph pixels drawn as scaled blocks, rotated text, rectangles,
// clipping, and anti-aliased lines whose ink matches their area.
#include "jawsim/plugin/report/canvas.h"

#include <gtest/gtest.h>

#include <bitset>
#include <cmath>

#include "jawsim/plugin/report/bitmap_font.h"

namespace jawsim::plugin::report {
namespace {

int countInk(const Canvas& canvas, Rgb ink) {
  int count = 0;
  for (int y = 0; y < canvas.getHeight(); ++y) {
    for (int x = 0; x < canvas.getWidth(); ++x) count += canvas.getPixel(x, y) == ink;
  }
  return count;
}

int countGlyphBits(const std::string& text) {
  int bits = 0;
  for (char c : text) {
    for (std::uint8_t column : getGlyph(c)) bits += static_cast<int>(std::bitset<8>(column).count());
  }
  return bits;
}

/// The bounding box of the pixels of colour `ink`.
PixelRect findInk(const Canvas& canvas, Rgb ink) {
  PixelRect box{canvas.getWidth(), canvas.getHeight(), -1, -1};
  for (int y = 0; y < canvas.getHeight(); ++y) {
    for (int x = 0; x < canvas.getWidth(); ++x) {
      if (canvas.getPixel(x, y) != ink) continue;
      box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x + 1), std::max(box.y1, y + 1)};
    }
  }
  return box;
}

TEST(Canvas, TextIsItsGlyphBitsInScaledBlocks) {
  const Rgb ink{200, 0, 0};
  for (int scale : {1, 2, 3}) {
    Canvas canvas(200, 60);
    canvas.drawText(5, 5, "kPa 0.5", ink, scale);
    EXPECT_EQ(countInk(canvas, ink), countGlyphBits("kPa 0.5") * scale * scale) << "scale " << scale;
    EXPECT_EQ(Canvas::getTextWidth("kPa 0.5", scale), (7 * kGlyphAdvance - 1) * scale);
    const PixelRect box = findInk(canvas, ink);
    EXPECT_EQ(box.x0, 5);
    EXPECT_LE(box.x1, 5 + Canvas::getTextWidth("kPa 0.5", scale));
    EXPECT_LE(box.y1, 5 + Canvas::getTextHeight(scale));
  }
  // Every printable character has ink, except the space; unprintable ones are '?'.
  for (char c = 33; c < 127; ++c) EXPECT_GT(countGlyphBits(std::string(1, c)), 0) << c;
  EXPECT_EQ(countGlyphBits(" "), 0);
  EXPECT_EQ(getGlyph('\n'), getGlyph('?'));
}

TEST(Canvas, UpwardTextIsTheSameInkTurnedAQuarter) {
  const Rgb ink{0, 0, 200};
  Canvas canvas(100, 200);
  canvas.drawTextUp(50, 100, "time [s]", ink, 2);
  EXPECT_EQ(countInk(canvas, ink), countGlyphBits("time [s]") * 4);
  const PixelRect box = findInk(canvas, ink);
  // The text runs upwards: tall and narrow, around the anchor.
  EXPECT_GT(box.getHeight(), 3 * box.getWidth());
  EXPECT_LE(box.getHeight(), Canvas::getTextWidth("time [s]", 2));
  EXPECT_NEAR(0.5 * (box.y0 + box.y1), 100, 8);
  EXPECT_NEAR(0.5 * (box.x0 + box.x1), 50, 8);
  // The first letter ('t') is at the bottom: its rows are the lowest ink.
  Canvas first(100, 200);
  first.drawTextUp(50, 100, "t       ", ink, 2);
  EXPECT_EQ(findInk(first, ink).y1, box.y1);
}

TEST(Canvas, RectanglesAndTheClipCountTheirPixels) {
  const Rgb ink{10, 200, 10};
  Canvas canvas(50, 40);
  canvas.fillRect({5, 6, 25, 16}, ink);
  EXPECT_EQ(countInk(canvas, ink), 200);
  canvas.setClip({0, 0, 15, 40});
  canvas.fillRect({10, 20, 30, 30}, ink);  // only x < 15 is drawn
  EXPECT_EQ(countInk(canvas, ink), 200 + 50);
  canvas.resetClip();
  canvas.strokeRect({30, 20, 40, 30}, ink, 1);
  EXPECT_EQ(countInk(canvas, ink), 250 + 36);
  EXPECT_THROW(canvas.getPixel(50, 0), std::out_of_range);
  canvas.setPixel(-1, 3, ink);  // ignored, no throw
}

TEST(Canvas, AnAntialiasedLineInksItsArea) {
  // Coverage summed over the pixels = ink area ≈ length × width + the round caps π w²/4.
  for (double width : {1.0, 3.0, 6.0}) {
    Canvas canvas(300, 300, kWhite);
    canvas.drawLine(20.3, 30.1, 260.7, 210.9, kBlack, width);
    double ink = 0;
    for (int y = 0; y < 300; ++y) {
      for (int x = 0; x < 300; ++x) ink += 1.0 - canvas.getPixel(x, y).r / 255.0;
    }
    const double length = std::hypot(260.7 - 20.3, 210.9 - 30.1);
    const double area = length * width + M_PI * width * width / 4;
    EXPECT_NEAR(ink, area, 0.04 * area + 2) << "width " << width;
  }
  // 280 px in dashes and gaps of 10 px: 14 dashes, each 10 × 2 px plus its caps (π px²).
  Canvas dashed(300, 50, kWhite);
  dashed.drawLine(10, 25.5, 290, 25.5, kBlack, 2.0, 10.0);
  double ink = 0;
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 300; ++x) ink += 1.0 - dashed.getPixel(x, y).r / 255.0;
  }
  const double dash_area = 14 * (10 * 2 + M_PI);
  EXPECT_NEAR(ink, dash_area, 0.04 * dash_area);
}

}  // namespace
}  // namespace jawsim::plugin::report
