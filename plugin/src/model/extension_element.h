#pragma once
/// @file
/// Private to the model loader: reading one element of the `<jawsim>` extension with its
/// units, and reporting unknown parts as warnings (or errors when strict).
///
/// Messages name "file:line <element name='x'>" so that a user finds the element at once.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "jawsim/plugin/model/model_loader.h"

namespace tinyxml2 {
class XMLElement;
}  // namespace tinyxml2

namespace jawsim::plugin::model::internal {

/// What every element reader needs: the file, the length unit and the strictness.
struct ExtensionContext {
  std::string file;              ///< the model file, for messages
  double length_scale_m = 1.0;   ///< metres per extension length unit (1 or 0.001)
  bool strict = false;
  LoadReport* report = nullptr;  ///< never null while reading

  /// A warning, or an InputError(where, problem, fix) when strict.
  void warnOrFail(const std::string& where, const std::string& problem, const std::string& fix) const;
};

/// A read-only view of one extension element.
class ExtensionElement {
 public:
  ExtensionElement(const tinyxml2::XMLElement* element, const ExtensionContext* context);

  std::string tag() const;
  int line() const;
  /// "file:line <tag name='x'>" (the name only when the element has one).
  std::string where() const;

  /// Reports every attribute not in `known` (warning, or error when strict).
  void checkAttributes(std::initializer_list<const char*> known) const;
  /// Reports every child element not in `known`, and any text content.
  void checkChildren(std::initializer_list<const char*> known) const;

  bool has(const char* attribute) const;
  /// A required attribute's text (InputError when absent or empty).
  std::string getString(const char* attribute) const;
  std::string getString(const char* attribute, const std::string& default_value) const;
  /// One of `choices`; InputError listing them otherwise.
  std::string getChoice(const char* attribute, std::initializer_list<const char*> choices) const;
  /// A finite number (no unit conversion: the attribute name carries the SI unit).
  double getDouble(const char* attribute) const;
  double getDouble(const char* attribute, double default_value) const;
  /// A length in the extension's unit, returned in m.
  double getLength(const char* attribute) const;
  double getLength(const char* attribute, double default_value_m) const;
  /// A length, or nullopt for the keyword "initial".
  std::optional<double> getLengthOrInitial(const char* attribute) const;
  /// Three finite numbers (no unit conversion), e.g. a direction.
  Eigen::Vector3d getVector3(const char* attribute) const;
  Eigen::Vector3d getVector3(const char* attribute, const Eigen::Vector3d& default_value) const;
  /// Three lengths in the extension's unit, returned in m.
  Eigen::Vector3d getPoint(const char* attribute) const;

  /// Checks of a value already read, failing with the attribute named.
  void requirePositive(const char* attribute, double value) const;
  void requireNonNegative(const char* attribute, double value) const;

  std::vector<ExtensionElement> children() const;
  std::vector<ExtensionElement> children(const char* tag) const;
  /// Exactly one child `tag` (InputError when absent or repeated).
  ExtensionElement requiredChild(const char* tag) const;
  /// At most one child `tag`.
  std::optional<ExtensionElement> optionalChild(const char* tag) const;

  [[noreturn]] void fail(const std::string& problem, const std::string& fix) const;
  [[noreturn]] void failAttribute(const char* attribute, const std::string& problem,
                                  const std::string& fix) const;

  const ExtensionContext& context() const { return *context_; }

 private:
  const tinyxml2::XMLElement* element_;
  const ExtensionContext* context_;
};

/// The file named by `attribute` of `e` (relative paths are relative to the folder of the model
/// file `urdf`), made absolute and normalised. InputError naming the element, the attribute and
/// the path looked for when it is not a regular file.
std::filesystem::path resolveModelFile(const ExtensionElement& e, const char* attribute,
                                       const std::filesystem::path& urdf);

}  // namespace jawsim::plugin::model::internal
