#pragma once
/// @file
/// A Hill-type muscle along the straight line from an origin station on one body to an
/// insertion station on another, as a Simbody force element. Its tension follows the law that
/// model::Muscle::law names (muscle_law.h) with the activation from MuscleActivations; it pulls
/// the two stations towards each other with equal and opposite forces along the line.
///
/// calcPotentialEnergy() is 0: the passive elastic force is conservative, but jawsim does not
/// track its energy (nothing uses an energy balance including muscles, and the active part is
/// not conservative anyway), so Simbody's energy reports exclude muscles.

#include <Simbody.h>

#include "jawsim/plugin/model/jaw_model.h"
#include "jawsim/plugin/muscle/muscle_activations.h"
#include "jawsim/plugin/muscle/tension_derivatives.h"

namespace jawsim::plugin::muscle {

namespace internal {
class PointToPointMuscleImpl;
}

/// One point-to-point muscle. Reference semantics, as every Simbody handle.
class PointToPointMuscle : public SimTK::Force::Custom {
 public:
  /// Adds the muscle to `forces` (which must belong to a MultibodySystem).
  /// @param origin_body     the body of muscle.origin; its Simbody body frame must be the
  ///                        model body's frame B, since muscle.origin.p_B_m is used as given
  /// @param insertion_body  likewise for muscle.insertion
  /// @param muscle          the law and its parameters (copied)
  /// @param activations     the element that owns the activation of this muscle
  /// @param muscle_index    the muscle's index in `activations`
  /// @throws jawsim::fem::InputError if the law's parameters are invalid (validateMuscleLaw)
  ///         or `muscle_index` is outside `activations`.
  PointToPointMuscle(SimTK::GeneralForceSubsystem& forces, const SimTK::MobilizedBody& origin_body,
                     const SimTK::MobilizedBody& insertion_body, const model::Muscle& muscle,
                     const MuscleActivations& activations, int muscle_index);

  /// An empty handle.
  PointToPointMuscle() = default;

  /// The muscle this element models.
  const model::Muscle& getMuscle() const;

  /// Path length l = |p_G_insertion − p_G_origin| [m]; requires Stage::Position.
  double calcLength(const SimTK::State& state) const;

  /// Lengthening speed l̇ [m/s] (positive while the muscle lengthens); requires Stage::Velocity.
  double calcLengtheningSpeed(const SimTK::State& state) const;

  /// Tension F(a, l, l̇) [N] by the muscle's law (positive pulls); requires Stage::Velocity.
  double calcTension(const SimTK::State& state) const;

  /// ∂F/∂l, ∂F/∂l̇, ∂F/∂a at the state; requires Stage::Velocity.
  TensionDerivatives calcTensionDerivatives(const SimTK::State& state) const;

 private:
  const internal::PointToPointMuscleImpl& getMuscleImpl() const;
};

}  // namespace jawsim::plugin::muscle
