#include "jawsim/plugin/sweep/sweep_table.h"

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::sweep {

using output::JsonValue;

namespace {

/// A parameter value as JSON: the number when the text is one, else the text; null when absent.
JsonValue parameterJson(const std::optional<std::string>& text) {
  if (!text) return JsonValue();
  if (const std::optional<double> number = xml::parseFiniteDouble(*text)) return JsonValue(*number);
  return JsonValue(*text);
}

JsonValue figureJson(const std::optional<double>& value) { return value ? JsonValue(*value) : JsonValue(); }

/// A CSV cell (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

JsonValue makeSweepJson(const SweepTable& table) {
  JsonValue parameter_names = JsonValue::array();
  for (const std::string& name : table.parameter_names) parameter_names.push(name);
  JsonValue figure_names = JsonValue::array();
  for (const std::string& name : table.figure_names) figure_names.push(name);
  JsonValue summary_paths = JsonValue::object();
  for (std::size_t f = 0; f < table.figure_summary_paths.size() && f < table.figure_names.size(); ++f) {
    if (!table.figure_summary_paths[f].empty()) summary_paths.set(table.figure_names[f], table.figure_summary_paths[f]);
  }
  JsonValue variants = JsonValue::array();
  for (const SweepRow& row : table.rows) {
    JsonValue parameters = JsonValue::object();
    for (std::size_t p = 0; p < table.parameter_names.size(); ++p) {
      parameters.set(table.parameter_names[p], parameterJson(row.parameter_values[p]));
    }
    JsonValue figures = JsonValue::object();
    for (std::size_t f = 0; f < table.figure_names.size(); ++f) {
      figures.set(table.figure_names[f], figureJson(row.figures[f]));
    }
    variants.push(JsonValue::object()
                      .set("name", row.name)
                      .set("dir", row.dir)
                      .set("status", row.completed ? "completed" : "failed")
                      .set("reason", row.completed ? JsonValue() : JsonValue(row.reason))
                      .set("wall_time_s", row.wall_time_s)
                      .set("parameters", std::move(parameters))
                      .set("figures", std::move(figures)));
  }
  return JsonValue::object()
      .set("name", table.name)
      .set("sweep_file", table.sweep_file.string())
      .set("scenario_file", table.scenario_file.string())
      .set("model_file", table.model_file ? JsonValue(table.model_file->string()) : JsonValue())
      .set("reference", table.reference ? JsonValue(*table.reference) : JsonValue())
      .set("parameters", std::move(parameter_names))
      .set("figures", std::move(figure_names))
      .set("figure_summary_paths", std::move(summary_paths))
      .set("variants", std::move(variants));
}

std::string makeSweepCsv(const SweepTable& table) {
  std::string csv = "variant,status";
  for (const std::string& name : table.parameter_names) csv += "," + csvCell(name);
  for (const std::string& name : table.figure_names) csv += "," + csvCell(name);
  csv += "\n";
  for (const SweepRow& row : table.rows) {
    csv += csvCell(row.name) + (row.completed ? ",completed" : ",failed");
    for (const std::optional<std::string>& value : row.parameter_values) csv += "," + csvCell(value.value_or(""));
    for (const std::optional<double>& value : row.figures) {
      csv += "," + (value ? output::formatDouble(*value) : std::string());
    }
    csv += "\n";
  }
  return csv;
}

output::StoTable makeSweepSto(const SweepTable& table) {
  output::StoTable sto;
  sto.name = table.name;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A parameter is a column when every value it has is a number.
  std::vector<std::size_t> numeric_parameters;
  for (std::size_t p = 0; p < table.parameter_names.size(); ++p) {
    bool numeric = true;
    for (const SweepRow& row : table.rows) {
      const std::optional<std::string>& value = row.parameter_values[p];
      numeric = numeric && (!value || xml::parseFiniteDouble(*value).has_value());
    }
    if (numeric) {
      numeric_parameters.push_back(p);
      sto.column_labels.push_back(table.parameter_names[p]);
    }
  }
  for (const std::string& name : table.figure_names) sto.column_labels.push_back(name);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    const SweepRow& row = table.rows[r];
    std::vector<double> values;
    for (std::size_t p : numeric_parameters) {
      const std::optional<std::string>& value = row.parameter_values[p];
      values.push_back(value ? *xml::parseFiniteDouble(*value) : nan);
    }
    for (const std::optional<double>& value : row.figures) values.push_back(value.value_or(nan));
    sto.appendRow(static_cast<double>(r), std::move(values));
  }
  return sto;
}

void writeSweepTable(const SweepTable& table, const std::filesystem::path& out_dir) {
  fem::AtomicFileWriter json((out_dir / "sweep.json").string());
  json.stream() << makeSweepJson(table).dump() << '\n';
  fem::AtomicFileWriter csv((out_dir / "sweep.csv").string());
  csv.stream() << makeSweepCsv(table);
  fem::AtomicFileWriter sto((out_dir / "sweep.sto").string());
  output::writeSto(sto.stream(), makeSweepSto(table));
  json.finish();
  csv.finish();
  sto.finish();
  json.commit();
  csv.commit();
  sto.commit();
}

}  // namespace jawsim::plugin::sweep
