#pragma once
/// @file
/// Reading sweep files (docs/sweep-format.md): a strict, allow-listed XML format like the
/// scenario's (xml/strict_xml.h). Relative paths (the scenario, the model) are relative to the
/// sweep file's folder. The base scenario is read and checked too, and the variants are
/// expanded, so that a sweep that reads without error can be run. Every error is an
/// InputError naming "file:line <element>", the problem and the fix.

#include <filesystem>
#include <string>

#include "jawsim/plugin/sweep/sweep.h"

namespace jawsim::plugin::sweep {

/// Reads and checks the sweep file `path` and the base scenario it names.
/// @throws fem::InputError for anything wrong in either file (the sweep's <scenario> element
///         is named for an error in the scenario), a missing scenario or model file, duplicate
///         variant names, or a reference that names no variant.
Sweep readSweep(const std::filesystem::path& path);

/// Parses sweep XML `text`; `display_name` names the file in messages, and relative paths are
/// resolved against `base_dir`.
Sweep parseSweep(const std::string& text, const std::string& display_name, const std::filesystem::path& base_dir);

}  // namespace jawsim::plugin::sweep
