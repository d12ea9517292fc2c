#pragma once
/// @file
/// Reads jawsim's FE problem XML format (docs/fem-problem-format.md) into a FemProblem.
/// Strict: an unknown element or attribute, a malformed or non-finite number, a missing
/// required item or a reference to an undefined node set or load curve is an InputError that
/// names the file, the line and the fix. Lengths are converted to m once, here, using the
/// <mesh length_unit>; relative mesh paths are resolved against the problem file's folder.

#include <filesystem>
#include <string>

#include "jawsim/plugin/fem_problem/fem_problem.h"

namespace jawsim::plugin::fem_problem {

/// Reads and validates the problem file at `path`.
FemProblem readFemProblemXml(const std::filesystem::path& path);

/// Reads and validates problem XML from `text`. `display_name` names it in messages and
/// `base_dir` resolves relative mesh paths.
FemProblem parseFemProblemXml(const std::string& text, const std::string& display_name,
                              const std::filesystem::path& base_dir);

}  // namespace jawsim::plugin::fem_problem
