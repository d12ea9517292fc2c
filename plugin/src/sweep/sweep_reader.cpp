#include "jawsim/plugin/sweep/sweep_reader.h"

#include <algorithm>
#include <set>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/scenario/scenario_reader.h"
#include "jawsim/plugin/sweep/variant_expansion.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::sweep {

using fem::InputError;
using output::formatDouble;
using xml::StrictElement;

namespace {

bool isLetter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// A column name: a letter, then letters, digits and single underscores ("__" joins the
/// parameters of a product variant's name).
bool isColumnName(const std::string& text) {
  if (text.empty() || !isLetter(text.front())) return false;
  for (char c : text) {
    if (!isLetter(c) && !isDigit(c) && c != '_') return false;
  }
  return text.find("__") == std::string::npos;
}

/// Text that may be a folder name and a table cell: letters, digits and . _ + - , starting with
/// a letter or digit (so never "." or "..").
bool isFolderSafe(const std::string& text) {
  if (text.empty() || !(isLetter(text.front()) || isDigit(text.front()))) return false;
  for (char c : text) {
    if (!isLetter(c) && !isDigit(c) && c != '_' && c != '.' && c != '+' && c != '-') return false;
  }
  return true;
}

const char* kFolderSafeRule = "letters, digits and . _ + -, starting with a letter or digit";

/// Column names the table uses itself.
bool isReservedColumn(const std::string& name) { return name == "variant" || name == "status" || name == "time"; }

std::filesystem::path resolvePath(const std::filesystem::path& base_dir, const std::string& file) {
  std::filesystem::path path(file);
  if (path.is_relative()) path = base_dir / path;
  return std::filesystem::absolute(path).lexically_normal();
}

std::string getNonEmptyString(const StrictElement& element, const char* attribute) {
  const std::string value = element.getString(attribute);
  if (value.empty()) element.failAttribute(attribute, "is empty", "give a non-empty value");
  return value;
}

/// The file named by `file` of `element`, which must exist.
std::filesystem::path getExistingFile(const StrictElement& element, const std::filesystem::path& base_dir) {
  element.checkAttributes({"file"});
  element.checkChildren({});
  const std::string text = getNonEmptyString(element, "file");
  const std::filesystem::path path = resolvePath(base_dir, text);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    element.failAttribute("file", "names '" + text + "', but there is no file " + path.string(),
                          "check the path; a relative path is relative to the sweep file's folder");
  }
  return path;
}

ParameterTarget readTarget(const StrictElement& element) {
  element.checkAttributes({"path", "attribute"});
  element.checkChildren({});
  return ParameterTarget{getNonEmptyString(element, "path"), getNonEmptyString(element, "attribute")};
}

SweepParameter readParameter(const StrictElement& element) {
  element.checkAttributes({"name", "values"});
  element.checkChildren({"set"});
  SweepParameter parameter;
  parameter.source = element.where();
  parameter.name = element.getString("name");
  if (!isColumnName(parameter.name) || isReservedColumn(parameter.name)) {
    element.failAttribute("name", "is '" + parameter.name + "', which is not a parameter name",
                          "use a letter, then letters, digits and single underscores (not variant, status "
                          "or time), e.g. name=\"c1\"");
  }
  parameter.values = xml::splitList(element.getString("values"));
  if (parameter.values.empty()) {
    element.failAttribute("values", "lists no values", "list the values separated by spaces, e.g. values=\"9e4 9e5 9e6\"");
  }
  std::set<std::string> seen;
  for (const std::string& value : parameter.values) {
    if (!isFolderSafe(value)) {
      element.failAttribute("values", "holds '" + value + "', which cannot be part of a variant name",
                            std::string("write each value with ") + kFolderSafeRule +
                                " (numbers such as 9e4 or 0.45), or list such variants as <variant> elements");
    }
    if (!seen.insert(value).second) {
      element.failAttribute("values", "lists '" + value + "' twice", "list each value once");
    }
  }
  for (const StrictElement& set : element.children("set")) parameter.targets.push_back(readTarget(set));
  if (parameter.targets.empty()) {
    element.fail("the parameter sets no model attribute",
                 "add <set path=\"robot/jawsim/...\" attribute=\"...\"/> inside <parameter> for each attribute "
                 "the value goes to");
  }
  return parameter;
}

ExplicitVariant readVariant(const StrictElement& element) {
  element.checkAttributes({"name"});
  element.checkChildren({"override"});
  ExplicitVariant variant;
  variant.source = element.where();
  variant.name = element.getString("name");
  if (!isFolderSafe(variant.name)) {
    element.failAttribute("name", "is '" + variant.name + "', which cannot name a folder",
                          std::string("write the name with ") + kFolderSafeRule);
  }
  for (const StrictElement& change : element.children("override")) {
    change.checkAttributes({"path", "attribute", "value"});
    change.checkChildren({});
    variant.overrides.push_back(scenario::ScenarioOverride{getNonEmptyString(change, "path"),
                                                           getNonEmptyString(change, "attribute"),
                                                           change.getString("value")});
  }
  return variant;
}

TableStatistic parseStatistic(const StrictElement& element) {
  const std::string name = element.getChoice(
      "statistic", {"final", "max", "min", "final_diff_to_reference", "max_abs_diff_to_reference"});
  if (name == "final") return TableStatistic::kFinal;
  if (name == "max") return TableStatistic::kMax;
  if (name == "min") return TableStatistic::kMin;
  if (name == "final_diff_to_reference") return TableStatistic::kFinalDiffToReference;
  return TableStatistic::kMaxAbsDiffToReference;
}

/// A figure from summary.json or a disk's map takes no column or statistic (those belong to table).
void rejectTableAttributes(const StrictElement& element, const std::string& problem, const std::string& fix) {
  for (const char* attribute : {"column", "statistic"}) {
    if (element.hasAttribute(attribute)) element.failAttribute(attribute, problem, fix);
  }
}

FigureSpec readFigure(const StrictElement& element) {
  element.checkAttributes({"name", "summary", "table", "column", "statistic", "disk", "field"});
  element.checkChildren({});
  FigureSpec figure;
  figure.source = element.where();
  figure.name = element.getString("name");
  if (!isColumnName(figure.name) || isReservedColumn(figure.name)) {
    element.failAttribute("name", "is '" + figure.name + "', which is not a figure name",
                          "use a letter, then letters, digits and single underscores (not variant, status or "
                          "time), with the unit at the end, e.g. name=\"max_gap_m\"");
  }
  const bool from_summary = element.hasAttribute("summary");
  const bool from_table = element.hasAttribute("table");
  const bool from_disk = element.hasAttribute("disk");
  if (int(from_summary) + int(from_table) + int(from_disk) != 1) {
    element.fail(from_summary || from_table || from_disk ? "names more than one of summary, table and disk"
                                                         : "names none of summary, table and disk",
                 "give summary=\"dotted.path\" (a number in summary.json), table=\"states.sto\" with column "
                 "and statistic, or disk=\"disk_left\" with field (its map's difference to the reference's)");
  }
  if (from_disk) {
    rejectTableAttributes(element, "is given with disk", "remove it: a disk figure takes disk and field");
    figure.source_kind = FigureSource::kDiskFieldDifference;
    figure.disk = getNonEmptyString(element, "disk");
    figure.field = getNonEmptyString(element, "field");
    return figure;
  }
  if (element.hasAttribute("field")) element.failAttribute("field", "is given without disk", "add disk=\"disk_left\" or remove field");
  if (from_summary) {
    rejectTableAttributes(element, "is given with summary", "remove it: column and statistic belong to table");
    figure.source_kind = FigureSource::kSummary;
    figure.summary_path = getNonEmptyString(element, "summary");
    return figure;
  }
  figure.source_kind = FigureSource::kTable;
  figure.table = getNonEmptyString(element, "table");
  const bool plain_name = figure.table.find('/') == std::string::npos && figure.table.find('\\') == std::string::npos;
  if (!plain_name || figure.table.size() <= 4 || figure.table.substr(figure.table.size() - 4) != ".sto") {
    element.failAttribute("table", "is '" + figure.table + "', which is not a .sto table of a run folder",
                          "name a table file that `jawsim run` writes, e.g. table=\"states.sto\"");
  }
  figure.column = getNonEmptyString(element, "column");
  figure.statistic = parseStatistic(element);
  return figure;
}

}  // namespace

Sweep parseSweep(const std::string& text, const std::string& display_name, const std::filesystem::path& base_dir) {
  const xml::StrictDocument document = xml::StrictDocument::parse(text, display_name);
  const StrictElement root = document.root("sweep");
  root.checkAttributes({"version", "name"});
  root.checkChildren({"description", "scenario", "model", "time", "parameter", "variant", "reference", "figure"});
  Sweep sweep;
  sweep.source_file = display_name;
  sweep.version = root.getInt("version");
  if (sweep.version != 1) {
    root.failAttribute("version", "is " + std::to_string(sweep.version) + ", but this jawsim reads sweep version 1",
                       "write version=\"1\" (see docs/sweep-format.md)");
  }
  sweep.name = root.getString("name");
  if (!isFolderSafe(sweep.name)) {
    root.failAttribute("name", "is '" + sweep.name + "', which cannot name a folder",
                       std::string("write the name with ") + kFolderSafeRule);
  }
  if (std::optional<StrictElement> description = root.optionalChild("description")) {
    description->checkAttributes({});
    description->checkChildren({}, /*text_allowed=*/true);
    const std::string raw = description->getText();
    const std::size_t first = raw.find_first_not_of(" \t\r\n");
    const std::size_t last = raw.find_last_not_of(" \t\r\n");
    sweep.description = first == std::string::npos ? "" : raw.substr(first, last - first + 1);
  }

  const StrictElement scenario_element = root.requiredChild("scenario");
  sweep.scenario_file = getExistingFile(scenario_element, base_dir);
  try {
    sweep.base_scenario = scenario::readScenario(sweep.scenario_file);
  } catch (const InputError& error) {
    throw InputError(error.where(), error.problem() + " (the base scenario of " + scenario_element.where() + ")",
                     error.fix());
  }
  if (std::optional<StrictElement> model = root.optionalChild("model")) {
    sweep.model_file = getExistingFile(*model, base_dir);
  }
  if (std::optional<StrictElement> time = root.optionalChild("time")) {
    time->checkAttributes({"duration_s"});
    time->checkChildren({});
    const double duration_s = time->getDouble("duration_s");
    if (!(duration_s > 0)) {
      time->failAttribute("duration_s", "is " + formatDouble(duration_s) + " s; it must be positive",
                          "give the simulated time of every variant in seconds, e.g. duration_s=\"0.1\"");
    }
    if (duration_s < sweep.base_scenario.step_s) {
      time->failAttribute("duration_s",
                          "(" + formatDouble(duration_s) + " s) is shorter than the base scenario's step_s (" +
                              formatDouble(sweep.base_scenario.step_s) + " s)",
                          "make duration_s at least one step");
    }
    sweep.duration_s = duration_s;
  }

  std::set<std::string> columns;
  for (const StrictElement& element : root.children("parameter")) {
    sweep.parameters.push_back(readParameter(element));
    if (!columns.insert(sweep.parameters.back().name).second) {
      element.failAttribute("name", "'" + sweep.parameters.back().name + "' names another parameter already",
                            "give every parameter its own name");
    }
  }
  for (const StrictElement& element : root.children("variant")) sweep.variants.push_back(readVariant(element));
  for (const StrictElement& element : root.children("figure")) {
    sweep.figures.push_back(readFigure(element));
    if (!columns.insert(sweep.figures.back().name).second) {
      element.failAttribute("name", "'" + sweep.figures.back().name + "' names a parameter or figure already",
                            "give every parameter and figure its own column name");
    }
  }
  if (sweep.parameters.empty() && sweep.variants.empty()) {
    root.fail("the sweep has no variants",
              "add <parameter name=\"...\" values=\"...\"> elements (their product is the variants) or "
              "<variant name=\"...\"> elements");
  }

  const std::vector<Variant> variants = expandVariants(sweep);  // throws for duplicate names
  const std::optional<StrictElement> reference = root.optionalChild("reference");
  if (reference) {
    reference->checkAttributes({"variant"});
    reference->checkChildren({});
    const std::string name = getNonEmptyString(*reference, "variant");
    if (findVariant(variants, name) < 0) {
      std::string names;
      for (std::size_t i = 0; i < variants.size() && i < 20; ++i) names += (i ? ", " : "") + variants[i].name;
      if (variants.size() > 20) names += ", ...";
      reference->failAttribute("variant", "is '" + name + "', which is none of the sweep's variants",
                               "name one of: " + names);
    }
    sweep.reference = name;
  }
  for (const FigureSpec& figure : sweep.figures) {
    if (needsReference(figure) && !sweep.reference) {
      throw InputError(figure.source,
                       std::string(figure.source_kind == FigureSource::kDiskFieldDifference
                                       ? "a disk figure"
                                       : figure.statistic == TableStatistic::kFinalDiffToReference
                                             ? "the statistic final_diff_to_reference"
                                             : "the statistic max_abs_diff_to_reference") +
                           " compares with the reference variant, but the sweep has no <reference>",
                       "add <reference variant=\"NAME\"/> naming the variant to compare with");
    }
  }
  return sweep;
}

Sweep readSweep(const std::filesystem::path& path) {
  const std::string text = xml::readTextFile(path);
  std::filesystem::path base_dir = path.parent_path();
  if (base_dir.empty()) base_dir = ".";
  Sweep sweep = parseSweep(text, path.string(), base_dir);
  sweep.source_file = std::filesystem::absolute(path).lexically_normal();
  return sweep;
}

}  // namespace jawsim::plugin::sweep
