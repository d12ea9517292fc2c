#pragma once
/// @file
/// How the report shows an SI quantity named by jawsim's conventions (the unit is the name's
/// suffix: "_m", "_pa", "_n", ...): the display unit and its factor (m → mm, Pa → kPa).

#include <string>

namespace jawsim::plugin::report {

struct DisplayUnit {
  double per_si = 1;  ///< display value = SI value × per_si
  std::string unit;   ///< "mm", "kPa", "N", "s", "" (none)
};

/// The display unit of a quantity named `name` (a summary key or dotted path, a .sto label),
/// by its suffix, case-insensitive: _m → mm (×1e3), _m2 → mm² (×1e6, shown "mm^2"), _pa → kPa
/// (×1e-3), _n → N, _s → s, _m_per_s → mm/s (×1e3); a dotted path whose last part has none
/// takes its parent's ("max_tmj_reaction_n.left" → N); anything else as it is, without a unit.
DisplayUnit getDisplayUnit(const std::string& name);

/// `value` to 4 significant digits ("36.67", "0.0123", "1.25e+05"); "n/a" for NaN or ±∞.
std::string formatValue(double value);

}  // namespace jawsim::plugin::report
