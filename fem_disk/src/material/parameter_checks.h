#pragma once
/// @file
/// Private helpers for the material constructors' input checks: every message names the
/// parameter, shows the offending value with enough digits to recognise it (std::to_string
/// would print 1e-9 as "0.000000"), and says what to give instead.

#include <cmath>
#include <sstream>
#include <string>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem::internal {

/// The value as "%.10g" would print it ("nan", "inf", "-5", "9e+05").
inline std::string formatParameterValue(double value) {
  std::ostringstream os;
  os.precision(10);
  os << value;
  return os.str();
}

/// Throws InputError unless `value` is finite and > 0.
/// @param where  e.g. "NeoHookeanMaterial: Young's modulus E"
/// @param symbol e.g. "E"; @param unit e.g. " Pa" (or "" for dimensionless)
inline void requirePositiveFinite(double value, const std::string& where, const std::string& symbol,
                                  const std::string& unit, const std::string& fix) {
  JAWSIM_THROW_UNLESS(std::isfinite(value) && value > 0, where,
                      symbol + " = " + formatParameterValue(value) + unit +
                          " is not a positive finite number",
                      fix);
}

/// Throws InputError unless `value` is finite and ≥ 0.
inline void requireNonNegativeFinite(double value, const std::string& where,
                                     const std::string& symbol, const std::string& unit,
                                     const std::string& fix) {
  JAWSIM_THROW_UNLESS(std::isfinite(value) && value >= 0, where,
                      symbol + " = " + formatParameterValue(value) + unit +
                          " is not a finite number ≥ 0",
                      fix);
}

/// Throws InputError unless −1 < ν < 0.5 (the range where μ > 0 and κ > 0 for E > 0).
inline void requirePoissonRatio(double poisson_ratio, const std::string& where) {
  JAWSIM_THROW_UNLESS(std::isfinite(poisson_ratio) && poisson_ratio > -1 && poisson_ratio < 0.5,
                      where,
                      "ν = " + formatParameterValue(poisson_ratio) +
                          " is outside the open interval (−1, 0.5)",
                      "give −1 < ν < 0.5; for a nearly incompressible solid use e.g. ν = 0.49 "
                      "(ν = 0.5 makes the bulk modulus infinite)");
}

}  // namespace jawsim::fem::internal
