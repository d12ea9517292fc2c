#pragma once
/// @file
/// OpenSim Storage (.sto) tables: the time-series format of every jawsim result table
/// (reactions, states, muscles, ...), readable by OpenSim, ArtiSynth scripts and pandas.
///
/// Layout written (OpenSim 4 "Storage" version 1):
///   <name>
///   version=1
///   nRows=<rows>
///   nColumns=<columns including time>
///   inDegrees=no
///   endheader
///   time<TAB>label1<TAB>label2...
///   0<TAB>...
/// Numbers are written in the shortest form that reads back to the identical double.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace jawsim::plugin::output {

/// A table with a time column [s] and named data columns (SI units; the unit belongs in the
/// label, e.g. "bottom_Fz_N").
struct StoTable {
  std::string name;                         ///< first header line
  std::vector<std::string> column_labels;   ///< data columns, without "time"
  std::vector<double> times_s;              ///< one per row
  std::vector<std::vector<double>> rows;    ///< one per row, column_labels.size() values each
  bool in_degrees = false;                  ///< the inDegrees header flag (jawsim writes SI: no)

  /// Appends one row; throws std::invalid_argument when the row's size is wrong.
  void appendRow(double time_s, std::vector<double> values);
  int numRows() const { return static_cast<int>(times_s.size()); }
  /// The index of a data column by label, −1 when absent.
  int findColumn(const std::string& label) const;
};

/// Writes `table` to a stream. Throws std::invalid_argument for a label containing a tab or
/// newline, or rows of the wrong size.
void writeSto(std::ostream& out, const StoTable& table);

/// Writes `table` to `path` atomically (a temporary file renamed when complete).
void writeStoFile(const std::filesystem::path& path, const StoTable& table);

/// Formats a double in its shortest round-trip form ("0.1", "1e-07", "nan", "inf").
std::string formatDouble(double value);

}  // namespace jawsim::plugin::output
