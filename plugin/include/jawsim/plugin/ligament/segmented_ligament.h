#pragma once
/// @file
/// SegmentedLigament: a model::Ligament without a wrap cylinder as a Simbody force element: a
/// frictionless cord from points[0] through the via points (eyelets fixed on their bodies) to
/// points.back(), pulled by the LigamentLaw tension F(l, l̇). Its length is the sum of the
/// straight segments, l = Σ|p_{i+1} − p_i|, its lengthening speed l̇ = Σ e_i·(v_{i+1} − v_i)
/// with e_i the segments' unit vectors, and the uniform tension pulls each segment's two ends
/// together (a via point receives the sum of its two segments' pulls).
///
/// Why not Simbody's CablePath, which computes the same for via points: its path data are
/// refreshed through the integrator's per-step event handling, so a stepper of jawsim's own
/// (backward Euler, the coupled disk stepper) would see stale forces; this element is a pure
/// function of the state. Ligaments over a wrap cylinder use CableLigament (cable_ligament.h).

#include <string>
#include <vector>

#include <Simbody.h>

#include "jawsim/plugin/ligament/ligament_law.h"
#include "jawsim/plugin/model/jaw_model.h"

namespace jawsim::plugin::ligament {

namespace internal {
class SegmentedLigamentImpl;
}

/// A ligament along straight segments (see the file comment). A handle: copies refer to the
/// same force element, which the GeneralForceSubsystem owns.
class SegmentedLigament : public SimTK::Force::Custom {
 public:
  /// Adds model.ligaments[ligament_index] to `forces`.
  /// @param mobilized_bodies the Simbody body of each model body (same indices as
  ///        model.bodies; the root's is Ground).
  /// @throws InputError if the law's parameters are out of range, the ligament has fewer than
  ///         2 points or a wrap cylinder, or a body index is out of range.
  SegmentedLigament(SimTK::GeneralForceSubsystem& forces, const model::JawModel& model,
                    int ligament_index, const std::vector<SimTK::MobilizedBody>& mobilized_bodies);
  SegmentedLigament() = default;

  /// The model ligament's name.
  const std::string& getName() const;
  /// The tension law (stiffness, rest length, damping, toe strain).
  const LigamentLaw& getLaw() const;
  /// Path length l [m]; state realized to Position.
  double getLength(const SimTK::State& state) const;
  /// l̇ [m/s], positive while lengthening; state realized to Velocity.
  double getLengtheningSpeed(const SimTK::State& state) const;
  /// F(l, l̇) ≥ 0 [N]; state realized to Velocity.
  double getTension(const SimTK::State& state) const;

 private:
  const internal::SegmentedLigamentImpl& getImpl() const;
};

}  // namespace jawsim::plugin::ligament
