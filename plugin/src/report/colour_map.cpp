#include "jawsim/plugin/report/colour_map.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace jawsim::plugin::report {

namespace {

constexpr std::array<Rgb, 10> kViridis = {{{0x44, 0x01, 0x54},
                                           {0x48, 0x28, 0x78},
                                           {0x3E, 0x49, 0x89},
                                           {0x31, 0x68, 0x8E},
                                           {0x26, 0x82, 0x8E},
                                           {0x1F, 0x9E, 0x89},
                                           {0x35, 0xB7, 0x79},
                                           {0x6E, 0xCE, 0x58},
                                           {0xB5, 0xDE, 0x2B},
                                           {0xFD, 0xE7, 0x25}}};

}  // namespace

Rgb mapViridis(double t) {
  if (std::isnan(t)) return {128, 128, 128};
  const double s = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const std::size_t k = std::min(static_cast<std::size_t>(s), kViridis.size() - 2);
  const double f = s - static_cast<double>(k);
  const Rgb& a = kViridis[k];
  const Rgb& b = kViridis[k + 1];
  auto mix = [f](std::uint8_t from, std::uint8_t to) {
    return static_cast<std::uint8_t>(std::lround(from + f * (static_cast<double>(to) - from)));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

double ColourRange::normalise(double value) const {
  if (std::isnan(value)) return value;
  if (!(hi > lo)) return 0;
  return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

}  // namespace jawsim::plugin::report
