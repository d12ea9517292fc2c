#include "jawsim/plugin/ligament/cylinder_wrap_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>


#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::ligament {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The 2-D tangent construction on one side: tangent points T_A, T_B (angles about the axis),
// tangent lengths t_A, t_B, and the arc angle θ ≥ 0 travelled from T_A to T_B.
struct PlanarWrap {
  double angle_a = 0, angle_b = 0;  // polar angles of T_A, T_B
  double tangent_a = 0, tangent_b = 0;
  double arc = 0;
  double direction = 0;  // +1: counter-clockwise about +z from T_A to T_B, −1: clockwise
};

PlanarWrap calcPlanarWrap(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S, double radius,
                          WrapSide side) {
  const double da = std::hypot(a_S.x(), a_S.y());
  const double db = std::hypot(b_S.x(), b_S.y());
  JAWSIM_ASSERT(da > radius && db > radius);
  PlanarWrap w;
  // Wrapping on the left of A→B means travelling clockwise about +z (think of a cable over
  // the top of a post from the left to the right), on the right counter-clockwise.
  w.direction = side > 0 ? -1.0 : 1.0;
  const double beta_a = std::acos(radius / da), beta_b = std::acos(radius / db);
  w.angle_a = std::atan2(a_S.y(), a_S.x()) + w.direction * beta_a;
  w.angle_b = std::atan2(b_S.y(), b_S.x()) - w.direction * beta_b;
  w.tangent_a = std::sqrt(da * da - radius * radius);
  w.tangent_b = std::sqrt(db * db - radius * radius);
  double arc = std::fmod(w.direction * (w.angle_b - w.angle_a), 2 * kPi);
  if (arc < 0) arc += 2 * kPi;
  // Rounding at a tangency can leave 2π − ε for what is a zero arc.
  if (arc > 2 * kPi - 1e-9) arc = 0;
  w.arc = arc;
  return w;
}

}  // namespace

double calcLineOffsetTowardSide(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                WrapSide side) {
  const Eigen::Vector2d a = a_S.head<2>(), d = (b_S - a_S).head<2>();
  const double length = d.norm();
  if (!(length > 0)) return std::numeric_limits<double>::quiet_NaN();
  const Eigen::Vector2d left(-d.y() / length, d.x() / length);  // ẑ × d, normalised
  return (side > 0 ? 1.0 : -1.0) * a.dot(left);
}

WrapSide calcShorterWrapSide(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S) {
  return calcLineOffsetTowardSide(a_S, b_S, +1) >= 0 ? +1 : -1;
}

double calcSegmentDistanceToAxis(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S) {
  const Eigen::Vector2d a = a_S.head<2>(), d = (b_S - a_S).head<2>();
  const double length_squared = d.squaredNorm();
  const double t = length_squared > 0 ? std::clamp(-a.dot(d) / length_squared, 0.0, 1.0) : 0.0;
  return (a + t * d).norm();
}

CylinderWrapHints calcCylinderWrapHints(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                        double radius_m, WrapSide side) {
  const PlanarWrap w = calcPlanarWrap(a_S, b_S, radius_m, side);
  const double planar_length = w.tangent_a + radius_m * w.arc + w.tangent_b;
  const double dz = b_S.z() - a_S.z();
  // The geodesic unrolls into a straight line, so height grows in proportion to the planar
  // path length travelled.
  const double z_p = a_S.z() + dz * w.tangent_a / planar_length;
  const double z_q = a_S.z() + dz * (w.tangent_a + radius_m * w.arc) / planar_length;
  const double angle_mid = w.angle_a + w.direction * w.arc / 2;
  CylinderWrapHints hints;
  hints.p_hint_S = Eigen::Vector3d(radius_m * std::cos(w.angle_a), radius_m * std::sin(w.angle_a), z_p);
  hints.q_hint_S = Eigen::Vector3d(radius_m * std::cos(w.angle_b), radius_m * std::sin(w.angle_b), z_q);
  hints.near_point_S = Eigen::Vector3d(radius_m * std::cos(angle_mid), radius_m * std::sin(angle_mid),
                                       (z_p + z_q) / 2);
  return hints;
}

double calcWrappedLength(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S, double radius_m,
                         WrapSide side) {
  const double offset = calcLineOffsetTowardSide(a_S, b_S, side);
  if (!(offset < radius_m)) return (b_S - a_S).norm();  // the straight line clears the cylinder
  const PlanarWrap w = calcPlanarWrap(a_S, b_S, radius_m, side);
  const double planar_length = w.tangent_a + radius_m * w.arc + w.tangent_b;
  return std::hypot(planar_length, b_S.z() - a_S.z());
}

}  // namespace jawsim::plugin::ligament
