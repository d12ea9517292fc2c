#pragma once
/// @file
/// Loading a jaw model: one URDF file with the `<jawsim>` extension (docs/model-format.md)
/// becomes an immutable, validated JawModel in SI units.
///
/// The loader reads the file with TinyXML2, applies the overrides to the XML document, reads
/// the links and joints with urdfdom (from the modified document) and the extension with
/// TinyXML2 (from the same document, so line numbers in messages are those of the file).
/// Every problem is a fem::InputError whose message names the file, the line and element,
/// and the fix; nothing is half-loaded.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::model {

/// One change to the model file before it is read: sets `attribute` to `value` on every
/// element that `path` selects. This is how scenarios and sweeps change any model attribute.
///
/// `path` is an XPath-lite selector from the document root: element names separated by '/',
/// each optionally with one predicate `[@attr='value']` (or `[@attr="value"]`), e.g.
/// `robot/joint[@name='hyoid_joint']/origin` or `robot/jawsim/muscle[@name='rat']`.
/// The value is the attribute's text exactly as it would appear in the file (lengths in the
/// extension's `length_unit`).
struct ModelOverride {
  std::string path;
  std::string attribute;
  std::string value;
};

/// How loadJawModel treats the file.
struct LoadOptions {
  /// When true, an unknown extension element or attribute is an InputError; otherwise it
  /// is a warning in LoadReport (a file written for a newer jawsim still loads).
  bool strict = false;
  /// Applied in order before anything is read; an override whose path selects no element
  /// is an InputError naming the path.
  std::vector<ModelOverride> overrides;
};

/// What the loader noticed without refusing the file.
struct LoadReport {
  /// One line each, starting "file:line <element>: ", e.g. unknown extension attributes,
  /// and urdfdom's own warnings.
  std::vector<std::string> warnings;
};

/// Loads, overrides and validates the model in `urdf` (see the file comment and
/// docs/model-format.md for the format and every check).
/// Lengths: URDF values are in m and kg; the extension's lengths are scaled by its
/// `length_unit` ("m" or "mm"); meshes are relative to the URDF file and scaled the same way.
/// `optimal_length="initial"` and `rest_length="initial"` are resolved from the initial pose
/// (calcInitialPointInWorld; a ligament's length is the sum of its straight segments).
/// Bodies: the root (skull) first, then depth-first in the file's order of the `<link>`
/// elements, so a parent always comes before its children.
/// @param report  receives the warnings; may be null (then warnings are dropped).
/// @throws fem::InputError for every invalid input (see docs/model-format.md, "Checks").
std::shared_ptr<const JawModel> loadJawModel(const std::filesystem::path& urdf,
                                             const LoadOptions& options,
                                             LoadReport* report = nullptr);

}  // namespace jawsim::plugin::model
