#pragma once
/// @file
/// Exact closest point on a triangle to a query point, with barycentric coordinates and the
/// Voronoi feature (vertex, edge or face) it lies on.
///
/// Source: C. Ericson, "Real-Time Collision Detection", Morgan Kaufmann 2004, §5.1.5
/// (ClosestPtPointTriangle). The point is classified against the 7 Voronoi regions of the
/// triangle using only dot products; no square roots and no iteration. Inline because it is the
/// innermost call of every BVH proximity query.

#include <cmath>

#include <Eigen/Core>

namespace jawsim::fem {

/// The Voronoi region of a triangle (a, b, c) that a closest point lies in.
enum class TriangleFeature {
  kVertexA,
  kVertexB,
  kVertexC,
  kEdgeAB,
  kEdgeBC,
  kEdgeCA,
  kFace,  ///< strictly inside the triangle: the closest point is the projection on its plane.
};

/// Result of `calcClosestPointOnTriangle`.
struct TriangleClosestPoint {
  Eigen::Vector3d point;        ///< closest point on the (closed) triangle, same units as input.
  Eigen::Vector3d barycentric;  ///< (u, v, w) with point = u a + v b + w c, u + v + w = 1, all ≥ 0 (up to rounding).
  TriangleFeature feature;      ///< the Voronoi region of the query point.
};

namespace internal {

/// Closest point on segment [a, b]; t ∈ [0, 1] with point = a + t (b − a). A zero-length
/// segment returns t = 0.
inline double calcClosestSegmentParameter(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (!(length_squared > 0.0)) return 0.0;
  const double t = ab.dot(p - a) / length_squared;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

/// Closest point on the three edges of (a, b, c), for degenerate (collinear or coincident)
/// triangles, where the face region has no meaning.
inline TriangleClosestPoint calcClosestPointOnTriangleEdges(const Eigen::Vector3d& p,
                                                            const Eigen::Vector3d& a,
                                                            const Eigen::Vector3d& b,
                                                            const Eigen::Vector3d& c) {
  const double t_ab = calcClosestSegmentParameter(p, a, b);
  const double t_bc = calcClosestSegmentParameter(p, b, c);
  const double t_ca = calcClosestSegmentParameter(p, c, a);
  const Eigen::Vector3d on_ab = a + t_ab * (b - a);
  const Eigen::Vector3d on_bc = b + t_bc * (c - b);
  const Eigen::Vector3d on_ca = c + t_ca * (a - c);
  const double d_ab = (p - on_ab).squaredNorm();
  const double d_bc = (p - on_bc).squaredNorm();
  const double d_ca = (p - on_ca).squaredNorm();
  if (d_ab <= d_bc && d_ab <= d_ca) {
    return {on_ab, Eigen::Vector3d(1.0 - t_ab, t_ab, 0.0), TriangleFeature::kEdgeAB};
  }
  if (d_bc <= d_ca) return {on_bc, Eigen::Vector3d(0.0, 1.0 - t_bc, t_bc), TriangleFeature::kEdgeBC};
  return {on_ca, Eigen::Vector3d(t_ca, 0.0, 1.0 - t_ca), TriangleFeature::kEdgeCA};
}

}  // namespace internal

/// Closest point to `p` on the closed triangle (a, b, c) (Ericson 2004, §5.1.5), exact up to
/// rounding. Units are those of the input. Any vertex order works; the barycentrics refer to
/// the order given.
///
/// Degenerate triangles (collinear or coincident vertices, |ab × ac|² ≤ 1e-24 |ab|²|ac|²)
/// have no interior: for them the closest point on the three edges is returned. For nearly
/// degenerate triangles (sin² of the angle at a below 1e-8) the face-region projection is
/// ill-conditioned, so it is also compared with the edges and the closer point wins. Inputs
/// must be finite (not checked here: this is the hot inner call; TriangleBvh checks its mesh).
inline TriangleClosestPoint calcClosestPointOnTriangle(const Eigen::Vector3d& p,
                                                       const Eigen::Vector3d& a,
                                                       const Eigen::Vector3d& b,
                                                       const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return {a, Eigen::Vector3d(1.0, 0.0, 0.0), TriangleFeature::kVertexA};

  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return {b, Eigen::Vector3d(0.0, 1.0, 0.0), TriangleFeature::kVertexB};

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return {a + v * ab, Eigen::Vector3d(1.0 - v, v, 0.0), TriangleFeature::kEdgeAB};
  }

  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return {c, Eigen::Vector3d(0.0, 0.0, 1.0), TriangleFeature::kVertexC};

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return {a + w * ac, Eigen::Vector3d(1.0 - w, 0.0, w), TriangleFeature::kEdgeCA};
  }

  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + w * (c - b), Eigen::Vector3d(0.0, 1.0 - w, w), TriangleFeature::kEdgeBC};
  }

  // Face region. va + vb + vc = |ab|²|ac|² − (ab·ac)² = |ab × ac|² (Lagrange's identity), so
  // its size relative to |ab|²|ac|² is sin² of the angle at a: the conditioning of the solve.
  const double denominator = va + vb + vc;
  const double scale = ab.squaredNorm() * ac.squaredNorm();
  if (!(denominator > 1e-24 * scale)) return internal::calcClosestPointOnTriangleEdges(p, a, b, c);
  const double v = vb / denominator;
  const double w = vc / denominator;
  TriangleClosestPoint face{a + v * ab + w * ac, Eigen::Vector3d(1.0 - v - w, v, w),
                            TriangleFeature::kFace};
  if (denominator < 1e-8 * scale) {
    const TriangleClosestPoint edge = internal::calcClosestPointOnTriangleEdges(p, a, b, c);
    if ((p - edge.point).squaredNorm() < (p - face.point).squaredNorm()) return edge;
  }
  return face;
}

}  // namespace jawsim::fem
