#pragma once
/// @file
/// Strict reading of XML input files (TinyXML2) for every jawsim input format: each element
/// and attribute is checked against an allow-list, every number is parsed completely and must
/// be finite, and every error is an InputError naming "file:line <element>" and the fix.
/// Generic on purpose: the model, scenario and FE problem readers all use it.

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace tinyxml2 {
class XMLDocument;
class XMLElement;
}  // namespace tinyxml2

namespace jawsim::plugin::xml {

class StrictElement;

/// A parsed XML document that owns its TinyXML2 tree.
class StrictDocument {
 public:
  /// Reads and parses `path`. Throws InputError naming the file when it cannot be read, and
  /// the file and line for an XML syntax error.
  static StrictDocument load(const std::filesystem::path& path);
  /// Parses `text`; `display_name` stands for the file name in messages.
  static StrictDocument parse(const std::string& text, const std::string& display_name);

  /// The root element; throws InputError unless it is named `expected_name`.
  StrictElement root(const std::string& expected_name) const;
  /// The root element's name ("" when the document has none).
  std::string rootName() const;
  /// The name used for the file in messages.
  const std::string& displayName() const { return display_name_; }

 private:
  StrictDocument(std::shared_ptr<tinyxml2::XMLDocument> document, std::string display_name);
  std::shared_ptr<tinyxml2::XMLDocument> document_;
  std::string display_name_;
};

/// One element of a StrictDocument (a cheap view; keeps the document alive).
class StrictElement {
 public:
  StrictElement(std::shared_ptr<const tinyxml2::XMLDocument> document,
                const tinyxml2::XMLElement* element, std::string display_name);

  std::string name() const;
  int line() const;
  const std::string& file() const { return display_name_; }
  /// "file:line <name>", the `where` of every InputError about this element.
  std::string where() const;

  /// Throws InputError for an attribute not in `allowed`, listing the allowed names.
  void checkAttributes(std::initializer_list<const char*> allowed) const;
  /// Throws InputError for a child element not in `allowed` (listing them), and for text
  /// content unless `text_allowed`.
  void checkChildren(std::initializer_list<const char*> allowed, bool text_allowed = false) const;

  bool hasAttribute(const char* name) const;
  /// A required attribute's text; throws InputError when it is absent.
  std::string getString(const char* name) const;
  std::string getString(const char* name, const std::string& default_value) const;
  /// The attribute's text, which must be one of `choices` (InputError listing them otherwise).
  std::string getChoice(const char* name, std::initializer_list<const char*> choices) const;
  std::string getChoice(const char* name, std::initializer_list<const char*> choices,
                        const std::string& default_value) const;
  /// A finite real number (required, or with a default).
  double getDouble(const char* name) const;
  double getDouble(const char* name, double default_value) const;
  /// An integer (required, or with a default).
  int getInt(const char* name) const;
  int getInt(const char* name, int default_value) const;
  /// "true" / "false" (also "1" / "0").
  bool getBool(const char* name, bool default_value) const;
  /// Three finite numbers separated by spaces or commas.
  Eigen::Vector3d getVector3(const char* name) const;
  Eigen::Vector3d getVector3(const char* name, const Eigen::Vector3d& default_value) const;

  /// The element's text content ("" when none).
  std::string getText() const;

  /// Child elements named `name`, in document order.
  std::vector<StrictElement> children(const char* name) const;
  /// All child elements, in document order.
  std::vector<StrictElement> children() const;
  /// The child `name` if present; throws InputError if it appears more than once.
  std::optional<StrictElement> optionalChild(const char* name) const;
  /// The child `name`; throws InputError if it is absent or repeated.
  StrictElement requiredChild(const char* name) const;

  /// Throws InputError(where(), problem, fix).
  [[noreturn]] void fail(const std::string& problem, const std::string& fix) const;
  /// Throws InputError about attribute `attribute` of this element.
  [[noreturn]] void failAttribute(const char* attribute, const std::string& problem,
                                  const std::string& fix) const;

 private:
  std::shared_ptr<const tinyxml2::XMLDocument> document_;
  const tinyxml2::XMLElement* element_;
  std::string display_name_;
};

/// The whole content of a text file; throws InputError naming the file when it cannot be read.
std::string readTextFile(const std::filesystem::path& path);
/// Parses a complete finite real number ("1e-3", "+2.5"; no trailing text). Returns nullopt
/// for anything else, including "nan" and "inf".
std::optional<double> parseFiniteDouble(const std::string& text);
/// Parses a complete base-10 integer that fits an int.
std::optional<int> parseInt(const std::string& text);
/// Splits on spaces, tabs, newlines and commas, dropping empty pieces.
std::vector<std::string> splitList(const std::string& text);
/// Whether `name` is one of `names` (an allow-list of element, attribute or choice names).
bool isNameIn(std::initializer_list<const char*> names, const char* name);
/// The allow-list as "a, b, c" for a message's fix, or "(none)" when it is empty.
std::string joinNames(std::initializer_list<const char*> names);

}  // namespace jawsim::plugin::xml
