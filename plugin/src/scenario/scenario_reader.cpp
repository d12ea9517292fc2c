#include "jawsim/plugin/scenario/scenario_reader.h"

#include <cmath>
#include <set>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/sto_reader.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/scenario/artisynth_probe.h"
#include "jawsim/plugin/scenario/controls_table.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::scenario {

using fem::InputError;
using output::formatDouble;
using xml::StrictElement;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// `file` made absolute against `base_dir` (when relative) and normalised.
std::filesystem::path resolvePath(const std::filesystem::path& base_dir, const std::string& file) {
  std::filesystem::path path(file);
  if (path.is_relative()) path = base_dir / path;
  return std::filesystem::absolute(path).lexically_normal();
}

/// The file named by attribute `attribute` of `element`, which must exist and be a file.
std::filesystem::path getExistingFile(const StrictElement& element, const char* attribute,
                                      const std::filesystem::path& base_dir) {
  const std::string text = element.getString(attribute);
  if (text.empty()) element.failAttribute(attribute, "is empty", "give a file path");
  const std::filesystem::path path = resolvePath(base_dir, text);
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    element.failAttribute(attribute,
                          "names '" + text + "', but there is no file " + path.string(),
                          "check the path; a relative path is relative to the scenario file's "
                          "folder");
  }
  return path;
}

/// The metres per unit of an optional length_unit attribute ("m" default, or "mm").
double getLengthUnit_m(const StrictElement& element) {
  return element.getChoice("length_unit", {"m", "mm"}, "m") == "mm" ? 1e-3 : 1.0;
}

std::string getNonEmptyString(const StrictElement& element, const char* attribute) {
  const std::string value = element.getString(attribute);
  if (value.empty()) element.failAttribute(attribute, "is empty", "give a non-empty value");
  return value;
}

/// Knots written as "t v" pairs separated by ';' or line breaks.
std::vector<Knot> parseKnotText(const StrictElement& element) {
  const std::string text = element.getText();
  std::vector<Knot> knots;
  std::string piece;
  int knot_number = 0;
  auto take_piece = [&]() {
    std::vector<std::string> fields;
    std::string field;
    for (char c : piece + " ") {
      if (c == ' ' || c == '\t' || c == '\r') {
        if (!field.empty()) fields.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    piece.clear();
    if (fields.empty()) return;
    ++knot_number;
    const std::string knot_text = fields.size() == 1 ? fields[0] : fields[0] + " " + fields[1] +
                                                                       (fields.size() > 2 ? " ..." : "");
    const std::string which = "knot " + std::to_string(knot_number) + " '" + knot_text + "'";
    const std::optional<double> time_s =
        fields.size() == 2 ? xml::parseFiniteDouble(fields[0]) : std::nullopt;
    const std::optional<double> value =
        fields.size() == 2 ? xml::parseFiniteDouble(fields[1]) : std::nullopt;
    if (!time_s || !value) {
      element.fail(which + " is not a pair of finite numbers 'time_s value'",
                   "write knots as 'time_s value' pairs separated by ';' or line breaks, e.g. "
                   "\"0 0; 0.5 1\"");
    }
    if (!knots.empty() && !(*time_s > knots.back().time_s)) {
      element.fail(which + ": time " + formatDouble(*time_s) +
                       " s does not follow the previous knot's " +
                       formatDouble(knots.back().time_s) + " s",
                   "list knots with strictly increasing times");
    }
    if (*value < 0 || *value > 1) {
      element.fail(which + ": excitation " + formatDouble(*value) + " is outside [0, 1]",
                   "write excitations between 0 and 1");
    }
    knots.push_back(Knot{*time_s, *value});
  };
  for (char c : text) {
    if (c == ';' || c == '\n') {
      take_piece();
    } else {
      piece += c;
    }
  }
  take_piece();
  if (knots.empty()) {
    element.fail("the excitation has no knots",
                 "write 'time_s value' pairs as the element's text, e.g. "
                 "<excitation target=\"openers\">0 0; 0.5 1</excitation>, or give probe_file");
  }
  return knots;
}

ExcitationSpec readExcitation(const StrictElement& element,
                              const std::filesystem::path& base_dir) {
  element.checkAttributes({"target", "interpolation", "probe_file"});
  element.checkChildren({}, /*text_allowed=*/true);
  const std::string target = getNonEmptyString(element, "target");
  if (element.hasAttribute("probe_file")) {
    if (element.hasAttribute("interpolation")) {
      element.failAttribute("interpolation", "is given together with probe_file",
                            "remove interpolation: the probe file states its own");
    }
    if (!xml::splitList(element.getText()).empty()) {
      element.fail("has both knot text and probe_file",
                   "keep either the knots or the probe_file");
    }
    const std::filesystem::path path = getExistingFile(element, "probe_file", base_dir);
    const ArtisynthProbe probe = parseArtisynthProbe(xml::readTextFile(path), path.string());
    return makeExcitationFromProbe(probe, target, element.where() + " (" + path.string() + ")");
  }
  ExcitationSpec spec;
  spec.target = target;
  spec.interpolation =
      element.getChoice("interpolation", {"linear", "smooth-step"}, "linear") == "linear"
          ? Interpolation::kLinear
          : Interpolation::kSmoothStep;
  spec.knots = parseKnotText(element);
  spec.source = element.where();
  return spec;
}

std::vector<ExcitationSpec> readControls(const StrictElement& element,
                                         const std::filesystem::path& base_dir) {
  element.checkAttributes({"file"});
  element.checkChildren({});
  const std::filesystem::path path = getExistingFile(element, "file", base_dir);
  try {
    return makeExcitationsFromControls(output::readStoFile(path), path.string());
  } catch (const InputError& error) {
    // Name the scenario element too: the user may not know which scenario pulled the table in.
    throw InputError(error.where(), error.problem() + " (controls file of " + element.where() + ")",
                     error.fix());
  }
}

void readTime(const StrictElement& element, Scenario* scenario) {
  element.checkAttributes({"duration_s", "step_s"});
  element.checkChildren({});
  scenario->duration_s = element.getDouble("duration_s");
  scenario->step_s = element.getDouble("step_s");
  if (!(scenario->duration_s > 0)) {
    element.failAttribute("duration_s", "is " + formatDouble(scenario->duration_s) +
                                            " s; it must be positive",
                          "give the simulated time in seconds, e.g. duration_s=\"1.0\"");
  }
  if (!(scenario->step_s > 0)) {
    element.failAttribute("step_s", "is " + formatDouble(scenario->step_s) +
                                        " s; it must be positive",
                          "give the step in seconds, e.g. step_s=\"0.001\"");
  }
  if (scenario->step_s > scenario->duration_s) {
    element.failAttribute("step_s", "(" + formatDouble(scenario->step_s) +
                                        " s) is longer than duration_s (" +
                                        formatDouble(scenario->duration_s) + " s)",
                          "make step_s at most duration_s");
  }
}

IntegratorSettings readIntegrator(const StrictElement& element) {
  element.checkAttributes({"type", "accuracy", "newton", "disk_tangent"});
  element.checkChildren({});
  IntegratorSettings settings;
  const std::string newton = element.getChoice("newton", {"auto", "full", "linearized"}, "auto");
  settings.newton = newton == "full" ? NewtonChoice::kFull
                    : newton == "linearized" ? NewtonChoice::kLinearized
                                             : NewtonChoice::kAuto;
  settings.lag_disk_tangent = element.getChoice("disk_tangent", {"lagged", "exact"}, "lagged") == "lagged";
  const std::string type =
      element.getChoice("type", {"rk-merson", "cpodes", "backward-euler"}, "backward-euler");
  settings.type = type == "rk-merson" ? IntegratorType::kRungeKuttaMerson
                  : type == "cpodes"  ? IntegratorType::kCPodes
                                      : IntegratorType::kBackwardEuler;
  settings.accuracy = element.getDouble("accuracy", settings.accuracy);
  if (!(settings.accuracy > 0 && settings.accuracy < 1)) {
    element.failAttribute("accuracy", "is " + formatDouble(settings.accuracy) +
                                          "; it must lie in (0, 1)",
                          "give a relative accuracy such as 1e-4");
  }
  return settings;
}

MandibleOffset readMandibleOffset(const StrictElement& element) {
  element.checkAttributes({"translation", "axis", "angle_deg", "center", "length_unit"});
  element.checkChildren({});
  const double unit_m = getLengthUnit_m(element);
  MandibleOffset offset;
  offset.translation_G_m = unit_m * element.getVector3("translation", Eigen::Vector3d::Zero());
  offset.rotation_angle_rad = element.getDouble("angle_deg", 0.0) * kPi / 180.0;
  if (element.hasAttribute("angle_deg") && !element.hasAttribute("axis")) {
    element.failAttribute("axis", "is missing while angle_deg is given",
                          "add axis=\"x y z\", the rotation axis in the skull frame");
  }
  if (element.hasAttribute("axis")) {
    const Eigen::Vector3d axis = element.getVector3("axis");
    if (!(axis.norm() > 1e-12)) {
      element.failAttribute("axis", "is the zero vector", "give a non-zero direction such as 1 0 0");
    }
    offset.rotation_axis_G = axis.normalized();
  }
  if (element.hasAttribute("center")) {
    if (!element.hasAttribute("angle_deg")) {
      element.failAttribute("center", "is given without a rotation",
                            "add axis and angle_deg, or remove center");
    }
    offset.rotation_center_G_m = unit_m * element.getVector3("center");
  }
  return offset;
}

InitialPose readInitialPose(const StrictElement& element) {
  element.checkAttributes({"settle", "settle_time_s", "disk_settle_time_s"});
  element.checkChildren({"mandible_offset"});
  InitialPose pose;
  pose.settle = element.getBool("settle", false);
  pose.disk_settle_time_s = element.getDouble("disk_settle_time_s", pose.disk_settle_time_s);
  if (!(pose.disk_settle_time_s >= 0)) {
    element.failAttribute("disk_settle_time_s", "is " + formatDouble(pose.disk_settle_time_s) + "; it must be >= 0",
                          "give the disks' settling time in seconds, or 0 to start the disks as they are");
  }
  if (pose.settle) {
    pose.settle_time_s = element.getDouble("settle_time_s", 0.5);
    if (!(pose.settle_time_s > 0)) {
      element.failAttribute("settle_time_s", "is " + formatDouble(pose.settle_time_s) +
                                                 " s; it must be positive",
                            "give the settling time in seconds, e.g. settle_time_s=\"0.5\"");
    }
  } else if (element.hasAttribute("settle_time_s")) {
    element.failAttribute("settle_time_s", "is given but settle is false",
                          "set settle=\"true\" or remove settle_time_s");
  }
  if (std::optional<StrictElement> offset = element.optionalChild("mandible_offset")) {
    pose.mandible_offset = readMandibleOffset(*offset);
  }
  return pose;
}

OutputSettings readOutputs(const StrictElement& element) {
  element.checkAttributes({"sampling_hz", "states", "muscles", "ligaments", "contact"});
  element.checkChildren({});
  OutputSettings outputs;
  outputs.sampling_hz = element.getDouble("sampling_hz", outputs.sampling_hz);
  if (!(outputs.sampling_hz > 0)) {
    element.failAttribute("sampling_hz", "is " + formatDouble(outputs.sampling_hz) +
                                             " Hz; it must be positive",
                          "give the rows per simulated second, e.g. sampling_hz=\"100\"");
  }
  outputs.states = element.getBool("states", outputs.states);
  outputs.muscles = element.getBool("muscles", outputs.muscles);
  outputs.ligaments = element.getBool("ligaments", outputs.ligaments);
  outputs.contact = element.getBool("contact", outputs.contact);
  return outputs;
}

void checkSamplingAgainstStep(const Scenario& scenario, const std::optional<StrictElement>& outputs,
                              const StrictElement& time) {
  // Results are sampled at step ends; a sampling period shorter than a step has no data.
  const double period_s = 1.0 / scenario.outputs.sampling_hz;
  if (!(period_s < scenario.step_s * (1 - 1e-9))) return;
  const std::string fix = "make sampling_hz at most 1/step_s = " +
                          formatDouble(1.0 / scenario.step_s) + " Hz, or shorten step_s";
  if (outputs) {
    outputs->failAttribute("sampling_hz",
                           "(" + formatDouble(scenario.outputs.sampling_hz) + " Hz, every " +
                               formatDouble(period_s) + " s) is finer than step_s = " +
                               formatDouble(scenario.step_s) + " s",
                           fix);
  }
  time.failAttribute("step_s",
                     "(" + formatDouble(scenario.step_s) +
                         " s) is longer than the default output period " +
                         formatDouble(period_s) + " s (sampling_hz = " +
                         formatDouble(scenario.outputs.sampling_hz) + ")",
                     "add <outputs sampling_hz=\"...\"/> of at most 1/step_s = " +
                         formatDouble(1.0 / scenario.step_s) + " Hz, or shorten step_s");
}

BodyOffset readBodyOffset(const StrictElement& element) {
  element.checkAttributes({"body", "translation", "length_unit"});
  element.checkChildren({});
  BodyOffset offset;
  offset.body = getNonEmptyString(element, "body");
  offset.translation_P_m = getLengthUnit_m(element) * element.getVector3("translation");
  offset.source = element.where();
  return offset;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& display_name,
                       const std::filesystem::path& base_dir) {
  const xml::StrictDocument document = xml::StrictDocument::parse(text, display_name);
  const StrictElement root = document.root("scenario");
  root.checkAttributes({"version", "name"});
  root.checkChildren({"description", "model", "override", "body_offset", "time", "integrator",
                      "gravity", "initial_pose", "excitations", "outputs"});
  Scenario scenario;
  scenario.source_file = display_name;
  scenario.version = root.getInt("version");
  if (scenario.version != 1) {
    root.failAttribute("version", "is " + std::to_string(scenario.version) +
                                      ", but this jawsim reads scenario version 1",
                       "write version=\"1\" (see docs/scenario-format.md)");
  }
  scenario.name = getNonEmptyString(root, "name");

  if (std::optional<StrictElement> description = root.optionalChild("description")) {
    description->checkAttributes({});
    description->checkChildren({}, /*text_allowed=*/true);
    scenario.description = description->getText();
    // Trim the white space around the text the XML layout adds.
    const std::size_t first = scenario.description.find_first_not_of(" \t\r\n");
    const std::size_t last = scenario.description.find_last_not_of(" \t\r\n");
    scenario.description =
        first == std::string::npos ? "" : scenario.description.substr(first, last - first + 1);
  }

  const StrictElement model = root.requiredChild("model");
  model.checkAttributes({"file"});
  model.checkChildren({});
  scenario.model_file = resolvePath(base_dir, getNonEmptyString(model, "file"));

  for (const StrictElement& element : root.children("override")) {
    element.checkAttributes({"path", "attribute", "value"});
    element.checkChildren({});
    scenario.overrides.push_back(ScenarioOverride{getNonEmptyString(element, "path"),
                                                  getNonEmptyString(element, "attribute"),
                                                  element.getString("value")});
  }

  std::set<std::string> offset_bodies;
  for (const StrictElement& element : root.children("body_offset")) {
    scenario.body_offsets.push_back(readBodyOffset(element));
    if (!offset_bodies.insert(scenario.body_offsets.back().body).second) {
      element.failAttribute("body", "'" + scenario.body_offsets.back().body +
                                        "' has a <body_offset> already",
                            "keep one <body_offset> per body");
    }
  }

  const StrictElement time = root.requiredChild("time");
  readTime(time, &scenario);
  if (std::optional<StrictElement> integrator = root.optionalChild("integrator")) {
    scenario.integrator = readIntegrator(*integrator);
  }
  if (std::optional<StrictElement> gravity = root.optionalChild("gravity")) {
    gravity->checkAttributes({"enabled"});
    gravity->checkChildren({});
    if (!gravity->hasAttribute("enabled")) {
      gravity->failAttribute("enabled", "is missing", "write enabled=\"true\" or \"false\"");
    }
    scenario.gravity_enabled = gravity->getBool("enabled", true);
  }
  if (std::optional<StrictElement> pose = root.optionalChild("initial_pose")) {
    scenario.initial_pose = readInitialPose(*pose);
  }
  if (std::optional<StrictElement> excitations = root.optionalChild("excitations")) {
    excitations->checkAttributes({});
    excitations->checkChildren({"excitation", "controls"});
    for (const StrictElement& element : excitations->children()) {
      if (element.name() == "excitation") {
        scenario.excitations.push_back(readExcitation(element, base_dir));
      } else {
        std::vector<ExcitationSpec> columns = readControls(element, base_dir);
        scenario.excitations.insert(scenario.excitations.end(), columns.begin(), columns.end());
      }
    }
  }
  const std::optional<StrictElement> outputs = root.optionalChild("outputs");
  if (outputs) scenario.outputs = readOutputs(*outputs);
  checkSamplingAgainstStep(scenario, outputs, time);
  return scenario;
}

Scenario readScenario(const std::filesystem::path& path) {
  const std::string text = xml::readTextFile(path);
  std::filesystem::path base_dir = path.parent_path();
  if (base_dir.empty()) base_dir = ".";
  Scenario scenario = parseScenario(text, path.string(), base_dir);
  scenario.source_file = path;
  return scenario;
}

}  // namespace jawsim::plugin::scenario
