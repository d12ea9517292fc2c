#pragma once
/// @file
/// A tension-only disk ligament between a DistributedAttachment point P on a FEM disk and a point
/// Q on a rigid body (Q = p + R r_B) or fixed in the world, straight or wrapped over a cylinder
/// fixed to the same rigid body (the lineage's anterior ligament). Forces on the disk nodes, the
/// spatial force on the rigid body and every Jacobian the coupled implicit step needs.
///
/// Conventions (world frame throughout; rigid pose (R, p) with origin p):
///  - rigid perturbation (δθ, δp): a small world-frame rotation R ← (I + [δθ]×) R and a
///    translation of the origin p ← p + δp; rigid velocity (ω, v_p): angular velocity and the
///    velocity of the origin. The 6-vectors are ordered (angular, linear) as Simbody's
///    SpatialVec (note: ef_contact.h orders its blocks (δp, δθ) and (F, M)).
///  - the body's spatial force is (M, F): the moment about the body origin p and the force.
///  - every Jacobian is the derivative of a force (not a stiffness K = −∂f/∂x).
///
/// Physics: L = path length (wrap_path.h), gradient g = ∂L/∂P, Hessian H = ∂²L/∂P²; the path's
/// geometry other than P moves with the body, so L depends only on P relative to the body and
/// its rate is L̇ = g·w with w = v_P − v_p − ω × s, s = P − p. With the tension T(L, L̇)
/// (ligament_tension.h): f_P = −T g, f_i = w_i f_P on the attachment's nodes, and the body gets
/// the reaction of P's force at P: F = T g, M = s × F (the path is massless, so whatever the
/// cylinder takes is the body's too; for the straight path this equals f at Q).
/// Position Jacobians, with dT/dP = T_L g + T_L̇ (H w + ω × g),
/// dT/dδθ = T_L (g × s) + T_L̇ ([g]× w − [s]× H w), dT/dδp = −dT/dP:
///   ∂f_P/∂P = −g dT/dPᵀ − T H,  ∂f_P/∂δθ = −g dT/dδθᵀ − T (H [s]× − [g]×),  ∂f_P/∂δp = −∂f_P/∂P,
///   ∂F/∂· = −∂f_P/∂·,  ∂M/∂P = −[F]× + [s]× ∂F/∂P,  ∂M/∂δp = [F]× + [s]× ∂F/∂δp,  ∂M/∂δθ = [s]× ∂F/∂δθ,
///   and by the chain rule through P = Σ w_j x_j: ∂f_i/∂x_j = w_i w_j ∂f_P/∂P, ∂f_i/∂(δθ, δp) =
///   w_i ∂f_P/∂(δθ, δp), ∂(M, F)/∂x_j = w_j ∂(M, F)/∂P.
/// By default (`include_damping_position_terms` = false, as ArtiSynth and ef_contact.h do) the
/// position Jacobians are those of the elastic force −Fe(L) g alone (T → Fe, T_L → dFe/dL,
/// T_L̇ → 0): exact at zero velocity, and the node block w wᵀ ⊗ (−dFe/dL g gᵀ − Fe H) is
/// symmetric negative semi-definite, so the FEM block of the step stays SPD. With the option the
/// position Jacobians are the exact ones of the total force (damping included; unsymmetric).
/// Velocity Jacobians (damping, T_L̇ = c σ): ∂f_P/∂v_P = −T_L̇ g gᵀ, ∂f_P/∂ω = −T_L̇ g (g × s)ᵀ,
/// ∂f_P/∂v_p = T_L̇ g gᵀ; the body's follow as above (s does not depend on velocities).
/// For a world anchor, R = I, p = 0 and the body blocks are zero.
/// Sources: ArtiSynth AxialSpring / MultiPointSpring / PointFem3dAttachment (the lineage's
/// construction), Sagl et al. 2019 (the disk ligaments).

#include <string>

#include <Eigen/Core>

#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/coupling/distributed_attachment.h"
#include "jawsim/fem_disk/coupling/ligament_tension.h"
#include "jawsim/fem_disk/coupling/wrap_path.h"

namespace jawsim::fem {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Which frame a ligament's rigid end point is fixed in.
enum class LigamentAnchorFrame {
  kWorld,  ///< a point fixed in the world (e.g. the fixed skull): no body outputs
  kBody,   ///< a point of the rigid body whose pose is passed to calcNodeLigament
};

/// One disk ligament. Immutable model data.
struct NodeLigament {
  std::string name;
  DistributedAttachment attachment;   ///< P, on the disk
  LigamentAnchorFrame anchor_frame = LigamentAnchorFrame::kBody;
  Eigen::Vector3d anchor_point = Eigen::Vector3d::Zero();  ///< Q: r_B (body frame) or world [m]
  bool has_wrap_cylinder = false;     ///< requires kBody: the cylinder is fixed to the same body
  WrapCylinder wrap_cylinder;         ///< in the body frame [m]
  LigamentTensionParameters law;
};

/// @throws InputError(where + ": <name>", ...) for invalid law parameters, a wrap cylinder with a
/// world anchor, a cylinder with ρ ≤ 0 or a non-unit axis, or non-finite geometry.
void validateNodeLigament(const NodeLigament& ligament, const std::string& where);

struct NodeLigamentOptions {
  bool compute_jacobians = true;
  /// Include the variation of the damping force with positions (see the file comment).
  bool include_damping_position_terms = false;
};

/// One evaluation. Node quantities are over the attachment's n nodes, in its order (node k at
/// rows 3k..3k+2); scatter them to the mesh with the attachment's node list.
struct NodeLigamentData {
  PathGeometry path;                     ///< world frame
  Eigen::Vector3d point = Eigen::Vector3d::Zero();           ///< P [m]
  Eigen::Vector3d point_velocity = Eigen::Vector3d::Zero();  ///< Ṗ [m/s]
  Eigen::Vector3d anchor_world = Eigen::Vector3d::Zero();    ///< Q in the world [m]
  double length_m = 0;
  double lengthening_speed_m_per_s = 0;  ///< L̇
  LigamentTension tension;               ///< T and its partials
  Eigen::Vector3d point_force = Eigen::Vector3d::Zero();     ///< f_P = −T g [N]
  Eigen::VectorXd node_forces;           ///< [3n] f_i = w_i f_P [N]
  Vector6d body_spatial_force = Vector6d::Zero();            ///< (M about p [N·m], F [N])
  // Position Jacobians (filled when compute_jacobians).
  Eigen::MatrixXd node_node_jacobian;    ///< [3n×3n] ∂f/∂x [N/m]
  Eigen::MatrixXd node_body_jacobian;    ///< [3n×6]  ∂f/∂(δθ, δp) [N/rad | N/m]
  Matrix6d body_body_jacobian = Matrix6d::Zero();  ///< ∂(M, F)/∂(δθ, δp)
  Eigen::MatrixXd body_node_jacobian;    ///< [6×3n]  ∂(M, F)/∂x
  // Velocity (damping) Jacobians.
  Eigen::MatrixXd node_node_damping;     ///< [3n×3n] ∂f/∂v [N·s/m]
  Eigen::MatrixXd node_body_damping;     ///< [3n×6]  ∂f/∂(ω, v_p)
  Matrix6d body_body_damping = Matrix6d::Zero();   ///< ∂(M, F)/∂(ω, v_p)
  Eigen::MatrixXd body_node_damping;     ///< [6×3n]  ∂(M, F)/∂v
};

/// Evaluates `ligament` at the disk's node positions `x` and velocities `v` (3N each, world; v
/// may be empty for zero velocities) and the body's `pose` and `twist` (ignored for a world
/// anchor). The ligament is assumed valid (validateNodeLigament).
void calcNodeLigament(const NodeLigament& ligament, const RigidPose& pose, const RigidTwist& twist,
                      const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& v,
                      const NodeLigamentOptions& options, NodeLigamentData* data);

/// The current path length of `ligament` [m] (straight or wrapped), e.g. to set a rest length
/// as initial length + slack.
double calcNodeLigamentLength(const NodeLigament& ligament, const RigidPose& pose,
                              const Eigen::Ref<const Eigen::VectorXd>& x);

}  // namespace jawsim::fem
