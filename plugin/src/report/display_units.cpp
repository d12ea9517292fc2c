#include "jawsim/plugin/report/display_units.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace jawsim::plugin::report {

namespace {

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

DisplayUnit getDisplayUnit(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  if (endsWith(lower, "_m_per_s")) return {1e3, "mm/s"};
  if (endsWith(lower, "_m2")) return {1e6, "mm^2"};
  if (endsWith(lower, "_m")) return {1e3, "mm"};
  if (endsWith(lower, "_pa")) return {1e-3, "kPa"};
  if (endsWith(lower, "_n")) return {1, "N"};
  if (endsWith(lower, "_s")) return {1, "s"};
  // A dotted path whose last part names no unit (max_tmj_reaction_n.left): the part before.
  const std::size_t dot = name.find_last_of('.');
  if (dot != std::string::npos) return getDisplayUnit(name.substr(0, dot));
  return {1, ""};
}

std::string formatValue(double value) {
  if (!std::isfinite(value)) return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

}  // namespace jawsim::plugin::report
