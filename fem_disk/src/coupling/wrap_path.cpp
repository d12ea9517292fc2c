#include "jawsim/fem_disk/coupling/wrap_path.h"

#include <cmath>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {
namespace {

// Columns e1, e2, e3 = axis: a right-handed orthonormal frame of the cylinder.
Eigen::Matrix3d cylinderBasis(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d helper =
      std::abs(axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = (helper - helper.dot(axis) * axis).normalized();
  Eigen::Matrix3d basis;
  basis.col(0) = e1;
  basis.col(1) = axis.cross(e1);
  basis.col(2) = axis;
  return basis;
}

}  // namespace

PathGeometry calcStraightPath(const Eigen::Vector3d& P, const Eigen::Vector3d& Q) {
  PathGeometry path;
  const Eigen::Vector3d d = P - Q;
  path.length_m = d.norm();
  JAWSIM_ASSERT(path.length_m > 0);
  const Eigen::Vector3d u = d / path.length_m;
  path.dLength_dP = u;
  path.dLength_dQ = -u;
  path.d2Length_dP2 = (Eigen::Matrix3d::Identity() - u * u.transpose()) / path.length_m;
  path.tangent_point_P = Q;
  path.tangent_point_Q = P;
  return path;
}

PathGeometry calcCylinderWrapPath(const Eigen::Vector3d& P, const Eigen::Vector3d& Q, const WrapCylinder& cylinder) {
  JAWSIM_ASSERT(cylinder.radius_m > 0 && std::abs(cylinder.axis.norm() - 1) < 1e-9);
  const double rho = cylinder.radius_m;
  const Eigen::Matrix3d C = cylinderBasis(cylinder.axis);
  const Eigen::Vector3d pc = C.transpose() * (P - cylinder.center);
  const Eigen::Vector3d qc = C.transpose() * (Q - cylinder.center);
  const Eigen::Vector2d p2 = pc.head<2>(), q2 = qc.head<2>();
  const double rp = p2.norm(), rq = q2.norm();
  if (!(rp > rho && rq > rho)) {
    PathGeometry path = calcStraightPath(P, Q);
    path.endpoint_inside = true;
    return path;
  }
  const double cross = p2.x() * q2.y() - p2.y() * q2.x();
  const double dalpha = std::atan2(std::abs(cross), p2.dot(q2));
  const double beta_p = std::acos(rho / rp), beta_q = std::acos(rho / rq);
  const double phi = dalpha - beta_p - beta_q;
  if (!(phi > 0)) return calcStraightPath(P, Q);  // the segment misses the cylinder

  const double turn = cross >= 0 ? 1.0 : -1.0;  // +1: counter-clockwise about e3
  const double theta_p = std::atan2(p2.y(), p2.x()) + turn * beta_p;
  const double theta_q = theta_p + turn * phi;
  const Eigen::Vector2d tp2 = rho * Eigen::Vector2d(std::cos(theta_p), std::sin(theta_p));
  const Eigen::Vector2d tq2 = rho * Eigen::Vector2d(std::cos(theta_q), std::sin(theta_q));
  const double t_p = std::sqrt(rp * rp - rho * rho), t_q = std::sqrt(rq * rq - rho * rho);
  const double a = t_p + t_q + rho * phi;  // unrolled in-plane length
  const double dz = qc.z() - pc.z();
  const double L = std::hypot(a, dz);

  // Unit in-plane directions from the tangent points to the end points.
  const Eigen::Vector2d e_p = (p2 - tp2) / t_p;
  const Eigen::Vector2d e_q = (q2 - tq2) / t_q;
  const Eigen::Vector2d e_p_perp(-e_p.y(), e_p.x());

  Eigen::Vector3d g_p, g_q;
  g_p << (a / L) * e_p, -dz / L;
  g_q << (a / L) * e_q, dz / L;
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  const double L3 = L * L * L;
  H.topLeftCorner<2, 2>() = (a / L) * e_p_perp * e_p_perp.transpose() / t_p + (dz * dz / L3) * e_p * e_p.transpose();
  H.topRightCorner<2, 1>() = (a * dz / L3) * e_p;
  H.bottomLeftCorner<1, 2>() = (a * dz / L3) * e_p.transpose();
  H(2, 2) = a * a / L3;

  PathGeometry path;
  path.length_m = L;
  path.wrapped = true;
  path.wrap_angle_rad = phi;
  path.dLength_dP = C * g_p;
  path.dLength_dQ = C * g_q;
  path.d2Length_dP2 = C * H * C.transpose();
  // The helix rises uniformly with the unrolled length: Δz · t/a over each tangent segment.
  path.tangent_point_P = cylinder.center + C * Eigen::Vector3d(tp2.x(), tp2.y(), pc.z() + dz * t_p / a);
  path.tangent_point_Q = cylinder.center + C * Eigen::Vector3d(tq2.x(), tq2.y(), qc.z() - dz * t_q / a);
  return path;
}

}  // namespace jawsim::fem
