#pragma once
// Private: base64 decoding for VTK XML inline binary data.

#include <string>
#include <string_view>
#include <vector>

namespace jawsim::fem::io_detail {

/// Decodes base64 text, skipping white space. Padding ('=') may also occur in the middle:
/// VTK may encode the size header and the data as separate base64 blocks, each padded.
/// Throws InputError(where, ...) on a character outside the base64 alphabet or an incomplete
/// final group.
std::vector<unsigned char> decodeBase64(std::string_view text, const std::string& where);

}  // namespace jawsim::fem::io_detail
