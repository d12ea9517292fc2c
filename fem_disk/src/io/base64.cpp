#include "base64.h"

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem::io_detail {

namespace {
int sextetOf(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}
}  // namespace

std::vector<unsigned char> decodeBase64(std::string_view text, const std::string& where) {
  std::vector<unsigned char> bytes;
  bytes.reserve(text.size() / 4 * 3);
  char group[4];
  int filled = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
    if (c != '=' && sextetOf(c) < 0) {
      throw InputError(where, std::string("invalid base64 character '") + c + "'",
                       "re-export the file (the binary data are corrupt)");
    }
    group[filled++] = c;
    if (filled < 4) continue;
    filled = 0;
    const int padding = (group[3] == '=') + (group[2] == '=');
    if (group[0] == '=' || group[1] == '=' || (group[2] == '=' && group[3] != '=')) {
      throw InputError(where, "misplaced base64 padding", "re-export the file");
    }
    const unsigned value = (static_cast<unsigned>(sextetOf(group[0])) << 18) |
                           (static_cast<unsigned>(sextetOf(group[1])) << 12) |
                           (padding < 2 ? static_cast<unsigned>(sextetOf(group[2])) << 6 : 0u) |
                           (padding < 1 ? static_cast<unsigned>(sextetOf(group[3])) : 0u);
    bytes.push_back(static_cast<unsigned char>((value >> 16) & 0xff));
    if (padding < 2) bytes.push_back(static_cast<unsigned char>((value >> 8) & 0xff));
    if (padding < 1) bytes.push_back(static_cast<unsigned char>(value & 0xff));
  }
  if (filled != 0) {
    throw InputError(where, "the base64 data end with an incomplete group (truncated?)",
                     "re-export the complete file");
  }
  return bytes;
}

}  // namespace jawsim::fem::io_detail
