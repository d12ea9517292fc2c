#pragma once
/// @file
/// Private to the model loader: the `<jawsim>` extension element of a model file.

#include <filesystem>

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/model/model_loader.h"

namespace tinyxml2 {
class XMLDocument;
}  // namespace tinyxml2

namespace jawsim::plugin::model::internal {

/// Reads the (optional, single) `<jawsim>` element of `document` into `model`, whose bodies
/// are already read: markers, muscles (resolving optimal_length="initial"), muscle groups
/// (nested groups expanded), ligaments (rest_length="initial" + slack), TMJ contacts (with
/// their articular surface meshes, relative to `urdf` and scaled by length_unit), bite planes,
/// gravity, body damping and the FEM-disk elements (disk_elements.h). Every check of docs/model-format.md ("Checks") is made here;
/// unknown elements and attributes are warnings in `report`, or errors when options.strict.
void readJawsimExtension(const tinyxml2::XMLDocument& document, const std::filesystem::path& urdf,
                         const LoadOptions& options, LoadReport* report, JawModel* model);

}  // namespace jawsim::plugin::model::internal
