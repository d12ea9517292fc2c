#pragma once
/// @file
/// Reading OpenSim Storage (.sto) tables back, for round-trip tests and for inputs such as
/// excitation tables.

#include <filesystem>
#include <iosfwd>
#include <string>

#include "jawsim/plugin/output/sto_writer.h"

namespace jawsim::plugin::output {

/// Reads a Storage file (version 1 header, tab- or space-separated columns, a "time" first
/// column). Throws InputError naming the file and line for a malformed table.
StoTable readStoFile(const std::filesystem::path& path);
/// Reads from a stream; `display_name` names it in messages.
StoTable readSto(std::istream& in, const std::string& display_name);

}  // namespace jawsim::plugin::output
