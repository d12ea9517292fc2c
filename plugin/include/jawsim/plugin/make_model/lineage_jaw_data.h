#pragma once
/// @file
/// The jaw figures of the ArtiSynth jaw lineage that the parametric jaw reuses: the 24 Peck
/// muscles (origins, insertions, Fmax, lmax/lopt, tendon ratios), their groups, the markers
/// (incisors, teeth, ligament anchors, capsule points), the bite planes, the disk-ligament
/// anchors and wrap cylinders, the frames (jaw and hyoid origins), the condyle positions and the
/// mandible's mass properties.
///
/// Source: the ArtiSynth jaw model of Hannam et al. (2008), J. Biomech. 41(5):1069–1076, with the
/// FEM TMJ of Sagl et al. (2019), Front. Physiol. 10:1156; the numbers as the data set
/// amir-abdi/artisynth-rl (MIT, © 2018 Amir Abdi) writes them out in `model.yaml`, transcribed
/// (not read) here in the frames of the converted model (docs/fem-jaw-conversion.md): world =
/// skull frame (+x subject left, +y posterior, +z superior), mm; mandible points relative to the
/// jaw frame origin, hyoid points relative to the hyoid frame origin. The mandible's centre of
/// mass and inertia are the converter's documented estimate (docs/fem-jaw-conversion.md,
/// "Mandible centre of mass and inertia"), not a lineage number.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace jawsim::plugin::make_model {

/// One Peck muscle of the lineage.
struct LineageMuscle {
  const char* name;
  double max_force_N;
  double max_length_ratio;  ///< lmax / lopt (max_length_code / opt_length_code)
  double tendon_ratio;
  const char* origin_body;  ///< "skull", "mandible" or "hyoid"
  std::array<double, 3> origin_mm;
  const char* insertion_body;
  std::array<double, 3> insertion_mm;
};

/// A muscle group: members are muscles or earlier groups, space separated.
struct LineageGroup {
  const char* name;
  const char* members;
};

/// A named point of a body, in its frame [mm].
struct LineagePoint {
  const char* name;
  const char* body;
  std::array<double, 3> point_mm;
};

/// A bite plane: a mandible point, and the plane on the skull (point, unit normal toward the
/// allowed side) [mm].
struct LineageBitePlane {
  const char* name;
  std::array<double, 3> jaw_point_mm;
  std::array<double, 3> plane_point_mm;
  std::array<double, 3> normal;
};

/// A disk ligament's bone side: the anchor (a marker of the table) and, for the anterior
/// ligaments, a wrap cylinder on the mandible (mandible frame, mm).
struct LineageDiskLigament {
  const char* name;         ///< anterior_left, …
  const char* side;         ///< "left" or "right"
  const char* kind;         ///< "anterior", "posterior", "lateral", "medial"
  const char* anchor_body;  ///< "mandible" or "skull"
  std::array<double, 3> anchor_mm;
  double slack_mm;          ///< ligaments.list[*].slack
  bool wraps;
  std::array<double, 3> wrap_center_mm;
  std::array<double, 3> wrap_axis;
  double wrap_radius_mm;
};

/// The lineage's figures (see the file comment).
struct LineageJawData {
  std::vector<LineageMuscle> muscles;       ///< 24
  std::vector<LineageGroup> groups;         ///< 26, each after its members
  std::vector<LineagePoint> markers;        ///< incisors, teeth, ligament and capsule markers
  std::vector<LineageBitePlane> bite_planes;  ///< 9 (the lineage's 5 + 4 right mirrors)
  std::vector<LineageDiskLigament> disk_ligaments;  ///< 8
  Eigen::Vector3d jaw_origin_mm;    ///< mandible frame origin in G
  Eigen::Vector3d hyoid_origin_mm;  ///< hyoid frame origin in G (the shifted hyoid)
  /// Top of each condyle's articular surface in G [mm]: x the middle of the condylar cartilage's
  /// mediolateral extent, y its vertex centroid, z its highest point (cartilage_mandible_*.obj).
  Eigen::Vector3d condyle_top_left_mm, condyle_top_right_mm;
  double mandible_mass_kg;                 ///< 0.2
  Eigen::Vector3d mandible_com_mm;         ///< in the mandible frame
  Eigen::Matrix3d mandible_inertia_kgmm2;  ///< about the COM, mandible axes
  Eigen::Vector3d gravity_m_per_s2;        ///< (0, 0, −9.8)
  double jaw_linear_damping_Ns_per_m;      ///< 50
  double jaw_angular_damping_Nms_per_rad;  ///< 1e-4
  double muscle_passive_fraction;          ///< 0.015
  double capsule_stiffness_N_per_m;        ///< 2450
  double capsule_slack_mm;                 ///< 7.5
  double disk_ligament_stiffness_N_per_m;  ///< 2.5e5
  double disk_ligament_damping_Ns_per_m;   ///< 50
};

/// The transcribed table (see the file comment).
const LineageJawData& getLineageJawData();

/// The marker named `name` of the table; throws std::out_of_range naming it when absent.
const LineagePoint& findLineageMarker(const std::string& name);

}  // namespace jawsim::plugin::make_model
