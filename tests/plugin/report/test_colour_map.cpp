// The viridis colour map: its published endpoints, clamping, NaN, and its defining property,
// lightness rising monotonically; the value range's normalisation.
#include "jawsim/plugin/report/colour_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace jawsim::plugin::report {
namespace {

/// Relative luminance (ITU-R BT.709 on linearised sRGB).
double calcLuminance(Rgb c) {
  auto linear = [](std::uint8_t v) {
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
  };
  return 0.2126 * linear(c.r) + 0.7152 * linear(c.g) + 0.0722 * linear(c.b);
}

TEST(ColourMap, EndpointsAreViridisAndOutsideValuesClamp) {
  EXPECT_EQ(mapViridis(0.0), (Rgb{0x44, 0x01, 0x54}));
  EXPECT_EQ(mapViridis(1.0), (Rgb{0xFD, 0xE7, 0x25}));
  EXPECT_EQ(mapViridis(-3.0), mapViridis(0.0));
  EXPECT_EQ(mapViridis(7.0), mapViridis(1.0));
  EXPECT_EQ(mapViridis(std::numeric_limits<double>::quiet_NaN()), (Rgb{128, 128, 128}));
  // Halfway between two samples (k/9) is their rounded mean: #21908C between #26828E and #1F9E89.
  EXPECT_EQ(mapViridis(4.5 / 9), (Rgb{0x23, 0x90, 0x8C}));
}

TEST(ColourMap, LightnessRisesMonotonically) {
  double previous = -1;
  for (int k = 0; k <= 200; ++k) {
    const double luminance = calcLuminance(mapViridis(k / 200.0));
    EXPECT_GT(luminance, previous) << "at t = " << k / 200.0;
    previous = luminance;
  }
}

TEST(ColourMap, RangeNormalises) {
  const ColourRange range{-100, 300};
  EXPECT_DOUBLE_EQ(range.normalise(-100), 0);
  EXPECT_DOUBLE_EQ(range.normalise(100), 0.5);
  EXPECT_DOUBLE_EQ(range.normalise(900), 1);
  EXPECT_DOUBLE_EQ(range.normalise(-900), 0);
  EXPECT_TRUE(std::isnan(range.normalise(std::numeric_limits<double>::quiet_NaN())));
  EXPECT_DOUBLE_EQ((ColourRange{5, 5}).normalise(7), 0);
}

}  // namespace
}  // namespace jawsim::plugin::report
