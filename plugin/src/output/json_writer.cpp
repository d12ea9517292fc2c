#include "jawsim/plugin/output/json_writer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "jawsim/fem_disk/io/atomic_file.h"
#include "jawsim/plugin/output/sto_writer.h"

namespace jawsim::plugin::output {

JsonValue::JsonValue(bool value) : kind_(Kind::kBool), bool_(value) {}
JsonValue::JsonValue(double value) : kind_(Kind::kNumber), number_(value) {}
JsonValue::JsonValue(int value) : JsonValue(static_cast<double>(value)) {}
JsonValue::JsonValue(long value) : JsonValue(static_cast<double>(value)) {}
JsonValue::JsonValue(long long value) : JsonValue(static_cast<double>(value)) {}
JsonValue::JsonValue(unsigned long value) : JsonValue(static_cast<double>(value)) {}
JsonValue::JsonValue(unsigned long long value) : JsonValue(static_cast<double>(value)) {}
JsonValue::JsonValue(const char* value) : kind_(Kind::kString), string_(value) {}
JsonValue::JsonValue(std::string value) : kind_(Kind::kString), string_(std::move(value)) {}

JsonValue JsonValue::array(std::vector<JsonValue> items) {
  JsonValue value;
  value.kind_ = Kind::kArray;
  value.items_ = std::move(items);
  return value;
}

JsonValue JsonValue::object() {
  JsonValue value;
  value.kind_ = Kind::kObject;
  return value;
}

JsonValue& JsonValue::set(const std::string& key, JsonValue value) {
  if (kind_ != Kind::kObject) throw std::logic_error("JsonValue::set on a non-object");
  for (auto& member : members_) {
    if (member.first == key) {
      member.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

JsonValue& JsonValue::push(JsonValue value) {
  if (kind_ != Kind::kArray) throw std::logic_error("JsonValue::push on a non-array");
  items_.push_back(std::move(value));
  return *this;
}

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& member : members_) {
    if (member.first == key) return &member.second;
  }
  return nullptr;
}

std::string escapeJsonString(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '"': escaped += "\\\""; break;
      case '\\': escaped += "\\\\"; break;
      case '\n': escaped += "\\n"; break;
      case '\r': escaped += "\\r"; break;
      case '\t': escaped += "\\t"; break;
      case '\b': escaped += "\\b"; break;
      case '\f': escaped += "\\f"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
          escaped += buffer;
        } else {
          escaped += c;  // UTF-8 passes through unchanged
        }
    }
  }
  return escaped;
}

void JsonValue::dumpTo(std::string* out, int indent, int depth) const {
  auto newline = [&](int level) {
    if (indent <= 0) return;
    *out += '\n';
    out->append(static_cast<std::size_t>(indent * level), ' ');
  };
  switch (kind_) {
    case Kind::kNull: *out += "null"; break;
    case Kind::kBool: *out += bool_ ? "true" : "false"; break;
    case Kind::kNumber: *out += std::isfinite(number_) ? formatDouble(number_) : "null"; break;
    case Kind::kString: *out += '"' + escapeJsonString(string_) + '"'; break;
    case Kind::kArray:
      if (items_.empty()) {
        *out += "[]";
        break;
      }
      *out += '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i > 0) *out += ',';
        newline(depth + 1);
        items_[i].dumpTo(out, indent, depth + 1);
      }
      newline(depth);
      *out += ']';
      break;
    case Kind::kObject:
      if (members_.empty()) {
        *out += "{}";
        break;
      }
      *out += '{';
      for (std::size_t i = 0; i < members_.size(); ++i) {
        if (i > 0) *out += ',';
        newline(depth + 1);
        *out += '"' + escapeJsonString(members_[i].first) + (indent > 0 ? "\": " : "\":");
        members_[i].second.dumpTo(out, indent, depth + 1);
      }
      newline(depth);
      *out += '}';
      break;
  }
}

std::string JsonValue::dump(int indent) const {
  std::string out;
  dumpTo(&out, indent, 0);
  return out;
}

void writeJsonFile(const std::filesystem::path& path, const JsonValue& value) {
  fem::AtomicFileWriter writer(path.string());
  writer.stream() << value.dump() << '\n';
  writer.commit();
}

}  // namespace jawsim::plugin::output
