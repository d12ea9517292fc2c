#include "jawsim/plugin/sweep/sweep_figures.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

}  // namespace

FigureValue calcFigure(const FigureSpec& figure, const std::filesystem::path& run_dir,
                       const std::filesystem::path* reference_dir) {
  try {
    return figure.source_kind == FigureSource::kSummary ? fromSummary(figure, run_dir)
                                                         : fromTable(figure, run_dir, reference_dir);
  } catch (const std::exception& error) {  // an unreadable or malformed file
    return {std::nullopt, error.what()};
  }
}

}  // namespace jawsim::plugin::sweep
