#pragma once
/// @file
/// KnotCurve: a scalar function of time through knots, linear or smooth-step between them and
/// constant outside — the evaluation behind every excitation curve. Cheap to evaluate (a binary
/// search over the knot times, no allocation), so it can run at every force evaluation.

#include <vector>

#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::scenario {

/// The smooth step 3s² − 2s³ on s ∈ [0, 1] (ArtiSynth's CubicStep weight): 0 and 1 at the ends
/// with zero slope there. `s` is clamped to [0, 1].
double calcSmoothStepWeight(double s);

class KnotCurve {
 public:
  /// Builds the curve of `spec`. Throws std::invalid_argument when it has no knots or its knot
  /// times are not finite and strictly increasing (the readers check this first with file and
  /// line; this guards programmatic use).
  explicit KnotCurve(const ExcitationSpec& spec);

  /// The value at `time_s` [s]: for t in [t_i, t_i+1], u_i + (u_i+1 − u_i)·w(s) with
  /// s = (t − t_i)/(t_i+1 − t_i) and w(s) = s (linear) or 3s² − 2s³ (smooth step); u_0 before
  /// the first knot, the last value after the last knot. Times after `hold_from_s` evaluate as
  /// `hold_from_s`.
  double calcValue(double time_s) const;

  /// The knot times [s] (and hold_from_s when it lies inside them): where the curve's slope
  /// may jump.
  std::vector<double> getBreakTimes() const;

 private:
  Interpolation interpolation_;
  std::vector<double> times_s_;
  std::vector<double> values_;
  double hold_from_s_;
};

}  // namespace jawsim::plugin::scenario
