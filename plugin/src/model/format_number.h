#pragma once
/// @file
/// Private to the model loader and summary: numbers in messages and tables, as C++ streams
/// print them (`precision` significant digits, shortest form).

#include <sstream>
#include <string>

namespace jawsim::plugin::model::internal {

/// `value` with `precision` significant digits (std::ostream's default format).
inline std::string formatNumber(double value, int precision = 6) {
  std::ostringstream os;
  os.precision(precision);
  os << value;
  return os.str();
}

}  // namespace jawsim::plugin::model::internal
