#pragma once
// Private: a small XML reader, enough for VTK's XML files (.vtu, .pvd): elements, attributes,
// character data, comments, processing instructions, CDATA and the five predefined entities.
// No namespaces, no DTD processing. Every element remembers its line for error messages.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jawsim::fem::io_detail {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< entity-decoded values
  std::string text;  ///< the character data directly inside, concatenated
  std::vector<XmlElement> children;
  int line = 0;  ///< 1-based line of the start tag

  /// The attribute's value, or nullptr when absent.
  const std::string* attribute(std::string_view attribute_name) const;
  /// The first child with this name, or nullptr.
  const XmlElement* child(std::string_view child_name) const;
  /// All children with this name, in document order.
  std::vector<const XmlElement*> childrenNamed(std::string_view child_name) const;
};

/// Parses `text` (the content of `path`) and returns the root element. Throws
/// InputError("path:line", ...) for malformed XML (unclosed or mismatched tags, bad attributes,
/// unknown entities, a missing root element, or the end of the text inside a construct).
XmlElement parseXml(const std::string& path, std::string_view text);

/// `text` with & < > " ' replaced by entities, for attribute values and character data.
std::string escapeXml(std::string_view text);

/// The 1-based line of byte `offset` of `text`.
int lineOfOffset(std::string_view text, std::size_t offset);

}  // namespace jawsim::fem::io_detail
