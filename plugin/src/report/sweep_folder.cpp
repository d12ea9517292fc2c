#include "jawsim/plugin/report/sweep_folder.h"

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/json_reader.h"

namespace jawsim::plugin::report {

namespace fs = std::filesystem;
using output::JsonValue;

namespace {

const char* kSweepFix = "give a folder written by 'jawsim sweep' (its sweep.json is written last, when all variants ran)";

class SweepFileReader {
 public:
  explicit SweepFileReader(std::string path) : path_(std::move(path)) {}

  const JsonValue& require(const JsonValue& object, const std::string& key, const std::string& where) const {
    const JsonValue* value = object.find(key);
    JAWSIM_THROW_UNLESS(value != nullptr, path_ + ": " + where, "has no \"" + key + "\"", kSweepFix);
    return *value;
  }
  std::string requireString(const JsonValue& object, const std::string& key, const std::string& where,
                            bool nullable = false) const {
    const JsonValue& value = require(object, key, where);
    if (nullable && value.isNull()) return "";
    JAWSIM_THROW_UNLESS(value.kind() == JsonValue::Kind::kString, path_ + ": " + join(where, key),
                        nullable ? "is not a string or null" : "is not a string", kSweepFix);
    return value.asString();
  }
  std::vector<std::string> requireNames(const JsonValue& object, const std::string& key) const {
    const JsonValue& value = require(object, key, "sweep");
    JAWSIM_THROW_UNLESS(value.kind() == JsonValue::Kind::kArray, path_ + ": " + key, "is not an array", kSweepFix);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < value.items().size(); ++i) {
      const JsonValue& item = value.items()[i];
      JAWSIM_THROW_UNLESS(item.kind() == JsonValue::Kind::kString, path_ + ": " + key + "[" + std::to_string(i) + "]",
                          "is not a string", kSweepFix);
      names.push_back(item.asString());
    }
    return names;
  }
  const std::string& path() const { return path_; }
  static std::string join(const std::string& where, const std::string& key) {
    return where == "sweep" ? key : where + "." + key;
  }

 private:
  std::string path_;
};

std::string formatParameter(const JsonValue& value) {
  switch (value.kind()) {
    case JsonValue::Kind::kNumber:
      return output::formatDouble(value.asNumber());
    case JsonValue::Kind::kString:
      return value.asString();
    case JsonValue::Kind::kBool:
      return value.asBool() ? "true" : "false";
    case JsonValue::Kind::kNull:
      return "null";
    default:
      return value.dump(0);
  }
}

}  // namespace

bool looksLikeSweepFolder(const fs::path& dir) { return fs::is_regular_file(dir / "sweep.json"); }

SweepFolder readSweepFolder(const fs::path& dir) {
  const fs::path file = dir / "sweep.json";
  const SweepFileReader reader(file.string());
  const JsonValue root = output::readJsonFile(file);
  JAWSIM_THROW_UNLESS(root.kind() == JsonValue::Kind::kObject, file.string(), "is not a JSON object", kSweepFix);
  SweepFolder sweep;
  sweep.dir = dir;
  sweep.name = reader.requireString(root, "name", "sweep");
  sweep.sweep_file = reader.requireString(root, "sweep_file", "sweep", true);
  sweep.scenario_file = reader.requireString(root, "scenario_file", "sweep", true);
  sweep.model_file = reader.requireString(root, "model_file", "sweep", true);
  sweep.reference = reader.requireString(root, "reference", "sweep", true);
  sweep.parameters = reader.requireNames(root, "parameters");
  sweep.figures = reader.requireNames(root, "figures");
  const JsonValue* summary_paths = root.find("figure_summary_paths");
  JAWSIM_THROW_UNLESS(summary_paths == nullptr || summary_paths->kind() == JsonValue::Kind::kObject,
                      file.string() + ": figure_summary_paths", "is not an object", kSweepFix);
  for (const std::string& figure : sweep.figures) {
    const JsonValue* path = summary_paths != nullptr ? summary_paths->find(figure) : nullptr;
    sweep.figure_summary_paths.push_back(path != nullptr && path->kind() == JsonValue::Kind::kString ? path->asString()
                                                                                                  : "");
  }
  const JsonValue& variants = reader.require(root, "variants", "sweep");
  JAWSIM_THROW_UNLESS(variants.kind() == JsonValue::Kind::kArray, file.string() + ": variants", "is not an array",
                      kSweepFix);
  bool reference_found = sweep.reference.empty();
  for (std::size_t i = 0; i < variants.items().size(); ++i) {
    const JsonValue& item = variants.items()[i];
    const std::string where = "variants[" + std::to_string(i) + "]";
    JAWSIM_THROW_UNLESS(item.kind() == JsonValue::Kind::kObject, file.string() + ": " + where, "is not an object",
                        kSweepFix);
    SweepVariant variant;
    variant.name = reader.requireString(item, "name", where);
    variant.dir = dir / reader.requireString(item, "dir", where);
    variant.status = reader.requireString(item, "status", where);
    JAWSIM_THROW_UNLESS(variant.status == "completed" || variant.status == "failed",
                        file.string() + ": " + where + ".status",
                        "is '" + variant.status + "', expected \"completed\" or \"failed\"", kSweepFix);
    variant.reason = reader.requireString(item, "reason", where, true);
    const JsonValue* wall = item.find("wall_time_s");
    variant.wall_time_s = wall != nullptr && wall->kind() == JsonValue::Kind::kNumber
                              ? wall->asNumber()
                              : std::numeric_limits<double>::quiet_NaN();
    if (const JsonValue* parameters = item.find("parameters")) {
      JAWSIM_THROW_UNLESS(parameters->kind() == JsonValue::Kind::kObject, file.string() + ": " + where + ".parameters",
                          "is not an object", kSweepFix);
      for (const auto& [name, value] : parameters->members()) variant.parameters.emplace_back(name, formatParameter(value));
    }
    const JsonValue* figures = item.find("figures");
    JAWSIM_THROW_UNLESS(figures == nullptr || figures->kind() == JsonValue::Kind::kObject,
                        file.string() + ": " + where + ".figures", "is not an object", kSweepFix);
    for (const std::string& figure : sweep.figures) {
      const JsonValue* value = figures != nullptr ? figures->find(figure) : nullptr;
      JAWSIM_THROW_UNLESS(value == nullptr || value->isNull() || value->kind() == JsonValue::Kind::kNumber,
                          file.string() + ": " + where + ".figures." + figure, "is not a number or null", kSweepFix);
      variant.figures.push_back(value != nullptr && !value->isNull() ? value->asNumber()
                                                                      : std::numeric_limits<double>::quiet_NaN());
    }
    if (looksLikeRunFolder(variant.dir)) {
      // The reference variant's run is read whole: it stands for the sweep beside the paper.
      const bool fields = variant.name == sweep.reference;
      if (variant.isCompleted()) {
        variant.run = readRunFolder(variant.dir, fields);
      } else {
        try {
          variant.run = readRunFolder(variant.dir, fields);
        } catch (const fem::InputError& error) {
          variant.run_problem = error.what();  // a failed variant may leave a partial folder
        }
      }
      if (variant.run) variant.run->label = sweep.name + "/" + variant.name;
    } else {
      JAWSIM_THROW_UNLESS(!variant.isCompleted(), file.string() + ": " + where,
                          "variant '" + variant.name + "' completed but " + variant.dir.string() + " has no summary.json",
                          "copy the sweep folder whole, with its variants/ folders");
      variant.run_problem = "no run folder";
    }
    reference_found = reference_found || variant.name == sweep.reference;
    sweep.variants.push_back(std::move(variant));
  }
  JAWSIM_THROW_UNLESS(reference_found, file.string() + ": reference",
                      "names '" + sweep.reference + "', which is no variant's name", kSweepFix);
  return sweep;
}

}  // namespace jawsim::plugin::report
