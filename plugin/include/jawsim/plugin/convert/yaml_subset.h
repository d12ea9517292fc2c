#pragma once
/// @file
/// A small YAML reader: the subset that the data sets' descriptions (e.g.
/// `../shared/anatomy/fem_jaw/model.yaml`) use, read into a YamlNode tree whose typed accessors
/// throw InputError naming the file, the line and the key path on a type mismatch.
///
/// Supported (YAML 1.2 semantics for these constructs):
///  - block mappings `key: value` (plain or quoted keys) and block sequences `- item`, nested by
///    indentation (spaces only; a tab in the indentation is an error); a sequence may sit at the
///    same indentation as its parent key; `- key: value` starts a mapping inside a sequence;
///  - flow sequences `[a, b]` and flow mappings `{k: v, ...}`, nested to any depth (`[[1, 2],
///    [3, 4]]`), also spread over several lines;
///  - scalars: plain, "double-quoted" (escapes \" \\ \/ \n \t \r \0 \uXXXX for ASCII) and
///    'single-quoted' ('' is a quote); `null`, `~` and an empty value are null;
///  - `|` and `>` block scalars: kept as text (lines joined with '\n', common indentation removed;
///    `>` is not folded: the text is kept as written);
///  - `#` comments (at the start of a line or after a space, outside quotes).
/// Not supported (an InputError names the line): anchors/aliases (`&`, `*`), tags (`!`),
/// documents (`---`), complex keys (`?`), multi-line plain scalars.
/// Duplicate keys in one mapping are an error.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace jawsim::plugin::convert {

/// One node of a parsed YAML document. Immutable after parsing; copying is cheap enough for the
/// small documents it is meant for (the source name is shared).
class YamlNode {
 public:
  enum class Kind { kNull, kScalar, kSequence, kMapping };

  /// What the node is; the is* tests below ask the same one kind at a time.
  Kind getKind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::kNull; }
  bool isScalar() const { return kind_ == Kind::kScalar; }
  bool isSequence() const { return kind_ == Kind::kSequence; }
  bool isMapping() const { return kind_ == Kind::kMapping; }
  /// Whether a scalar was written in quotes (then it is a string, never a number or null).
  bool isQuoted() const { return quoted_; }

  /// 1-based line where the node starts in the source.
  int getLine() const { return line_; }
  /// The key path from the root, e.g. `muscles.list[3].fmax_N` (empty for the root).
  const std::string& getPath() const { return path_; }
  /// The source name given to the parser (usually the file path).
  const std::string& getSource() const;
  /// "source:line (path)" — the `where` of every InputError this node throws.
  std::string where() const;

  // --- mappings ------------------------------------------------------------------------------
  /// Whether this is a mapping with `key`.
  bool has(const std::string& key) const;
  /// The value of `key`, or nullptr when absent. Throws InputError unless this is a mapping.
  const YamlNode* find(const std::string& key) const;
  /// The value of `key`. Throws InputError naming this node's line and path (and the key) when
  /// this is not a mapping or has no such key.
  const YamlNode& at(const std::string& key) const;
  /// The (key, value) pairs in file order. Throws InputError unless this is a mapping.
  const std::vector<std::pair<std::string, YamlNode>>& getEntries() const;

  // --- sequences -----------------------------------------------------------------------------
  /// Number of items of a sequence or entries of a mapping; throws InputError otherwise.
  std::size_t size() const;
  /// Item `index` of a sequence; throws InputError unless this is a sequence with that item.
  const YamlNode& item(std::size_t index) const;
  /// The items in file order. Throws InputError unless this is a sequence.
  const std::vector<YamlNode>& getItems() const;
  /// The first item of a sequence of mappings whose `key` is the scalar `value` (e.g. the body
  /// with `name: jaw`). Throws InputError naming the path when there is none.
  const YamlNode& findItemWith(const std::string& key, const std::string& value) const;

  // --- scalars -------------------------------------------------------------------------------
  /// The text of a scalar (quoted or plain). Throws InputError for null, sequences and mappings.
  const std::string& asString() const;
  /// A plain scalar that is a finite decimal number (`12`, `-4.5`, `1.0e-5`). Throws InputError
  /// (naming file, line, key and the text found) otherwise, also for quoted numbers.
  double asDouble() const;
  /// A plain scalar that is a whole number fitting an int. Throws InputError otherwise.
  int asInt() const;
  /// A plain `true` or `false`. Throws InputError otherwise.
  bool asBool() const;
  /// A sequence of numbers (each as asDouble). Throws InputError otherwise.
  std::vector<double> asDoubles() const;
  /// A sequence of exactly 3 numbers. Throws InputError otherwise.
  Eigen::Vector3d asVector3() const;
  /// A sequence of 3 rows of 3 numbers (row-major). Throws InputError otherwise.
  Eigen::Matrix3d asMatrix3() const;
  /// A sequence of scalars, as text. Throws InputError otherwise.
  std::vector<std::string> asStrings() const;

  /// Builders used by the parser (not for general use).
  static YamlNode makeNull(std::shared_ptr<const std::string> source, int line, std::string path);
  static YamlNode makeScalar(std::shared_ptr<const std::string> source, int line, std::string path,
                             std::string text, bool quoted);
  static YamlNode makeSequence(std::shared_ptr<const std::string> source, int line, std::string path);
  static YamlNode makeMapping(std::shared_ptr<const std::string> source, int line, std::string path);
  /// Appends to a sequence.
  void appendItem(YamlNode node);
  /// Adds an entry to a mapping; throws InputError naming `node`'s line for a duplicate key.
  void appendEntry(std::string key, YamlNode node);

 private:
  [[noreturn]] void throwType(const std::string& expected) const;
  std::string describe() const;

  Kind kind_ = Kind::kNull;
  bool quoted_ = false;
  int line_ = 0;
  std::shared_ptr<const std::string> source_;
  std::string path_;
  std::string text_;
  std::vector<YamlNode> items_;
  std::vector<std::pair<std::string, YamlNode>> entries_;
};

/// Parses YAML text (the subset above). `source_name` names it in errors (a file path).
/// An empty document is a null node. Throws InputError("source:line", ...) for syntax outside
/// the subset (unbalanced brackets, unterminated quotes, bad indentation, duplicate keys).
YamlNode parseYaml(const std::string& text, const std::string& source_name);

/// Reads and parses a file. Throws InputError naming the path when it cannot be read.
YamlNode readYamlFile(const std::filesystem::path& path);

}  // namespace jawsim::plugin::convert
