#pragma once
/// @file
/// Private to the model loader: the bodies of a JawModel from the URDF links and joints.

#include <filesystem>

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/model/model_loader.h"

namespace tinyxml2 {
class XMLDocument;
}  // namespace tinyxml2

namespace jawsim::plugin::model::internal {

/// Fills model->bodies and model->mandible (and model->name) from the `<link>` and `<joint>`
/// elements of `document` (the already overridden model file `urdf`).
/// The link tree is checked on the document first (line numbers: unique names, floating or
/// fixed joints, existing parent and child links, one parent per link, exactly one root,
/// finite numbers), then read with urdfdom, whose messages are captured (errors go into the
/// InputError, warnings into `report`). Checks the inertial properties (zero inertial rpy;
/// mass ≥ 0 and > 0 for floating bodies; inertia symmetric positive (semi)definite with the
/// triangle inequalities) and that every visual mesh file exists (relative to the URDF file).
/// Body order: the root, then depth-first with siblings in the file's `<link>` order.
void readUrdfBodies(const tinyxml2::XMLDocument& document, const std::filesystem::path& urdf,
                    LoadReport* report, JawModel* model);

}  // namespace jawsim::plugin::model::internal
