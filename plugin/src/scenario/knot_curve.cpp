#include "jawsim/plugin/scenario/knot_curve.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jawsim::plugin::scenario {

double calcSmoothStepWeight(double s) {
  const double clamped = std::clamp(s, 0.0, 1.0);
  return clamped * clamped * (3.0 - 2.0 * clamped);
}

KnotCurve::KnotCurve(const ExcitationSpec& spec)
    : interpolation_(spec.interpolation), hold_from_s_(spec.hold_from_s) {
  if (spec.knots.empty()) {
    throw std::invalid_argument("KnotCurve '" + spec.target + "': no knots");
  }
  times_s_.reserve(spec.knots.size());
  values_.reserve(spec.knots.size());
  for (const Knot& knot : spec.knots) {
    if (!std::isfinite(knot.time_s) || !std::isfinite(knot.value) ||
        (!times_s_.empty() && !(knot.time_s > times_s_.back()))) {
      throw std::invalid_argument("KnotCurve '" + spec.target +
                                  "': knot times must be finite and strictly increasing");
    }
    times_s_.push_back(knot.time_s);
    values_.push_back(knot.value);
  }
  if (std::isnan(hold_from_s_)) {
    throw std::invalid_argument("KnotCurve '" + spec.target + "': hold_from_s is NaN");
  }
}

double KnotCurve::calcValue(double time_s) const {
  const double t = std::min(time_s, hold_from_s_);
  // The first knot time strictly greater than t; the segment is [next − 1, next].
  const auto next = std::upper_bound(times_s_.begin(), times_s_.end(), t);
  if (next == times_s_.begin()) return values_.front();
  if (next == times_s_.end()) return values_.back();
  const std::size_t i1 = static_cast<std::size_t>(next - times_s_.begin());
  const std::size_t i0 = i1 - 1;
  const double s = (t - times_s_[i0]) / (times_s_[i1] - times_s_[i0]);
  const double w = interpolation_ == Interpolation::kLinear ? s : calcSmoothStepWeight(s);
  return values_[i0] + (values_[i1] - values_[i0]) * w;
}

std::vector<double> KnotCurve::getBreakTimes() const {
  std::vector<double> breaks;
  for (double t : times_s_) {
    if (t <= hold_from_s_) breaks.push_back(t);
  }
  // Freezing inside the knots is itself a kink (unless it falls on a knot).
  if (hold_from_s_ > times_s_.front() && hold_from_s_ < times_s_.back() &&
      breaks.back() != hold_from_s_) {
    breaks.push_back(hold_from_s_);
  }
  return breaks;
}

}  // namespace jawsim::plugin::scenario
