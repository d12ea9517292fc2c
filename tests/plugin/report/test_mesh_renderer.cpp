// The surface renderer: a quad of known colour covers its exact pixel area, the z-buffer keeps
// the nearer of two overlapping triangles from either side and in either drawing order, the
// value is interpolated across a triangle, and the light shades it by |n·l|.
#include "jawsim/plugin/report/mesh_renderer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace jawsim::plugin::report {
namespace {

/// A rectangle [x0, x1] × [y0, y1] at height z (G, m) as two triangles, normals +z.
fem::TriMesh makeRectangle(double x0, double x1, double y0, double y1, double z) {
  fem::TriMesh mesh;
  mesh.vertices.resize(3, 4);
  mesh.vertices << x0, x1, x1, x0, y0, y0, y1, y1, z, z, z, z;
  mesh.triangles.resize(3, 2);
  mesh.triangles << 0, 0, 1, 2, 2, 3;
  return mesh;
}

int countColour(const Canvas& canvas, Rgb colour) {
  int count = 0;
  for (int y = 0; y < canvas.getHeight(); ++y) {
    for (int x = 0; x < canvas.getWidth(); ++x) count += canvas.getPixel(x, y) == colour;
  }
  return count;
}

const SurfaceShading kHeadOn{Eigen::Vector3d(0, 0, 1), 0.45};  // light from the viewer: shade 1

TEST(MeshRenderer, ViewsAreRightHandedAndLookAlongTheVerticalAxis) {
  for (ViewDirection direction : {ViewDirection::kSuperior, ViewDirection::kInferior}) {
    const OrthographicView view = getOrthographicView(direction);
    EXPECT_TRUE(view.right.cross(view.up).isApprox(view.toward_viewer));
    EXPECT_DOUBLE_EQ(std::abs(view.toward_viewer.z()), 1.0);
    EXPECT_DOUBLE_EQ(view.up.y(), -1.0);  // anterior (−y) up in both views
  }
  EXPECT_DOUBLE_EQ(getOrthographicView(ViewDirection::kSuperior).right.x(), -1.0);  // subject's right to the right
  EXPECT_DOUBLE_EQ(getOrthographicView(ViewDirection::kInferior).right.x(), 1.0);
}

TEST(MeshRenderer, AQuadOfKnownColourCoversItsPixelArea) {
  // 10 mm × 5 mm at 10 px/mm, centred in a 200 × 200 viewport: edges on pixel boundaries, so
  // exactly 100 × 50 pixel centres are inside.
  const fem::TriMesh quad = makeRectangle(0.001, 0.011, 0.002, 0.007, 0.0);
  const Eigen::VectorXd values = Eigen::VectorXd::Zero(4);
  for (ViewDirection direction : {ViewDirection::kSuperior, ViewDirection::kInferior}) {
    Canvas canvas(240, 220);
    DepthBuffer depth(240, 220);
    const OrthographicView view = getOrthographicView(direction);
    const PixelRect viewport{20, 10, 220, 210};
    const ViewportMapping mapping = calcCentredMapping(calcScreenBounds(quad, view), viewport, 1e4);
    renderSurfaceField(&canvas, &depth, viewport, mapping, view, quad, values, {0, 1}, kHeadOn);
    EXPECT_EQ(countColour(canvas, mapViridis(0)), 5000);
    EXPECT_EQ(countColour(canvas, kWhite), 240 * 220 - 5000);
    EXPECT_EQ(canvas.getPixel(120, 110), mapViridis(0));  // the viewport's centre
    EXPECT_EQ(canvas.getPixel(69, 110), kWhite);          // 50 px left of it is outside
    EXPECT_EQ(canvas.getPixel(70, 110), mapViridis(0));
  }
  // Only the viewport is touched, though the quad is larger than it.
  Canvas canvas(100, 100);
  DepthBuffer depth(100, 100);
  const OrthographicView view = getOrthographicView(ViewDirection::kSuperior);
  const PixelRect viewport{10, 10, 30, 40};
  renderSurfaceField(&canvas, &depth, viewport, calcCentredMapping(calcScreenBounds(quad, view), viewport, 1e5), view,
                     quad, values, {0, 1}, kHeadOn);
  EXPECT_EQ(countColour(canvas, mapViridis(0)), 20 * 30);
}

TEST(MeshRenderer, TheDepthBufferKeepsTheNearerOfTwoOverlappingTriangles) {
  // Two 6 mm squares overlapping by half: the upper one (z = +1 mm) has the low colour, the
  // lower one (z = 0) the high colour. From above the upper one hides the overlap, from below
  // the lower one does, whichever is drawn first.
  fem::TriMesh upper = makeRectangle(0.000, 0.006, 0.0, 0.006, 0.001);
  fem::TriMesh lower = makeRectangle(0.003, 0.009, 0.0, 0.006, 0.000);
  fem::TriMesh both;
  both.vertices.resize(3, 8);
  both.vertices << upper.vertices, lower.vertices;
  for (bool upper_first : {true, false}) {
    both.triangles.resize(3, 4);
    if (upper_first) {
      both.triangles << upper.triangles, (lower.triangles.array() + 4).matrix();
    } else {
      both.triangles << (lower.triangles.array() + 4).matrix(), upper.triangles;
    }
    Eigen::VectorXd values(8);
    values << 0, 0, 0, 0, 1, 1, 1, 1;
    for (ViewDirection direction : {ViewDirection::kSuperior, ViewDirection::kInferior}) {
      Canvas canvas(200, 100);
      DepthBuffer depth(200, 100);
      const OrthographicView view = getOrthographicView(direction);
      const PixelRect viewport{0, 0, 200, 100};
      renderSurfaceField(&canvas, &depth, viewport, calcCentredMapping(calcScreenBounds(both, view), viewport, 1e4),
                         view, both, values, {0, 1}, kHeadOn);
      // 60 × 60 px squares overlapping in 30 × 60 px: the nearer one shows whole.
      const bool upper_near = direction == ViewDirection::kSuperior;
      EXPECT_EQ(countColour(canvas, mapViridis(upper_near ? 0 : 1)), 3600) << upper_first;
      EXPECT_EQ(countColour(canvas, mapViridis(upper_near ? 1 : 0)), 1800) << upper_first;
      EXPECT_EQ(depth.getDepth(100, 50), upper_near ? 0.001 : -0.0);
    }
  }
}

TEST(MeshRenderer, ValuesAreInterpolatedAcrossATriangleAndTheLightShades) {
  // A 20 mm square whose value rises linearly with x from 0 to 1: the pixel at column c shows
  // viridis of its centre's x (a linear field is reproduced exactly by the interpolation).
  const fem::TriMesh quad = makeRectangle(0.0, 0.020, 0.0, 0.020, 0.0);
  Eigen::VectorXd values(4);
  values << 0, 1, 1, 0;
  const OrthographicView view = getOrthographicView(ViewDirection::kInferior);  // right = +x
  const PixelRect viewport{0, 0, 200, 200};
  Canvas canvas(200, 200);
  DepthBuffer depth(200, 200);
  renderSurfaceField(&canvas, &depth, viewport, calcCentredMapping(calcScreenBounds(quad, view), viewport, 1e4), view,
                     quad, values, {0, 1}, kHeadOn);
  for (int x : {0, 37, 100, 163, 199}) {
    const Rgb expected = mapViridis((x + 0.5) / 200.0);
    const Rgb got = canvas.getPixel(x, 77);
    EXPECT_NEAR(got.r, expected.r, 1) << x;
    EXPECT_NEAR(got.g, expected.g, 1) << x;
    EXPECT_NEAR(got.b, expected.b, 1) << x;
  }
  // Light at 60° from the normal: shade = ambient + (1 − ambient) cos 60° = 0.45 + 0.275.
  Canvas lit(200, 200);
  DepthBuffer lit_depth(200, 200);
  const SurfaceShading oblique{Eigen::Vector3d(std::sin(M_PI / 3), 0, std::cos(M_PI / 3)), 0.45};
  renderSurfaceField(&lit, &lit_depth, viewport, calcCentredMapping(calcScreenBounds(quad, view), viewport, 1e4), view,
                     quad, Eigen::VectorXd::Ones(4), {0, 1}, oblique);
  const Rgb top = mapViridis(1);
  const double shade = 0.45 + 0.55 * 0.5;
  EXPECT_EQ(lit.getPixel(100, 100), (Rgb{static_cast<std::uint8_t>(std::lround(top.r * shade)),
                                         static_cast<std::uint8_t>(std::lround(top.g * shade)),
                                         static_cast<std::uint8_t>(std::lround(top.b * shade))}));
  EXPECT_THROW(renderSurfaceField(&lit, &lit_depth, viewport, {}, view, quad, Eigen::VectorXd::Ones(3), {0, 1}),
               std::invalid_argument);
}

}  // namespace
}  // namespace jawsim::plugin::report
