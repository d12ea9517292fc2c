#pragma once
/// @file
/// An estimate of the mandible's centre of mass and inertia for the fem_jaw data set, whose
/// full mandible mesh (`mandible_with_cartilage.obj`, from which ArtiSynth integrates the
/// inertia of a uniform 0.2 kg body) is missing. See docs/fem-jaw-conversion.md.
///
/// Model: the mandible is the union of
///  - the anterior mandibular body with the lower dentition (`mandible_with_cartilage_teeth.obj`,
///    a closed solid, rotated into the world frame), and
///  - two rami, each a rectangular plate (box) whose long axis runs from the posterior end of
///    the anterior body on that side (the centroid of its cut face) up to the condyle (the
///    vertex centroid of the condylar cartilage `cartilage_mandible_*.obj`), with a given width
///    (in the sagittal direction, perpendicular to the long axis) and thickness (across, along the
///    world x axis projected perpendicular to the long axis).
/// The density is uniform within each part; the rami's density relative to the anterior body is
/// an assumption (1 = uniform, as ArtiSynth's setInertiaFromMass), and the whole is scaled to
/// the total mass. The mass properties of each part come from calcSolidMassProperties.
///
/// Default dimensions: an adult mandibular ramus is about 30 mm wide (its minimum breadth is
/// commonly around 29–33 mm in adults) and 8–10 mm thick (cortical plates plus cancellous bone).
/// These are assumptions of typical anatomy, not cited measurements nor measurements of the data
/// set's subject; their influence is bounded by the sensitivity test (tests/plugin/convert).

#include <Eigen/Core>

#include "jawsim/fem_disk/mesh/mass_properties.h"
#include "jawsim/fem_disk/mesh/tri_mesh.h"

namespace jawsim::plugin::convert {

/// The assumptions of the estimate (the parameters a sensitivity study varies).
struct MandibleInertiaAssumptions {
  double total_mass_kg = 0.2;          ///< the lineage's jaw mass (setInertiaFromMass(0.2))
  double ramus_width_mm = 30.0;        ///< plate width, perpendicular to its long axis
  double ramus_thickness_mm = 9.0;     ///< plate thickness (mediolateral)
  double ramus_density_ratio = 1.0;    ///< ramus density / anterior body density (1: uniform)
  /// The anterior body's cut face on one side: its vertices within this distance (along +y,
  /// posterior) of that side's most posterior vertex. Their centroid is the ramus' lower end.
  double cut_face_depth_mm = 5.0;
  /// World x of the midsagittal plane, which separates the left (x > it) and right sides.
  double midsagittal_x_mm = 4.49293;
};

/// The geometry the estimate uses, in the world frame, mm.
struct MandibleGeometry {
  fem::TriMesh anterior_body_mm;            ///< closed, outward oriented
  Eigen::Vector3d condyle_left_mm = Eigen::Vector3d::Zero();   ///< ramus upper end, left (x > midline)
  Eigen::Vector3d condyle_right_mm = Eigen::Vector3d::Zero();  ///< ramus upper end, right
};

/// One ramus plate.
struct RamusPlate {
  Eigen::Vector3d lower_end_mm = Eigen::Vector3d::Zero();  ///< cut-face centroid of the anterior body
  Eigen::Vector3d upper_end_mm = Eigen::Vector3d::Zero();  ///< the condyle point
  /// Columns: long axis (lower → upper end), width axis, thickness axis; a proper rotation.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_extents_mm = Eigen::Vector3d::Zero();  ///< half length, width, thickness
  fem::RigidMass mass;                                       ///< kg, mm, kg·mm²
};

/// The estimate: the whole and its parts, in the world frame (kg, mm, kg·mm², inertia about
/// each part's own centre of mass).
struct MandibleInertiaEstimate {
  fem::RigidMass total;
  fem::RigidMass anterior_body;
  RamusPlate ramus_left;
  RamusPlate ramus_right;
  double anterior_body_volume_mm3 = 0;
  double ramus_mass_share = 0;  ///< (mass of both rami) / total mass
};

/// Computes the estimate described in the file comment.
/// @throws InputError("mandible inertia estimate", ...) for non-positive or non-finite
///         assumptions, a side of the anterior body without vertices, or a condyle point not
///         posterior-superior enough to give a ramus (lower and upper end closer than the
///         ramus width); what calcSolidMassProperties throws for a bad mesh.
MandibleInertiaEstimate estimateMandibleInertia(const MandibleGeometry& geometry,
                                                const MandibleInertiaAssumptions& assumptions);

}  // namespace jawsim::plugin::convert
