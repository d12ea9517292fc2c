#include "jawsim/plugin/scenario/controls_table.h"

#include <cmath>
#include <set>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::scenario {

std::string getControlsTargetName(const std::string& column_label) {
  std::string name = column_label;
  const std::string prefix = "/forceset/";
  const std::string suffix = ".excitation";
  if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0) {
    name = name.substr(prefix.size());
  }
  if (name.size() > suffix.size() &&
      name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    name = name.substr(0, name.size() - suffix.size());
  }
  return name;
}

std::vector<ExcitationSpec> makeExcitationsFromControls(const output::StoTable& table,
                                                        const std::string& display_name) {
  JAWSIM_THROW_UNLESS(!table.column_labels.empty(), display_name,
                      "the controls table has only a time column",
                      "add one column per muscle or muscle group, labelled with its name");
  JAWSIM_THROW_UNLESS(table.numRows() > 0, display_name, "the controls table has no rows",
                      "add rows 'time value...' after the column labels");
  std::set<std::string> targets;
  for (const std::string& label : table.column_labels) {
    JAWSIM_THROW_UNLESS(targets.insert(getControlsTargetName(label)).second, display_name,
                        "two columns drive '" + getControlsTargetName(label) + "' (column '" +
                            label + "')",
                        "keep one column per muscle or group");
  }
  auto row_where = [&](int row) {
    return display_name + " (data row " + std::to_string(row + 1) + ", time " +
           output::formatDouble(table.times_s[static_cast<std::size_t>(row)]) + ")";
  };
  for (int row = 0; row < table.numRows(); ++row) {
    const double time_s = table.times_s[static_cast<std::size_t>(row)];
    JAWSIM_THROW_UNLESS(std::isfinite(time_s), row_where(row), "the time is not finite",
                        "write finite times in seconds");
    JAWSIM_THROW_UNLESS(row == 0 || time_s > table.times_s[static_cast<std::size_t>(row) - 1],
                        row_where(row), "the time does not follow the previous row's",
                        "sort the rows by strictly increasing time");
  }

  std::vector<ExcitationSpec> specs;
  for (std::size_t column = 0; column < table.column_labels.size(); ++column) {
    ExcitationSpec spec;
    spec.target = getControlsTargetName(table.column_labels[column]);
    spec.interpolation = Interpolation::kLinear;
    spec.source = display_name + " column '" + table.column_labels[column] + "'";
    for (int row = 0; row < table.numRows(); ++row) {
      const double value = table.rows[static_cast<std::size_t>(row)][column];
      JAWSIM_THROW_UNLESS(std::isfinite(value) && value >= 0 && value <= 1, row_where(row),
                          "column '" + table.column_labels[column] + "' has excitation " +
                              output::formatDouble(value) + ", outside [0, 1]",
                          "write excitations between 0 and 1");
      spec.knots.push_back(Knot{table.times_s[static_cast<std::size_t>(row)], value});
    }
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace jawsim::plugin::scenario
