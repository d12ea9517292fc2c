#pragma once
/// @file
/// Where the muscle excitations u(t) come from: the scenario's schedule in a run, constants in
/// tests. MuscleActivations asks its source once per Time-stage realization.

#include <vector>

namespace jawsim::plugin::muscle {

/// The neural excitations of a model's muscles as a function of time. Implementations must be
/// pure functions of time (no hidden state), because Simbody's integrators evaluate them at
/// trial times out of order and repeat steps.
class ExcitationSource {
 public:
  /// Virtual: sources are shared through base pointers (JawSystem, MuscleActivations).
  virtual ~ExcitationSource();

  /// Writes u_i(t) [-] for every model muscle i into `excitations`, resized to the number of
  /// muscles, at simulation time `time_s` [s]. Values outside [0, 1] are allowed (the
  /// activation dynamics clamp them); they must be finite.
  virtual void calcExcitations(double time_s, std::vector<double>* excitations) const = 0;
};

/// Excitations that stay at given constants for all time.
class ConstantExcitation final : public ExcitationSource {
 public:
  /// `excitations`: u_i [-] for each model muscle i.
  explicit ConstantExcitation(std::vector<double> excitations);

  /// The constants given at construction, whatever `time_s`.
  void calcExcitations(double time_s, std::vector<double>* excitations) const override;

 private:
  std::vector<double> excitations_;
};

}  // namespace jawsim::plugin::muscle
