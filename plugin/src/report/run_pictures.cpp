#include "jawsim/plugin/report/run_pictures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "jawsim/fem_disk/mesh/surface_extraction.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {

namespace fs = std::filesystem;

namespace {

const char* kOrientation = "along the vertical axis, anterior up; inferior views mirrored";

std::vector<double> scaled(std::vector<double> values, double factor, double offset = 0) {
  for (double& v : values) v = factor * (v - offset);
  return values;
}

std::string formatTime(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", t);
  return text;
}

/// A point's sagittal path [mm] from the states' columns <prefix>_y_m, <prefix>_z_m.
bool addSagittalPath(LineChart* chart, const RunFolder& run, const std::string& prefix, const std::string& label,
                     Rgb colour) {
  const std::vector<double> y = getColumn(run.states, prefix + "_y_m");
  const std::vector<double> z = getColumn(run.states, prefix + "_z_m");
  if (y.empty() || z.empty()) return false;
  chart->series.push_back({label, scaled(y, -1e3, y.front()), scaled(z, 1e3, z.front()), colour, false, true});
  return true;
}

ViewDirection viewOfLayer(const RunCartilage& layer) {
  if (layer.body == "mandible") return ViewDirection::kSuperior;
  if (layer.body == "skull") return ViewDirection::kInferior;
  double nz = 0;
  const fem::TriMesh& s = layer.last.surface_m;
  for (int t = 0; t < s.numTriangles(); ++t) {
    const Eigen::Vector3d a = s.vertices.col(s.triangles(0, t)), b = s.vertices.col(s.triangles(1, t)),
                          c = s.vertices.col(s.triangles(2, t));
    nz += (b - a).cross(c - a).z();
  }
  return nz >= 0 ? ViewDirection::kSuperior : ViewDirection::kInferior;
}

}  // namespace

LineChart makeGapChart(const RunFolder& run) {
  LineChart chart;
  chart.text = {"Inter-incisal gap, " + run.label, "time [s]", "gap [mm]"};
  chart.y_from_zero = true;
  const std::vector<double> gap = getColumn(run.states, "interincisal_gap_m");
  if (!gap.empty()) chart.series.push_back({"jawsim (" + run.scenario + ")", run.states.times_s, scaled(gap, 1e3), getSeriesColour(0)});
  if (run.scenario == "open") chart.reference_lines.push_back({30, "paper: 30 mm", {110, 110, 110}});
  if (run.scenario == "rest") chart.reference_lines.push_back({5, "paper: 5 mm", {110, 110, 110}});
  return chart;
}

LineChart makeIncisorPathChart(const RunFolder& run) {
  LineChart chart;
  chart.text = {"Incisor path, sagittal plane, " + run.label, "anterior displacement [mm]",
                "superior displacement [mm]"};
  chart.equal_aspect = true;
  addSagittalPath(&chart, run, "incisor", "incisor (disc: start)", getSeriesColour(0));
  return chart;
}

LineChart makeCondylePathChart(const RunFolder& run) {
  LineChart chart;
  chart.text = {"Condyle paths, sagittal plane, " + run.label, "anterior displacement [mm]",
                "superior displacement [mm]"};
  chart.equal_aspect = true;
  addSagittalPath(&chart, run, "condyle_left", "left condyle", getSeriesColour(0));
  addSagittalPath(&chart, run, "condyle_right", "right condyle", getSeriesColour(1));
  if (!chart.series.empty()) chart.series.front().label += " (disc: start)";
  return chart;
}

LineChart makeMuscleForceChart(const RunFolder& run, int count) {
  LineChart chart;
  chart.text = {"Largest muscle forces, " + run.label, "time [s]", "force [N]"};
  chart.y_from_zero = true;
  if (!run.muscles) return chart;
  const output::StoTable& table = *run.muscles;
  const std::string suffix = "_force_N";
  std::vector<std::pair<double, int>> peaks;
  for (int c = 0; c < static_cast<int>(table.column_labels.size()); ++c) {
    const std::string& label = table.column_labels[static_cast<std::size_t>(c)];
    if (label.size() <= suffix.size() || label.compare(label.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    double peak = 0;
    for (const std::vector<double>& row : table.rows) peak = std::max(peak, std::abs(row[static_cast<std::size_t>(c)]));
    peaks.emplace_back(peak, c);
  }
  std::stable_sort(peaks.begin(), peaks.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (int k = 0; k < std::min<int>(count, static_cast<int>(peaks.size())); ++k) {
    const int c = peaks[static_cast<std::size_t>(k)].second;
    const std::string& label = table.column_labels[static_cast<std::size_t>(c)];
    std::vector<double> force;
    for (const std::vector<double>& row : table.rows) force.push_back(row[static_cast<std::size_t>(c)]);
    chart.series.push_back({label.substr(0, label.size() - suffix.size()), table.times_s, force, getSeriesColour(k)});
  }
  return chart;
}

FieldMapFigure makeDiskStressFigure(const RunFolder& run, const std::string& field, const std::string& what,
                                    const std::string& bar_title) {
  FieldMapFigure figure;
  double time = 0;
  for (const RunDisk& disk : run.disks) {
    const fem::FieldData* values = findField(disk.last.fields.point_data, field);
    if (values == nullptr || values->num_components != 1) continue;
    time = disk.last.time_s;
    const fem::ExtractedSurface surface = fem::extractSurface(disk.last.mesh_m);
    Eigen::VectorXd nodal(surface.surface.numVertices());
    for (int k = 0; k < nodal.size(); ++k) {
      nodal(k) = values->values[static_cast<std::size_t>(surface.surface_to_node[static_cast<std::size_t>(k)])];
    }
    for (ViewDirection view : {ViewDirection::kSuperior, ViewDirection::kInferior}) {
      FieldMapPanel panel;
      panel.caption = disk.side + " disk, " + (view == ViewDirection::kSuperior ? "superior" : "inferior") + " view";
      panel.surface_m = surface.surface;
      panel.values = nodal;
      panel.view = view;
      figure.panels.push_back(std::move(panel));
    }
  }
  figure.title = "Disk " + what + ", t = " + formatTime(time) + " s, " + run.label;
  figure.bar_title = bar_title;
  figure.footer = kOrientation;
  return figure;
}

FieldMapFigure makeCartilagePressureFigure(const RunFolder& run) {
  FieldMapFigure figure;
  double time = 0;
  for (const RunCartilage& layer : run.cartilages) {
    const fem::FieldData* values = findField(layer.last.fields.point_data, "contact_pressure_pa");
    if (values == nullptr || values->num_components != 1) continue;
    time = layer.last.time_s;
    FieldMapPanel panel;
    panel.view = viewOfLayer(layer);
    panel.caption = layer.disk_side + " " + layer.body + " layer, " +
                    (panel.view == ViewDirection::kSuperior ? "superior" : "inferior");
    panel.surface_m = layer.last.surface_m;
    // Framed by its disk (the layer may reach far beyond it), 15 % to spare.
    for (const RunDisk& disk : run.disks) {
      if (disk.side != layer.disk_side) continue;
      Eigen::Matrix2d box = calcScreenBounds(fem::extractSurface(disk.last.mesh_m).surface, getOrthographicView(panel.view));
      const Eigen::Vector2d margin = 0.15 * (box.col(1) - box.col(0));
      box.col(0) -= margin;
      box.col(1) += margin;
      panel.fit_bounds_uv = box;
    }
    panel.values = Eigen::Map<const Eigen::VectorXd>(values->values.data(), static_cast<Eigen::Index>(values->values.size()));
    figure.panels.push_back(std::move(panel));
  }
  figure.title = "Cartilage contact pressure, t = " + formatTime(time) + " s, " + run.label;
  figure.bar_title = "pressure [kPa]";
  figure.footer = kOrientation;
  return figure;
}

std::vector<Picture> writeRunPictures(const RunFolder& run, const fs::path& report_dir, const std::string& folder,
                                      const PictureSize& size) {
  fs::create_directories(report_dir / folder);
  std::vector<Picture> pictures;
  auto add = [&](const std::string& name, const Canvas& canvas, const std::string& title, const std::string& caption) {
    const std::string file = folder + "/" + name;
    canvas.writePng(report_dir / file);
    pictures.push_back({title, file, caption});
  };
  const LineChart gap = makeGapChart(run);
  if (!gap.series.empty()) {
    add("gap.png", renderLineChart(gap, size.width, size.height), "Inter-incisal gap",
        "The distance between the upper and lower incisor points over time.");
  }
  const LineChart incisor = makeIncisorPathChart(run);
  if (!incisor.series.empty()) {
    add("incisor_path.png", renderLineChart(incisor, size.width, size.height), "Incisor path",
        "The lower incisor point's path in the sagittal plane, from its first sample (equal scales).");
  }
  const LineChart condyles = makeCondylePathChart(run);
  if (!condyles.series.empty()) {
    add("condyle_paths.png", renderLineChart(condyles, size.width, size.height), "Condyle paths",
        "Each condyle point's path in the sagittal plane, from its first sample (equal scales).");
  }
  const LineChart muscles = makeMuscleForceChart(run);
  if (!muscles.series.empty()) {
    add("muscle_forces.png", renderLineChart(muscles, size.width, size.height), "Muscle forces",
        "The " + std::to_string(muscles.series.size()) + " muscles with the largest peak force.");
  }
  struct StressMap {
    const char* field;
    const char* file;
    const char* what;  // in the figure's and the section's titles
    const char* bar_title;
    const char* averaging;
  };
  const StressMap maps[] = {
      {"von_mises_pa", "disk_von_mises.png", "von Mises stress", "von Mises [kPa]", "Nodal (volume-averaged) stress"},
      {"max_principal_pa", "disk_max_principal.png", "maximum principal stress", "max principal [kPa]",
       "Nodal (volume-averaged) stress"},
      {"max_abs_principal_pa", "disk_max_abs_principal.png", "MAP stress (max-abs principal)", "MAP [kPa]",
       "The principal stress of largest magnitude, signed, of the nodal stress tensor (averaged over each node's tets)"},
  };
  for (const StressMap& map : maps) {
    const FieldMapFigure figure = makeDiskStressFigure(run, map.field, map.what, map.bar_title);
    if (figure.panels.empty()) continue;
    add(map.file, renderFieldMapFigure(figure, size.width, size.height), std::string("Disk ") + map.what,
        std::string(map.averaging) +
            " on each disk's boundary surface at the last frame (deformed), in orthographic views along the skull's "
            "vertical axis: superior views from above with anterior up and the subject's right on the right, inferior "
            "views from below (mirrored: the subject's left on the right). The colour scale ends at the 99th "
            "percentile of the values shown; the maximum is printed under it.");
  }
  const FieldMapFigure pressure = makeCartilagePressureFigure(run);
  if (!pressure.panels.empty()) {
    add("contact_pressure.png", renderFieldMapFigure(pressure, size.width, size.height), "Cartilage contact pressure",
        "The elastic-foundation pressure on each cartilage layer's articular surface at the last frame, framed by "
        "its disk: the mandible's layers seen from above, the skull's from below (orientation as the disk maps). "
        "The colour scale ends at the 99th percentile of the values shown.");
  }
  return pictures;
}

}  // namespace jawsim::plugin::report
