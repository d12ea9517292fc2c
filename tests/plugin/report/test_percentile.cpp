// Percentiles by linear interpolation between order statistics, against hand-computed values.
#include "jawsim/plugin/report/percentile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace jawsim::plugin::report {
namespace {

TEST(Percentile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> values = {11, 3, 1, 2, 4, 5, 6, 7, 8, 9, 10};  // 1..11 shuffled
  EXPECT_DOUBLE_EQ(calcPercentile(values, 0.9), 10);   // h = 9 → v_9 = 10
  EXPECT_DOUBLE_EQ(calcPercentile(values, 0.95), 10.5);  // h = 9.5
  EXPECT_DOUBLE_EQ(calcPercentile(values, 0), 1);
  EXPECT_DOUBLE_EQ(calcPercentile(values, 1), 11);
  EXPECT_DOUBLE_EQ(calcPercentile({4, NAN, 2}, 0.5), 3);
  EXPECT_TRUE(std::isnan(calcPercentile({}, 0.5)));
  EXPECT_THROW(calcPercentile(values, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace jawsim::plugin::report
