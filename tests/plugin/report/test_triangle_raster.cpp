// The triangle scan conversion: pixel counts by lattice-point counting, shared edges and
// vertices covered exactly once, barycentric weights that reproduce a linear function.
#include "jawsim/plugin/report/triangle_raster.h"

#include <gtest/gtest.h>

#include <vector>

namespace jawsim::plugin::report {
namespace {

using Eigen::Vector2d;

TEST(TriangleRaster, ARightTriangleCoversTheLatticeCountOfItsCentres) {
  // Legs 20 px from (0.25, 0.25): centre (i + 0.5, j + 0.5) is inside iff i + j + 0.5 < 20, i.e.
  // i + j <= 19, which holds for 1 + 2 + ... + 20 = 210 centres (no centre lies on an edge).
  for (bool reversed : {false, true}) {
    int count = 0;
    const Vector2d a(0.25, 0.25), b(20.25, 0.25), c(0.25, 20.25);
    auto counter = [&](int x, int y, double, double, double) {
      ++count;
      EXPECT_LE(x + y, 19);
    };
    if (reversed) {
      rasterizeTriangle(a, c, b, 64, 64, counter);
    } else {
      rasterizeTriangle(a, b, c, 64, 64, counter);
    }
    EXPECT_EQ(count, 210) << (reversed ? "clockwise" : "counter-clockwise");
  }
}

TEST(TriangleRaster, AClippedTriangleCoversOnlyTheCanvas) {
  int count = 0;
  rasterizeTriangle(Vector2d(-50, -50), Vector2d(150, -50), Vector2d(-50, 150), 10, 10,
                    [&](int x, int y, double, double, double) {
                      ++count;
                      EXPECT_TRUE(x >= 0 && x < 10 && y >= 0 && y < 10);
                    });
  EXPECT_EQ(count, 100);  // the hypotenuse x + y = 100 passes outside the 10 x 10 canvas
}

TEST(TriangleRaster, TrianglesSharingEdgesAndVerticesCoverEachPixelOnce) {
  // A 10 x 10 grid of squares with corners ON pixel centres, each split into two triangles,
  // the diagonals alternating: every centre on an inner edge or vertex must be claimed by
  // exactly one triangle; centres strictly inside the union [0.5, 10.5]^2 all exactly once.
  const int n = 12;
  std::vector<int> hits(static_cast<std::size_t>(n * n), 0);
  auto counter = [&](int x, int y, double, double, double) { ++hits[static_cast<std::size_t>(y * n + x)]; };
  for (int i = 0; i < 10; ++i) {
    for (int j = 0; j < 10; ++j) {
      const Vector2d p00(i + 0.5, j + 0.5), p10(i + 1.5, j + 0.5), p01(i + 0.5, j + 1.5), p11(i + 1.5, j + 1.5);
      if ((i + j) % 2 == 0) {
        rasterizeTriangle(p00, p10, p11, n, n, counter);
        rasterizeTriangle(p00, p11, p01, n, n, counter);
      } else {
        rasterizeTriangle(p00, p10, p01, n, n, counter);
        rasterizeTriangle(p10, p11, p01, n, n, counter);
      }
    }
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const int h = hits[static_cast<std::size_t>(y * n + x)];
      EXPECT_LE(h, 1) << "pixel (" << x << ", " << y << ") drawn twice";
      if (x >= 1 && x <= 9 && y >= 1 && y <= 9) {
        EXPECT_EQ(h, 1) << "pixel (" << x << ", " << y << ") left out";
      }
    }
  }
}

TEST(TriangleRaster, WeightsReproduceALinearFunctionAndDegenerateTrianglesCoverNothing) {
  const Vector2d a(3.1, 2.2), b(40.7, 9.3), c(12.4, 33.9);
  auto f = [](const Vector2d& p) { return 2 * p.x() - 3 * p.y() + 1; };
  int count = 0;
  rasterizeTriangle(a, b, c, 64, 64, [&](int x, int y, double w0, double w1, double w2) {
    ++count;
    EXPECT_NEAR(w0 + w1 + w2, 1.0, 1e-12);
    EXPECT_GE(std::min({w0, w1, w2}), 0.0);
    EXPECT_NEAR(w0 * f(a) + w1 * f(b) + w2 * f(c), f(Vector2d(x + 0.5, y + 0.5)), 1e-9);
  });
  // The area is 1/2 |(b − a) × (c − a)| ≈ 634 px²; the count of centres is close to it.
  const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  EXPECT_NEAR(count, area, 0.1 * area);
  int degenerate = 0;
  rasterizeTriangle(a, b, a + 2 * (b - a), 64, 64, [&](int, int, double, double, double) { ++degenerate; });
  EXPECT_EQ(degenerate, 0);
}

}  // namespace
}  // namespace jawsim::plugin::report
