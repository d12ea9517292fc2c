#pragma once
/// @file
/// The scenario file of one sweep variant: the base scenario's own XML (its comments too) with
/// the model made absolute, every other file path made absolute (so the file can live in the
/// variant's output folder), the sweep's duration, and the variant's overrides after the
/// scenario's own (so they win). The text depends only on its inputs, so a resumed sweep can
/// compare it with the file a previous run wrote.

#include <filesystem>
#include <optional>
#include <string>

#include "jawsim/plugin/sweep/variant_expansion.h"

namespace jawsim::plugin::sweep {

/// The scenario XML of `variant`.
/// @param base_scenario_file the base scenario (absolute), read again as XML.
/// @param model_file the model the variant runs on (absolute), written into <model file>.
/// @param duration_s replaces <time duration_s> when given [s].
/// @param note a line put in a comment at the top (which sweep and variant wrote the file).
/// @throws fem::InputError when the base scenario cannot be read or parsed.
std::string makeVariantScenarioXml(const std::filesystem::path& base_scenario_file,
                                   const std::filesystem::path& model_file, std::optional<double> duration_s,
                                   const Variant& variant, const std::string& note);

}  // namespace jawsim::plugin::sweep
