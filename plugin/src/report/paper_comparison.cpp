#include "jawsim/plugin/report/paper_comparison.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace jawsim::plugin::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct TaskFigure {
  std::string task;
  double paper;
  std::string paper_text;
};

/// Adds one row per run of `task` (or a "not run" row) with `value` of its metrics.
void addTaskRows(std::vector<PaperRow>* rows, const std::vector<LabelledMetrics>& runs, const std::string& figure,
                 const TaskFigure& task, bool needs_disks, const std::function<double(const RunMetrics&)>& value) {
  // A disk figure leaves out the task's rigid-TMJ runs when another run of it has disks.
  bool task_has_disks = false;
  for (const LabelledMetrics& run : runs) {
    task_has_disks = task_has_disks || (run.metrics.task == task.task && !run.metrics.disks.empty());
  }
  bool any = false;
  for (const LabelledMetrics& run : runs) {
    if (run.metrics.task != task.task) continue;
    if (needs_disks && task_has_disks && run.metrics.disks.empty()) continue;
    any = true;
    PaperRow row{figure, task.task, run.label, task.paper_text, task.paper, kNaN, ""};
    if (needs_disks && run.metrics.disks.empty()) {
      row.jawsim_text = "rigid TMJ (no disks)";
    } else {
      row.jawsim = value(run.metrics);
      if (!std::isfinite(row.jawsim)) row.jawsim_text = "n/a";
    }
    rows->push_back(row);
  }
  if (!any) rows->push_back({figure, task.task, "", task.paper_text, task.paper, kNaN, "not run"});
}

const std::vector<TaskFigure> kVonMises = {{"open", 250, "~250"}, {"protrude", 150, "~150"}, {"clench", 500, "~500"}};
const std::vector<TaskFigure> kPrincipal = {{"open", 150, "~150"}, {"protrude", 100, "~100"}, {"clench", 250, "~250"}};

}  // namespace

double PaperRow::getRatio() const {
  if (!std::isfinite(paper) || !std::isfinite(jawsim) || paper == 0) return kNaN;
  return jawsim / paper;
}

std::vector<PaperRow> comparePaperFigures(const std::vector<LabelledMetrics>& runs) {
  std::vector<PaperRow> rows;
  addTaskRows(&rows, runs, "rest gap [mm]", {"rest", 5, "5"}, false,
              [](const RunMetrics& m) { return 1e3 * m.final_gap_m; });
  addTaskRows(&rows, runs, "max opening gap [mm]", {"open", 30, "30 (in vivo 44-51)"}, false,
              [](const RunMetrics& m) { return 1e3 * m.max_gap_m; });
  // Each disk stress measure against the paper's peaks: the element peaks, the peaks of the nodal
  // averages (the paper's figures are nodal colour maps) and the last frame's element P90.
  struct StressFigure {
    const char* figure;
    const std::vector<TaskFigure>& paper;
    const char* paper_suffix;
    double (RunMetrics::*value)() const;  // [Pa]
  };
  const StressFigure stress_figures[] = {
      {"peak disk von Mises [kPa]", kVonMises, "", &RunMetrics::getPeakVonMises},
      {"peak disk max principal [kPa]", kPrincipal, "", &RunMetrics::getPeakMaxPrincipal},
      {"peak nodal von Mises [kPa]", kVonMises, "", &RunMetrics::getPeakNodalVonMises},
      {"peak nodal max principal [kPa]", kPrincipal, "", &RunMetrics::getPeakNodalMaxPrincipal},
      // ArtiSynth's principal-stress map (MAP: the largest-magnitude principal stress, here its
      // magnitude), the lineage's own measure.
      {"peak |max abs principal| (ArtiSynth MAP) [kPa]", kPrincipal, "", &RunMetrics::getPeakMaxAbsPrincipal},
      {"peak nodal |max abs principal| (ArtiSynth MAP) [kPa]", kPrincipal, "",
       &RunMetrics::getPeakNodalMaxAbsPrincipal},
      {"P90 element von Mises, last frame [kPa]", kVonMises, " (peak)", &RunMetrics::getP90VonMises},
      {"P90 element max principal, last frame [kPa]", kPrincipal, " (peak)", &RunMetrics::getP90MaxPrincipal},
  };
  for (const StressFigure& stress : stress_figures) {
    for (const TaskFigure& task : stress.paper) {
      addTaskRows(&rows, runs, stress.figure, {task.task, task.paper, task.paper_text + stress.paper_suffix}, true,
                  [&stress](const RunMetrics& m) { return 1e-3 * (m.*stress.value)(); });
    }
  }
  for (const std::string task : {"open", "protrude", "clench"}) {
    addTaskRows(&rows, runs, "peak contact pressure / peak max principal", {task, 10, "~10"}, true,
                [](const RunMetrics& m) { return m.peak_contact_pressure_pa / m.getPeakMaxPrincipal(); });
    addTaskRows(&rows, runs, "P90 contact pressure / P90 max principal, last frame", {task, 10, "~10"}, true,
                [](const RunMetrics& m) { return m.getP90ContactPressure() / m.getP90MaxPrincipal(); });
  }
  // Mesh quality: the paper's two disks, in the order it gives them, beside jawsim's left and
  // right; once per model (its runs share the meshes).
  const double paper_ratio[2] = {2.25, 1.85}, paper_dihedral[2] = {113, 110.9};
  std::vector<std::string> models_seen;
  for (const LabelledMetrics& run : runs) {
    if (run.metrics.disks.empty() || !run.metrics.disks.front().has_frames) continue;
    if (std::find(models_seen.begin(), models_seen.end(), run.metrics.model) != models_seen.end()) continue;
    models_seen.push_back(run.metrics.model);
    for (std::size_t k = 0; k < run.metrics.disks.size(); ++k) {
      const DiskMetrics& disk = run.metrics.disks[k];
      if (!disk.has_frames) continue;
      const std::size_t p = std::min<std::size_t>(k, 1);
      rows.push_back({"mean radius-edge ratio, " + disk.side + " disk", run.metrics.task, run.label,
                      k == 0 ? "2.25" : "1.85", paper_ratio[p], disk.rest_quality.radius_edge_ratio.mean, ""});
      rows.push_back({"mean max dihedral angle, " + disk.side + " disk [deg]", run.metrics.task, run.label,
                      k == 0 ? "113" : "110.9", paper_dihedral[p], disk.rest_quality.max_dihedral_deg.mean, ""});
    }
  }
  for (const LabelledMetrics& run : runs) {
    PaperRow row{"wall time per simulated second [s]" + std::string(run.metrics.disks.empty() ? " (rigid TMJ)" : ""),
                 run.metrics.task, run.label, "441", 441, run.metrics.wall_per_simulated_s, ""};
    if (!std::isfinite(row.jawsim)) row.jawsim_text = "n/a";
    rows.push_back(row);
  }
  return rows;
}

double getPaperValueForFigure(const std::string& figure, const std::string& task) {
  if (figure == "max_interincisal_gap_m") return task == "open" ? 30 : kNaN;
  if (figure == "final_interincisal_gap_m") return task == "rest" ? 5 : kNaN;
  auto endsWith = [&](const std::string& suffix) {
    return figure.rfind("disks.", 0) == 0 && figure.size() > suffix.size() &&
           figure.compare(figure.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  const std::vector<TaskFigure>* table = endsWith(".peak_von_mises_pa")       ? &kVonMises
                                         : endsWith(".peak_max_principal_pa") ? &kPrincipal
                                                                              : nullptr;
  if (table == nullptr) return kNaN;
  for (const TaskFigure& entry : *table) {
    if (entry.task == task) return entry.paper;
  }
  return kNaN;
}

}  // namespace jawsim::plugin::report
