#include "extension_element.h"

#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/plugin/xml/strict_xml.h"

namespace jawsim::plugin::model::internal {
using xml::isNameIn;
using xml::joinNames;

void ExtensionContext::warnOrFail(const std::string& where, const std::string& problem,
                                  const std::string& fix) const {
  if (strict) throw fem::InputError(where, problem, fix);
  report->warnings.push_back(where + ": " + problem + " (ignored)");
}

ExtensionElement::ExtensionElement(const tinyxml2::XMLElement* element, const ExtensionContext* context)
    : element_(element), context_(context) {}

std::string ExtensionElement::tag() const { return element_->Name(); }
int ExtensionElement::line() const { return element_->GetLineNum(); }

std::string ExtensionElement::where() const {
  std::string text = context_->file + ":" + std::to_string(line()) + " <" + tag();
  if (const char* name = element_->Attribute("name")) text += std::string(" name='") + name + "'";
  return text + ">";
}

void ExtensionElement::fail(const std::string& problem, const std::string& fix) const {
  throw fem::InputError(where(), problem, fix);
}

void ExtensionElement::failAttribute(const char* attribute, const std::string& problem,
                                     const std::string& fix) const {
  fail(std::string("attribute '") + attribute + "' " + problem, fix);
}

void ExtensionElement::checkAttributes(std::initializer_list<const char*> known) const {
  for (const tinyxml2::XMLAttribute* a = element_->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (!isNameIn(known, a->Name())) {
      context_->warnOrFail(where(), std::string("unknown attribute '") + a->Name() + "'",
                           "remove it or correct its spelling; <" + tag() + "> takes " + joinNames(known));
    }
  }
}

void ExtensionElement::checkChildren(std::initializer_list<const char*> known) const {
  for (const tinyxml2::XMLNode* node = element_->FirstChild(); node != nullptr; node = node->NextSibling()) {
    if (const tinyxml2::XMLElement* child = node->ToElement()) {
      if (!isNameIn(known, child->Name())) {
        const ExtensionElement unknown(child, context_);
        context_->warnOrFail(unknown.where(),
                             "unknown element <" + unknown.tag() + "> inside <" + tag() + ">",
                             "remove it or correct its spelling; <" + tag() + "> contains " + joinNames(known));
      }
    } else if (node->ToText() != nullptr) {
      context_->warnOrFail(where(), "unexpected text content inside <" + tag() + ">",
                           "remove the text; values go in attributes");
    }
  }
}

bool ExtensionElement::has(const char* attribute) const { return element_->Attribute(attribute) != nullptr; }

std::string ExtensionElement::getString(const char* attribute) const {
  const char* value = element_->Attribute(attribute);
  if (value == nullptr) failAttribute(attribute, "is missing", std::string("add ") + attribute + "=\"...\"");
  if (*value == '\0') failAttribute(attribute, "is empty", std::string("give ") + attribute + " a value");
  return value;
}

std::string ExtensionElement::getString(const char* attribute, const std::string& default_value) const {
  return has(attribute) ? getString(attribute) : default_value;
}

std::string ExtensionElement::getChoice(const char* attribute, std::initializer_list<const char*> choices) const {
  const std::string value = getString(attribute);
  if (!isNameIn(choices, value.c_str())) {
    failAttribute(attribute, "is '" + value + "'", "use one of: " + joinNames(choices));
  }
  return value;
}

double ExtensionElement::getDouble(const char* attribute) const {
  const std::string text = getString(attribute);
  const std::optional<double> value = xml::parseFiniteDouble(text);
  if (!value) {
    failAttribute(attribute, "is '" + text + "', which is not a finite number",
                  "write a plain number such as 12.5 or 1e-3 (no unit; the attribute name or "
                  "length_unit gives the unit)");
  }
  return *value;
}

double ExtensionElement::getDouble(const char* attribute, double default_value) const {
  return has(attribute) ? getDouble(attribute) : default_value;
}

double ExtensionElement::getLength(const char* attribute) const {
  return getDouble(attribute) * context_->length_scale_m;
}

double ExtensionElement::getLength(const char* attribute, double default_value_m) const {
  return has(attribute) ? getLength(attribute) : default_value_m;
}

std::optional<double> ExtensionElement::getLengthOrInitial(const char* attribute) const {
  if (getString(attribute) == "initial") return std::nullopt;
  return getLength(attribute);
}

Eigen::Vector3d ExtensionElement::getVector3(const char* attribute) const {
  const std::string text = getString(attribute);
  const std::vector<std::string> pieces = xml::splitList(text);
  Eigen::Vector3d vector = Eigen::Vector3d::Zero();
  bool ok = pieces.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const std::optional<double> value = xml::parseFiniteDouble(pieces[i]);
    ok = value.has_value();
    if (ok) vector[static_cast<Eigen::Index>(i)] = *value;
  }
  if (!ok) {
    failAttribute(attribute, "is '" + text + "', which is not three finite numbers",
                  "write three plain numbers separated by spaces, e.g. \"0 0 1\" (no unit; "
                  "length_unit gives it)");
  }
  return vector;
}

Eigen::Vector3d ExtensionElement::getVector3(const char* attribute, const Eigen::Vector3d& default_value) const {
  return has(attribute) ? getVector3(attribute) : default_value;
}

Eigen::Vector3d ExtensionElement::getPoint(const char* attribute) const {
  return getVector3(attribute) * context_->length_scale_m;
}

void ExtensionElement::requirePositive(const char* attribute, double value) const {
  if (!(value > 0)) {
    failAttribute(attribute, "is " + getString(attribute) + "; it must be greater than 0",
                  std::string("give a positive ") + attribute);
  }
}

void ExtensionElement::requireNonNegative(const char* attribute, double value) const {
  if (!(value >= 0)) {
    failAttribute(attribute, "is " + getString(attribute) + "; it must not be negative",
                  std::string("give ") + attribute + " >= 0");
  }
}

std::vector<ExtensionElement> ExtensionElement::children() const {
  std::vector<ExtensionElement> found;
  for (const tinyxml2::XMLElement* c = element_->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    found.emplace_back(c, context_);
  }
  return found;
}

std::vector<ExtensionElement> ExtensionElement::children(const char* child_tag) const {
  std::vector<ExtensionElement> found;
  for (const tinyxml2::XMLElement* c = element_->FirstChildElement(child_tag); c != nullptr;
       c = c->NextSiblingElement(child_tag)) {
    found.emplace_back(c, context_);
  }
  return found;
}

ExtensionElement ExtensionElement::requiredChild(const char* child_tag) const {
  const std::vector<ExtensionElement> found = children(child_tag);
  if (found.empty()) {
    fail(std::string("has no <") + child_tag + "> child", std::string("add one <") + child_tag + " .../> inside it");
  }
  if (found.size() > 1) {
    found[1].fail(std::string("<") + child_tag + "> appears more than once in <" + tag() + ">", "keep only one");
  }
  return found.front();
}

std::optional<ExtensionElement> ExtensionElement::optionalChild(const char* child_tag) const {
  const std::vector<ExtensionElement> found = children(child_tag);
  if (found.size() > 1) {
    found[1].fail(std::string("<") + child_tag + "> appears more than once in <" + tag() + ">", "keep only one");
  }
  if (found.empty()) return std::nullopt;
  return found.front();
}

std::filesystem::path resolveModelFile(const ExtensionElement& e, const char* attribute,
                                       const std::filesystem::path& urdf) {
  const std::string filename = e.getString(attribute);
  std::filesystem::path path(filename);
  if (path.is_relative()) path = urdf.parent_path() / path;
  path = path.lexically_normal();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    e.failAttribute(attribute, "names the file '" + filename + "', which is not found (looked for " +
                                   path.string() + ")",
                    "put the file there or correct the file name (relative to the URDF file's folder)");
  }
  return std::filesystem::absolute(path, error);
}

}  // namespace jawsim::plugin::model::internal
