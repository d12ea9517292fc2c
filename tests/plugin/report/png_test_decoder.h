#pragma once
// An independent PNG reader for the report tests: checks the signature, every chunk's CRC-32,
// IHDR (8-bit RGB, no interlace) and IEND, inflates the concatenated IDAT data with zlib and
// undoes the scanline filters (all five PNG filter types, so the test does not assume the
// writer's choice). Failures are gtest failures with the reason, and an empty image.

#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

namespace jaw_test {

struct DecodedPng {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 bytes per pixel, rows from the top
  bool ok = false;
  std::uint32_t pixel(int x, int y) const {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
    return (std::uint32_t{rgb[i]} << 16) | (std::uint32_t{rgb[i + 1]} << 8) | rgb[i + 2];
  }
};

inline std::uint32_t readBigEndian32(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  return (std::uint32_t{bytes[at]} << 24) | (std::uint32_t{bytes[at + 1]} << 16) | (std::uint32_t{bytes[at + 2]} << 8) |
         bytes[at + 3];
}

inline DecodedPng decodePng(const std::vector<std::uint8_t>& bytes) {
  DecodedPng image;
  const std::vector<std::uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 8 || !std::equal(signature.begin(), signature.end(), bytes.begin())) {
    ADD_FAILURE() << "no PNG signature";
    return image;
  }
  std::size_t at = 8;
  std::vector<std::uint8_t> idat;
  bool seen_header = false, seen_end = false;
  while (at + 12 <= bytes.size()) {
    const std::uint32_t length = readBigEndian32(bytes, at);
    if (at + 12 + length > bytes.size()) {
      ADD_FAILURE() << "chunk at " << at << " runs past the end";
      return image;
    }
    const std::string type(bytes.begin() + static_cast<std::ptrdiff_t>(at + 4), bytes.begin() + static_cast<std::ptrdiff_t>(at + 8));
    const std::uint32_t crc = readBigEndian32(bytes, at + 8 + length);
    const uLong expected = crc32(0L, bytes.data() + at + 4, static_cast<uInt>(4 + length));
    if (crc != expected) {
      ADD_FAILURE() << "chunk " << type << ": CRC " << crc << " != " << expected;
      return image;
    }
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      if (length != 13) {
        ADD_FAILURE() << "IHDR length " << length;
        return image;
      }
      image.width = static_cast<int>(readBigEndian32(bytes, data));
      image.height = static_cast<int>(readBigEndian32(bytes, data + 4));
      if (bytes[data + 8] != 8 || bytes[data + 9] != 2 || bytes[data + 10] != 0 || bytes[data + 11] != 0 ||
          bytes[data + 12] != 0) {
        ADD_FAILURE() << "IHDR is not 8-bit RGB, deflate, filter 0, no interlace";
        return image;
      }
      seen_header = true;
    } else if (type == "IDAT") {
      idat.insert(idat.end(), bytes.begin() + static_cast<std::ptrdiff_t>(data),
                  bytes.begin() + static_cast<std::ptrdiff_t>(data + length));
    } else if (type == "IEND") {
      seen_end = true;
      if (at + 12 != bytes.size()) ADD_FAILURE() << "bytes after IEND";
      break;
    }
    at += 12 + length;
  }
  if (!seen_header || !seen_end || idat.empty()) {
    ADD_FAILURE() << "missing IHDR, IDAT or IEND";
    return image;
  }
  const std::size_t stride = 3 * static_cast<std::size_t>(image.width);
  std::vector<std::uint8_t> raw((stride + 1) * static_cast<std::size_t>(image.height));
  uLongf raw_size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &raw_size, idat.data(), static_cast<uLong>(idat.size())) != Z_OK || raw_size != raw.size()) {
    ADD_FAILURE() << "IDAT does not inflate to " << raw.size() << " bytes";
    return image;
  }
  image.rgb.resize(stride * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t filter = raw[static_cast<std::size_t>(y) * (stride + 1)];
    const std::uint8_t* in = &raw[static_cast<std::size_t>(y) * (stride + 1) + 1];
    std::uint8_t* out = &image.rgb[static_cast<std::size_t>(y) * stride];
    const std::uint8_t* up = y > 0 ? out - stride : nullptr;
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= 3 ? out[i - 3] : 0, b = up ? up[i] : 0, c = (up && i >= 3) ? up[i - 3] : 0;
      int predictor = 0;
      switch (filter) {
        case 0: predictor = 0; break;
        case 1: predictor = a; break;
        case 2: predictor = b; break;
        case 3: predictor = (a + b) / 2; break;
        case 4: {
          const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
          predictor = (pa <= pb && pa <= pc) ? a : pb <= pc ? b : c;
          break;
        }
        default:
          ADD_FAILURE() << "row " << y << ": filter type " << int{filter};
          return image;
      }
      out[i] = static_cast<std::uint8_t>(in[i] + predictor);
    }
  }
  image.ok = true;
  return image;
}

inline DecodedPng readPng(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    ADD_FAILURE() << "cannot open " << path;
    return {};
  }
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodePng(bytes);
}

/// How many distinct colours an image holds.
inline std::size_t countColours(const DecodedPng& image) {
  std::set<std::uint32_t> colours;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) colours.insert(image.pixel(x, y));
  }
  return colours.size();
}

/// The fraction of pixels that differ from the top-left pixel (the background).
inline double calcNonBackgroundFraction(const DecodedPng& image) {
  if (image.width == 0) return 0;
  const std::uint32_t background = image.pixel(0, 0);
  long count = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) count += image.pixel(x, y) != background;
  }
  return static_cast<double>(count) / (static_cast<double>(image.width) * image.height);
}

}  // namespace jaw_test
