#pragma once
/// @file
/// DiskFieldRecorder: the FEM disks' fields of a run, for ParaView (DESIGN.md, "Outputs"):
///  - `<disk>.pvd` with `.vtu` frames (folder `<disk>_frames/`): point fields displacement_m,
///    von_mises_pa and max_principal_pa (nodal averages, rest-volume weighted) and
///    contact_pressure_pa (the EF pressure on the surface nodes); cell fields von_mises_pa and
///    max_principal_pa (per element, Cauchy stress); and max_abs_principal_pa as point and cell
///    field: the principal stress of largest magnitude, signed (fem::calcMaxAbsPrincipalStress,
///    ArtiSynth's MAP stress), at a node of the stress tensor averaged over the node's tets with
///    equal weights, as ArtiSynth's FemNode3d computes the stress of its colour maps;
///  - `<cartilage>.pvd` with frames of each cartilage layer's articular surface in G and its
///    contact_pressure_pa: at a layer vertex, the largest pressure of the disk nodes whose
///    closest layer triangle uses that vertex;
///  - the summary's `disks` object: per side peak_von_mises_pa, peak_max_principal_pa (over all
///    recorded samples and elements), peak_nodal_von_mises_pa, peak_nodal_max_principal_pa (the
///    same over the nodal averages of the point fields: what a nodal colour map such as the
///    paper's shows, without the single-element peaks of slivers), peak_max_abs_principal_pa and
///    peak_nodal_max_abs_principal_pa (the largest |max_abs_principal_pa| of the elements and of
///    the nodes: a magnitude, compression or tension), tets and nodes.
/// Frames are written every `frame_interval_s` of simulated time and at the last sample;
/// each file is written atomically, and the .pvd is rewritten with every frame, so a run that
/// stops part-way leaves complete files up to its last frame.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/plugin/output/json_writer.h"

namespace jawsim::plugin::system {
class JawSystem;
}

namespace jawsim::plugin::output {

class DiskFieldRecorder {
 public:
  /// Records the disks of `system` (none: a no-op); frames go to `out_dir` when `write_files`.
  DiskFieldRecorder(const system::JawSystem& system, std::filesystem::path out_dir, bool write_files,
                    double frame_interval_s);

  /// Samples the stresses at `state` (realized to Velocity) at time t [s]; writes a frame when
  /// one is due or `last` is set.
  void record(const SimTK::State& state, double time_s, bool last);
  /// Adds `disks` (per side) to the summary.
  void addSummaryKeys(JsonValue* summary) const;

 private:
  void writeFrames(const SimTK::State& state, double time_s);

  const system::JawSystem& system_;
  std::filesystem::path out_dir_;
  bool write_files_;
  double frame_interval_s_;
  double next_frame_s_ = 0;
  std::vector<double> peak_von_mises_pa_;     ///< [disks]
  std::vector<double> peak_max_principal_pa_; ///< [disks]
  std::vector<double> peak_nodal_von_mises_pa_, peak_nodal_max_principal_pa_;  ///< [disks]
  std::vector<double> peak_max_abs_principal_pa_, peak_nodal_max_abs_principal_pa_;  ///< [disks], magnitudes
  std::vector<std::vector<fem::PvdFrame>> disk_frames_, cartilage_frames_;
  // Per disk, the last sample's element and nodal fields (for the next frame).
  std::vector<Eigen::VectorXd> element_von_mises_, element_max_principal_, element_max_abs_principal_;
  std::vector<Eigen::VectorXd> nodal_von_mises_, nodal_max_principal_, nodal_max_abs_principal_;
};

}  // namespace jawsim::plugin::output
