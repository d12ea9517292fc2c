#include "jawsim/plugin/xml/strict_xml.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::xml {

using fem::InputError;

std::string joinNames(std::initializer_list<const char*> names) {
  std::string joined;
  for (const char* name : names) {
    if (!joined.empty()) joined += ", ";
    joined += name;
  }
  return joined.empty() ? "(none)" : joined;
}

bool isNameIn(std::initializer_list<const char*> names, const char* name) {
  for (const char* candidate : names) {
    if (std::strcmp(candidate, name) == 0) return true;
  }
  return false;
}

std::optional<double> parseFiniteDouble(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  // from_chars is locale-independent but rejects a leading '+', which users write.
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return std::nullopt;
  double value = 0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<int> parseInt(const std::string& text) {
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end) return std::nullopt;
  int value = 0;
  const auto [stop, error] = std::from_chars(begin, end, value);
  if (error != std::errc() || stop != end) return std::nullopt;
  return value;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> pieces;
  std::string current;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',') {
      if (!current.empty()) pieces.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) pieces.push_back(current);
  return pieces;
}

// ------------------------------------------------------------------------------------------
StrictDocument::StrictDocument(std::shared_ptr<tinyxml2::XMLDocument> document,
                               std::string display_name)
    : document_(std::move(document)), display_name_(std::move(display_name)) {}

std::string readTextFile(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(path.string(), "is a folder, not a file", "give the path of a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "cannot open the file",
                     "check the path (relative paths are relative to the working directory)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

StrictDocument StrictDocument::load(const std::filesystem::path& path) {
  return parse(readTextFile(path), path.string());
}

StrictDocument StrictDocument::parse(const std::string& text, const std::string& display_name) {
  auto document = std::make_shared<tinyxml2::XMLDocument>();
  if (document->Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* detail = document->ErrorStr();
    throw InputError(display_name + ":" + std::to_string(document->ErrorLineNum()),
                     std::string("XML syntax error: ") + (detail ? detail : "unknown"),
                     "correct the XML at that line (matching tags, quoted attributes)");
  }
  return StrictDocument(document, display_name);
}

std::string StrictDocument::rootName() const {
  const tinyxml2::XMLElement* root = document_->RootElement();
  return root == nullptr ? std::string() : std::string(root->Name());
}

StrictElement StrictDocument::root(const std::string& expected_name) const {
  const tinyxml2::XMLElement* root = document_->RootElement();
  if (root == nullptr) {
    throw InputError(display_name_, "the file has no root element",
                     "the file must contain a <" + expected_name + "> element");
  }
  StrictElement element(document_, root, display_name_);
  if (element.name() != expected_name) {
    element.fail("the root element is <" + element.name() + ">, expected <" + expected_name + ">",
                 "make <" + expected_name + "> the root element");
  }
  return element;
}

// ------------------------------------------------------------------------------------------
StrictElement::StrictElement(std::shared_ptr<const tinyxml2::XMLDocument> document,
                             const tinyxml2::XMLElement* element, std::string display_name)
    : document_(std::move(document)), element_(element), display_name_(std::move(display_name)) {}

std::string StrictElement::name() const { return element_->Name(); }
int StrictElement::line() const { return element_->GetLineNum(); }

std::string StrictElement::where() const {
  return display_name_ + ":" + std::to_string(line()) + " <" + name() + ">";
}

void StrictElement::fail(const std::string& problem, const std::string& fix) const {
  throw InputError(where(), problem, fix);
}

void StrictElement::failAttribute(const char* attribute, const std::string& problem,
                                  const std::string& fix) const {
  throw InputError(where(), std::string("attribute '") + attribute + "' " + problem, fix);
}

void StrictElement::checkAttributes(std::initializer_list<const char*> allowed) const {
  for (const tinyxml2::XMLAttribute* attribute = element_->FirstAttribute(); attribute != nullptr;
       attribute = attribute->Next()) {
    if (!isNameIn(allowed, attribute->Name())) {
      fail(std::string("unknown attribute '") + attribute->Name() + "'",
           "use one of the attributes allowed on <" + name() + ">: " + joinNames(allowed));
    }
  }
}

void StrictElement::checkChildren(std::initializer_list<const char*> allowed,
                                  bool text_allowed) const {
  for (const tinyxml2::XMLNode* node = element_->FirstChild(); node != nullptr;
       node = node->NextSibling()) {
    if (const tinyxml2::XMLElement* child = node->ToElement()) {
      if (!isNameIn(allowed, child->Name())) {
        StrictElement(document_, child, display_name_)
            .fail("unknown element <" + std::string(child->Name()) + "> inside <" + name() + ">",
                  "use one of the elements allowed in <" + name() + ">: " + joinNames(allowed));
      }
    } else if (node->ToText() != nullptr && !text_allowed) {
      std::string text = node->Value();
      if (!splitList(text).empty()) {
        fail("unexpected text '" + text.substr(0, 40) + "'",
             "remove the text; <" + name() + "> takes only attributes and child elements");
      }
    }
  }
}

bool StrictElement::hasAttribute(const char* attribute) const {
  return element_->Attribute(attribute) != nullptr;
}

std::string StrictElement::getString(const char* attribute) const {
  const char* value = element_->Attribute(attribute);
  if (value == nullptr) {
    fail(std::string("the required attribute '") + attribute + "' is missing",
         std::string("add ") + attribute + "=\"...\" to <" + name() + ">");
  }
  return value;
}

std::string StrictElement::getString(const char* attribute,
                                     const std::string& default_value) const {
  const char* value = element_->Attribute(attribute);
  return value == nullptr ? default_value : std::string(value);
}

std::string StrictElement::getChoice(const char* attribute,
                                     std::initializer_list<const char*> choices) const {
  const std::string value = getString(attribute);
  if (!isNameIn(choices, value.c_str())) {
    failAttribute(attribute, "is '" + value + "', which is not allowed",
                  "use one of: " + joinNames(choices));
  }
  return value;
}

std::string StrictElement::getChoice(const char* attribute,
                                     std::initializer_list<const char*> choices,
                                     const std::string& default_value) const {
  return hasAttribute(attribute) ? getChoice(attribute, choices) : default_value;
}

double StrictElement::getDouble(const char* attribute) const {
  const std::string text = getString(attribute);
  const std::optional<double> value = parseFiniteDouble(text);
  if (!value) {
    failAttribute(attribute, "is '" + text + "', which is not a finite number",
                  "write a plain decimal number such as 0.25 or 1e-3");
  }
  return *value;
}

double StrictElement::getDouble(const char* attribute, double default_value) const {
  return hasAttribute(attribute) ? getDouble(attribute) : default_value;
}

int StrictElement::getInt(const char* attribute) const {
  const std::string text = getString(attribute);
  const std::optional<int> value = parseInt(text);
  if (!value) {
    failAttribute(attribute, "is '" + text + "', which is not an integer",
                  "write a whole number such as 10");
  }
  return *value;
}

int StrictElement::getInt(const char* attribute, int default_value) const {
  return hasAttribute(attribute) ? getInt(attribute) : default_value;
}

bool StrictElement::getBool(const char* attribute, bool default_value) const {
  if (!hasAttribute(attribute)) return default_value;
  const std::string text = getString(attribute);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  failAttribute(attribute, "is '" + text + "', which is not a boolean", "write true or false");
}

Eigen::Vector3d StrictElement::getVector3(const char* attribute) const {
  const std::string text = getString(attribute);
  const std::vector<std::string> pieces = splitList(text);
  Eigen::Vector3d vector;
  bool ok = pieces.size() == 3;
  for (std::size_t i = 0; ok && i < 3; ++i) {
    const std::optional<double> value = parseFiniteDouble(pieces[i]);
    ok = value.has_value();
    if (ok) vector[static_cast<int>(i)] = *value;
  }
  if (!ok) {
    failAttribute(attribute, "is '" + text + "', which is not three finite numbers",
                  "write three numbers separated by spaces, e.g. \"0 0 1\"");
  }
  return vector;
}

Eigen::Vector3d StrictElement::getVector3(const char* attribute,
                                          const Eigen::Vector3d& default_value) const {
  return hasAttribute(attribute) ? getVector3(attribute) : default_value;
}

std::string StrictElement::getText() const {
  std::string text;
  for (const tinyxml2::XMLNode* node = element_->FirstChild(); node != nullptr;
       node = node->NextSibling()) {
    if (node->ToText() != nullptr) text += std::string(node->Value()) + " ";
  }
  return text;
}

std::vector<StrictElement> StrictElement::children(const char* child_name) const {
  std::vector<StrictElement> found;
  for (const tinyxml2::XMLElement* child = element_->FirstChildElement(child_name);
       child != nullptr; child = child->NextSiblingElement(child_name)) {
    found.emplace_back(document_, child, display_name_);
  }
  return found;
}

std::vector<StrictElement> StrictElement::children() const {
  std::vector<StrictElement> found;
  for (const tinyxml2::XMLElement* child = element_->FirstChildElement(); child != nullptr;
       child = child->NextSiblingElement()) {
    found.emplace_back(document_, child, display_name_);
  }
  return found;
}

std::optional<StrictElement> StrictElement::optionalChild(const char* child_name) const {
  std::vector<StrictElement> found = children(child_name);
  if (found.empty()) return std::nullopt;
  if (found.size() > 1) {
    found[1].fail("<" + std::string(child_name) + "> appears more than once in <" + name() + ">",
                  "keep a single <" + std::string(child_name) + ">");
  }
  return found.front();
}

StrictElement StrictElement::requiredChild(const char* child_name) const {
  std::optional<StrictElement> child = optionalChild(child_name);
  if (!child) {
    fail("the required element <" + std::string(child_name) + "> is missing",
         "add a <" + std::string(child_name) + "> inside <" + name() + ">");
  }
  return *child;
}

}  // namespace jawsim::plugin::xml
