#pragma once
/// @file
/// A tiny JSON value and writer for result summaries (summary.json), with no external
/// library. Objects keep their keys in insertion order, so files diff cleanly; numbers are
/// written in shortest round-trip form and non-finite numbers as null (JSON has no NaN).

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

namespace jawsim::plugin::output {

class JsonValue {
 public:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };

  JsonValue() = default;                       ///< null
  JsonValue(bool value);                       // NOLINT: implicit, for brace initialisation
  JsonValue(double value);                     // NOLINT
  JsonValue(int value);                        // NOLINT
  JsonValue(long value);                       // NOLINT
  JsonValue(long long value);                  // NOLINT
  JsonValue(unsigned long value);              // NOLINT
  JsonValue(unsigned long long value);         // NOLINT
  JsonValue(const char* value);                // NOLINT
  JsonValue(std::string value);                // NOLINT

  static JsonValue array(std::vector<JsonValue> items = {});
  static JsonValue object();

  Kind kind() const { return kind_; }
  bool isNull() const { return kind_ == Kind::kNull; }

  /// Sets `key` in an object (replacing an existing value, keeping its position) and
  /// returns *this for chaining. Throws std::logic_error when this is not an object.
  JsonValue& set(const std::string& key, JsonValue value);
  /// Appends to an array. Throws std::logic_error when this is not an array.
  JsonValue& push(JsonValue value);

  /// Looks up a key in an object (nullptr when absent or not an object).
  const JsonValue* find(const std::string& key) const;
  double asNumber() const { return number_; }
  bool asBool() const { return bool_; }
  const std::string& asString() const { return string_; }
  const std::vector<JsonValue>& items() const { return items_; }
  const std::vector<std::pair<std::string, JsonValue>>& members() const { return members_; }

  /// The JSON text, pretty-printed with `indent` spaces per level (0: one line).
  std::string dump(int indent = 2) const;

 private:
  void dumpTo(std::string* out, int indent, int depth) const;

  Kind kind_ = Kind::kNull;
  bool bool_ = false;
  double number_ = 0;
  std::string string_;
  std::vector<JsonValue> items_;
  std::vector<std::pair<std::string, JsonValue>> members_;
};

/// Escapes a string for JSON (quotes, backslash, control characters), without the quotes.
std::string escapeJsonString(const std::string& text);

/// Writes `value.dump()` and a newline to `path` atomically.
void writeJsonFile(const std::filesystem::path& path, const JsonValue& value);

}  // namespace jawsim::plugin::output
