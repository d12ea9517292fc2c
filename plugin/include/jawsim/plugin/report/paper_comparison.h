#pragma once
/// @file
/// The table of `jawsim report` that sets jawsim's figures beside those of B. Sagl et al.
/// (2019), "A Dynamic Jaw Model With a Finite-Element Temporomandibular Joint", Front. Physiol.
/// 10:1156: the rest gap (5 mm) and maximum opening gap (30 mm; 44–51 mm in vivo), the peak disk
/// von Mises stress in opening, protrusion and clenching (≈ 250, 150, 500 kPa) and maximum
/// principal stress (≈ 150, 100, 250 kPa), the contact pressure about an order of magnitude above
/// the principal stress, the disk meshes' mean radius-edge ratio (2.25, 1.85) and mean maximum
/// dihedral angle (113°, 110.9°), and 441 s of wall time per simulated second.

#include <string>
#include <vector>

#include "jawsim/plugin/report/run_metrics.h"

namespace jawsim::plugin::report {

/// A run's figures under the name the report gives it.
struct LabelledMetrics {
  std::string label;
  RunMetrics metrics;
};

/// One row: a figure of one run (or "not run") against the paper's, in display units.
struct PaperRow {
  std::string figure;      ///< "max opening gap [mm]"
  std::string task;        ///< rest, open, protrude, clench, or "any"
  std::string run;         ///< the run's label; empty when no run of the task was given
  std::string paper_text;  ///< the paper's value as it reads ("30 (in vivo 44-51)")
  double paper = 0;        ///< the paper's value for the ratio (NaN: none)
  double jawsim = 0;       ///< jawsim's value (NaN: see jawsim_text)
  std::string jawsim_text; ///< instead of a number: "not run", "rigid TMJ (no disks)"
  /// jawsim / paper (NaN when either is missing).
  double getRatio() const;
};

/// The rows for `runs`: per figure one row per run of its task (a task without a run shows one
/// "not run" row; a disk figure shows a task's rigid-TMJ runs, as "rigid TMJ (no disks)", only
/// when none of its runs has disks); the mesh-quality rows for the first run with disks of every model, and the
/// wall time of every run.
std::vector<PaperRow> comparePaperFigures(const std::vector<LabelledMetrics>& runs);

/// The paper's figure (display units) for a sweep figure named `figure` (a summary key path) in
/// a sweep of task `task`, NaN when the paper has none: max_interincisal_gap_m (open: 30 mm),
/// final_interincisal_gap_m (rest: 5 mm), disks.<side>.peak_von_mises_pa and
/// disks.<side>.peak_max_principal_pa (open, protrude, clench: the values above, in kPa).
double getPaperValueForFigure(const std::string& figure, const std::string& task);

}  // namespace jawsim::plugin::report
