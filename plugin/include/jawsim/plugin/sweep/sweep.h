#pragma once
/// @file
/// Sweep: a study of one scenario run in several variants (docs/sweep-format.md), after parsing.
/// A sweep names a base scenario, optionally a model and a duration that replace the scenario's,
/// the variants (the Cartesian product of parameters' value lists and/or explicitly listed
/// variants, each a list of model overrides), an optional reference variant, and the figures to
/// collect from every variant's results. Immutable after reading (sweep_reader.h); the variants
/// are expanded by variant_expansion.h.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::sweep {

/// One model attribute that a parameter sets to its value: every element `path` selects (the
/// XPath-lite of scenario overrides, docs/model-format.md#overrides) gets `attribute` = value.
struct ParameterTarget {
  std::string path;       ///< e.g. robot/jawsim/disk[@name='disk_left']/mooney_rivlin
  std::string attribute;  ///< e.g. c1_pa
};

/// A swept parameter: a name, its values (text, in the unit the model file uses for the
/// attribute) and the attributes it sets. The sweep's variants are the Cartesian product of
/// all parameters' values.
struct SweepParameter {
  std::string name;                     ///< a column of the table and a variant name prefix
  std::vector<std::string> values;      ///< at least one, no two alike, in file order
  std::vector<ParameterTarget> targets; ///< at least one
  std::string source;                   ///< "file:line <parameter>", for messages
};

/// A variant listed by name in the sweep file, with its own overrides (none: the base scenario
/// as it is).
struct ExplicitVariant {
  std::string name;
  std::vector<scenario::ScenarioOverride> overrides;  ///< applied after the scenario's own
  std::string source;                                 ///< "file:line <variant>"
};

/// Where a figure's value comes from.
enum class FigureSource {
  kSummary,  ///< a number in the variant's summary.json, found by a dotted path
  kTable,    ///< a statistic of one column of one of the variant's .sto tables
  /// how a disk's nodal field at the last frame (<disk>.pvd) differs from the reference
  /// variant's, over the nodes the two meshes share (the same rest position): Σ|f − f_ref| /
  /// Σ|f_ref|, the mean difference relative to the mean field (Sagl et al. 2019's mesh study:
  /// 2.7 % above 8000 elements). TetGen keeps a preserved disk surface's vertices, so remeshed
  /// disks share at least their surface nodes.
  kDiskFieldDifference,
};

/// The statistic of a table column x(t) (rows t_0 … t_n of the variant's table). The
/// *_to_reference statistics compare with the same column of the reference variant's table,
/// row by row at the same times.
enum class TableStatistic {
  kFinal,                   ///< x(t_n)
  kMax,                     ///< max_k x(t_k)
  kMin,                     ///< min_k x(t_k)
  kFinalDiffToReference,    ///< x(t_n) − x_ref(t_n)
  kMaxAbsDiffToReference,   ///< max_k |x(t_k) − x_ref(t_k)| (Sagl et al. 2019's material study)
};

/// A number collected from every variant into the sweep's table.
struct FigureSpec {
  std::string name;                 ///< the table's column name (carries the unit, e.g. max_gap_m)
  FigureSource source_kind = FigureSource::kSummary;
  std::string summary_path;         ///< kSummary: e.g. disks.left.peak_von_mises_pa
  std::string table;                ///< kTable: a file of the run folder, e.g. states.sto
  std::string column;               ///< kTable: a column label of that table, e.g. incisor_x_m
  TableStatistic statistic = TableStatistic::kFinal;  ///< kTable only
  std::string disk;                 ///< kDiskFieldDifference: the disk's name (its <disk>.pvd)
  std::string field;                ///< kDiskFieldDifference: a point field, e.g. von_mises_pa
  std::string source;               ///< "file:line <figure>"
};

/// Whether the figure compares with the reference variant.
inline bool needsReference(const FigureSpec& figure) {
  return figure.source_kind == FigureSource::kDiskFieldDifference ||
         (figure.source_kind == FigureSource::kTable &&
          (figure.statistic == TableStatistic::kFinalDiffToReference ||
           figure.statistic == TableStatistic::kMaxAbsDiffToReference));
}

/// A parsed and checked sweep file.
struct Sweep {
  int version = 1;
  std::string name;                   ///< also the default output folder results/<name>
  std::string description;            ///< free text, may be empty
  std::filesystem::path source_file;  ///< the sweep file (readSweep: absolute; parseSweep: the display name)
  std::filesystem::path scenario_file;             ///< the base scenario, absolute
  scenario::Scenario base_scenario;                ///< the base scenario as read (checked)
  std::optional<std::filesystem::path> model_file; ///< replaces the scenario's model; absolute
  std::optional<double> duration_s;                ///< replaces the scenario's duration_s [s]
  std::vector<SweepParameter> parameters;          ///< in file order; the product's axes
  std::vector<ExplicitVariant> variants;           ///< in file order, after the product
  std::optional<std::string> reference;            ///< the reference variant's name
  std::vector<FigureSpec> figures;                 ///< in file order
};

}  // namespace jawsim::plugin::sweep
