#include "jawsim/fem_disk/coupling/node_ligament.h"

#include <cmath>

#include <Eigen/Geometry>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

struct WorldGeometry {
  Eigen::Vector3d anchor;
  WrapCylinder cylinder;
};

WorldGeometry toWorld(const NodeLigament& ligament, const RigidPose& pose) {
  WorldGeometry g;
  if (ligament.anchor_frame == LigamentAnchorFrame::kWorld) {
    g.anchor = ligament.anchor_point;
    return g;
  }
  g.anchor = pose.translation + pose.rotation * ligament.anchor_point;
  if (ligament.has_wrap_cylinder) {
    g.cylinder.center = pose.translation + pose.rotation * ligament.wrap_cylinder.center;
    g.cylinder.axis = (pose.rotation * ligament.wrap_cylinder.axis).normalized();
    g.cylinder.radius_m = ligament.wrap_cylinder.radius_m;
  }
  return g;
}

PathGeometry calcPath(const NodeLigament& ligament, const Eigen::Vector3d& P, const WorldGeometry& g) {
  return ligament.has_wrap_cylinder ? calcCylinderWrapPath(P, g.anchor, g.cylinder) : calcStraightPath(P, g.anchor);
}

}  // namespace

void validateNodeLigament(const NodeLigament& ligament, const std::string& where) {
  const std::string at = where + ": " + ligament.name;
  validateLigamentTensionParameters(ligament.law, at);
  JAWSIM_THROW_UNLESS(ligament.anchor_point.allFinite(), at, "the anchor point is not finite",
                      "give a finite point in m");
  if (!ligament.has_wrap_cylinder) return;
  JAWSIM_THROW_UNLESS(ligament.anchor_frame == LigamentAnchorFrame::kBody, at,
                      "a wrap cylinder needs the anchor on a rigid body",
                      "fix the cylinder and the anchor to the same body");
  const WrapCylinder& c = ligament.wrap_cylinder;
  JAWSIM_THROW_UNLESS(std::isfinite(c.radius_m) && c.radius_m > 0, at,
                      "wrap cylinder radius " + std::to_string(c.radius_m) + " m is not > 0",
                      "give a positive radius in m (the lineage uses 4 mm)");
  JAWSIM_THROW_UNLESS(c.center.allFinite() && c.axis.allFinite() && std::abs(c.axis.norm() - 1) < 1e-9, at,
                      "the wrap cylinder centre or axis is not finite, or the axis is not a unit vector",
                      "give a finite centre in m and a unit axis");
}

double calcNodeLigamentLength(const NodeLigament& ligament, const RigidPose& pose,
                              const Eigen::Ref<const Eigen::VectorXd>& x) {
  return calcPath(ligament, ligament.attachment.calcPosition(x), toWorld(ligament, pose)).length_m;
}

void calcNodeLigament(const NodeLigament& ligament, const RigidPose& pose_in, const RigidTwist& twist_in,
                      const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& v,
                      const NodeLigamentOptions& options, NodeLigamentData* data) {
  NodeLigamentData& d = *data;
  const DistributedAttachment& att = ligament.attachment;
  const bool on_body = ligament.anchor_frame == LigamentAnchorFrame::kBody;
  // A world anchor is an anchor on a body at rest at the identity pose whose outputs are dropped.
  const RigidPose pose = on_body ? pose_in : RigidPose{};
  const RigidTwist twist = on_body ? twist_in : RigidTwist{};
  const int n = att.numNodes();
  const std::vector<double>& weights = att.getWeights();

  const WorldGeometry geometry = toWorld(ligament, pose);
  d.point = att.calcPosition(x);
  d.point_velocity = v.size() > 0 ? att.calcVelocity(v) : Eigen::Vector3d::Zero();
  d.anchor_world = geometry.anchor;
  d.path = calcPath(ligament, d.point, geometry);
  const Eigen::Vector3d& g = d.path.dLength_dP;
  const Eigen::Matrix3d& H = d.path.d2Length_dP2;
  const Eigen::Vector3d s = d.point - pose.translation;
  const Eigen::Vector3d w = d.point_velocity - twist.linear - twist.angular.cross(s);  // P relative to the body
  d.length_m = d.path.length_m;
  d.lengthening_speed_m_per_s = g.dot(w);
  d.tension = calcLigamentTension(ligament.law, d.length_m, d.lengthening_speed_m_per_s);
  const double T = d.tension.tension_n;
  d.point_force = -T * g;
  d.node_forces.resize(3 * n);
  for (int k = 0; k < n; ++k) d.node_forces.segment<3>(3 * k) = weights[k] * d.point_force;
  const Eigen::Vector3d F = T * g;
  d.body_spatial_force.head<3>() = on_body ? Eigen::Vector3d(s.cross(F)) : Eigen::Vector3d::Zero();
  d.body_spatial_force.tail<3>() = on_body ? F : Eigen::Vector3d::Zero();
  if (!options.compute_jacobians) return;

  // Point-level blocks: derivatives of f_P with respect to P, δθ, δp.
  double T_geo, T_L, T_Ld;
  Eigen::Vector3d dT_dP, dT_dTheta;
  const Eigen::Vector3d Hw = H * w;
  if (options.include_damping_position_terms) {
    T_geo = T;
    T_L = d.tension.dTension_dLength;
    T_Ld = d.tension.dTension_dSpeed;
    dT_dP = T_L * g + T_Ld * (Hw + twist.angular.cross(g));
    dT_dTheta = T_L * g.cross(s) + T_Ld * (g.cross(w) - s.cross(Hw));
  } else {
    T_geo = d.tension.elastic_n;
    T_L = d.tension.dElastic_dLength;
    dT_dP = T_L * g;
    dT_dTheta = T_L * g.cross(s);
  }
  const Eigen::Matrix3d S = skew(s);
  const Eigen::Matrix3d df_dP = -g * dT_dP.transpose() - T_geo * H;
  const Eigen::Matrix3d df_dTheta = -g * dT_dTheta.transpose() - T_geo * (H * S - skew(g));
  const Eigen::Matrix3d df_dp = -df_dP;
  const Eigen::Vector3d F_geo = T_geo * g;  // the force whose position derivatives these are
  Eigen::Matrix<double, 6, 3> dW_dP;        // ∂(M, F)/∂P
  dW_dP.bottomRows<3>() = -df_dP;
  dW_dP.topRows<3>() = -skew(F_geo) + S * dW_dP.bottomRows<3>();
  Matrix6d dW_dBody;
  dW_dBody.block<3, 3>(3, 0) = -df_dTheta;
  dW_dBody.block<3, 3>(3, 3) = -df_dp;
  dW_dBody.block<3, 3>(0, 0) = S * dW_dBody.block<3, 3>(3, 0);
  dW_dBody.block<3, 3>(0, 3) = skew(F_geo) + S * dW_dBody.block<3, 3>(3, 3);

  // Velocity blocks of f_P (damping).
  const double c = d.tension.dTension_dSpeed;
  const Eigen::Matrix3d df_dvP = -c * g * g.transpose();
  const Eigen::Matrix3d df_dOmega = -c * g * g.cross(s).transpose();
  const Eigen::Matrix3d df_dvp = -df_dvP;
  Eigen::Matrix<double, 6, 3> dW_dvP;
  dW_dvP.bottomRows<3>() = -df_dvP;
  dW_dvP.topRows<3>() = S * dW_dvP.bottomRows<3>();
  Matrix6d dW_dBodyVelocity;
  dW_dBodyVelocity.block<3, 3>(3, 0) = -df_dOmega;
  dW_dBodyVelocity.block<3, 3>(3, 3) = -df_dvp;
  dW_dBodyVelocity.block<3, 3>(0, 0) = S * dW_dBodyVelocity.block<3, 3>(3, 0);
  dW_dBodyVelocity.block<3, 3>(0, 3) = S * dW_dBodyVelocity.block<3, 3>(3, 3);

  // Distribute through P = Σ w_j x_j.
  d.node_node_jacobian.resize(3 * n, 3 * n);
  d.node_node_damping.resize(3 * n, 3 * n);
  d.node_body_jacobian.setZero(3 * n, 6);
  d.node_body_damping.setZero(3 * n, 6);
  d.body_node_jacobian.setZero(6, 3 * n);
  d.body_node_damping.setZero(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      d.node_node_jacobian.block<3, 3>(3 * i, 3 * j) = (weights[i] * weights[j]) * df_dP;
      d.node_node_damping.block<3, 3>(3 * i, 3 * j) = (weights[i] * weights[j]) * df_dvP;
    }
    if (!on_body) continue;
    d.node_body_jacobian.block<3, 3>(3 * i, 0) = weights[i] * df_dTheta;
    d.node_body_jacobian.block<3, 3>(3 * i, 3) = weights[i] * df_dp;
    d.node_body_damping.block<3, 3>(3 * i, 0) = weights[i] * df_dOmega;
    d.node_body_damping.block<3, 3>(3 * i, 3) = weights[i] * df_dvp;
    d.body_node_jacobian.block<6, 3>(0, 3 * i) = weights[i] * dW_dP;
    d.body_node_damping.block<6, 3>(0, 3 * i) = weights[i] * dW_dvP;
  }
  d.body_body_jacobian = on_body ? dW_dBody : Matrix6d::Zero();
  d.body_body_damping = on_body ? dW_dBodyVelocity : Matrix6d::Zero();
}

}  // namespace jawsim::fem
