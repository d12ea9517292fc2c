#pragma once
/// @file
/// The perceptually uniform colour map of the report's field pictures: viridis (S. van der Walt
/// and N. Smith, matplotlib 2.0, 2015), dark blue-violet at the low end to yellow at the high
/// end, monotonic in lightness, readable in grey scale and by colour-blind readers.

#include "jawsim/plugin/report/canvas.h"

namespace jawsim::plugin::report {

/// The colour of t ∈ [0, 1] (clamped): linear interpolation in sRGB between viridis sampled at
/// t = k/9, k = 0..9 (matplotlib's viridis(np.linspace(0, 1, 10))): t = 0 is #440154, t = 1
/// #FDE725. A NaN gives mid grey (128, 128, 128), which no viridis colour is.
Rgb mapViridis(double t);

/// A value interval [lo, hi] shown by the colour map (e.g. Pa).
struct ColourRange {
  double lo = 0, hi = 1;
  /// (v − lo) / (hi − lo), clamped to [0, 1] (0 when hi ≤ lo; NaN stays NaN).
  double normalise(double value) const;
};

}  // namespace jawsim::plugin::report
