#include "text_input.h"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem::io_detail {

std::string readWholeFile(const std::string& path) {
  errno = 0;
  std::ifstream in(path, std::ios::in | std::ios::binary);
  if (!in) {
    const int open_errno = errno;
    throw InputError(path,
                     std::string("cannot open the file") +
                         (open_errno != 0 ? std::string(": ") + std::strerror(open_errno) : ""),
                     "check the path (relative paths are relative to the working directory) and "
                     "the file's permissions");
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw InputError(path, "reading the file failed", "check the file and the disk");
  return std::move(contents).str();
}

bool LineCursor::next(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', position_);
  const std::size_t stop = end == std::string_view::npos ? text_.size() : end;
  line = text_.substr(position_, stop - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  position_ = stop + 1;
  ++line_number_;
  return true;
}

std::string LineCursor::where() const { return path_ + ":" + std::to_string(line_number_); }

std::string_view stripComment(std::string_view line, char comment_char) {
  const std::size_t hash = line.find(comment_char);
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
}  // namespace

std::string_view trim(std::string_view text) {
  std::size_t begin = 0;
  std::size_t end = text.size();
  while (begin < end && isSpace(text[begin])) ++begin;
  while (end > begin && isSpace(text[end - 1])) --end;
  return text.substr(begin, end - begin);
}

std::vector<std::string_view> splitWhitespace(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !isSpace(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

std::vector<std::string_view> splitFields(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(separator, start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

std::string toLower(std::string_view text) {
  std::string lower(text);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

double parseReal(std::string_view token, const std::string& where, std::string_view what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty() ||
      !std::isfinite(value)) {
    throw InputError(where,
                     std::string(what) + " '" + std::string(token) + "' is not a finite number",
                     "correct or re-export the file");
  }
  return value;
}

long long parseInteger(std::string_view token, const std::string& where, std::string_view what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    throw InputError(where, std::string(what) + " '" + std::string(token) + "' is not an integer",
                     "correct or re-export the file");
  }
  return value;
}

}  // namespace jawsim::fem::io_detail
