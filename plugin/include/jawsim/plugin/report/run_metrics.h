#pragma once
/// @file
/// The figures `jawsim report` sets beside the paper's (Sagl et al. 2019), computed from a run
/// folder: gaps, the disks' peak and robust stresses, contact pressure against principal
/// stress, the disk meshes' quality and the wall time per simulated second.

#include <string>
#include <vector>

#include "jawsim/fem_disk/post/mesh_quality.h"
#include "jawsim/plugin/report/run_folder.h"

namespace jawsim::plugin::report {

/// One disk's figures (SI).
struct DiskMetrics {
  std::string side;
  double peak_von_mises_pa = 0;       ///< summary: over every recorded sample and element
  double peak_max_principal_pa = 0;   ///< summary: as above
  /// summary: the same over the nodal averages (NaN for a run written before they were kept)
  double peak_nodal_von_mises_pa = 0, peak_nodal_max_principal_pa = 0;
  /// summary: the largest |max-absolute principal stress| (ArtiSynth's MAP stress) of the elements
  /// and of the nodes (NaN for a run written before they were kept)
  double peak_max_abs_principal_pa = 0, peak_nodal_max_abs_principal_pa = 0;
  double last_time_s = 0;             ///< the time of the last frame
  double p90_von_mises_pa = 0;        ///< 90th percentile of the element von Mises, last frame
  double p90_max_principal_pa = 0;    ///< 90th percentile of the element max principal, last frame
  double p90_contact_pressure_pa = 0; ///< 90th percentile of the positive node contact pressures, last frame (NaN: none)
  int tets = 0, nodes = 0;             ///< summary
  bool has_frames = false;             ///< the run folder holds the disk's series (else the P90s are NaN)
  /// The quality of the rest mesh: the first frame's nodes less their displacement_m (when
  /// has_frames).
  fem::MeshQualityReport rest_quality{};
};

struct RunMetrics {
  std::string task;                    ///< the scenario's name
  std::string model;                   ///< the model's name
  std::string status;                  ///< "completed" or "failed"
  double max_gap_m = 0;                ///< summary max_interincisal_gap_m (NaN when absent)
  double final_gap_m = 0;              ///< summary final_interincisal_gap_m
  double wall_time_s = 0, simulated_time_s = 0;
  double wall_per_simulated_s = 0;     ///< wall_time_s / simulated_time_s (NaN when 0 s simulated)
  double peak_contact_pressure_pa = 0; ///< summary (NaN on a rigid TMJ)
  std::vector<DiskMetrics> disks;      ///< the summary's disks; empty on a rigid TMJ
  /// The largest of the disks' (NaN without disks).
  double getPeakVonMises() const;
  double getPeakMaxPrincipal() const;
  double getPeakNodalVonMises() const;
  double getPeakNodalMaxPrincipal() const;
  double getPeakMaxAbsPrincipal() const;
  double getPeakNodalMaxAbsPrincipal() const;
  double getP90VonMises() const;
  double getP90MaxPrincipal() const;
  double getP90ContactPressure() const;
};

/// The figures of `run` (the per-frame ones from the series it was read with). Throws fem::InputError naming the frame file when a disk frame lacks
/// the cell fields von_mises_pa and max_principal_pa.
RunMetrics calcRunMetrics(const RunFolder& run);

}  // namespace jawsim::plugin::report
