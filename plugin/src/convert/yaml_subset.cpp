#include "jawsim/plugin/convert/yaml_subset.h"

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::convert {

using fem::InputError;

// ---------------------------------------------------------------------------------------------
// YamlNode
// ---------------------------------------------------------------------------------------------

namespace {
const std::string& emptyString() {
  static const std::string empty;
  return empty;
}

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
}  // namespace

YamlNode YamlNode::makeNull(std::shared_ptr<const std::string> source, int line, std::string path) {
  YamlNode node;
  node.kind_ = Kind::kNull;
  node.source_ = std::move(source);
  node.line_ = line;
  node.path_ = std::move(path);
  return node;
}

YamlNode YamlNode::makeScalar(std::shared_ptr<const std::string> source, int line, std::string path,
                              std::string text, bool quoted) {
  YamlNode node = makeNull(std::move(source), line, std::move(path));
  node.kind_ = Kind::kScalar;
  node.text_ = std::move(text);
  node.quoted_ = quoted;
  return node;
}

YamlNode YamlNode::makeSequence(std::shared_ptr<const std::string> source, int line, std::string path) {
  YamlNode node = makeNull(std::move(source), line, std::move(path));
  node.kind_ = Kind::kSequence;
  return node;
}

YamlNode YamlNode::makeMapping(std::shared_ptr<const std::string> source, int line, std::string path) {
  YamlNode node = makeNull(std::move(source), line, std::move(path));
  node.kind_ = Kind::kMapping;
  return node;
}

void YamlNode::appendItem(YamlNode node) {
  JAWSIM_ASSERT(kind_ == Kind::kSequence);
  items_.push_back(std::move(node));
}

void YamlNode::appendEntry(std::string key, YamlNode node) {
  JAWSIM_ASSERT(kind_ == Kind::kMapping);
  for (const auto& entry : entries_) {
    if (entry.first == key) {
      throw InputError(getSource() + ":" + std::to_string(node.getLine()),
                       "duplicate key '" + key + "' (first given on line " +
                           std::to_string(entry.second.getLine()) + ")",
                       "remove one of the two entries");
    }
  }
  entries_.emplace_back(std::move(key), std::move(node));
}

const std::string& YamlNode::getSource() const { return source_ ? *source_ : emptyString(); }

std::string YamlNode::where() const {
  std::string w = getSource() + ":" + std::to_string(line_);
  if (!path_.empty()) w += " (" + path_ + ")";
  return w;
}

std::string YamlNode::describe() const {
  switch (kind_) {
    case Kind::kNull:
      return "null";
    case Kind::kScalar:
      return quoted_ ? "the quoted text \"" + text_ + "\"" : "the text '" + text_ + "'";
    case Kind::kSequence:
      return "a sequence of " + std::to_string(items_.size()) + " items";
    case Kind::kMapping:
      return "a mapping";
  }
  return "?";
}

void YamlNode::throwType(const std::string& expected) const {
  throw InputError(where(), "expected " + expected + ", found " + describe(),
                   "correct the value of '" + (path_.empty() ? std::string("the document") : path_) + "'");
}

bool YamlNode::has(const std::string& key) const {
  if (kind_ != Kind::kMapping) return false;
  for (const auto& entry : entries_) {
    if (entry.first == key) return true;
  }
  return false;
}

const YamlNode* YamlNode::find(const std::string& key) const {
  if (kind_ != Kind::kMapping) throwType("a mapping (looking up '" + key + "')");
  for (const auto& entry : entries_) {
    if (entry.first == key) return &entry.second;
  }
  return nullptr;
}

const YamlNode& YamlNode::at(const std::string& key) const {
  const YamlNode* value = find(key);
  if (value == nullptr) {
    throw InputError(where(), "missing key '" + joinPath(path_, key) + "'",
                     "add '" + key + ":' to this mapping");
  }
  return *value;
}

const std::vector<std::pair<std::string, YamlNode>>& YamlNode::getEntries() const {
  if (kind_ != Kind::kMapping) throwType("a mapping");
  return entries_;
}

std::size_t YamlNode::size() const {
  if (kind_ == Kind::kSequence) return items_.size();
  if (kind_ == Kind::kMapping) return entries_.size();
  throwType("a sequence or a mapping");
}

const YamlNode& YamlNode::item(std::size_t index) const {
  if (kind_ != Kind::kSequence) throwType("a sequence");
  if (index >= items_.size()) {
    throw InputError(where(),
                     "item " + std::to_string(index) + " requested, but the sequence has " +
                         std::to_string(items_.size()) + " items",
                     "give at least " + std::to_string(index + 1) + " items");
  }
  return items_[index];
}

const std::vector<YamlNode>& YamlNode::getItems() const {
  if (kind_ != Kind::kSequence) throwType("a sequence");
  return items_;
}

const YamlNode& YamlNode::findItemWith(const std::string& key, const std::string& value) const {
  for (const YamlNode& candidate : getItems()) {
    if (!candidate.isMapping()) continue;
    const YamlNode* field = candidate.find(key);
    if (field != nullptr && field->isScalar() && field->text_ == value) return candidate;
  }
  throw InputError(where(), "no item with '" + key + ": " + value + "'",
                   "add an item with " + key + ": " + value + " to '" + path_ + "'");
}

const std::string& YamlNode::asString() const {
  if (kind_ != Kind::kScalar) throwType("a scalar");
  return text_;
}

double YamlNode::asDouble() const {
  if (kind_ != Kind::kScalar || quoted_) throwType("a number");
  // Decimal notation only: strtod alone would also take hex floats, "inf" and "nan".
  bool has_digit = false;
  for (const char c : text_) {
    if (c >= '0' && c <= '9') {
      has_digit = true;
    } else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') {
      throwType("a number");
    }
  }
  if (!has_digit) throwType("a number");
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text_.c_str(), &end);
  if (end != text_.c_str() + text_.size() || errno == ERANGE || !std::isfinite(value)) {
    throwType("a finite number");
  }
  return value;
}

int YamlNode::asInt() const {
  if (kind_ != Kind::kScalar || quoted_ || text_.empty()) throwType("a whole number");
  std::size_t start = (text_[0] == '-' || text_[0] == '+') ? 1 : 0;
  if (start == text_.size()) throwType("a whole number");
  for (std::size_t i = start; i < text_.size(); ++i) {
    if (text_[i] < '0' || text_[i] > '9') throwType("a whole number");
  }
  errno = 0;
  const long long value = std::strtoll(text_.c_str(), nullptr, 10);
  if (errno == ERANGE || value < INT_MIN || value > INT_MAX) throwType("a whole number that fits an int");
  return static_cast<int>(value);
}

bool YamlNode::asBool() const {
  if (kind_ == Kind::kScalar && !quoted_) {
    if (text_ == "true" || text_ == "True" || text_ == "TRUE") return true;
    if (text_ == "false" || text_ == "False" || text_ == "FALSE") return false;
  }
  throwType("true or false");
}

std::vector<double> YamlNode::asDoubles() const {
  if (kind_ != Kind::kSequence) throwType("a sequence of numbers");
  std::vector<double> values;
  values.reserve(items_.size());
  for (const YamlNode& value : items_) values.push_back(value.asDouble());
  return values;
}

Eigen::Vector3d YamlNode::asVector3() const {
  if (kind_ != Kind::kSequence || items_.size() != 3) throwType("a sequence of 3 numbers [x, y, z]");
  return Eigen::Vector3d(items_[0].asDouble(), items_[1].asDouble(), items_[2].asDouble());
}

Eigen::Matrix3d YamlNode::asMatrix3() const {
  if (kind_ != Kind::kSequence || items_.size() != 3) throwType("3 rows of 3 numbers");
  Eigen::Matrix3d matrix;
  for (int row = 0; row < 3; ++row) matrix.row(row) = items_[row].asVector3().transpose();
  return matrix;
}

std::vector<std::string> YamlNode::asStrings() const {
  if (kind_ != Kind::kSequence) throwType("a sequence of scalars");
  std::vector<std::string> values;
  values.reserve(items_.size());
  for (const YamlNode& value : items_) values.push_back(value.asString());
  return values;
}

// ---------------------------------------------------------------------------------------------
// Parser
// ---------------------------------------------------------------------------------------------

namespace {

struct RawLine {
  int number = 0;    // 1-based
  std::string text;  // without the line ending
};

/// A line with content (not blank, not only a comment).
struct Line {
  int number = 0;
  std::size_t raw_index = 0;
  int indent = 0;
  std::string content;  // after the indentation, comment removed, right-trimmed
};

bool isSpace(char c) { return c == ' ' || c == '\t'; }

std::string trim(const std::string& s) {
  std::size_t begin = 0, end = s.size();
  while (begin < end && isSpace(s[begin])) ++begin;
  while (end > begin && isSpace(s[end - 1])) --end;
  return s.substr(begin, end - begin);
}

/// Whether a quote at position i opens a quoted scalar: it must begin a token (after the start,
/// a space, or a flow/indicator character), not sit inside a plain word like "ArtiSynth's".
bool quoteOpensAt(const std::string& s, std::size_t i) {
  if (i == 0) return true;
  const char previous = s[i - 1];
  if (previous == '[' || previous == '{' || previous == ',') return true;
  if (!isSpace(previous)) return false;
  std::size_t j = i;
  while (j > 0 && isSpace(s[j - 1])) --j;
  if (j == 0) return true;
  const char token = s[j - 1];
  return token == ':' || token == ',' || token == '[' || token == '{' || token == '-';
}

/// Moves the quote state `quote` (0 outside quotes, else the open quote character) over s[i]; on an
/// escape (`\x` in double quotes, `''` in single quotes) it also steps `i` over the escaped character.
/// Returns true when s[i] is plain text outside any quote (neither quoted nor an opening quote), so that
/// the caller may read it as syntax. Shared by the scanners below so they agree on what is quoted.
bool stepOutsideQuotes(const std::string& s, std::size_t& i, char& quote) {
  const char c = s[i];
  if (quote == '"') {
    if (c == '\\') {
      ++i;
    } else if (c == '"') {
      quote = 0;
    }
    return false;
  }
  if (quote == '\'') {
    if (c == '\'') {
      if (i + 1 < s.size() && s[i + 1] == '\'') {
        ++i;
      } else {
        quote = 0;
      }
    }
    return false;
  }
  if ((c == '"' || c == '\'') && quoteOpensAt(s, i)) {
    quote = c;
    return false;
  }
  return true;
}

/// Removes a `#` comment (at the start or after a space, outside quotes) and trailing spaces.
std::string stripComment(const std::string& s) {
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!stepOutsideQuotes(s, i, quote)) continue;
    if (s[i] == '#' && (i == 0 || isSpace(s[i - 1]))) return trim(s.substr(0, i));
  }
  return trim(s);
}

/// Bracket depth at the end of `s` (outside quotes); > 0 means a flow collection continues.
int flowDepth(const std::string& s) {
  int depth = 0;
  char quote = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!stepOutsideQuotes(s, i, quote)) continue;
    const char c = s[i];
    if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return depth;
}

bool isSequenceItem(const std::string& content) {
  return content == "-" || (content.size() >= 2 && content[0] == '-' && content[1] == ' ');
}

bool isNullText(const std::string& text) {
  return text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL";
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& source_name)
      : source_(std::make_shared<const std::string>(source_name)) {
    splitLines(text);
  }

  YamlNode parseDocument() {
    if (lines_.empty()) return YamlNode::makeNull(source_, 1, "");
    YamlNode root = parseBlockNode(lines_[0].indent, "");
    if (pos_ < lines_.size()) {
      fail(lines_[pos_].number, "this line is indented less than the document's first line",
           "indent every top-level key by the same amount");
    }
    return root;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& problem, const std::string& fix) const {
    throw InputError(*source_ + ":" + std::to_string(line), problem, fix);
  }

  void splitLines(const std::string& text) {
    std::size_t start = 0;
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) start = 3;  // UTF-8 byte order mark
    int number = 0;
    while (start <= text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      std::string line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      raw_.push_back({++number, line});
      if (end == text.size()) break;
      start = end + 1;
    }
    for (std::size_t r = 0; r < raw_.size(); ++r) {
      const std::string& line = raw_[r].text;
      std::size_t indent = 0;
      while (indent < line.size() && isSpace(line[indent])) ++indent;
      const std::string content = stripComment(line.substr(indent));
      if (content.empty()) continue;
      if (line.substr(0, indent).find('\t') != std::string::npos) {
        fail(raw_[r].number, "a tab in the indentation", "indent with spaces only (YAML forbids tabs)");
      }
      if (content == "---" || content == "..." || content.rfind("--- ", 0) == 0 || content[0] == '%') {
        fail(raw_[r].number, "document markers and directives ('---', '...', '%') are not supported",
             "give a single document without markers");
      }
      lines_.push_back({raw_[r].number, r, static_cast<int>(indent), content});
    }
  }

  /// A node whose first line (lines_[pos_]) starts at column `indent`.
  YamlNode parseBlockNode(int indent, const std::string& path) {
    const Line& line = lines_[pos_];
    JAWSIM_ASSERT(line.indent == indent);
    if (isSequenceItem(line.content)) return parseSequence(indent, path);
    std::string key, rest;
    if (splitKey(line.content, line.number, key, rest)) return parseMapping(indent, path);
    YamlNode value = parseInlineValue(line.content, path);  // consumes the line(s)
    if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
      fail(lines_[pos_].number, "unexpected indentation after a scalar value",
           "align this line with its siblings, or make the value above a mapping");
    }
    return value;
  }

  YamlNode parseMapping(int indent, const std::string& path) {
    YamlNode node = YamlNode::makeMapping(source_, lines_[pos_].number, path);
    while (pos_ < lines_.size() && lines_[pos_].indent == indent) {
      const Line line = lines_[pos_];
      if (isSequenceItem(line.content)) {
        fail(line.number, "a sequence item '- ...' where a 'key: value' line was expected",
             "indent the item under its key, or give it a key");
      }
      std::string key, rest;
      if (!splitKey(line.content, line.number, key, rest)) {
        fail(line.number, "expected 'key: value', found '" + line.content + "'",
             "write the entry as 'key: value'");
      }
      const std::string child_path = joinPath(path, key);
      YamlNode child;
      if (rest.empty()) {
        ++pos_;
        if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
          child = parseBlockNode(lines_[pos_].indent, child_path);
        } else if (pos_ < lines_.size() && lines_[pos_].indent == indent && isSequenceItem(lines_[pos_].content)) {
          child = parseSequence(indent, child_path);
        } else {
          child = YamlNode::makeNull(source_, line.number, child_path);
        }
      } else if (rest[0] == '|' || rest[0] == '>') {
        child = parseBlockScalar(line, rest, indent, child_path);
      } else {
        lines_[pos_].content = rest;  // parse the value as if it stood alone on the line
        child = parseInlineValue(rest, child_path);
        if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
          fail(lines_[pos_].number, "unexpected indentation after '" + key + ": " + rest + "'",
               "a key with a value on its line cannot have indented children");
        }
      }
      node.appendEntry(key, std::move(child));
    }
    if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
      fail(lines_[pos_].number, "unexpected indentation (" + std::to_string(lines_[pos_].indent) +
                                    " spaces; the mapping above uses " + std::to_string(indent) + ")",
           "align the line with its siblings");
    }
    return node;
  }

  YamlNode parseSequence(int indent, const std::string& path) {
    YamlNode node = YamlNode::makeSequence(source_, lines_[pos_].number, path);
    while (pos_ < lines_.size() && lines_[pos_].indent == indent && isSequenceItem(lines_[pos_].content)) {
      Line& line = lines_[pos_];
      const std::string child_path = path + "[" + std::to_string(node.size()) + "]";
      std::size_t spaces = 1;
      while (spaces < line.content.size() && line.content[spaces] == ' ') ++spaces;
      if (spaces >= line.content.size()) {  // "-" alone: the item is on the following lines
        const int number = line.number;
        ++pos_;
        if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
          node.appendItem(parseBlockNode(lines_[pos_].indent, child_path));
        } else {
          node.appendItem(YamlNode::makeNull(source_, number, child_path));
        }
        continue;
      }
      // "- x": re-read the rest of the line as a node at the column where x starts, so that
      // "- key: value" continues with the keys aligned under "key".
      line.indent += static_cast<int>(spaces);
      line.content = line.content.substr(spaces);
      node.appendItem(parseBlockNode(line.indent, child_path));
    }
    if (pos_ < lines_.size() && lines_[pos_].indent > indent) {
      fail(lines_[pos_].number, "unexpected indentation inside a sequence", "align the line with its siblings");
    }
    return node;
  }

  /// `|` or `>` block scalar: the following lines indented deeper than the key, as text.
  YamlNode parseBlockScalar(const Line& key_line, const std::string& header, int indent,
                            const std::string& path) {
    const bool strip = header.find('-') != std::string::npos;
    std::size_t r = key_line.raw_index + 1;
    std::vector<std::string> block;
    int block_indent = -1;
    for (; r < raw_.size(); ++r) {
      const std::string& text = raw_[r].text;
      std::size_t spaces = 0;
      while (spaces < text.size() && text[spaces] == ' ') ++spaces;
      if (spaces == text.size()) {  // blank line: part of the block
        block.emplace_back();
        continue;
      }
      if (static_cast<int>(spaces) <= indent) break;
      if (block_indent < 0) block_indent = static_cast<int>(spaces);
      if (static_cast<int>(spaces) < block_indent) {
        fail(raw_[r].number, "a block scalar line indented less than its first line",
             "indent every line of the block at least as deep as its first");
      }
      block.push_back(text.substr(static_cast<std::size_t>(block_indent)));
    }
    while (!block.empty() && block.back().empty()) block.pop_back();
    std::string text;
    for (std::size_t i = 0; i < block.size(); ++i) {
      text += block[i];
      if (i + 1 < block.size() || !strip) text += '\n';
    }
    while (pos_ < lines_.size() && lines_[pos_].raw_index < r) ++pos_;
    return YamlNode::makeScalar(source_, key_line.number, path, text, true);
  }

  /// The value in `text` (a scalar or a flow collection) on lines_[pos_]; a flow collection may
  /// continue on the following lines. Advances pos_ past every line it used.
  YamlNode parseInlineValue(std::string text, const std::string& path) {
    const int number = lines_[pos_].number;
    ++pos_;
    if (!text.empty() && (text[0] == '[' || text[0] == '{')) {
      while (flowDepth(text) > 0) {
        if (pos_ >= lines_.size()) {
          fail(number, "the flow collection starting here is not closed", "add the missing ']' or '}'");
        }
        text += " " + lines_[pos_].content;
        ++pos_;
      }
    }
    std::size_t i = 0;
    YamlNode value = parseFlowValue(text, i, number, path, false);
    skipSpaces(text, i);
    if (i != text.size()) {
      fail(number, "unexpected text '" + text.substr(i) + "' after the value",
           "quote the value if it is one string, or remove the extra text");
    }
    return value;
  }

  static void skipSpaces(const std::string& s, std::size_t& i) {
    while (i < s.size() && isSpace(s[i])) ++i;
  }

  std::string parseQuoted(const std::string& s, std::size_t& i, int number) const {
    const char quote = s[i++];
    std::string out;
    while (i < s.size()) {
      const char c = s[i++];
      if (quote == '\'' && c == '\'') {
        if (i < s.size() && s[i] == '\'') {
          out += '\'';
          ++i;
          continue;
        }
        return out;
      }
      if (quote == '"' && c == '"') return out;
      if (quote == '"' && c == '\\') {
        if (i >= s.size()) break;
        const char e = s[i++];
        switch (e) {
          case 'n': out += '\n'; break;
          case 't': out += '\t'; break;
          case 'r': out += '\r'; break;
          case '0': out += '\0'; break;
          case '"': case '\\': case '/': case ' ': out += e; break;
          case 'u': {
            if (i + 4 > s.size()) fail(number, "a truncated \\u escape", "write \\uXXXX with 4 hex digits");
            const unsigned long code = std::strtoul(s.substr(i, 4).c_str(), nullptr, 16);
            if (code > 0x7F) fail(number, "a non-ASCII \\u escape", "write the character itself (UTF-8)");
            out += static_cast<char>(code);
            i += 4;
            break;
          }
          default:
            fail(number, std::string("an unsupported escape '\\") + e + "' in a quoted string",
                 "use \\\" \\\\ \\n \\t \\r or \\uXXXX, or a single-quoted string");
        }
        continue;
      }
      out += c;
    }
    fail(number, std::string("an unterminated ") + (quote == '"' ? "double" : "single") + "-quoted string",
         "add the closing quote (strings cannot span lines in this reader)");
  }

  void rejectUnsupported(const std::string& s, std::size_t i, int number) const {
    if (i >= s.size()) return;
    const char c = s[i];
    if (c == '&' || c == '*' || c == '!' || c == '?' || c == '@' || c == '`' || c == '%') {
      fail(number, std::string("'") + c + "' (anchors, aliases, tags, complex keys) is not supported",
           "write the value out in full, or quote it");
    }
  }

  YamlNode parseFlowValue(const std::string& s, std::size_t& i, int number, const std::string& path,
                          bool in_flow) {
    skipSpaces(s, i);
    if (i < s.size() && s[i] == '[') {
      ++i;
      YamlNode node = YamlNode::makeSequence(source_, number, path);
      skipSpaces(s, i);
      if (i < s.size() && s[i] == ']') {
        ++i;
        return node;
      }
      while (true) {
        node.appendItem(parseFlowValue(s, i, number, path + "[" + std::to_string(node.size()) + "]", true));
        skipSpaces(s, i);
        if (i < s.size() && s[i] == ',') {
          ++i;
          skipSpaces(s, i);
          if (i < s.size() && s[i] == ']') {  // trailing comma
            ++i;
            return node;
          }
          continue;
        }
        if (i < s.size() && s[i] == ']') {
          ++i;
          return node;
        }
        fail(number, "expected ',' or ']' in a flow sequence" + (i < s.size() ? ", found '" + s.substr(i) + "'" : ""),
             "separate the items with commas and close the sequence with ']'");
      }
    }
    if (i < s.size() && s[i] == '{') {
      ++i;
      YamlNode node = YamlNode::makeMapping(source_, number, path);
      while (true) {
        skipSpaces(s, i);
        if (i < s.size() && s[i] == '}') {
          ++i;
          return node;
        }
        std::string key;
        if (i < s.size() && (s[i] == '"' || s[i] == '\'')) {
          key = parseQuoted(s, i, number);
        } else {
          rejectUnsupported(s, i, number);
          const std::size_t begin = i;
          while (i < s.size() && s[i] != ':' && s[i] != ',' && s[i] != '}' && s[i] != '[' && s[i] != '{' &&
                 s[i] != ']') {
            ++i;
          }
          key = trim(s.substr(begin, i - begin));
        }
        skipSpaces(s, i);
        if (i >= s.size() || s[i] != ':' || key.empty()) {
          fail(number, "expected 'key: value' in a flow mapping" + (i < s.size() ? ", found '" + s.substr(i) + "'" : ""),
               "write the entries as {key: value, ...}");
        }
        ++i;
        const std::string child_path = joinPath(path, key);
        skipSpaces(s, i);
        YamlNode value = (i < s.size() && (s[i] == ',' || s[i] == '}'))
                             ? YamlNode::makeNull(source_, number, child_path)
                             : parseFlowValue(s, i, number, child_path, true);
        node.appendEntry(key, std::move(value));
        skipSpaces(s, i);
        if (i < s.size() && s[i] == ',') {
          ++i;
          continue;
        }
        if (i < s.size() && s[i] == '}') {
          ++i;
          return node;
        }
        fail(number, "expected ',' or '}' in a flow mapping" + (i < s.size() ? ", found '" + s.substr(i) + "'" : ""),
             "separate the entries with commas and close the mapping with '}'");
      }
    }
    if (i < s.size() && (s[i] == '"' || s[i] == '\'')) {
      std::string text = parseQuoted(s, i, number);
      return YamlNode::makeScalar(source_, number, path, std::move(text), true);
    }
    rejectUnsupported(s, i, number);
    if (!in_flow && i < s.size() && (s[i] == '|' || s[i] == '>')) {
      fail(number, "a block scalar ('|' or '>') inside a sequence item is not supported",
           "give the text as a quoted string");
    }
    const std::size_t begin = i;
    if (in_flow) {
      while (i < s.size() && s[i] != ',' && s[i] != ']' && s[i] != '}') ++i;
    } else {
      i = s.size();
    }
    const std::string text = trim(s.substr(begin, i - begin));
    if (isNullText(text)) return YamlNode::makeNull(source_, number, path);
    return YamlNode::makeScalar(source_, number, path, text, false);
  }

  /// Splits "key: rest" (or "key:" at the end of the line). False when the content is not a
  /// mapping entry (a flow collection, a quoted scalar without a colon after it, a plain scalar).
  bool splitKey(const std::string& content, int number, std::string& key, std::string& rest) const {
    if (content.empty() || content[0] == '[' || content[0] == '{') return false;
    std::size_t i = 0;
    if (content[0] == '"' || content[0] == '\'') {
      key = parseQuoted(content, i, number);
      skipSpaces(content, i);
      if (i >= content.size() || content[i] != ':') return false;
    } else {
      rejectUnsupported(content, 0, number);
      while (i < content.size() && !(content[i] == ':' && (i + 1 == content.size() || isSpace(content[i + 1])))) ++i;
      if (i >= content.size()) return false;
      key = trim(content.substr(0, i));
      if (key.empty()) return false;
    }
    rest = trim(content.substr(i + 1));
    return true;
  }

  std::shared_ptr<const std::string> source_;
  std::vector<RawLine> raw_;
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
};

}  // namespace

YamlNode parseYaml(const std::string& text, const std::string& source_name) {
  return Parser(text, source_name).parseDocument();
}

YamlNode readYamlFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path.string(), "cannot open the file", "check that the path exists and is readable");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), "reading the file failed", "check the file system");
  return parseYaml(text.str(), path.string());
}

}  // namespace jawsim::plugin::convert
