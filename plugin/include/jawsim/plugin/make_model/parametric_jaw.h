#pragma once
/// @file
/// `jawsim make-model parametric`: the project's own default jaw (models/parametric_jaw/), built
/// from published figures rather than from a data set. The body frames, muscles, ligaments, bite
/// planes, markers and mass properties are the ArtiSynth lineage's figures (lineage_jaw_data.h);
/// the two TMJs (condyle, fossa and eminence, disk, cartilage layers) are generated from a few
/// parameters (tmj_geometry.h), each placed where the lineage's condyle of that side sits.
/// What is generated and how it differs from the anatomical model: models/README.md.

#include <filesystem>
#include <string>
#include <vector>

#include "jawsim/plugin/make_model/tmj_geometry.h"

namespace jawsim::plugin::make_model {

/// The generator's options (the command line's). Defaults are the figures of issue 5.
struct ParametricJawOptions {
  TmjShapeOptions tmj;               ///< both joints
  /// `<disk max_edge_length>` [mm] (TetGen -a, a volume bound); ≤ 0: none (the surface and the
  /// radius-edge bound set the mesh, about 6k tets per disk with the default spacing).
  double disk_max_edge_mm = 0;
  /// `<disk radius_edge_ratio>` (TetGen -q) with `preserve_surface="true"` (-Y): interior points
  /// are added until the tets' radius-edge ratio is at most this, the surface (FEM node i = vertex
  /// i) is kept. Without it (TetGen -pQ) the thick, curved disk is filled with flat tets spanning
  /// four surface nodes, which invert under the first conforming contact.
  double disk_radius_edge_ratio = 2.0;
  /// Disk-ligament attachments: this many disk surface vertices nearest the ligament's target
  /// point on the disk rim, uniformly weighted.
  int attachment_nodes = 16;
};

/// What a generation wrote, and figures of the geometry (for the command's summary and tests).
struct ParametricJawReport {
  std::filesystem::path urdf_path;        ///< DIR/parametric_jaw.urdf (FEM disks)
  std::filesystem::path rigid_urdf_path;  ///< DIR/parametric_jaw_rigid.urdf (rigid TMJ)
  std::vector<std::filesystem::path> mesh_paths;
  TmjGeometry joints[2];                  ///< left, right
  double rigid_condyle_radius_mm[2] = {0, 0};  ///< sphere radius of the rigid variant
  int num_muscles = 0;
};

/// Builds both joints and writes DIR/parametric_jaw.urdf, DIR/parametric_jaw_rigid.urdf and
/// DIR/meshes/*.obj (mm). Output is deterministic: the same options give byte-identical files.
/// @throws fem::InputError naming the option for bad options (validateTmjShape, a non-positive
///         `--disk-max-edge-mm`), or naming the path when the folder cannot be written.
ParametricJawReport generateParametricJaw(const std::filesystem::path& out_dir, const ParametricJawOptions& options);

/// Indices of the `count` vertices of `mesh` nearest `target` (ties by index), in increasing
/// distance: a disk ligament's attachment nodes.
std::vector<int> findNearestVertices(const fem::TriMesh& mesh, const Eigen::Vector3d& target, int count);

}  // namespace jawsim::plugin::make_model
