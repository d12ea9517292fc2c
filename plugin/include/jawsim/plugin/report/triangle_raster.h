#pragma once
/// @file
/// Scan conversion of one triangle in pixel coordinates: the pixels whose centres lie inside,
/// with their barycentric weights (for depth and Gouraud interpolation). Edge functions
/// (J. Pineda, "A parallel algorithm for polygon rasterization", SIGGRAPH 1988) with a
/// tie-breaking rule for centres exactly on an edge, so that two triangles sharing an edge
/// cover each of its pixels exactly once: no gaps, no double coverage.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace jawsim::plugin::report {

/// 2 × the signed area of (a, b, c) in pixel coordinates (y down: positive when a → b → c turns
/// clockwise on screen).
inline double calcEdgeFunction(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
}

/// Whether a centre exactly on edge a → b belongs to this triangle (the triangle oriented so that
/// its edge functions are positive inside): d = b − a owns it when d.y > 0, or d.y = 0 and
/// d.x < 0. The neighbour across the edge traverses it as −d, which never passes the same test.
inline bool ownsEdge(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return d.y() > 0 || (d.y() == 0 && d.x() < 0);
}

/// Calls fragment(x, y, w0, w1, w2) for every pixel (x, y) of [0, width) × [0, height) whose
/// centre (x + 0.5, y + 0.5) lies inside the triangle (p0, p1, p2) [px], with the barycentric
/// weights w_k of the centre (w0 + w1 + w2 = 1; w_k = 1 at p_k). Either orientation; a
/// degenerate (zero-area) or non-finite triangle covers nothing.
template <typename Fragment>
void rasterizeTriangle(const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& p2, int width,
                       int height, Fragment&& fragment) {
  if (!p0.allFinite() || !p1.allFinite() || !p2.allFinite()) return;
  const double area2 = calcEdgeFunction(p0, p1, p2);
  if (area2 == 0) return;
  // Orient positively; the weights then follow the swapped corners.
  const bool flipped = area2 < 0;
  const Eigen::Vector2d& a = p0;
  const Eigen::Vector2d& b = flipped ? p2 : p1;
  const Eigen::Vector2d& c = flipped ? p1 : p2;
  const double area = std::abs(area2);
  const bool own_ab = ownsEdge(a, b), own_bc = ownsEdge(b, c), own_ca = ownsEdge(c, a);
  // The bounds are clamped as doubles before the casts (a huge finite corner would overflow int).
  const auto clampToPixels = [](double value, int last) { return static_cast<int>(std::clamp(value, -1.0, last + 1.0)); };
  const int x_lo = std::max(0, clampToPixels(std::floor(std::min({a.x(), b.x(), c.x()}) - 0.5), width - 1));
  const int x_hi = std::min(width - 1, clampToPixels(std::ceil(std::max({a.x(), b.x(), c.x()}) - 0.5), width - 1));
  const int y_lo = std::max(0, clampToPixels(std::floor(std::min({a.y(), b.y(), c.y()}) - 0.5), height - 1));
  const int y_hi = std::min(height - 1, clampToPixels(std::ceil(std::max({a.y(), b.y(), c.y()}) - 0.5), height - 1));
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) {
      const Eigen::Vector2d p(x + 0.5, y + 0.5);
      const double e_bc = calcEdgeFunction(b, c, p);  // weight of a
      const double e_ca = calcEdgeFunction(c, a, p);  // weight of b
      const double e_ab = calcEdgeFunction(a, b, p);  // weight of c
      if (e_bc < 0 || e_ca < 0 || e_ab < 0) continue;
      if ((e_bc == 0 && !own_bc) || (e_ca == 0 && !own_ca) || (e_ab == 0 && !own_ab)) continue;
      const double wa = e_bc / area, wb = e_ca / area, wc = e_ab / area;
      if (flipped) {
        fragment(x, y, wa, wc, wb);
      } else {
        fragment(x, y, wa, wb, wc);
      }
    }
  }
}

}  // namespace jawsim::plugin::report
