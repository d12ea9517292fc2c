#pragma once
/// @file
/// JawModel: a jaw model description after loading, the immutable input of every run
/// (MuJoCo's mjModel). Every quantity is in SI units (m, kg, s, N) whatever the file used, and
/// every reference between parts is resolved and checked by the loader, so code that builds a
/// Simbody system from a JawModel never meets a bad name or a unit question.
///
/// Frames: G is the world (= skull) frame; B is the frame of the body a quantity belongs to.
/// A point named `p_B_m` is measured from B's origin in B's axes, in metres. A body's initial
/// pose is given relative to its parent P (`R_PB`, `p_PB_m`); the root's parent is G.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"
#include "jawsim/fem_disk/contact/cartilage_layer.h"
#include "jawsim/fem_disk/contact/ef_contact.h"
#include "jawsim/fem_disk/contact/elastic_foundation_law.h"
#include "jawsim/fem_disk/mesh/tet_mesh.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::plugin::model {

/// How a body is connected to its parent (URDF joint types that jawsim accepts).
enum class JointType {
  kRoot,      ///< the root link: welded to the world; the skull
  kFloating,  ///< six degrees of freedom (a Simbody Free mobilizer); the mandible
  kFixed,     ///< welded to its parent; the hyoid in the paper's set-up
};

/// A point fixed on a body.
struct BodyPoint {
  int body = -1;              ///< index into JawModel::bodies
  Eigen::Vector3d p_B_m = Eigen::Vector3d::Zero();
};

/// A rigid body (a URDF link).
struct Body {
  std::string name;
  JointType joint = JointType::kRoot;
  int parent = -1;                                           ///< index; −1 for the root
  Eigen::Matrix3d R_PB = Eigen::Matrix3d::Identity();       ///< initial orientation in P
  Eigen::Vector3d p_PB_m = Eigen::Vector3d::Zero();         ///< initial origin of B in P
  double mass_kg = 0;
  Eigen::Vector3d p_B_com_m = Eigen::Vector3d::Zero();      ///< centre of mass in B
  Eigen::Matrix3d inertia_com_B_kgm2 = Eigen::Matrix3d::Zero();  ///< about the COM, B axes
  /// Viscous damping of the body's motion relative to the world (the lineage's "frame
  /// damping" 50 N·s/m and "rotary damping" 1e-4 N·m·s/rad); floating bodies only.
  double linear_damping_Ns_per_m = 0;
  double angular_damping_Nms_per_rad = 0;
  std::vector<std::filesystem::path> visual_meshes;         ///< absolute paths (display only)
};

/// Peck et al. (2000) muscle law parameters (the ArtiSynth lineage's PeckAxialMuscle).
struct PeckParameters {
  double max_length_m = 0;       ///< lmax: passive force reaches 1 (× Fmax × passive_fraction)
  double passive_fraction = 0.015;
};

/// Thelen (2003) curve parameters, OpenSim 4 defaults. The tendon is rigid: the fibre
/// length is the path length minus the tendon slack length r·lopt.
struct ThelenParameters {
  double fl_shape = 0.45;              ///< γ of the Gaussian active force-length curve
  double passive_shape = 5.0;          ///< k_PE of the exponential passive curve
  double passive_strain_at_fmax = 0.6; ///< ε0: fibre strain at which passive force = Fmax
  double fv_shape_af = 0.25;           ///< Af, force-velocity shape
  double fv_max_lengthening = 1.4;     ///< Flen, lengthening force plateau (× isometric)
  double max_contraction_velocity_per_s = 10.0;  ///< Vmax in optimal fibre lengths per second
};

enum class MuscleLaw { kPeck, kThelen };

/// A point-to-point Hill-type muscle from `origin` to `insertion`.
struct Muscle {
  std::string name;
  MuscleLaw law = MuscleLaw::kPeck;
  BodyPoint origin;
  BodyPoint insertion;
  double max_force_N = 0;            ///< Fmax
  double optimal_length_m = 0;       ///< lopt of the whole path (resolved: the lineage sets it
                                     ///< to the length at the initial pose)
  double tendon_ratio = 0;           ///< r in [0, 1): tendon share of lopt
  double damping_Ns_per_m = 0;       ///< d in F = … + d·l̇
  double activation_time_s = 0.015;  ///< τ_act
  double deactivation_time_s = 0.050;///< τ_deact
  PeckParameters peck;
  ThelenParameters thelen;
};

/// A named set of muscles; excitations may address a group (nested groups are expanded).
struct MuscleGroup {
  std::string name;
  std::vector<int> muscles;          ///< indices into JawModel::muscles, sorted, unique
};

/// An infinite cylinder a ligament wraps over (Simbody CableObstacle::Surface).
struct WrapCylinder {
  int body = -1;
  Eigen::Vector3d p_B_center_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_B = Eigen::Vector3d::UnitZ();   ///< unit
  double radius_m = 0;
};

/// A tension-only ligament between rigid bodies: points[0] → via points … → points.back(),
/// optionally over one wrap cylinder (JawSystem makes it a ligament::SegmentedLigament, or a
/// ligament::CableLigament on a Simbody CablePath when it has a wrap cylinder).
/// Law: linear above the rest length, or with a Blankevoort (1991) quadratic toe region
/// when `toe_strain` > 0; damping acts only while taut.
struct Ligament {
  std::string name;
  std::vector<BodyPoint> points;     ///< ≥ 2: origin, via points, termination
  bool has_wrap_cylinder = false;
  WrapCylinder wrap_cylinder;
  double stiffness_N_per_m = 0;
  double rest_length_m = 0;          ///< resolved (initial length + slack, or given)
  double damping_Ns_per_m = 0;
  double toe_strain = 0;             ///< ε_t, strain at the end of the toe region (0: linear)
};

/// Unilateral penalty law shared by the rigid contacts (Hunt & Crossley 1975):
/// f = k·δ^e·(1 + 1.5·c·δ̇) for penetration δ > 0, and never negative.
struct PenaltyLaw {
  double stiffness = 0;              ///< k: N/m^e (bite planes); Pa/m^e for TMJ contacts (a pressure law)
  double exponent = 1.0;             ///< e ≥ 1
  double dissipation_s_per_m = 0;    ///< c
};

/// Rigid TMJ: a sphere on the mandible (the condyle with its cartilage and, without FEM disks,
/// the disk's thickness) in unilateral contact with the articular surface of the skull (the
/// fossa and eminence), a triangle mesh whose normals point into the joint space.
struct TmjContact {
  std::string name;
  std::string side;                  ///< "left" or "right"
  BodyPoint condyle_center;
  double condyle_radius_m = 0;
  int surface_body = -1;
  std::filesystem::path surface_mesh_file;  ///< absolute path, for messages and outputs
  fem::TriMesh surface_B_m;          ///< the articular surface in the surface body's frame, m
  PenaltyLaw law;
};

/// Teeth against a surface (point-against-mesh contact): a small sphere at a tooth point of
/// the jaw pressed against a triangle mesh on the skull (an occlusal surface or the opposing
/// dentition), whose normals point toward the teeth. Same distributed law as TmjContact.
struct ToothContact {
  std::string name;
  BodyPoint tooth;                   ///< the sphere's centre, on the moving jaw
  double radius_m = 0;               ///< the sphere's radius (a cusp's)
  int surface_body = -1;
  std::filesystem::path surface_mesh_file;  ///< absolute path, for messages and outputs
  fem::TriMesh surface_B_m;          ///< the surface in the surface body's frame, m
  PenaltyLaw law;                    ///< a pressure law: stiffness in Pa/m^exponent
};

/// A bite plane: a point on the mandible that must stay on the side of a plane (fixed to the
/// skull) that its normal points to (the lineage's unilateral PlanarConnector). Teeth contact.
struct BitePlane {
  std::string name;
  BodyPoint point;                   ///< on the moving jaw
  int plane_body = -1;
  Eigen::Vector3d p_B_plane_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal_B = Eigen::Vector3d::UnitZ();  ///< unit, points to the allowed side
  PenaltyLaw law;
};

/// The disk material: uncoupled Mooney-Rivlin, W = C1 (Ī1 − 3) + C2 (Ī2 − 3) + U(J) with the
/// quadratic U(J) = κ/2 (J − 1)² (FEBio's "Mooney-Rivlin"; ArtiSynth's MooneyRivlinMaterial).
/// Sagl et al. 2019: C1 = 9e5 Pa, C2 = 9e2 Pa; the lineage's κ = 9e7 Pa.
struct DiskMaterial {
  double c1_pa = 9e5;
  double c2_pa = 9e2;
  double bulk_modulus_pa = 9e7;      ///< κ
  bool nodal_volumetric = false;     ///< U(J) on nodal-averaged J (anti-locking) instead of per element
  /// U(J) = κ/2 (J − 1)² (false; ArtiSynth's QUADRATIC bulk potential, the lineage's) or
  /// κ/2 (ln J)² (true; FEBio's), whose energy grows without bound as a tet is crushed (J → 0).
  bool logarithmic_bulk_potential = false;
};

/// A FEM TMJ disk: a linear-tetrahedron mesh in the world frame G at the model's initial pose.
/// Nodes 0..S−1 are the vertices of the surface it was meshed from, in that surface's order
/// (TetGen -p keeps it), so attachment lists index nodes directly.
struct Disk {
  std::string name;                  ///< e.g. "disk_left"
  std::string side;                  ///< "left" or "right"
  std::filesystem::path mesh_file;   ///< absolute path of the source mesh, for messages and outputs
  fem::TetMesh rest_mesh_G_m;        ///< nodes in G [m] (3×N), tets 4×E with positive volume
  DiskMaterial material;
  double mass_kg = 0.6e-3;           ///< total mass; the density is mass / rest volume
  double rayleigh_mass_per_s = 0;    ///< α of D = αM + βK [1/s]
  double rayleigh_stiffness_s = 0;   ///< β [s]
  /// The stiffness K of the β term: corotated linear (default; positive semi-definite) or the
  /// tangent (fem::StiffnessDamping).
  fem::StiffnessDamping stiffness_damping = fem::StiffnessDamping::kCorotatedLinear;
};

/// An elastic-foundation cartilage layer on a rigid body (Bei & Fregly 2004; Sagl et al. 2019).
/// Either a closed thin shell that IS the layer (its articular face is found by
/// fem::CartilageLayer::fromClosedShell, with the disk nodes voting for the joint side), or the
/// articular surface itself (normals into the joint) with the thickness given.
struct Cartilage {
  std::string name;
  int body = -1;                     ///< the rigid body carrying the layer
  std::filesystem::path mesh_file;   ///< absolute path, for messages and outputs
  fem::TriMesh surface_B_m;          ///< the shell or the articular surface in the body's frame [m]
  bool closed_shell = true;          ///< true: a shell (the thickness is only the law's h)
  fem::ElasticFoundationParameters law;  ///< E, ν, h, damping (SI)
  /// The layer built by the loader in the body's frame [m] (for a shell, the surface nodes of
  /// the disks in contact with it, at the initial pose, vote for the articular face).
  std::shared_ptr<const fem::CartilageLayer> layer;
};

/// A disk in EF contact with a cartilage layer: the disk's surface nodes against the layer.
struct DiskContact {
  std::string name;
  int disk = -1;                     ///< index into JawModel::disks
  int cartilage = -1;                ///< index into JawModel::cartilages
  fem::EfAreaMode area_mode = fem::EfAreaMode::kTributary;
};

/// A tension-only disk ligament from a point carried by disk nodes (the lineage's
/// PointFem3dAttachment, fem::DistributedAttachment) to a point on a rigid body (the root: fixed
/// in the world), straight or over a wrap cylinder fixed to that body (fem::NodeLigament).
struct DiskLigament {
  std::string name;
  int disk = -1;
  std::vector<int> nodes;            ///< disk node indices (0-based)
  std::vector<double> weights;       ///< one per node, Σ = 1; empty: uniform
  BodyPoint anchor;                  ///< on a rigid body
  bool has_wrap_cylinder = false;
  WrapCylinder wrap_cylinder;        ///< on anchor.body
  double stiffness_N_per_m = 2.5e5;  ///< lineage: 250 N/mm
  double damping_Ns_per_m = 50;
  double rest_length_m = 0;          ///< resolved: initial path length + slack, or given
  double blend_fraction = 0.01;      ///< toe window / rest length (fem::LigamentTensionParameters)
};

/// A named point on a body (the lower incisor, the condyles…), reported in states.sto.
struct Marker {
  std::string name;
  BodyPoint point;
};

/// The complete model.
struct JawModel {
  std::string name;
  std::filesystem::path source_file;               ///< the URDF it was loaded from
  std::vector<Body> bodies;                        ///< bodies[0] is the root (skull)
  std::vector<Muscle> muscles;
  std::vector<MuscleGroup> muscle_groups;
  std::vector<Ligament> ligaments;
  std::vector<TmjContact> tmj_contacts;
  std::vector<BitePlane> bite_planes;
  std::vector<ToothContact> tooth_contacts;
  std::vector<Marker> markers;
  std::vector<Disk> disks;
  std::vector<Cartilage> cartilages;
  std::vector<DiskContact> disk_contacts;
  std::vector<DiskLigament> disk_ligaments;
  Eigen::Vector3d gravity_G_m_per_s2{0, 0, -9.81};
  int upper_incisor_marker = -1;                   ///< inter-incisal gap = |lower − upper|
  int lower_incisor_marker = -1;
  int condyle_marker_left = -1;                    ///< condyle paths in states.sto
  int condyle_marker_right = -1;
  int mandible = -1;                               ///< the floating jaw body

  /// Index lookups by name; −1 when absent.
  int findBody(const std::string& wanted) const;
  int findMuscle(const std::string& wanted) const;
  int findMuscleGroup(const std::string& wanted) const;
  int findMarker(const std::string& wanted) const;
};

/// The world position [m] of a body point at the model's initial pose (the URDF joint
/// origins composed from the root).
Eigen::Vector3d calcInitialPointInWorld(const JawModel& model, const BodyPoint& point);

/// The initial pose of body `body` in the world: rotation R_GB and origin p_GB [m].
void calcInitialBodyPose(const JawModel& model, int body, Eigen::Matrix3d* R_GB,
                         Eigen::Vector3d* p_GB_m);

}  // namespace jawsim::plugin::model
