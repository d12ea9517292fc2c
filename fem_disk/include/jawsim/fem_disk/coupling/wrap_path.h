#pragma once
/// @file
/// Length of a ligament path from a point P to a point Q, straight or wrapped over an infinite
/// circular cylinder (the lineage's anterior disk ligament wraps over a cylinder of radius 4 mm
/// fixed to the mandible, ArtiSynth RigidCylinder / MultiPointSpring), with the length's
/// gradient with respect to both end points and its Hessian with respect to P. All in one
/// frame, the caller's (e.g. world) [m].
///
/// The shortest path around the cylinder (Garner & Pandy 2000, single cylinder): in the
/// cylinder frame (axis e3 through `center`), project P, Q onto the plane ⟂ e3 (P', Q' at radii
/// r_P, r_Q > ρ, angle Δα ∈ [0, π] between them). The tangent lines from P', Q' touch the circle
/// at half-angles β = acos(ρ/r) from the points' directions; if Δα ≤ β_P + β_Q the projected
/// segment misses the disc, so the 3-D segment misses the cylinder and the path is straight.
/// Otherwise it is tangent – helix – tangent around the short side (the side Q lies on as seen
/// from P, sign of P' × Q'), over the arc φ = Δα − β_P − β_Q. The tangent planes and the
/// cylinder unroll into one plane, where the path is a straight line, so
///   L = √(a² + Δz²),  a = t_P + ρ φ + t_Q,  t = √(r² − ρ²),  Δz = z_Q − z_P,
/// and the helix rises uniformly with the unrolled arc length.
///
/// Derivatives (analytic; the path is a geodesic, so by the envelope theorem the gradient with
/// respect to an end point is the unit tangent of the path there, pointing away from the path):
///   ∂L/∂P = ((a/L) e_P, −Δz/L) in cylinder coordinates, e_P = (P' − T'_P)/t_P;
///   ∂²L/∂P² = [(a/L) e_P⊥e_P⊥ᵀ/t_P + (Δz²/L³) e_P e_Pᵀ,  (aΔz/L³) e_P;  ·,  a²/L³]
/// (the tangent segment pivots about its tangent point: ∂e_P/∂P' = e_P⊥e_P⊥ᵀ/t_P). The length is
/// C¹ across the straight/wrapped transition (φ → 0 there), its Hessian jumps. At Δα = π exactly
/// (the segment through the axis) both sides are equally short; the path takes the
/// counter-clockwise one and the gradient jumps there.
/// An end point inside the cylinder (r ≤ ρ) has no tangent line: the path is then taken straight
/// and `endpoint_inside` is set (a configuration the model should not reach).

#include <Eigen/Core>

namespace jawsim::fem {

/// An infinite circular cylinder: a point on its axis, the axis direction and the radius.
struct WrapCylinder {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< [m]
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit
  double radius_m = 0;                               ///< ρ > 0
};

struct PathGeometry {
  double length_m = 0;
  Eigen::Vector3d dLength_dP = Eigen::Vector3d::Zero();  ///< unit vector [-]
  Eigen::Vector3d dLength_dQ = Eigen::Vector3d::Zero();  ///< unit vector [-]
  Eigen::Matrix3d d2Length_dP2 = Eigen::Matrix3d::Zero();  ///< [1/m], symmetric PSD
  bool wrapped = false;
  bool endpoint_inside = false;  ///< P or Q within the cylinder: straight path used
  double wrap_angle_rad = 0;     ///< φ (0 when straight)
  /// Where the path leaves P's tangent segment and joins Q's (on the cylinder; P and Q when straight).
  Eigen::Vector3d tangent_point_P = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangent_point_Q = Eigen::Vector3d::Zero();
};

/// The straight segment: L = |P − Q|, ∂L/∂P = u = (P − Q)/L, ∂²L/∂P² = (I − uuᵀ)/L.
/// Requires P ≠ Q (asserted: the direction is undefined).
PathGeometry calcStraightPath(const Eigen::Vector3d& P, const Eigen::Vector3d& Q);

/// The shortest path from P to Q that does not enter `cylinder` (see the file comment).
/// Requires a unit axis and ρ > 0 (asserted).
PathGeometry calcCylinderWrapPath(const Eigen::Vector3d& P, const Eigen::Vector3d& Q, const WrapCylinder& cylinder);

}  // namespace jawsim::fem
