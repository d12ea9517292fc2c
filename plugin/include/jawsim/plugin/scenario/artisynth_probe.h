#pragma once
/// @file
/// Reading ArtiSynth NumericInputProbe text files, the lineage's activation files
/// (../shared/anatomy/fem_jaw/input_activation.txt):
///
///   0.0 1.0 1.0            startTime stopTime timeScale
///   CubicStep 7 explicit   interpolation vectorSize explicit|timeStep
///   0.0 0                  knots: "time value" (explicit), or values only, at k·timeStep
///   0.5 1
///
/// A knot at probe time τ acts at simulation time t = startTime + timeScale·τ (ArtiSynth's
/// Probe.getVirtualTime inverted), and the probe drives its exciter only while
/// startTime ≤ t ≤ stopTime. '#' starts a comment. Numbers may be spread over lines as
/// ArtiSynth's tokenizer allows. Interpolations: "Linear" and "CubicStep" (smooth step).
///
/// The vector size is read and ignored, as ArtiSynth does for a scalar excitation property: it
/// uses the size of the driven property (1), so each knot carries one value.

#include <string>
#include <vector>

#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::scenario {

/// The content of a probe file, in the probe's own (virtual) time.
struct ArtisynthProbe {
  double start_time_s = 0;
  double stop_time_s = 0;
  double time_scale = 1;              ///< > 0
  Interpolation interpolation = Interpolation::kLinear;
  int declared_vector_size = 1;       ///< as written; not used (see the file comment)
  std::vector<Knot> knots;            ///< probe time τ, strictly increasing; values in [0, 1]
};

/// Parses probe text; `display_name` names the file in messages ("file:line: problem. Fix: ...").
/// Throws InputError for a malformed header, an unsupported interpolation, non-numbers,
/// times not strictly increasing, values outside [0, 1], stopTime < startTime, timeScale ≤ 0 or
/// no knots.
ArtisynthProbe parseArtisynthProbe(const std::string& text, const std::string& display_name);

/// The excitation of `target` that the probe produces in simulation time: knot times mapped to
/// startTime + timeScale·τ, held from stopTime on (ExcitationSpec::hold_from_s). Before
/// startTime the value is the first knot's (jawsim's constant extension; ArtiSynth leaves the
/// exciter at its previous value, which is the same for the lineage's files: first knot (0, 0)
/// at startTime 0).
ExcitationSpec makeExcitationFromProbe(const ArtisynthProbe& probe, const std::string& target,
                                       const std::string& source);

}  // namespace jawsim::plugin::scenario
