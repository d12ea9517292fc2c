#pragma once
/// @file
/// Converts the ArtiSynth-lineage data set `anatomy/fem_jaw` (Sagl et al. 2019; data of
/// amir-abdi/artisynth-rl, MIT) into a jawsim jaw model: a URDF file with the `<jawsim>`
/// extension (docs/model-format.md) and its meshes. What is converted, from which keys of
/// `model.yaml`, and how the missing data are filled in: docs/fem-jaw-conversion.md.
///
/// Frames: the world frame G is the data's world frame after the load-time transforms
/// (+x subject left, +y posterior, +z superior), which is the skull frame. The mandible frame
/// is the lineage's jaw frame (origin at the jaw mesh's vertex centroid, axes of G); the hyoid
/// frame is the lineage's hyoid frame, already including the (0, 7, −7) mm shift.
/// Units: the extension is written in mm (`length_unit="mm"`), URDF joint origins and inertia
/// in SI (m, kg, kg·m²) as URDF requires.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/plugin/convert/mandible_inertia.h"

namespace jawsim::plugin::convert {

/// Fixed choices of the conversion that the data do not give (documented in
/// docs/fem-jaw-conversion.md).
struct FemJawConversionOptions {
  MandibleInertiaAssumptions inertia;  ///< the mandible COM/inertia estimate
  /// Bite-plane penalty law: f = k δ^e (1 + 1.5 c δ̇), k in N/m^e.
  double contact_stiffness_N_per_m = 2e6;
  double contact_exponent = 1.0;
  double contact_dissipation_s_per_m = 2.0;
  /// Rigid-TMJ pressure law (distributed over the articular mesh): p = k δ^e (1 + 1.5 c δ̇),
  /// k in Pa/m^e. A sphere on a plane then carries F ≈ π k R δ² (e = 1): about 0.5 mm at 100 N
  /// for R ≈ 6 mm, a compliant substitute for the missing disk and cartilage.
  double tmj_stiffness_Pa_per_m = 2e10;
  double tmj_exponent = 1.0;
  double tmj_dissipation_s_per_m = 2.0;
  /// The disk model's cartilage layers: h of the elastic-foundation law [mm] (Sagl et al. 2019:
  /// 0.4 mm; the lineage's code uses 0.45 mm, model.yaml contact.elastic_foundation.thickness).
  double cartilage_thickness_mm = 0.4;
  /// The disk contacts' area mode (`<disk_contact area>`): "tributary" (each node's own area: the
  /// exact Jacobian) or "shared" (the paper's and ArtiSynth's AJL_CONTOUR penetration-region area).
  /// The shared area is the default: with tributary areas single surface nodes of the lineage's
  /// sliver-rich meshes carry the load alone, and a surface tet collapses under one (measured:
  /// opening fails at 0.2 s; with shared areas it runs to the end).
  std::string disk_contact_area = "shared";
};

/// What a conversion produced (for the command line's summary and for tests).
struct FemJawConversionReport {
  std::filesystem::path urdf_path;            ///< out_dir/fem_jaw.urdf (the disk model)
  std::filesystem::path rigid_urdf_path;      ///< out_dir/fem_jaw_rigid.urdf (the rigid-TMJ model)
  std::vector<std::filesystem::path> mesh_paths;  ///< every mesh written (under out_dir/meshes)
  int num_muscles = 0;
  int num_muscle_groups = 0;
  int num_markers = 0;
  int num_ligaments = 0;
  int num_bite_planes = 0;
  int num_tmj_contacts = 0;                   ///< in the rigid-TMJ model only
  int num_disks = 0;                          ///< in the disk model only, as the four below
  int num_cartilages = 0;
  int num_disk_contacts = 0;
  int num_disk_ligaments = 0;
  MandibleInertiaEstimate mandible;           ///< world frame, kg, mm, kg·mm²
  Eigen::Vector3d p_mandible_com_m = Eigen::Vector3d::Zero();  ///< COM in the mandible frame [m]
  double condyle_radius_left_mm = 0;          ///< centre to articular surface at the initial pose
  double condyle_radius_right_mm = 0;
};

/// The geometry of the mandible inertia estimate from the data set: the anterior body mesh and
/// the condylar cartilages' vertex centroids, rotated into the world frame with model.yaml's
/// amira rotation (mm). Throws InputError naming a missing or malformed file.
MandibleGeometry readFemJawMandibleGeometry(const std::filesystem::path& data_dir);

/// Reads `data_dir/model.yaml` and the data set's meshes and writes two models beside each other:
///  - `out_dir/fem_jaw.urdf`, the paper's model: FEM disks (meshed from the disk OBJs by TetGen at
///    load time), four elastic-foundation cartilage shells, four disk contacts and eight disk
///    ligaments; no rigid TMJ;
///  - `out_dir/fem_jaw_rigid.urdf`, the same jaw with the rigid TMJ (condyle spheres against the
///    fossae) and no disks;
/// and `out_dir/meshes/*.obj` (in mm, already in the frame of the body that carries them; the
/// disks in the world frame, vertex order kept). Every input is read and checked before anything
/// is written; every output file is first written completely under a temporary name, and the
/// URDFs are renamed into place last, so a failure never leaves a partial model: each URDF is
/// either absent, the previous one, or the new complete one. `out_dir` (and `meshes/`) are
/// created if absent.
/// @throws InputError naming the file (and line, key) for a missing or malformed input: a
///         missing data file, a model.yaml key of the wrong type, inconsistent frames (the hyoid or
///         cartilage centroids of the rotated meshes not matching model.yaml, a bite plane not on its
///         tooth point, a disk ligament's weighted attachment point off model.yaml's particle_world
///         by more than 1e-3 mm), a cartilage shell whose articular face cannot be found; or naming the
///         output file when it cannot be written.
FemJawConversionReport convertFemJaw(const std::filesystem::path& data_dir, const std::filesystem::path& out_dir,
                                     const FemJawConversionOptions& options = {});

}  // namespace jawsim::plugin::convert
