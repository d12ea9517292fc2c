// The PNG writer: what it writes decodes (independently, with zlib) to the same pixels, with a
// valid signature, IHDR, CRCs and IEND; bad sizes are refused.
#include "jawsim/plugin/report/png_writer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <stdexcept>

#include "plugin/report/png_test_decoder.h"

namespace jawsim::plugin::report {
namespace {

std::vector<std::uint8_t> makePattern(int width, int height, unsigned seed) {
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  std::mt19937 random(seed);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x));
      rgb[i] = static_cast<std::uint8_t>(x * 37);
      rgb[i + 1] = static_cast<std::uint8_t>(y * 53);
      rgb[i + 2] = static_cast<std::uint8_t>(random());
    }
  }
  return rgb;
}

TEST(PngWriter, WhatItWritesDecodesToTheSamePixels) {
  for (const auto& [width, height] : {std::pair{1, 1}, std::pair{7, 5}, std::pair{300, 2}, std::pair{640, 480}}) {
    const std::vector<std::uint8_t> rgb = makePattern(width, height, static_cast<unsigned>(width * 1000 + height));
    const jaw_test::DecodedPng decoded = jaw_test::decodePng(encodePng(width, height, rgb));
    ASSERT_TRUE(decoded.ok) << width << " x " << height;
    EXPECT_EQ(decoded.width, width);
    EXPECT_EQ(decoded.height, height);
    EXPECT_EQ(decoded.rgb, rgb) << width << " x " << height;
  }
}

TEST(PngWriter, TheFileStartsWithTheSignatureAndIhdrAndIsWrittenAtomically) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("jawsim_png_test_" + std::to_string(::getpid()) + ".png");
  const std::vector<std::uint8_t> rgb = makePattern(9, 4, 3);
  writePngFile(path, 9, 4, rgb);
  const jaw_test::DecodedPng decoded = jaw_test::readPng(path);
  EXPECT_TRUE(decoded.ok);
  EXPECT_EQ(decoded.rgb, rgb);
  const std::vector<std::uint8_t> bytes = encodePng(9, 4, rgb);
  // Signature, then the IHDR chunk: length 13, "IHDR", width 9, height 4, 8-bit RGB.
  const std::vector<std::uint8_t> head = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0, 13, 'I', 'H', 'D',
                                          'R',  0,   0,   0,   9,    0,    0,    0,    4, 8, 2};
  ASSERT_GE(bytes.size(), head.size());
  EXPECT_TRUE(std::equal(head.begin(), head.end(), bytes.begin()));
  std::filesystem::remove(path);
  for (const auto& entry : std::filesystem::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(path.filename().string() + ".tmp"), std::string::npos)
        << "a temporary file was left: " << entry.path();
  }
}

TEST(PngWriter, BadSizesAreRefused) {
  EXPECT_THROW(encodePng(0, 3, {}), std::invalid_argument);
  EXPECT_THROW(encodePng(2, 2, std::vector<std::uint8_t>(11)), std::invalid_argument);
}

}  // namespace
}  // namespace jawsim::plugin::report
