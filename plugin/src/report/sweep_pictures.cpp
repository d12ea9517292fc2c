#include "jawsim/plugin/report/sweep_pictures.h"

#include <cctype>
#include <cmath>

#include "jawsim/plugin/report/display_units.h"
#include "jawsim/plugin/report/paper_comparison.h"
#include "jawsim/plugin/report/plot_axes.h"

namespace jawsim::plugin::report {

namespace fs = std::filesystem;

std::string getSweepTask(const SweepFolder& sweep) {
  for (const SweepVariant& variant : sweep.variants) {
    if (variant.name == sweep.reference && variant.run) return variant.run->scenario;
  }
  for (const SweepVariant& variant : sweep.variants) {
    if (variant.run) return variant.run->scenario;
  }
  return "";
}

BarChart makeSweepFigureChart(const SweepFolder& sweep, std::size_t index) {
  const std::string& figure = sweep.figures.at(index);
  const DisplayUnit unit = getDisplayUnit(figure);
  BarChart chart;
  chart.text = {figure + ", sweep " + sweep.name, "", unit.unit.empty() ? figure : figure + " [" + unit.unit + "]"};
  for (const SweepVariant& variant : sweep.variants) {
    Bar bar;
    bar.label = variant.name;
    bar.value = variant.figures.at(index) * unit.per_si;
    bar.failed = !variant.isCompleted();
    bar.highlighted = variant.name == sweep.reference;
    chart.bars.push_back(bar);
  }
  const double paper = getPaperValueForFigure(getFigureSource(sweep, index), getSweepTask(sweep));
  if (std::isfinite(paper)) {
    chart.reference_lines.push_back({paper, "paper: " + formatValue(paper) + " " + unit.unit, {110, 110, 110}});
  }
  return chart;
}

LineChart makeSweepGapChart(const SweepFolder& sweep) {
  LineChart chart;
  chart.text = {"Inter-incisal gap of the variants, sweep " + sweep.name, "time [s]", "gap [mm]"};
  chart.y_from_zero = true;
  int k = 0;
  for (const SweepVariant& variant : sweep.variants) {
    if (!variant.run) continue;
    std::vector<double> gap = getColumn(variant.run->states, "interincisal_gap_m");
    if (gap.empty()) continue;
    for (double& g : gap) g *= 1e3;
    LineSeries series{variant.name + (variant.isCompleted() ? "" : " (failed)"), variant.run->states.times_s, gap,
                      getSeriesColour(k++)};
    series.dashed = variant.name == sweep.reference;
    chart.series.push_back(std::move(series));
  }
  if (chart.series.size() > 10) {
    for (LineSeries& series : chart.series) series.label.clear();  // too many for a legend
  }
  return chart;
}

std::vector<Picture> writeSweepPictures(const SweepFolder& sweep, const fs::path& report_dir, const std::string& folder,
                                        const PictureSize& size) {
  fs::create_directories(report_dir / folder);
  std::vector<Picture> pictures;
  for (std::size_t f = 0; f < sweep.figures.size(); ++f) {
    const std::string file = folder + "/figure_" + makeFileName(sweep.figures[f]) + ".png";
    renderBarChart(makeSweepFigureChart(sweep, f), size.width, size.height).writePng(report_dir / file);
    pictures.push_back({sweep.figures[f], file, "The figure " + sweep.figures[f] + " of each variant."});
  }
  const LineChart gap = makeSweepGapChart(sweep);
  if (!gap.series.empty()) {
    const std::string file = folder + "/gap_variants.png";
    renderLineChart(gap, size.width, size.height).writePng(report_dir / file);
    pictures.push_back({"Inter-incisal gap of the variants", file,
                        "The gap over time of every variant with a run folder (the reference dashed)."});
  }
  return pictures;
}

std::string makeFileName(const std::string& name) {
  std::string out;
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    out += (std::isalnum(u) || c == '-' || c == '_' || c == '.') ? c : '_';
  }
  if (out.empty() || out == "." || out == "..") out = "_" + out;
  return out;
}

}  // namespace jawsim::plugin::report
