#pragma once
/// @file
/// ExcitationSchedule: the muscle excitations u(t) of a scenario, resolved against a model's
/// muscles and groups. Immutable after construction and cheap to evaluate (one binary search
/// per curve, no allocation once the output vector is sized), since it runs at every force
/// evaluation.
///
/// Combination rule (as ArtiSynth's MuscleExciter, whose contributions sum): a muscle's
/// excitation is the SUM of the values of every curve whose target contains it (the muscle
/// itself, or any group it belongs to), then clamped to [0, 1]. A muscle that no curve targets
/// has excitation 0. Example: "openers" at 0.6 and "rad" (right anterior digastric, an opener)
/// at 0.7 give rad 1.0 (1.3 clamped) and the other openers 0.6.

#include <functional>
#include <string>
#include <vector>

#include "jawsim/plugin/scenario/knot_curve.h"
#include "jawsim/plugin/scenario/scenario.h"

namespace jawsim::plugin::scenario {

/// Maps an excitation target (a muscle or muscle-group name) to the indices of the muscles it
/// drives, in [0, number of muscles). Throws (any std::exception) for an unknown name.
using TargetResolver = std::function<std::vector<int>(const std::string& target)>;

class ExcitationSchedule {
 public:
  /// Resolves every curve's target with `resolve`. Throws InputError naming the curve's source
  /// (file and line, or .sto column) when the resolver throws for a target; throws
  /// std::logic_error (JAWSIM_ASSERT) when the resolver returns an index outside
  /// [0, num_muscles). Duplicate indices in one target count once.
  ExcitationSchedule(const std::vector<ExcitationSpec>& excitations, int num_muscles,
                     const TargetResolver& resolve);

  /// The number of model muscles the schedule was made for.
  int getNumMuscles() const { return num_muscles_; }

  /// The excitations at `time_s` [s], one per muscle, each in [0, 1] (summed, then clamped; see
  /// the file comment). `u` is resized to getNumMuscles() (no allocation when it already has
  /// that size).
  void calcExcitations(double time_s, std::vector<double>* u) const;

  /// All knot times [s] of all curves, sorted and without duplicates: the times where an
  /// excitation's slope may jump, where an integrator should end a step. Clamping the sum may
  /// add kinks at other times; those are not listed.
  const std::vector<double>& getBreakTimes() const { return break_times_s_; }

 private:
  struct DrivenCurve {
    KnotCurve curve;
    std::vector<int> muscles;  ///< sorted, unique
  };
  int num_muscles_ = 0;
  std::vector<DrivenCurve> curves_;
  std::vector<double> break_times_s_;
};

}  // namespace jawsim::plugin::scenario
