#pragma once
// Private helpers shared by the mesh readers: whole-file reading, line iteration with line
// numbers (CRLF tolerated), tokenising and number parsing that reports "file:line" on error.

#include <string>
#include <string_view>
#include <vector>

namespace jawsim::fem::io_detail {

/// The whole file as bytes. Throws InputError(path, "cannot open ...") when it cannot be read.
std::string readWholeFile(const std::string& path);

/// Iterates over the lines of a text held in memory. A trailing '\r' (CRLF files) is stripped.
class LineCursor {
 public:
  LineCursor(const std::string& path, std::string_view text) : path_(path), text_(text) {}

  /// Sets `line` to the next line and returns true; false at the end of the text.
  bool next(std::string_view& line);
  /// 1-based number of the line last returned by next() (0 before the first).
  int lineNumber() const { return line_number_; }
  /// "path:line" of the line last returned, for error messages.
  std::string where() const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string_view text_;
  std::size_t position_ = 0;
  int line_number_ = 0;
};

/// `line` without anything from the first `comment_char` on.
std::string_view stripComment(std::string_view line, char comment_char);
/// `text` without leading and trailing white space.
std::string_view trim(std::string_view text);
/// The white-space separated tokens of `line`.
std::vector<std::string_view> splitWhitespace(std::string_view line);
/// The fields of `line` separated by `separator`, each trimmed (Abaqus data lines).
std::vector<std::string_view> splitFields(std::string_view line, char separator);
/// ASCII lower case.
std::string toLower(std::string_view text);

/// Parses a whole token as a finite real number; otherwise throws InputError(where, "<what>
/// '<token>' is not a finite number").
double parseReal(std::string_view token, const std::string& where, std::string_view what);
/// Parses a whole token as an integer; otherwise throws InputError(where, ...).
long long parseInteger(std::string_view token, const std::string& where, std::string_view what);

}  // namespace jawsim::fem::io_detail
