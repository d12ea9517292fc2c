#include "jawsim/plugin/sweep/sweep_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>

#include "jawsim/fem_disk/io/pvd_io.h"
#include "jawsim/fem_disk/io/vtu_io.h"
#include "jawsim/plugin/output/json_reader.h"
#include "jawsim/plugin/output/sto_reader.h"

namespace jawsim::plugin::sweep {

namespace {

FigureValue fromSummary(const FigureSpec& figure, const std::filesystem::path& run_dir) {
  const output::JsonValue summary = output::readJsonFile(run_dir / "summary.json");
  const output::JsonValue* value = output::findJsonPath(summary, figure.summary_path);
  if (value == nullptr) return {std::nullopt, "summary.json has no '" + figure.summary_path + "'"};
  if (value->isNull()) return {std::nullopt, ""};  // jawsim writes non-finite numbers as null
  if (value->kind() != output::JsonValue::Kind::kNumber) {
    return {std::nullopt, "summary.json's '" + figure.summary_path + "' is not a number"};
  }
  return {value->asNumber(), ""};
}

/// The column `figure.column` of the table in `run_dir`; throws std::runtime_error when absent.
std::vector<double> readColumn(const FigureSpec& figure, const std::filesystem::path& run_dir,
                               std::vector<double>* times_s) {
  const output::StoTable table = output::readStoFile(run_dir / figure.table);
  const int column = table.findColumn(figure.column);
  if (column < 0) throw std::runtime_error(figure.table + " has no column '" + figure.column + "'");
  if (table.numRows() == 0) throw std::runtime_error(figure.table + " has no rows");
  std::vector<double> values;
  for (const std::vector<double>& row : table.rows) values.push_back(row[column]);
  *times_s = table.times_s;
  return values;
}

FigureValue fromTable(const FigureSpec& figure, const std::filesystem::path& run_dir,
                      const std::filesystem::path* reference_dir) {
  std::vector<double> times_s;
  std::vector<double> x = readColumn(figure, run_dir, &times_s);
  if (needsReference(figure)) {
    if (reference_dir == nullptr) return {std::nullopt, "the reference variant has no results"};
    std::vector<double> reference_times_s;
    const std::vector<double> x_ref = readColumn(figure, *reference_dir, &reference_times_s);
    bool same_times = reference_times_s.size() == times_s.size();
    for (std::size_t k = 0; same_times && k < times_s.size(); ++k) {
      same_times = std::abs(times_s[k] - reference_times_s[k]) <= 1e-9;
    }
    if (!same_times) {
      return {std::nullopt, figure.table + " has other times than the reference variant's (" +
                                std::to_string(times_s.size()) + " rows against " +
                                std::to_string(reference_times_s.size()) + ")"};
    }
    for (std::size_t k = 0; k < x.size(); ++k) x[k] -= x_ref[k];
  }
  for (double v : x) {
    if (!std::isfinite(v)) return {std::nullopt, figure.table + "'s column '" + figure.column + "' holds a non-finite value"};
  }
  double value = 0;
  switch (figure.statistic) {
    case TableStatistic::kFinal:
    case TableStatistic::kFinalDiffToReference:
      value = x.back();
      break;
    case TableStatistic::kMax:
      value = *std::max_element(x.begin(), x.end());
      break;
    case TableStatistic::kMin:
      value = *std::min_element(x.begin(), x.end());
      break;
    case TableStatistic::kMaxAbsDiffToReference:
      for (double d : x) value = std::max(value, std::abs(d));
      break;
  }
  return {value, ""};
}

/// A disk's nodal field at its last frame, by rest position (points − displacement_m) on a 1 nm
/// grid [m]; throws std::runtime_error when the series, the frame or the field is missing.
std::map<std::array<long long, 3>, double> readLastDiskField(const FigureSpec& figure,
                                                             const std::filesystem::path& run_dir) {
  const std::filesystem::path pvd = run_dir / (figure.disk + ".pvd");
  if (!std::filesystem::exists(pvd)) throw std::runtime_error("the run has no " + pvd.filename().string());
  const std::vector<fem::PvdFrame> frames = fem::readPvd(pvd.string());
  if (frames.empty()) throw std::runtime_error(pvd.filename().string() + " lists no frame");
  fem::VtuFields fields;
  const fem::TetMesh mesh = fem::readVtu((run_dir / frames.back().file).string(), &fields);
  const fem::FieldData* values = nullptr;
  const fem::FieldData* displacement = nullptr;
  for (const fem::FieldData& data : fields.point_data) {
    if (data.name == figure.field && data.num_components == 1) values = &data;
    if (data.name == "displacement_m" && data.num_components == 3) displacement = &data;
  }
  if (values == nullptr) throw std::runtime_error(frames.back().file + " has no scalar point field '" + figure.field + "'");
  if (displacement == nullptr) throw std::runtime_error(frames.back().file + " has no displacement_m");
  std::map<std::array<long long, 3>, double> by_rest_position;
  for (int n = 0; n < mesh.numNodes(); ++n) {
    std::array<long long, 3> key{};
    for (int i = 0; i < 3; ++i) key[i] = std::llround((mesh.nodes(i, n) - displacement->values[3 * n + i]) * 1e9);
    by_rest_position[key] = values->values[n];
  }
  return by_rest_position;
}

FigureValue fromDiskField(const FigureSpec& figure, const std::filesystem::path& run_dir,
                          const std::filesystem::path* reference_dir) {
  if (reference_dir == nullptr) return {std::nullopt, "the reference variant has no results"};
  const auto field = readLastDiskField(figure, run_dir);
  const auto reference = readLastDiskField(figure, *reference_dir);
  double difference = 0, magnitude = 0;
  for (const auto& [position, value] : field) {
    const auto match = reference.find(position);
    if (match == reference.end()) continue;
    difference += std::abs(value - match->second);
    magnitude += std::abs(match->second);
  }
  if (!(magnitude > 0) || !std::isfinite(difference)) {
    return {std::nullopt, figure.disk + ": no node shared with the reference mesh carries a finite, non-zero '" +
                              figure.field + "'"};
  }
  return {difference / magnitude, ""};
}

}  // namespace

FigureValue calcFigure(const FigureSpec& figure, const std::filesystem::path& run_dir,
                       const std::filesystem::path* reference_dir) {
  try {
    switch (figure.source_kind) {
      case FigureSource::kSummary: return fromSummary(figure, run_dir);
      case FigureSource::kTable: return fromTable(figure, run_dir, reference_dir);
      case FigureSource::kDiskFieldDifference: return fromDiskField(figure, run_dir, reference_dir);
    }
    return {std::nullopt, "unknown figure kind"};
  } catch (const std::exception& error) {  // an unreadable or malformed file
    return {std::nullopt, error.what()};
  }
}

}  // namespace jawsim::plugin::sweep
