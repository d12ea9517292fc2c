#pragma once
/// @file
/// Percentiles of samples, for the report's robust figures (a disk's 90th-percentile element
/// stress, the colour range of a field map).

#include <vector>

namespace jawsim::plugin::report {

/// The q-quantile (q ∈ [0, 1]) of `values` by linear interpolation between order statistics
/// (Hyndman and Fan 1996, definition 7; numpy's default): with the sorted values v_0..v_{n−1},
/// h = q (n − 1), Q = v_⌊h⌋ + (h − ⌊h⌋)(v_⌊h⌋+1 − v_⌊h⌋). NaNs are ignored; NaN when no value is
/// left. Throws std::invalid_argument for q outside [0, 1].
double calcPercentile(std::vector<double> values, double q);

}  // namespace jawsim::plugin::report
