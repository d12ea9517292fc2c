#pragma once
/// @file
/// Reading JSON text back into a JsonValue, for the tools that read results (`jawsim sweep`
/// collects each run's summary.json, `jawsim report` reads them). Strict RFC 8259: no comments,
/// no trailing commas, no NaN; numbers become doubles, `null` stays null (jawsim writes non-finite
/// numbers as null).

#include <filesystem>
#include <string>

#include "jawsim/plugin/output/json_writer.h"

namespace jawsim::plugin::output {

/// Parses `text` (a whole JSON document). Throws fem::InputError "<display_name>:<line>:<column>:
/// <problem>" for malformed text, and for a duplicate key in one object.
JsonValue parseJson(const std::string& text, const std::string& display_name);

/// Reads and parses a JSON file. Throws fem::InputError naming the file for an unreadable file
/// or malformed text.
JsonValue readJsonFile(const std::filesystem::path& path);

/// Follows a dotted path of object keys ("disks.left.peak_von_mises_pa") from `root`; nullptr
/// when a key is missing or a step is not an object.
const JsonValue* findJsonPath(const JsonValue& root, const std::string& dotted_path);

}  // namespace jawsim::plugin::output
