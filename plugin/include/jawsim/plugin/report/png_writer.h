#pragma once
/// @file
/// PNG encoding of 8-bit RGB images (the pictures of `jawsim report`), with zlib for the
/// deflate stream. Layout (PNG 1.2, ISO/IEC 15948): the 8-byte signature, IHDR (colour type 2
/// = RGB, bit depth 8, no interlace), one IDAT holding the zlib stream of the scanlines, each
/// prefixed by filter type 0 (None), and IEND; every chunk carries its CRC-32.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace jawsim::plugin::report {

/// The PNG file bytes of a width × height RGB image; `rgb` holds 3·width·height bytes, row by
/// row from the top, R, G, B per pixel. Throws std::invalid_argument for a non-positive size or
/// a buffer of the wrong length, std::runtime_error if zlib fails.
std::vector<std::uint8_t> encodePng(int width, int height, const std::vector<std::uint8_t>& rgb);

/// Writes encodePng(...) to `path` atomically (a temporary file renamed when complete).
/// Throws fem::InputError naming the path when it cannot be written.
void writePngFile(const std::filesystem::path& path, int width, int height,
                  const std::vector<std::uint8_t>& rgb);

}  // namespace jawsim::plugin::report
