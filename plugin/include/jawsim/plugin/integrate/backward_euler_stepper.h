#pragma once
/// @file
/// BackwardEulerStepper: fixed-step implicit (backward) Euler for a Simbody system, the
/// integrator of the paper (Sagl et al. 2019 use ArtiSynth's backward Euler at 1 ms) and the
/// rigid part of the coupled stepper of DESIGN.md. One step from t_n to t_{n+1} = t_n + h solves
///
///   u_{n+1} = u_n + h·u̇(q_{n+1}, u_{n+1}, z_{n+1}, t_{n+1})      q_{n+1} = q_n + h·N(q_n)·u_{n+1}
///   z_{n+1} = z_n + h·ż(q_{n+1}, u_{n+1}, z_{n+1}, t_{n+1})      (quaternions normalised after)
///
/// by Newton's method. Simbody supplies u̇ and ż through realize(Acceleration). The Jacobian of
/// the u-residual over u is formed by finite differences over the few rigid mobilities
/// (6 for the jaw) and kept across steps while Newton converges fast (modified Newton); it is
/// formed afresh whenever an update fails to lower the residual (a contact made since), and
/// with a fresh Jacobian such an update is halved until it does (a backtracking search). The
/// z-residual uses the diagonal of ∂ż/∂z, found with one perturbation of all z at once, which is
/// exact for independent first-order states such as muscle activations (whose ż_i depends on
/// z_i and t only) and convergent for the others (ż depending on q and u is iterated).
/// A step whose Newton iteration fails or meets a non-finite value is retried at h/2, down to
/// `min_step_s`; past that it throws std::runtime_error naming the time.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Simbody.h>

namespace jawsim::plugin::integrate {

struct BackwardEulerSettings {
  double step_s = 1e-3;              ///< h, the fixed step
  double min_step_s = 1e-7;          ///< the smallest step a cut may reach
  double velocity_tolerance = 1e-9;  ///< Newton stops when ‖Δu‖∞ ≤ this + rel·‖u‖∞ (m/s, rad/s)
  double relative_tolerance = 1e-7;  ///< rel
  int max_iterations = 12;           ///< Newton iterations per step before the step is cut
};

struct BackwardEulerStats {
  long long steps = 0;               ///< completed steps (cut steps count each piece)
  long long newton_iterations = 0;   ///< over all steps, failed ones included
  long long jacobian_updates = 0;    ///< finite-difference Jacobians formed
  long long step_cuts = 0;           ///< steps that failed and were halved
  long long realizations = 0;        ///< realize(Acceleration) calls
};

class BackwardEulerStepper {
 public:
  /// A stepper for `system` (which must outlive it) with `settings` (steps and the iteration
  /// limit must be positive: asserted); call initialize before stepTo.
  BackwardEulerStepper(const SimTK::MultibodySystem& system, const BackwardEulerSettings& settings);

  /// Starts from `state` (copied).
  void initialize(const SimTK::State& state);
  /// Advances to `time_s` in steps of at most h (the last one may be shorter).
  void stepTo(double time_s);
  /// The current state, realized to Acceleration.
  const SimTK::State& getState() const { return state_; }
  /// Counters since the last initialize (steps, Newton iterations, Jacobians, cuts, realizations).
  const BackwardEulerStats& getStats() const { return stats_; }

 private:
  /// One step of size h from state_; false (state_ unchanged) when Newton fails.
  bool tryStep(double h);
  bool tryNewton(double h);
  /// Evaluates at (u, z): the residuals r_u = u − u_n − h·u̇ and r_z likewise; returns ‖r_u‖∞,
  /// or +∞ when anything is non-finite.
  double calcResidual(const SimTK::Vector& u, const SimTK::Vector& z, double h,
                      Eigen::VectorXd* r_u, Eigen::VectorXd* r_z);
  /// Makes the (realized) trial the state at t_n + h.
  bool acceptTrial(int iterations);
  /// A step of h, cut into halves (recursively) while a part fails.
  void advance(double h);
  /// Sets t_n + h, q = q_n + h N(q_n) u (quaternions normalised), u and z into trial_.
  void setTrial(const SimTK::Vector& u, const SimTK::Vector& z, double h);
  /// setTrial, then realizes trial_ to Acceleration.
  void evaluate(const SimTK::Vector& u, const SimTK::Vector& z, double h);
  /// Forms ∂r_u/∂u and the diagonal of ∂r_z/∂z at (u, z) by forward differences from the
  /// residuals r_u, r_z already evaluated there.
  void updateJacobian(const SimTK::Vector& u, const SimTK::Vector& z, double h,
                      const Eigen::VectorXd& r_u, const Eigen::VectorXd& r_z);

  const SimTK::MultibodySystem& system_;
  BackwardEulerSettings settings_;
  SimTK::State state_;          ///< at t_n
  SimTK::State trial_;          ///< the Newton iterate at t_{n+1}
  SimTK::Vector qdot_per_u_;    ///< scratch
  Eigen::PartialPivLU<Eigen::MatrixXd> jacobian_lu_;  ///< of ∂r_u/∂u, [nu × nu]
  Eigen::VectorXd z_diagonal_;  ///< 1 − h ∂ż_i/∂z_i, [nz]
  double jacobian_h_ = 0;       ///< the step the Jacobian was formed for
  bool jacobian_valid_ = false;
  bool trial_is_iterate_ = false; ///< trial_ is realized at the current Newton iterate
  BackwardEulerStats stats_;
};

}  // namespace jawsim::plugin::integrate
