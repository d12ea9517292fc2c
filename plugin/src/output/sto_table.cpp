#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/output/sto_writer.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::output {

using fem::InputError;

std::string formatDouble(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

void StoTable::appendRow(double time_s, std::vector<double> values) {
  if (values.size() != column_labels.size()) {
    throw std::invalid_argument("StoTable '" + name + "': a row has " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(column_labels.size()) + " columns");
  }
  times_s.push_back(time_s);
  rows.push_back(std::move(values));
}

int StoTable::findColumn(const std::string& label) const {
  for (std::size_t i = 0; i < column_labels.size(); ++i) {
    if (column_labels[i] == label) return static_cast<int>(i);
  }
  return -1;
}

void writeSto(std::ostream& out, const StoTable& table) {
  auto is_clean = [](const std::string& text) {
    return text.find_first_of("\t\n\r") == std::string::npos && !text.empty();
  };
  if (!is_clean(table.name)) throw std::invalid_argument("StoTable: the name must be one non-empty line");
  for (const std::string& label : table.column_labels) {
    if (!is_clean(label) || label.find(' ') != std::string::npos) {
      throw std::invalid_argument("StoTable '" + table.name + "': column label '" + label +
                                  "' is empty or contains white space");
    }
  }
  if (table.rows.size() != table.times_s.size()) {
    throw std::invalid_argument("StoTable '" + table.name + "': rows and times differ in number");
  }
  out << table.name << "\n"
      << "version=1\n"
      << "nRows=" << table.times_s.size() << "\n"
      << "nColumns=" << table.column_labels.size() + 1 << "\n"
      << "inDegrees=" << (table.in_degrees ? "yes" : "no") << "\n"
      << "endheader\n";
  out << "time";
  for (const std::string& label : table.column_labels) out << '\t' << label;
  out << '\n';
  for (std::size_t r = 0; r < table.times_s.size(); ++r) {
    if (table.rows[r].size() != table.column_labels.size()) {
      throw std::invalid_argument("StoTable '" + table.name + "': row " + std::to_string(r) +
                                  " has the wrong number of values");
    }
    out << formatDouble(table.times_s[r]);
    for (double value : table.rows[r]) out << '\t' << formatDouble(value);
    out << '\n';
  }
}

void writeStoFile(const std::filesystem::path& path, const StoTable& table) {
  fem::AtomicFileWriter writer(path.string());
  writeSto(writer.stream(), table);
  writer.commit();
}

StoTable readSto(std::istream& in, const std::string& display_name) {
  StoTable table;
  std::string line;
  int line_number = 0;
  auto where = [&]() { return display_name + ":" + std::to_string(line_number); };
  auto next_line = [&]() -> bool {
    if (!std::getline(in, line)) return false;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return true;
  };

  long declared_rows = -1;
  long declared_columns = -1;
  bool saw_endheader = false;
  while (next_line()) {
    if (line == "endheader") {
      saw_endheader = true;
      break;
    }
    const std::size_t equals = line.find('=');
    if (line_number == 1 && equals == std::string::npos) {
      table.name = line;
      continue;
    }
    if (equals == std::string::npos) continue;  // free-text header lines are allowed
    const std::string key = line.substr(0, equals);
    const std::string value = line.substr(equals + 1);
    if (key == "nRows" || key == "nColumns") {
      const std::optional<int> count = xml::parseInt(value);
      JAWSIM_THROW_UNLESS(count && *count >= 0, where(), key + " is '" + value + "', not a count",
                          "write a whole number");
      (key == "nRows" ? declared_rows : declared_columns) = *count;
    } else if (key == "inDegrees") {
      table.in_degrees = value == "yes";
    }
  }
  JAWSIM_THROW_UNLESS(saw_endheader, display_name, "no 'endheader' line",
                      "a Storage file needs a header ending with 'endheader'");
  JAWSIM_THROW_UNLESS(next_line(), where(), "the column labels are missing",
                      "add a tab-separated line of labels after 'endheader'");
  const std::vector<std::string> labels = xml::splitList(line);
  JAWSIM_THROW_UNLESS(!labels.empty() && labels.front() == "time", where(),
                      "the first column is not 'time'", "make 'time' the first column");
  table.column_labels.assign(labels.begin() + 1, labels.end());
  JAWSIM_THROW_UNLESS(declared_columns < 0 || declared_columns == static_cast<long>(labels.size()),
                      where(),
                      "nColumns=" + std::to_string(declared_columns) + " but " +
                          std::to_string(labels.size()) + " labels",
                      "make nColumns count every column, time included");
  while (next_line()) {
    const std::vector<std::string> pieces = xml::splitList(line);
    if (pieces.empty()) continue;
    JAWSIM_THROW_UNLESS(pieces.size() == labels.size(), where(),
                        "the row has " + std::to_string(pieces.size()) + " values for " +
                            std::to_string(labels.size()) + " columns",
                        "give one value per column");
    std::vector<double> values;
    for (const std::string& piece : pieces) {
      double value = 0;
      if (piece == "nan" || piece == "NaN") {
        value = std::nan("");
      } else if (piece == "inf" || piece == "-inf") {
        value = piece[0] == '-' ? -INFINITY : INFINITY;
      } else {
        const std::optional<double> parsed = xml::parseFiniteDouble(piece);
        JAWSIM_THROW_UNLESS(parsed.has_value(), where(), "'" + piece + "' is not a number",
                            "write plain numbers");
        value = *parsed;
      }
      values.push_back(value);
    }
    table.times_s.push_back(values.front());
    table.rows.emplace_back(values.begin() + 1, values.end());
  }
  JAWSIM_THROW_UNLESS(declared_rows < 0 || declared_rows == table.numRows(), display_name,
                      "nRows=" + std::to_string(declared_rows) + " but the file has " +
                          std::to_string(table.numRows()) + " rows",
                      "the file is truncated or its header is wrong");
  return table;
}

StoTable readStoFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  JAWSIM_THROW_UNLESS(static_cast<bool>(in), path.string(), "cannot open the file", "check the path");
  return readSto(in, path.string());
}

}  // namespace jawsim::plugin::output
