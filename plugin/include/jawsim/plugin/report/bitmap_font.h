#pragma once
/// @file
/// A 5×7 pixel bitmap font of the printable ASCII characters with one row of descenders, for
/// the labels of the report's pictures (the classic column-wise 5×7 character-LCD layout, the
/// letters g j p q y and , ; _ moved down into an eighth row).

#include <array>
#include <cstdint>

namespace jawsim::plugin::report {

constexpr int kGlyphWidth = 5;    ///< columns of a glyph [px, before scaling]
constexpr int kGlyphHeight = 8;   ///< rows of a glyph, the descender row included [px]
constexpr int kGlyphAdvance = 6;  ///< horizontal advance per character, one column of spacing [px]

/// The glyph of `c`: five columns from the left; bit r (r = 0 the top row, 6 the baseline row,
/// 7 the descender row) of column k is set where pixel (k, r) is ink. Characters outside the printable range 32..126 give '?'.
const std::array<std::uint8_t, kGlyphWidth>& getGlyph(char c);

}  // namespace jawsim::plugin::report
