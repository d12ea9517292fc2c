#pragma once
/// @file
/// Reads FEBio `.feb` problems (format 4.0, the subset documented in docs/febio-format.md)
/// into a FemProblem, so that `jawsim fem` runs FEBio input unchanged. Strict, like the jawsim
/// XML reader: every element, attribute or value outside the subset is an InputError that
/// names it, the file and the line, and says what to do. Settings that jawsim maps onto its
/// own numerics (FEBio's BFGS run as full Newton, the automatic time stepper's step growth)
/// are listed in FemProblem::notes, which the runner prints and writes to summary.json.
///
/// FEBio is unit-free: jawsim uses the file's numbers as they stand, as SI values. In any
/// consistent unit system (mm, N, MPa, tonne, s, ...) the results are the numbers FEBio would
/// print in that system; only the unit names in jawsim's own outputs (m, Pa, N) must then be
/// read as the file's units.
///
/// FEBio's ids are 1-based and may come in any order with gaps: node n (0-based, in the order
/// of the <node> elements) has the id of its <node>, element e that of its <elem>; the logfile
/// tables print those ids.

#include <filesystem>
#include <string>

#include "jawsim/plugin/fem_problem/fem_problem.h"

namespace jawsim::plugin::fem_problem {

/// Reads and validates the .feb file at `path`. The problem is named after the file's stem.
FemProblem readFebProblem(const std::filesystem::path& path);

/// Reads and validates .feb text. `display_name` names it in messages; `problem_name` names
/// the problem (and so the default output folder; characters other than letters, digits,
/// '_', '-' and '.' become '_').
FemProblem parseFebProblem(const std::string& text, const std::string& display_name,
                           const std::string& problem_name);

/// True when the file's root element is <febio_spec> (checked without reading the rest of the
/// problem). Throws InputError when the file cannot be read or is not well-formed XML.
bool isFebFile(const std::filesystem::path& path);

}  // namespace jawsim::plugin::fem_problem
