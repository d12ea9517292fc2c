#pragma once
/// @file
/// Excitations from an OpenSim controls table (.sto): one column per muscle or muscle group,
/// linear interpolation between rows, constant before the first and after the last row.
/// Column labels are taken as target names, after removing OpenSim's decorations: a leading
/// "/forceset/" (OpenSim 4 / Moco control paths) and a trailing ".excitation" (CMC controls).

#include <string>
#include <vector>

#include "jawsim/plugin/output/sto_writer.h"
#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::scenario {

/// The target name a controls column label stands for ("/forceset/rat" → "rat",
/// "rat.excitation" → "rat", "openers" → "openers").
std::string getControlsTargetName(const std::string& column_label);

/// One linear ExcitationSpec per data column of `table`, read from file `display_name`.
/// Throws InputError naming the file for: no data columns, no rows, two columns for the same
/// target, times that are not finite and strictly increasing, and values that are not finite
/// or lie outside [0, 1] (naming the row and column).
std::vector<ExcitationSpec> makeExcitationsFromControls(const output::StoTable& table,
                                                        const std::string& display_name);

}  // namespace jawsim::plugin::scenario
