#pragma once
/// @file
/// Elastic-foundation contact of deformable surface nodes (a disk's surface) against a cartilage
/// layer on a rigid body: penetrations, pressures, forces on the nodes and the body, and their
/// analytic Jacobians for the coupled implicit step.
///
/// Model/data split (MuJoCo-like): the CartilageLayer, the ElasticFoundationLaw and the
/// EfNodeSurface are immutable; everything a step computes lands in EfContactData, which the
/// caller owns and reuses (it also carries the warm-start triangles from step to step).
///
/// Per node i with world position x_i (the layer's body has pose x = R y + p):
///  - closest point q_i on the articular face (BVH, warm-started from the previous triangle,
///    searched within `search_distance`);
///  - penetration d_i > 0 when x_i is behind the articular surface (on the bone side): d_i is the
///    distance |x_i − q_i|, signed by the face normal (face feature) or the edge / vertex
///    pseudo-normal (Bærentzen & Aanæs 2005) — on the face's boundary, by a 60° cone about it;
///  - contact normal n_i: the face normal for a face feature, (q_i − x_i)/d_i for an edge or vertex
///    feature (the exact gradient of the distance; it points out of the layer into the joint);
///  - pressure p_i = p(d_i) (ElasticFoundationLaw), force on the node f_i = p_i A_i n_i, plus the
///    damping force D ḋ_i n_i with ḋ_i = −n_i·(v_i − v_body(x_i)) the penetration rate (never
///    pulling: the normal force p_i A_i + D ḋ_i is kept ≥ 0 by limiting the damping);
///  - the body receives −f_i at x_i: body force F = −Σ f_i and moment M = −Σ (x_i − p) × f_i
///    about its origin p (world frame). Newton's third law holds exactly (also for the moment:
///    f_i ∥ x_i − q_i, so the point of application along the normal does not matter).
/// Areas A_i (EfAreaMode): the node's tributary area (1/3 of its disk-surface triangles' areas,
/// from EfNodeSurface), or the paper's / ArtiSynth's penetration-region area shared equally among
/// the region's penetrating nodes. See docs/contact.md.
///
/// Jacobians (all world frame; rigid-body perturbation = translation δp of the origin and a small
/// world-frame rotation δθ, R ← (I + [δθ]×) R):
///  - ∂f_i/∂x_i = −A p'(d) n nᵀ + A p(d) ∂n/∂x, with ∂n/∂x = 0 (face), −(I − nnᵀ − eeᵀ)/d (edge
///    with unit direction e), −(I − nnᵀ)/d (vertex). Exact for the elastic force with A held fixed
///    (exact in tributary mode; in shared mode the variation of the shared area is omitted).
///    f_i depends on no other node: the node block is block-diagonal.
///  - ∂f_i/∂(δp, δθ) = [−J_i, −[f_i]× + J_i [r_i]×] with J_i = ∂f_i/∂x_i, r_i = x_i − p.
///  - the damping force enters through velocity Jacobians only: ∂f_i/∂v_i = −D n nᵀ,
///    ∂f_i/∂(v_p, ω) = D n nᵀ [I, −[r_i]×]; its variation with positions (through n and r) is
///    omitted (it is O(D |v|), as in ArtiSynth).
/// Sources: Bei & Fregly 2004 (law); Servin et al. 2006 (compliance); Sagl et al. 2019 (the TMJ
/// set-up: disk surface nodes against condylar and fossa cartilage).

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::fem {

/// The deformable side of a contact: N surface nodes and the triangles between them (the disk's
/// surface, vertex k = node k of the contact). Immutable.
struct EfNodeSurface {
  Eigen::Matrix3Xi triangles;  ///< 3×T indices into the N nodes, counter-clockwise seen from outside.
  std::vector<double> tributary_area_m2;  ///< [N] the node's tributary area at rest [m²] (tributary mode)
  int numNodes() const { return static_cast<int>(tributary_area_m2.size()); }
};

/// Tributary areas [units²] of the vertices of a triangle mesh at positions `x` (3×N): one third
/// of the area of every triangle using the vertex. Σ = the surface's area.
/// @throws InputError for an index out of range or non-finite positions.
std::vector<double> calcTributaryAreas(const Eigen::Matrix3Xi& triangles, const Eigen::Matrix3Xd& x);

/// The node surface of a disk surface mesh at rest (m): its triangles and rest tributary areas.
/// @throws InputError(where, ...) for an empty mesh, an index out of range or non-finite vertices.
EfNodeSurface makeEfNodeSurface(const TriMesh& surface, const std::string& where = "EF node surface");

/// Pose of the layer's rigid body: world = rotation · body + translation [m].
struct RigidPose {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// Velocity of the layer's rigid body, world frame: the velocity of its origin [m/s] and its
/// angular velocity [rad/s]. A body point x moves with linear + angular × (x − translation).
struct RigidTwist {
  Eigen::Vector3d linear = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular = Eigen::Vector3d::Zero();
};

/// How the area A_i of a penetrating node is chosen.
enum class EfAreaMode {
  /// A_i = EfNodeSurface::tributary_area_m2[i] (rest tributary area, constant: exact Jacobian).
  kTributary,
  /// Sagl et al. 2019 / ArtiSynth (AJL_CONTOUR): A_i = (area of the node's penetration region) /
  /// (number of penetrating nodes in it). A region is an edge-connected set of penetrating nodes
  /// of the node surface; its area is the part of its surface triangles where the linear
  /// interpolant of the signed penetration is positive, at the current positions.
  kSharedPenetrating,
};

/// Options of one contact evaluation.
struct EfContactOptions {
  EfAreaMode area_mode = EfAreaMode::kTributary;
  /// Nodes farther than this from the articular face are not in contact and not queried further
  /// [m]; ≤ 0 means 2 h (twice the law's thickness). Penetrations up to it are resolved.
  double search_distance_m = 0;
  /// The per-node Jacobian blocks; false leaves those arrays of the data empty.
  bool compute_jacobians = true;
  /// Reuse the previous evaluation's data (same layer, same nodes) to go faster; the answer does
  /// not depend on it (exact queries), only the speed:
  ///  - the previous triangles are the BVH hints;
  ///  - motion culling: a node whose last query found the articular face farther than
  ///    c = search + cull_margin (or found nothing within c) is not queried again while its
  ///    body-frame position stays within c − search of that query point, since it then cannot
  ///    be within the search distance (triangle inequality).
  bool warm_start = true;
  /// The extra query radius that buys the motion culling [m]; ≤ 0 means the search distance.
  double cull_margin_m = 0;
  /// Motion culling inside the search distance too: a node that was outside the layer at
  /// distance D at its last query, and has since moved (body frame) by less than D, cannot
  /// penetrate yet (it cannot have crossed the articular face; a node whose closest point was on
  /// the layer's rim is excluded, see EfContactData::rim_feature) and is not queried. Its
  /// penetration_m is then −(D − moved), an upper bound of the true (negative) value, its
  /// closest_point / normal are not computed (zero) and its triangle is the last query's
  /// (exact_clearance_m keeps the nodes near the face exact). Contact decisions,
  /// forces, areas and Jacobians are exactly those of a full query: in shared-area mode the
  /// culled vertices of the triangles around the penetrating nodes are queried after all (a
  /// second pass), so that the region areas interpolate the same signed values.
  bool cull_outside_nodes = true;
  /// With cull_outside_nodes, a node is culled only where its clearance bound D − moved exceeds
  /// this distance [m] (≥ 0): every node that may be within it of the articular face (outside)
  /// is queried, so its penetration_m and triangle are exact (for a caller that uses the clear
  /// nodes near the face, e.g. predicted contacts within a band). 0: cull every node that cannot
  /// penetrate yet.
  double exact_clearance_m = 0;
};

/// Results of one evaluation, flat per-node arrays (N = number of nodes). Mutable per-step data.
struct EfContactData {
  // Per node (query).
  std::vector<int> triangle;              ///< [N] closest articular triangle (the next hint), −1 if none was found
  std::vector<signed char> feature;       ///< [N] TriangleFeature of the closest point (as int)
  /// [N] signed d_i [m]: > 0 penetrating, −distance outside within the search distance (or an
  /// upper bound −(D − moved) for a node culled by cull_outside_nodes), −∞ beyond it
  std::vector<double> penetration_m;
  std::vector<unsigned char> in_contact;  ///< [N] 1 if d_i > 0
  std::vector<unsigned char> queried;     ///< [N] 1 if the node was queried in this evaluation (not culled)
  std::vector<double> closest_point;      ///< [3N] q_i, world [m] (where queried and within the search distance)
  std::vector<double> normal;             ///< [3N] n_i, world, unit, out of the layer (valid where in_contact)
  std::vector<double> area_m2;            ///< [N] A_i used [m²] (0 where not in contact)
  std::vector<double> pressure_pa;        ///< [N] p(d_i) [Pa]
  std::vector<double> elastic_force_n;    ///< [N] A_i p(d_i) [N], the elastic normal force (no damping)
  std::vector<double> penetration_rate_m_per_s;  ///< [N] ḋ_i [m/s] (0 without velocities)
  std::vector<double> force;              ///< [3N] total force on node i (elastic + damping), world [N]
  // Per node Jacobians (column-major blocks), filled where in_contact, zero elsewhere.
  std::vector<double> node_stiffness;     ///< [9N] 3×3 ∂f_i/∂x_i [N/m]
  std::vector<double> node_body_stiffness;  ///< [18N] 3×6 ∂f_i/∂(δp, δθ) [N/m | N/rad]
  std::vector<double> node_damping;       ///< [9N] 3×3 ∂f_i/∂v_i [N·s/m]
  std::vector<double> node_body_damping;  ///< [18N] 3×6 ∂f_i/∂(v_p, ω) [N·s/m | N·s/rad]
  // Rigid body.
  Eigen::Vector3d body_force = Eigen::Vector3d::Zero();   ///< F = −Σ f_i, world [N]
  Eigen::Vector3d body_moment = Eigen::Vector3d::Zero();  ///< M = −Σ (x_i − p) × f_i about the body origin p [N·m]
  /// 6×6 ∂(F, M)/∂(δp, δθ) (elastic part) and ∂(F, M)/∂(v_p, ω) (damping part).
  Eigen::Matrix<double, 6, 6> body_stiffness = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> body_damping = Eigen::Matrix<double, 6, 6>::Zero();
  // Totals.
  int num_contacts = 0;             ///< penetrating nodes
  double contact_area_m2 = 0;       ///< Σ A_i over penetrating nodes [m²]
  double total_normal_force_n = 0;  ///< Σ (p_i A_i + damping) over penetrating nodes [N]
  double max_pressure_pa = 0;
  double max_penetration_m = 0;
  int num_clamped = 0;              ///< penetrating nodes beyond the law's clamp d_c
  int num_queries = 0;              ///< BVH queries made (N minus the nodes culled by motion)

  // Warm-start state (motion culling): the body-frame point of each node's last query and a lower
  // bound on its distance from the articular face there [m] (0: no bound); the layer it refers to.
  std::vector<double> query_point_body;
  std::vector<double> clearance_bound_m;
  /// 1 where that query found the node clear of the layer with its closest point on the rim (a
  /// boundary edge or vertex): beside the rim the sign of d_i can change off the surface (the 60°
  /// cone), so such a node is not culled as clear (cull_outside_nodes) until a query finds it
  /// elsewhere.
  std::vector<unsigned char> rim_feature;
  const void* layer_identity = nullptr;

  /// 6×3 ∂(F, M)/∂x_i of the body wrench w.r.t. node i: [−J_i; −[r_i]× J_i + [f_i]×].
  /// (Derived on demand from the stored blocks; requires the positions of the last evaluation.)
  Eigen::Matrix<double, 6, 3> calcBodyWrenchNodeJacobian(int node, const Eigen::Vector3d& body_origin,
                                                         const Eigen::Vector3d& node_position) const;
};

/// Evaluates the contact of the N nodes (positions `x` [3N], world, m; velocities `v` [3N] or
/// empty for no damping) against `layer` on a body at `pose` moving with `twist`. Fills `data`
/// (resized as needed; its triangles and culling bounds are the warm start of the next call: use
/// one EfContactData per (layer, node set) pair; any positions may follow — e.g. Newton trial
/// states and line-search back-steps — since the culling bounds hold by the triangle inequality).
/// @throws InputError if x (or a non-empty v) does not have 3N finite entries, N ≠ nodes.numNodes().
void calcEfContact(const CartilageLayer& layer, const ElasticFoundationLaw& law, const EfNodeSurface& nodes,
                   const RigidPose& pose, const Eigen::Ref<const Eigen::VectorXd>& x,
                   const Eigen::Ref<const Eigen::VectorXd>& v, const RigidTwist& twist,
                   const EfContactOptions& options, EfContactData* data);

/// The initial-state check (issue 4, bad input): every node's signed penetration against the layer
/// (unbounded search), and an InputError(where + ": node i", ...) naming the deepest node with
/// d ≥ h and its depth (and how many there are) when any node is that deep: the law is not
/// defined there and the start state is unphysical. Returns the largest penetration [m] (≤ 0 when
/// nothing penetrates).
double requireNoDeepPenetration(const CartilageLayer& layer, const ElasticFoundationLaw& law,
                                const RigidPose& pose, const Eigen::Ref<const Eigen::VectorXd>& x,
                                const std::string& where);

}  // namespace jawsim::fem
