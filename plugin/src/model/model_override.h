#pragma once
/// @file
/// Private to the model loader: applying ModelOverride selectors to a TinyXML2 document.

#include <string>

#include "jawsim/plugin/model/model_loader.h"

namespace tinyxml2 {
class XMLDocument;
}  // namespace tinyxml2

namespace jawsim::plugin::model::internal {

/// Sets `change.attribute` to `change.value` on every element `change.path` selects
/// (the XPath-lite syntax of ModelOverride). Returns the number of elements changed (≥ 1).
/// @param file the model file, for messages.
/// @throws fem::InputError for a malformed path, an empty attribute name, or a path that
///         selects no element (naming the path and the first step that matched nothing).
int applyModelOverride(tinyxml2::XMLDocument& document, const ModelOverride& change,
                       const std::string& file);

}  // namespace jawsim::plugin::model::internal
