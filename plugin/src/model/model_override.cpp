#include "model_override.h"

#include <optional>
#include <vector>

#include <tinyxml2.h>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::model::internal {
namespace {

/// One step of the path: an element name and an optional [@attribute='value'] predicate.
struct PathStep {
  std::string element;
  std::optional<std::pair<std::string, std::string>> predicate;
};

bool isNameChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-' || c == '.' || c == ':';
}

/// Splits "a/b[@name='x/y']/c" into steps; '/' inside a quoted predicate value is literal.
std::vector<PathStep> parsePath(const std::string& path, const std::string& where) {
  const std::string fix =
      "write element names separated by '/', each optionally followed by [@name='value'], "
      "starting at the root, e.g. robot/jawsim/muscle[@name='rat']";
  auto failAt = [&](std::size_t position, const std::string& problem) {
    throw fem::InputError(where, problem + " at character " + std::to_string(position + 1), fix);
  };
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    PathStep step;
    const std::size_t begin = i;
    while (i < path.size() && isNameChar(path[i])) ++i;
    if (i == begin) failAt(i, "expected an element name");
    step.element = path.substr(begin, i - begin);
    if (i < path.size() && path[i] == '[') {
      ++i;
      if (i >= path.size() || path[i] != '@') failAt(i, "expected '@' after '['");
      ++i;
      const std::size_t name_begin = i;
      while (i < path.size() && isNameChar(path[i])) ++i;
      if (i == name_begin) failAt(i, "expected an attribute name after '[@'");
      const std::string attribute = path.substr(name_begin, i - name_begin);
      if (i >= path.size() || path[i] != '=') failAt(i, "expected '=' in the predicate");
      ++i;
      if (i >= path.size() || (path[i] != '\'' && path[i] != '"')) failAt(i, "expected a quoted value");
      const char quote = path[i++];
      const std::size_t close = path.find(quote, i);
      if (close == std::string::npos) failAt(i, "the quoted value is not closed");
      step.predicate = std::make_pair(attribute, path.substr(i, close - i));
      i = close + 1;
      if (i >= path.size() || path[i] != ']') failAt(i, "expected ']' after the predicate");
      ++i;
    }
    steps.push_back(step);
    if (i == path.size()) break;
    if (path[i] != '/') failAt(i, std::string("unexpected '") + path[i] + "'");
    ++i;
  }
  return steps;
}

bool matches(const tinyxml2::XMLElement& element, const PathStep& step) {
  if (step.element != element.Name()) return false;
  if (!step.predicate) return true;
  const char* value = element.Attribute(step.predicate->first.c_str());
  return value != nullptr && step.predicate->second == value;
}

std::string describeStep(const PathStep& step) {
  std::string text = step.element;
  if (step.predicate) text += "[@" + step.predicate->first + "='" + step.predicate->second + "']";
  return text;
}

}  // namespace

int applyModelOverride(tinyxml2::XMLDocument& document, const ModelOverride& change,
                       const std::string& file) {
  const std::string where = file + ": override '" + change.path + "'";
  const std::vector<PathStep> steps = parsePath(change.path, where);
  bool name_ok = !change.attribute.empty();
  for (char c : change.attribute) name_ok = name_ok && isNameChar(c);
  if (!name_ok) {
    throw fem::InputError(where, "the attribute name '" + change.attribute + "' is not a valid XML name",
                          "give the name of the attribute to set, e.g. max_force_N");
  }

  const std::string fix =
      "check the element names and [@name='...'] values against the model file (paths start at "
      "the root element, e.g. robot/jawsim/muscle[@name='rat'])";
  tinyxml2::XMLElement* root = document.RootElement();
  std::vector<tinyxml2::XMLElement*> selected;
  if (root != nullptr && matches(*root, steps.front())) selected.push_back(root);
  if (selected.empty()) {
    throw fem::InputError(where,
                          "selects no element: its first step '" + describeStep(steps.front()) +
                              "' is not the root element <" + (root ? root->Name() : "") + ">",
                          fix);
  }
  std::string prefix = describeStep(steps.front());
  for (std::size_t s = 1; s < steps.size(); ++s) {
    std::vector<tinyxml2::XMLElement*> next;
    for (tinyxml2::XMLElement* parent : selected) {
      for (tinyxml2::XMLElement* child = parent->FirstChildElement(); child != nullptr;
           child = child->NextSiblingElement()) {
        if (matches(*child, steps[s])) next.push_back(child);
      }
    }
    if (next.empty()) {
      throw fem::InputError(
          where, "selects no element: step '" + describeStep(steps[s]) + "' matches nothing under " + prefix, fix);
    }
    selected = std::move(next);
    prefix += "/" + describeStep(steps[s]);
  }
  for (tinyxml2::XMLElement* element : selected) {
    element->SetAttribute(change.attribute.c_str(), change.value.c_str());
  }
  return static_cast<int>(selected.size());
}

}  // namespace jawsim::plugin::model::internal
