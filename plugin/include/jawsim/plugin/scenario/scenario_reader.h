#pragma once
/// @file
/// Reading scenario files (docs/scenario-format.md): a strict, allow-listed XML format in the
/// spirit of OpenSim setup files, with units in the attribute names (duration_s, step_s,
/// time_s, sampling_hz, angle_deg). Relative file paths (model, controls, probe files) are
/// relative to the scenario file's folder. Every error is an InputError naming
/// "file:line <element>", the problem and the fix.

#include <filesystem>
#include <string>

#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::scenario {

/// Reads and validates the scenario file `path`; reads the controls (.sto) and probe files it
/// names. The model file is only resolved to an absolute path (the model loader reads it).
Scenario readScenario(const std::filesystem::path& path);

/// Parses scenario XML `text`. `display_name` stands for the file in messages and becomes
/// Scenario::source_file; relative paths are resolved against `base_dir`.
Scenario parseScenario(const std::string& text, const std::string& display_name,
                       const std::filesystem::path& base_dir);

}  // namespace jawsim::plugin::scenario
