#include "jawsim/plugin/report/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/report/percentile.h"

namespace jawsim::plugin::report {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const std::vector<double>& requireCellField(const DiskFrame& frame, const std::string& name) {
  const fem::FieldData* field = findField(frame.fields.cell_data, name);
  JAWSIM_THROW_UNLESS(field != nullptr && field->num_components == 1, frame.file.string(),
                      "has no scalar cell field '" + name + "'",
                      "give the frames 'jawsim run' writes (disk_<side>_frames/*.vtu)");
  return field->values;
}

double maxOver(const std::vector<DiskMetrics>& disks, double DiskMetrics::*member) {
  double best = kNaN;
  for (const DiskMetrics& disk : disks) {
    if (std::isnan(disk.*member)) continue;
    best = std::isnan(best) ? disk.*member : std::max(best, disk.*member);
  }
  return best;
}

}  // namespace

double RunMetrics::getPeakVonMises() const { return maxOver(disks, &DiskMetrics::peak_von_mises_pa); }
double RunMetrics::getPeakMaxPrincipal() const { return maxOver(disks, &DiskMetrics::peak_max_principal_pa); }
double RunMetrics::getPeakNodalVonMises() const { return maxOver(disks, &DiskMetrics::peak_nodal_von_mises_pa); }
double RunMetrics::getPeakNodalMaxPrincipal() const {
  return maxOver(disks, &DiskMetrics::peak_nodal_max_principal_pa);
}
double RunMetrics::getPeakMaxAbsPrincipal() const { return maxOver(disks, &DiskMetrics::peak_max_abs_principal_pa); }
double RunMetrics::getPeakNodalMaxAbsPrincipal() const {
  return maxOver(disks, &DiskMetrics::peak_nodal_max_abs_principal_pa);
}
double RunMetrics::getP90VonMises() const { return maxOver(disks, &DiskMetrics::p90_von_mises_pa); }
double RunMetrics::getP90MaxPrincipal() const { return maxOver(disks, &DiskMetrics::p90_max_principal_pa); }
double RunMetrics::getP90ContactPressure() const { return maxOver(disks, &DiskMetrics::p90_contact_pressure_pa); }

RunMetrics calcRunMetrics(const RunFolder& run) {
  RunMetrics metrics;
  metrics.task = run.scenario;
  metrics.model = run.model;
  metrics.status = run.status;
  metrics.max_gap_m = getSummaryNumber(run, "max_interincisal_gap_m");
  metrics.final_gap_m = getSummaryNumber(run, "final_interincisal_gap_m");
  metrics.wall_time_s = getSummaryNumber(run, "wall_time_s");
  metrics.simulated_time_s = getSummaryNumber(run, "simulated_time_s");
  metrics.wall_per_simulated_s =
      metrics.simulated_time_s > 0 ? metrics.wall_time_s / metrics.simulated_time_s : kNaN;
  metrics.peak_contact_pressure_pa = getSummaryNumber(run, "peak_contact_pressure_pa");
  const output::JsonValue* disks = run.summary.find("disks");
  if (disks == nullptr || disks->kind() != output::JsonValue::Kind::kObject) return metrics;
  for (const auto& [side, entry] : disks->members()) {
    if (entry.kind() != output::JsonValue::Kind::kObject) continue;
    DiskMetrics d;
    d.side = side;
    d.peak_von_mises_pa = getSummaryNumber(run, "disks." + side + ".peak_von_mises_pa");
    d.peak_max_principal_pa = getSummaryNumber(run, "disks." + side + ".peak_max_principal_pa");
    d.peak_nodal_von_mises_pa = getSummaryNumber(run, "disks." + side + ".peak_nodal_von_mises_pa");
    d.peak_nodal_max_principal_pa = getSummaryNumber(run, "disks." + side + ".peak_nodal_max_principal_pa");
    d.peak_max_abs_principal_pa = getSummaryNumber(run, "disks." + side + ".peak_max_abs_principal_pa");
    d.peak_nodal_max_abs_principal_pa = getSummaryNumber(run, "disks." + side + ".peak_nodal_max_abs_principal_pa");
    d.tets = static_cast<int>(getSummaryNumber(run, "disks." + side + ".tets"));
    d.nodes = static_cast<int>(getSummaryNumber(run, "disks." + side + ".nodes"));
    d.last_time_s = d.p90_von_mises_pa = d.p90_max_principal_pa = d.p90_contact_pressure_pa = kNaN;
    const auto disk = std::find_if(run.disks.begin(), run.disks.end(), [&](const RunDisk& r) { return r.side == side; });
    if (disk != run.disks.end()) {
      d.has_frames = true;
      d.last_time_s = disk->last.time_s;
      d.p90_von_mises_pa = calcPercentile(requireCellField(disk->last, "von_mises_pa"), 0.9);
      d.p90_max_principal_pa = calcPercentile(requireCellField(disk->last, "max_principal_pa"), 0.9);
      if (const fem::FieldData* pressure = findField(disk->last.fields.point_data, "contact_pressure_pa")) {
        std::vector<double> positive;
        for (double p : pressure->values) {
          if (p > 0) positive.push_back(p);
        }
        d.p90_contact_pressure_pa = calcPercentile(positive, 0.9);
      }
      fem::TetMesh rest = disk->first.mesh_m;
      if (const fem::FieldData* u = findField(disk->first.fields.point_data, "displacement_m");
          u != nullptr && u->num_components == 3) {
        rest.nodes -= Eigen::Map<const Eigen::Matrix3Xd>(u->values.data(), 3, rest.numNodes());
      }
      d.rest_quality = fem::calcMeshQuality(rest);
    }
    metrics.disks.push_back(d);
  }
  return metrics;
}

}  // namespace jawsim::plugin::report
