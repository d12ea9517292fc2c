#pragma once
/// @file
/// Plane geometry of a straight cable segment A→B against an infinite cylinder, in the
/// cylinder's frame S (axis along S's z through S's origin). Pure functions, no Simbody: they
/// choose which side a ligament wraps on, give Simbody's CablePath its initial hints, and
/// detect lift-off, which Simbody 3.7 does not handle (see cable_ligament.h).
///
/// All of it works in the cross-section (the x–y plane of S): a straight segment touches the
/// infinite cylinder exactly when its projection passes within the radius of the axis.

#include <Eigen/Core>

namespace jawsim::plugin::ligament {

/// The side of the line A→B (projected on the cross-section) a cable wraps on: +1 for the
/// left (the side of ẑ × (B − A)), −1 for the right.
using WrapSide = int;

/// Signed offset [m] of the projected line A→B from the axis, measured toward `side`: the
/// straight cable touches the cylinder on that side while offset < radius, i.e. while
/// radius − offset > 0 (the "wrap clearance"). Points in S, metres. Returns NaN when the
/// projection of A→B has zero length (a segment parallel to the axis).
double calcLineOffsetTowardSide(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                WrapSide side);

/// The side on which a cable from A to B wraps the shorter way round: the side of the axis the
/// projected line passes on (+1 when the line passes exactly through the axis).
WrapSide calcShorterWrapSide(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S);

/// Distance [m] from the projected segment A–B (not its line) to the axis; the segment touches
/// the cylinder of that radius iff the distance is below the radius.
double calcSegmentDistanceToAxis(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S);

/// Initial guesses for Simbody's cable path over the cylinder, all in S [m].
struct CylinderWrapHints {
  Eigen::Vector3d near_point_S = Eigen::Vector3d::Zero();  ///< on the surface, on the wrap side, at the segment's mid-height
  Eigen::Vector3d p_hint_S = Eigen::Vector3d::Zero();      ///< where the cable from A meets the surface (2-D tangent point)
  Eigen::Vector3d q_hint_S = Eigen::Vector3d::Zero();      ///< where it leaves toward B
};

/// Hints for a cable A→B wrapping on `side` over a cylinder of `radius_m`: the 2-D tangent
/// points from A and B on that side, with the axial coordinate interpolated along the unrolled
/// path (exact for the geodesic), and the near point on the wrap side.
/// Requires A and B outside the cylinder in projection (|A_xy|, |B_xy| > radius).
CylinderWrapHints calcCylinderWrapHints(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                        double radius_m, WrapSide side);

/// Closed-form length [m] of the shortest cable A→B wrapped on `side` of the cylinder while
/// the straight line would cut it: two tangent segments and a helical arc, which unroll into
/// one straight line, so L = sqrt((t_A + R·θ + t_B)² + Δz²) with t the 2-D tangent lengths and
/// θ the arc angle. When the projected line clears the cylinder on `side` (θ ≤ 0), returns the
/// straight length |B − A|. A and B must lie outside the cylinder in projection.
double calcWrappedLength(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S, double radius_m,
                         WrapSide side);

}  // namespace jawsim::plugin::ligament
