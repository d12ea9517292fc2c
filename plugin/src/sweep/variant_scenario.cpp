#include "jawsim/plugin/sweep/variant_scenario.h"

#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::sweep {

namespace {

/// Makes the file attribute `attribute` of `element` absolute against `base_dir`.
void makePathAbsolute(tinyxml2::XMLElement* element, const char* attribute, const std::filesystem::path& base_dir) {
  const char* text = element->Attribute(attribute);
  if (text == nullptr || *text == '\0') return;
  std::filesystem::path path(text);
  if (path.is_relative()) path = base_dir / path;
  element->SetAttribute(attribute, std::filesystem::absolute(path).lexically_normal().string().c_str());
}

/// XML comments may not hold "--".
std::string commentSafe(std::string text) {
  for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) text.replace(at, 2, "- -");
  return text;
}

}  // namespace

std::string makeVariantScenarioXml(const std::filesystem::path& base_scenario_file,
                                   const std::filesystem::path& model_file, std::optional<double> duration_s,
                                   const Variant& variant, const std::string& note) {
  const std::string text = xml::readTextFile(base_scenario_file);
  tinyxml2::XMLDocument document;
  if (document.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw fem::InputError(base_scenario_file.string() + ":" + std::to_string(document.ErrorLineNum()),
                          std::string("XML syntax error: ") + document.ErrorStr(), "correct the scenario file");
  }
  tinyxml2::XMLElement* root = document.RootElement();
  JAWSIM_THROW_UNLESS(root != nullptr && std::string(root->Name()) == "scenario", base_scenario_file.string(),
                      "the root element is not <scenario>", "give a scenario file (docs/scenario-format.md)");
  const std::filesystem::path base_dir = base_scenario_file.parent_path();

  // Every file path of the scenario format: <model file>, <controls file>, <excitation probe_file>.
  tinyxml2::XMLElement* model = root->FirstChildElement("model");
  JAWSIM_THROW_UNLESS(model != nullptr, base_scenario_file.string(), "the scenario has no <model>",
                      "add <model file=\"...\"/>");
  model->SetAttribute("file", model_file.string().c_str());
  if (tinyxml2::XMLElement* excitations = root->FirstChildElement("excitations")) {
    for (tinyxml2::XMLElement* e = excitations->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      makePathAbsolute(e, std::string(e->Name()) == "controls" ? "file" : "probe_file", base_dir);
    }
  }
  if (duration_s) {
    tinyxml2::XMLElement* time = root->FirstChildElement("time");
    JAWSIM_THROW_UNLESS(time != nullptr, base_scenario_file.string(), "the scenario has no <time>",
                        "add <time duration_s=\"...\" step_s=\"...\"/>");
    time->SetAttribute("duration_s", output::formatDouble(*duration_s).c_str());
  }

  // The variant's overrides go after the scenario's own (or after <model>): applied last, they win.
  tinyxml2::XMLElement* anchor = model;
  for (tinyxml2::XMLElement* e = root->FirstChildElement("override"); e != nullptr;
       e = e->NextSiblingElement("override")) {
    anchor = e;
  }
  tinyxml2::XMLNode* after = anchor;
  after = root->InsertAfterChild(after, document.NewComment(commentSafe(" sweep variant " + variant.name + " ").c_str()));
  for (const scenario::ScenarioOverride& change : variant.overrides) {
    tinyxml2::XMLElement* element = document.NewElement("override");
    element->SetAttribute("path", change.path.c_str());
    element->SetAttribute("attribute", change.attribute.c_str());
    element->SetAttribute("value", change.value.c_str());
    after = root->InsertAfterChild(after, element);
  }
  root->InsertFirstChild(document.NewComment(commentSafe(" " + note + " ").c_str()));

  tinyxml2::XMLPrinter printer;
  document.Print(&printer);
  return printer.CStr();
}

}  // namespace jawsim::plugin::sweep
