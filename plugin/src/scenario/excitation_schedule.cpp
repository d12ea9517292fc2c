#include "jawsim/plugin/scenario/excitation_schedule.h"

#include <algorithm>
#include <exception>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::plugin::scenario {

ExcitationSchedule::ExcitationSchedule(const std::vector<ExcitationSpec>& excitations,
                                       int num_muscles, const TargetResolver& resolve)
    : num_muscles_(num_muscles) {
  JAWSIM_ASSERT(num_muscles >= 0);
  curves_.reserve(excitations.size());
  for (const ExcitationSpec& spec : excitations) {
    std::vector<int> muscles;
    try {
      muscles = resolve(spec.target);
    } catch (const std::exception& error) {
      throw fem::InputError(spec.source.empty() ? "excitation" : spec.source,
                            "the excitation target '" + spec.target +
                                "' is not a muscle or muscle group of the model (" +
                                error.what() + ")",
                            "use the name of a <muscle> or <muscle_group> of the model file");
    }
    for (int muscle : muscles) JAWSIM_ASSERT(muscle >= 0 && muscle < num_muscles);
    // A group listing a muscle twice must not double its share.
    std::sort(muscles.begin(), muscles.end());
    muscles.erase(std::unique(muscles.begin(), muscles.end()), muscles.end());
    curves_.push_back(DrivenCurve{KnotCurve(spec), std::move(muscles)});
    const std::vector<double> breaks = curves_.back().curve.getBreakTimes();
    break_times_s_.insert(break_times_s_.end(), breaks.begin(), breaks.end());
  }
  std::sort(break_times_s_.begin(), break_times_s_.end());
  break_times_s_.erase(std::unique(break_times_s_.begin(), break_times_s_.end()),
                       break_times_s_.end());
}

void ExcitationSchedule::calcExcitations(double time_s, std::vector<double>* u) const {
  JAWSIM_ASSERT(u != nullptr);
  u->assign(static_cast<std::size_t>(num_muscles_), 0.0);
  for (const DrivenCurve& driven : curves_) {
    const double value = driven.curve.calcValue(time_s);
    for (int muscle : driven.muscles) (*u)[static_cast<std::size_t>(muscle)] += value;
  }
  for (double& excitation : *u) excitation = std::clamp(excitation, 0.0, 1.0);
}

}  // namespace jawsim::plugin::scenario
