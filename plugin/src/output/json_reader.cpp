#include "jawsim/plugin/output/json_reader.h"

#include <charconv>
#include <system_error>
#include <fstream>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::output {
namespace {

// Recursive-descent parser over the whole text; positions are tracked for the messages.
class Parser {
 public:
  Parser(const std::string& text, const std::string& name) : text_(text), name_(name) {}

  JsonValue parseDocument() {
    JsonValue value = parseValue(0);
    skipSpace();
    if (pos_ != text_.size()) fail("unexpected text after the JSON value");
    return value;
  }

 private:
  static constexpr int kMaxDepth = 256;  // guards the stack against hostile nesting

  [[noreturn]] void fail(const std::string& problem) const {
    int line = 1, column = 1;
    for (size_t i = 0; i < pos_ && i < text_.size(); ++i) {
      if (text_[i] == '\n') { ++line; column = 1; } else { ++column; }
    }
    throw fem::InputError(name_ + ":" + std::to_string(line) + ":" + std::to_string(column), problem,
                          "write valid JSON (RFC 8259), as jawsim's own summary.json files are");
  }

  void skipSpace() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\n' ||
                                   text_[pos_] == '\r'))
      ++pos_;
  }

  bool consume(char c) {
    skipSpace();
    if (pos_ < text_.size() && text_[pos_] == c) { ++pos_; return true; }
    return false;
  }

  void expect(char c, const char* what) {
    if (!consume(c)) fail(std::string("expected ") + what);
  }

  bool consumeWord(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) != 0) return false;
    pos_ += w.size();
    return true;
  }

  JsonValue parseValue(int depth) {
    if (depth > kMaxDepth) fail("nesting deeper than 256 levels");
    skipSpace();
    if (pos_ >= text_.size()) fail("unexpected end of text, a value was expected");
    const char c = text_[pos_];
    if (c == '{') return parseObject(depth);
    if (c == '[') return parseArray(depth);
    if (c == '"') return JsonValue(parseString());
    if (consumeWord("true")) return JsonValue(true);
    if (consumeWord("false")) return JsonValue(false);
    if (consumeWord("null")) return JsonValue();
    if (c == '-' || (c >= '0' && c <= '9')) return JsonValue(parseNumber());
    fail(std::string("unexpected character '") + c + "'");
  }

  JsonValue parseObject(int depth) {
    ++pos_;  // '{'
    JsonValue object = JsonValue::object();
    if (consume('}')) return object;
    do {
      skipSpace();
      if (pos_ >= text_.size() || text_[pos_] != '"') fail("expected a key string");
      const size_t key_pos = pos_;
      std::string key = parseString();
      if (object.find(key)) {
        pos_ = key_pos;
        fail("duplicate key \"" + key + "\"");
      }
      expect(':', "':' after the key");
      object.set(key, parseValue(depth + 1));
    } while (consume(','));
    expect('}', "',' or '}' in the object");
    return object;
  }

  JsonValue parseArray(int depth) {
    ++pos_;  // '['
    JsonValue array = JsonValue::array();
    if (consume(']')) return array;
    do {
      array.push(parseValue(depth + 1));
    } while (consume(','));
    expect(']', "',' or ']' in the array");
    return array;
  }

  double parseNumber() {
    // The JSON grammar: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
    const size_t start = pos_;
    auto digits = [&] {
      const size_t from = pos_;
      while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') ++pos_;
      return pos_ - from;
    };
    if (text_[pos_] == '-') ++pos_;
    if (pos_ < text_.size() && text_[pos_] == '0') {
      ++pos_;
    } else if (digits() == 0) {
      fail("malformed number");
    }
    if (pos_ < text_.size() && text_[pos_] == '.') {
      ++pos_;
      if (digits() == 0) fail("malformed number: digits must follow '.'");
    }
    if (pos_ < text_.size() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      ++pos_;
      if (pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-')) ++pos_;
      if (digits() == 0) fail("malformed number: digits must follow the exponent");
    }
    // std::from_chars is independent of the C locale (strtod would read "1.5" as 1 under a
    // locale whose decimal separator is a comma).
    double value = 0;
    const std::from_chars_result result = std::from_chars(text_.data() + start, text_.data() + pos_, value);
    if (result.ec != std::errc() || result.ptr != text_.data() + pos_) {
      const std::string token = text_.substr(start, pos_ - start);
      pos_ = start;
      fail("number " + token + " is out of the range of a double");
    }
    return value;
  }

  unsigned parseHex4() {
    if (pos_ + 4 > text_.size()) fail("truncated \\u escape");
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = text_[pos_++];
      code <<= 4;
      if (h >= '0' && h <= '9') code |= unsigned(h - '0');
      else if (h >= 'a' && h <= 'f') code |= unsigned(h - 'a' + 10);
      else if (h >= 'A' && h <= 'F') code |= unsigned(h - 'A' + 10);
      else fail("malformed \\u escape");
    }
    return code;
  }

  static void appendUtf8(unsigned code, std::string* out) {
    if (code < 0x80) {
      out->push_back(char(code));
    } else if (code < 0x800) {
      out->push_back(char(0xC0 | (code >> 6)));
      out->push_back(char(0x80 | (code & 0x3F)));
    } else if (code < 0x10000) {
      out->push_back(char(0xE0 | (code >> 12)));
      out->push_back(char(0x80 | ((code >> 6) & 0x3F)));
      out->push_back(char(0x80 | (code & 0x3F)));
    } else {
      out->push_back(char(0xF0 | (code >> 18)));
      out->push_back(char(0x80 | ((code >> 12) & 0x3F)));
      out->push_back(char(0x80 | ((code >> 6) & 0x3F)));
      out->push_back(char(0x80 | (code & 0x3F)));
    }
  }

  std::string parseString() {
    ++pos_;  // opening quote
    std::string out;
    while (true) {
      if (pos_ >= text_.size()) fail("unterminated string");
      const char c = text_[pos_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) {
        --pos_;
        fail("control character in a string (escape it)");
      }
      if (c != '\\') {
        out.push_back(c);
        continue;
      }
      if (pos_ >= text_.size()) fail("unterminated escape");
      const char e = text_[pos_++];
      switch (e) {
        case '"': out.push_back('"'); break;
        case '\\': out.push_back('\\'); break;
        case '/': out.push_back('/'); break;
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': {
          unsigned code = parseHex4();
          if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair
            if (!consumeWord("\\u")) fail("unpaired UTF-16 surrogate");
            const unsigned low = parseHex4();
            if (low < 0xDC00 || low >= 0xE000) fail("unpaired UTF-16 surrogate");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            fail("unpaired UTF-16 surrogate");
          }
          appendUtf8(code, &out);
          break;
        }
        default:
          --pos_;
          fail(std::string("unknown escape '\\") + e + "'");
      }
    }
  }

  const std::string& text_;
  const std::string& name_;
  size_t pos_ = 0;
};

}  // namespace

JsonValue parseJson(const std::string& text, const std::string& display_name) {
  return Parser(text, display_name).parseDocument();
}

JsonValue readJsonFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  JAWSIM_THROW_UNLESS(in.good(), path.string(), "cannot open the file",
                      "check the path (a run folder holds summary.json once `jawsim run` has written it)");
  std::ostringstream text;
  text << in.rdbuf();
  return parseJson(text.str(), path.string());
}

const JsonValue* findJsonPath(const JsonValue& root, const std::string& dotted_path) {
  const JsonValue* node = &root;
  size_t start = 0;
  while (node && start <= dotted_path.size()) {
    const size_t dot = dotted_path.find('.', start);
    const std::string key = dotted_path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    node = node->find(key);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return node;
}

}  // namespace jawsim::plugin::output
