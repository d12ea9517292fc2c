#pragma once
/// @file
/// The jawsim version, from the CMake project version.

namespace jawsim::plugin {

/// The version string, "MAJOR.MINOR.PATCH".
const char* version();

}  // namespace jawsim::plugin
