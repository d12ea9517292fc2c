#pragma once
/// @file
/// The muscle activations a_i as continuous state variables (Simbody Z variables) with the
/// first-order dynamics of activation_dynamics.h, driven by an ExcitationSource.
///
/// One MuscleActivations element serves all muscles of a model: it applies no force; it
/// allocates one Z per muscle in realizeTopology (Subsystem::allocateZ of the
/// GeneralForceSubsystem it joins), evaluates the excitations at the state's time when the
/// system realizes Stage::Time (cached there), and writes ȧ_i = calcActivationRate(u_i, a_i,
/// τ_act,i, τ_deact,i) into ZDot at Stage::Acceleration. PointToPointMuscle reads a_i from it.
///
/// Freezing (setFrozen) holds every activation at its present value (ZDot = 0): static tests
/// and settling runs use it. It is an Instance-stage discrete variable of the State, so one
/// State says completely whether it is frozen.

#include <memory>
#include <vector>

#include <Simbody.h>

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/muscle/excitation_source.h"

namespace jawsim::plugin::muscle {

namespace internal {
class MuscleActivationsImpl;
}

/// A Simbody force element (zero force) that owns the muscle activation states.
/// Like every Simbody handle it has reference semantics: copies refer to the same element.
class MuscleActivations : public SimTK::Force::Custom {
 public:
  /// Adds the element to `forces`, which must already belong to a MultibodySystem.
  /// @param muscles              the model's muscles (τ_act, τ_deact each; names for messages)
  /// @param excitations          u(t) for every muscle, shared with the caller; not null
  /// @param initial_activations  the activations in the default State, one per muscle in
  ///                             [0, 1]; empty means all 0
  /// @throws jawsim::fem::InputError for a time constant ≤ 0, an initial activation outside
  ///         [0, 1] or a count that does not match the muscles.
  MuscleActivations(SimTK::GeneralForceSubsystem& forces, const std::vector<model::Muscle>& muscles,
                    std::shared_ptr<const ExcitationSource> excitations,
                    const std::vector<double>& initial_activations = {});

  /// An empty handle.
  MuscleActivations() = default;

  /// The number of muscles (and Z variables) this element owns.
  int getNumMuscles() const;

  /// a_i [-] of muscle `muscle` in `state` (available from Stage::Model).
  double getActivation(const SimTK::State& state, int muscle) const;

  /// Sets a_i [-]; invalidates Stage::Velocity and later, as any change of Z does.
  void setActivation(SimTK::State& state, int muscle, double activation) const;

  /// u_i [-] at the state's time, clamped to [0, 1]: the value the dynamics use.
  /// Requires the state realized to Stage::Time.
  double getExcitation(const SimTK::State& state, int muscle) const;

  /// ȧ_i [1/s] as written to ZDot; requires the state realized to Stage::Acceleration.
  double getActivationRate(const SimTK::State& state, int muscle) const;

  /// Holds all activations constant (ZDot = 0) while `frozen`; invalidates Stage::Instance.
  void setFrozen(SimTK::State& state, bool frozen) const;
  /// Whether setFrozen(state, true) is in effect (false by default).
  bool isFrozen(const SimTK::State& state) const;

  /// The index of a_i in the system's Z vector (State::getZ()); requires Stage::Model.
  int getSystemZIndex(const SimTK::State& state, int muscle) const;

 private:
  const internal::MuscleActivationsImpl& getActivationsImpl() const;
};

}  // namespace jawsim::plugin::muscle
