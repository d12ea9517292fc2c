// The charts: nice ticks (Heckbert's algorithm by hand), tick labels, a series drawn where the
// axes map it, equal scales for paths, bars in proportion to their values, failures marked.
#include <gtest/gtest.h>

#include <cmath>

#include "jawsim/plugin/report/bar_chart.h"
#include "jawsim/plugin/report/line_chart.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {
namespace {

int countColour(const Canvas& canvas, Rgb colour, const PixelRect& where) {
  int count = 0;
  for (int y = where.y0; y < where.y1; ++y) {
    for (int x = where.x0; x < where.x1; ++x) count += canvas.getPixel(x, y) == colour;
  }
  return count;
}

TEST(PlotAxes, NiceTicksFollowHeckbert) {
  // [0, 0.73], 6 ticks: range nice(0.73) = 1, step nice(1/5 = 0.2) = 0.2 → 0, 0.2, ..., 0.8.
  AxisTicks t = calcNiceTicks(0, 0.73, 6);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_NEAR(t.hi, 0.8, 1e-12);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_NEAR(t.values[3], 0.6, 1e-12);
  // [−3.2, 41]: range nice(44.2) = 50, step nice(10) = 10 → −10 ... 50.
  t = calcNiceTicks(-3.2, 41, 6);
  EXPECT_DOUBLE_EQ(t.step, 10);
  EXPECT_DOUBLE_EQ(t.lo, -10);
  EXPECT_DOUBLE_EQ(t.hi, 50);
  EXPECT_EQ(t.values.size(), 7u);
  // Kept range: only the multiples inside.
  t = calcNiceTicks(-3.2, 41, 6, false);
  EXPECT_DOUBLE_EQ(t.lo, -3.2);
  ASSERT_EQ(t.values.size(), 5u);
  EXPECT_DOUBLE_EQ(t.values.front(), 0);
  EXPECT_DOUBLE_EQ(t.values.back(), 40);
  // A constant series still gets a range.
  t = calcNiceTicks(5, 5);
  EXPECT_LT(t.lo, 5);
  EXPECT_GT(t.hi, 5);
  t = calcNiceTicks(NAN, 1);
  EXPECT_DOUBLE_EQ(t.lo, 0);
  EXPECT_DOUBLE_EQ(t.hi, 1);
}

TEST(PlotAxes, TickLabelsHaveTheDecimalsOfTheStep) {
  EXPECT_EQ(formatTickLabel(2.5, 0.5), "2.5");
  EXPECT_EQ(formatTickLabel(40, 20), "40");
  EXPECT_EQ(formatTickLabel(0.30000000000000004, 0.1), "0.3");
  EXPECT_EQ(formatTickLabel(-0.2, 0.1), "-0.2");
  EXPECT_EQ(formatTickLabel(1e-17, 0.1), "0");
  EXPECT_EQ(formatTickLabel(0.004, 0.002), "0.004");
}

TEST(LineChart, ASeriesIsDrawnWhereTheAxesMapIt) {
  LineChart chart;
  chart.text = {"gap", "time [s]", "gap [mm]"};
  const Rgb colour = getSeriesColour(1);
  chart.series.push_back({"gap", {0, 0.5, 1.0}, {0, 10, 20}, colour});
  const Canvas canvas = renderLineChart(chart, 900, 600);
  const PlotArea area = calcLineChartArea(chart, {0, 0, 900, 600});
  EXPECT_GT(area.rect.getWidth(), 600);
  EXPECT_GT(area.rect.getHeight(), 400);
  // The point (0.5, 10) is on the line: its pixel has the series colour.
  const int x = static_cast<int>(area.toPixelX(0.5)), y = static_cast<int>(area.toPixelY(10));
  EXPECT_EQ(canvas.getPixel(x, y), colour);
  // Far from the line, inside the plot, there is none of it.
  EXPECT_EQ(countColour(canvas, colour,
                        {static_cast<int>(area.toPixelX(0.6)), static_cast<int>(area.toPixelY(5)),
                         static_cast<int>(area.toPixelX(0.9)), static_cast<int>(area.toPixelY(2))}),
            0);
  EXPECT_GT(countColour(canvas, colour, area.rect), 500);
}

TEST(LineChart, PathsGetEqualScalesOnBothAxes) {
  LineChart chart;
  chart.text = {"path", "anterior [mm]", "superior [mm]"};
  chart.equal_aspect = true;
  chart.series.push_back({"incisor", {0, 2, 5}, {0, -10, -30}, getSeriesColour(0), false, true});
  const PlotArea area = calcLineChartArea(chart, {0, 0, 900, 600});
  const double px_per_x = area.rect.getWidth() / (area.x.hi - area.x.lo);
  const double px_per_y = area.rect.getHeight() / (area.y.hi - area.y.lo);
  EXPECT_NEAR(px_per_x / px_per_y, 1.0, 1e-9);
  EXPECT_LE(area.y.lo, -30);
  EXPECT_GE(area.y.hi, 0);
  EXPECT_LE(area.x.lo, 0);
  EXPECT_GE(area.x.hi, 5);
  for (double v : area.x.values) EXPECT_NEAR(std::remainder(v, area.x.step), 0, 1e-9);
}

TEST(BarChart, BarsAreInProportionAndFailuresAreMarked) {
  BarChart chart;
  chart.text = {"max gap", "", "gap [mm]"};
  chart.bars = {{"a", 10}, {"b", 20, false, true}, {"c", NAN, true}, {"d", NAN}};
  chart.reference_lines.push_back({30, "paper", {90, 90, 90}});
  const Canvas canvas = renderBarChart(chart, 900, 600);
  // Column heights of the two bar colours along each bar's centre.
  auto height = [&](Rgb colour) {
    int best = 0;
    for (int x = 0; x < 900; ++x) {
      int column = 0;
      for (int y = 0; y < 600; ++y) column += canvas.getPixel(x, y) == colour;
      best = std::max(best, column);
    }
    return best;
  };
  const int a = height(kBarColour), b = height(kHighlightedBarColour);
  ASSERT_GT(a, 50);
  EXPECT_NEAR(static_cast<double>(b) / a, 2.0, 0.05);
  int failed = 0;
  for (int y = 0; y < 600; ++y) {
    for (int x = 0; x < 900; ++x) failed += canvas.getPixel(x, y) == kFailedColour;
  }
  EXPECT_GT(failed, 100);  // the cross, "failed" and the red label
}

}  // namespace
}  // namespace jawsim::plugin::report
