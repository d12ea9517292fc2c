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
///
/// With FEM disks (disk::DiskForces) the step is the coupled one of DESIGN.md: the disks' node
/// velocities v join u and z as unknowns (x_{n+1} = x_n + h v), and each Newton update solves
/// the bordered system [A B; E C] (Δv, Δu) = −(r_v, r_u) by Schur complement
/// (fem::BorderedSolver): A the sparse disk blocks (CHOLMOD), C = ∂r_u/∂u by finite
/// differences, B by the same differences of the disk forces, E analytic (see disk_block.h).
/// The matrix is kept across iterations and steps like the rigid Jacobian (modified Newton). An
/// inverted element (J ≤ 0) at an iterate counts as a failed update: the update is halved, and
/// the step cut; past the floor the error names the disk, the element and the time.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Simbody.h>

#include "jawsim/plugin/disk/disk_forces.h"

namespace jawsim::plugin::integrate {

namespace internal {
class DiskBlock;
}

/// How many Newton iterations a step takes.
enum class NewtonMode {
  /// Iterate to the tolerances (modified Newton: the matrix is kept while it converges).
  kFull,
  /// The paper's and ArtiSynth's linearised backward Euler: one Newton update per step from
  /// (u_n, z_n, v_n) with a matrix formed afresh at that point; the step is accepted unless it
  /// meets a non-finite value or an inverted element. First order like the full method, and free
  /// of the convergence trouble of Newton on the disks' unilateral contacts. A few Newton
  /// corrections of u follow (the rigid contacts need them, see correctRigid): always in a model
  /// without disks, and with disks where the update missed a rigid contact (a large residual).
  kLinearized,
};

struct BackwardEulerSettings {
  double step_s = 1e-3;              ///< h, the fixed step
  NewtonMode newton = NewtonMode::kFull;
  double min_step_s = 1e-7;          ///< the smallest step a cut may reach
  double velocity_tolerance = 1e-9;  ///< Newton stops when ‖Δu‖∞ ≤ this + rel·‖u‖∞ (m/s, rad/s)
  double relative_tolerance = 1e-7;  ///< rel
  int max_iterations = 20;           ///< Newton iterations per step before the step is cut
  /// Disk nodes: Newton stops when every node's position update h‖Δv‖∞ is below this [m].
  double disk_position_tolerance_m = 1e-9;
  /// ... or when every node's residual force ‖r_v‖∞/h is below this [N] (FEBio's residual
  /// test): a disk between frictionless cartilage is nearly free to slide, and in that soft
  /// direction a force error of 1e-4 N leaves its position uncertain by micrometres that no
  /// tolerance on the update could, or need, resolve. (The joint loads are 1–100 N per node.)
  double disk_force_tolerance_n = 1e-4;
  /// Disks: keep a factorisation of the coupled matrix across steps and solve newer matrices by
  /// GMRES preconditioned with it (integrate/disk_block.h); false factorises every matrix.
  bool reuse_factorization = true;
  /// Disks with a corotated stiffness damping β ≫ h: a matrix whose factorisation is kept takes
  /// its elastic term h²K from the last tangent assembled instead of assembling one (the lagged
  /// tangent of integrate/disk_block.h); false assembles the tangent for every matrix.
  bool lag_disk_tangent = true;
};

struct BackwardEulerStats {
  long long steps = 0;               ///< completed steps (cut steps count each piece)
  long long newton_iterations = 0;   ///< over all steps, failed ones included
  long long jacobian_updates = 0;    ///< finite-difference Jacobians formed
  long long step_cuts = 0;           ///< steps that failed and were halved
  long long realizations = 0;        ///< realize(Acceleration) calls
  // With disks:
  long long factorizations = 0;      ///< CHOLMOD factorisations of the disk blocks
  /// Newton updates solved by GMRES preconditioned with an earlier matrix's factorisation, and
  /// their GMRES iterations in all (integrate/disk_block.h).
  long long gmres_solves = 0;
  long long gmres_iterations = 0;
  long long lagged_tangents = 0;     ///< disk matrices that took the lagged tangent (disk_block.h)
  long long contact_nodes = 0;       ///< penetrating disk nodes, summed over the accepted steps
  int max_contact_nodes = 0;         ///< the most in one accepted step
  /// Over the stepper's realizations of its trial state (each a fresh DiskForces evaluation):
  long long contact_pairs_computed = 0;  ///< disk–layer contacts computed
  long long contact_pairs_kept = 0;      ///< ... kept unchanged from the evaluation before (the
                                         ///< skull's, where only the mandible moved)
  long long contact_pairs_linearized = 0;  ///< ... expanded from it in the bodies' motion (the
                                           ///< Jacobian columns over u, DiskForces::setLinearized)
  double assembly_s = 0;             ///< wall time: disk material force and tangent
  double contact_s = 0;              ///< wall time: contacts and ligaments
  double factorization_s = 0;        ///< wall time: factorisations and Schur complements
  double solve_s = 0;                ///< wall time: bordered solves
  double rigid_s = 0;                ///< wall time: Simbody realizations (rigid forces, u̇, ż)
};

/// One accepted step's record (DESIGN.md: Newton iterations, contact count per step).
struct BackwardEulerStepRecord {
  double time_s = 0;                 ///< t_{n+1}
  double step_s = 0;                 ///< h
  int newton_iterations = 0;
  int contact_nodes = 0;             ///< penetrating disk nodes at t_{n+1}
};

class BackwardEulerStepper {
 public:
  /// A stepper for `system` (which must outlive it) with `settings` (steps and the iteration
  /// limit must be positive: asserted); call initialize before stepTo.
  /// `disks`, when given (it must outlive the stepper too), makes the step the coupled one.
  BackwardEulerStepper(const SimTK::MultibodySystem& system, const BackwardEulerSettings& settings,
                       const disk::DiskForces* disks = nullptr);
  ~BackwardEulerStepper();

  /// Starts from `state` (copied).
  void initialize(const SimTK::State& state);
  /// Advances to `time_s` in steps of at most h (the last one may be shorter).
  void stepTo(double time_s);
  /// While `frozen`, the rigid mobilities and Z states keep their values and only the disks move
  /// (u held, activations held): the disk settle phase, in which the disks relax an initial
  /// overlap with the cartilage between bones that stand still. Takes effect from the next step.
  void setRigidFrozen(bool frozen);
  /// The current state, realized to Acceleration.
  const SimTK::State& getState() const { return state_; }
  const BackwardEulerSettings& getSettings() const { return settings_; }
  /// Counters since the last initialize (steps, Newton iterations, Jacobians, cuts, realizations).
  const BackwardEulerStats& getStats() const { return stats_; }
  /// The accepted steps since the last call, in order (the caller drains them).
  std::vector<BackwardEulerStepRecord> takeStepRecords();

 private:
  /// One step of size h from state_; false (state_ unchanged) when Newton fails.
  bool tryStep(double h);
  bool tryNewton(double h);
  /// The linearised step (NewtonMode::kLinearized).
  bool tryLinearizedStep(double h);
  /// The Newton iterate: rigid mobilities, Z states, disk node velocities, and its residuals.
  struct Iterate {
    SimTK::Vector u, z;
    std::vector<Eigen::VectorXd> v;
    Eigen::VectorXd r_u, r_z;
    std::vector<Eigen::VectorXd> r_v;
    double residual = 0;  ///< max(‖r_u‖∞, max ‖M⁻¹r_v‖∞)
  };
  /// Evaluates `it` (sets trial_ to it, realizes): its residuals r_u = u − u_n − h·u̇, r_z
  /// likewise and r_v (disk_block.h); its residual is +∞ when anything is non-finite or an
  /// element inverted. Without `with_disks` only r_u and r_z are formed (the disk contacts are
  /// still evaluated by the realization; the finite differences over u need no more). With
  /// `with_disk_tangent` the disks' material tangent comes with their force, for the matrix that
  /// the caller forms next at `it`.
  void calcResidual(double h, Iterate* it, bool with_disks = true, bool with_disk_tangent = false);
  /// Makes the (realized) trial the state at t_n + h.
  bool acceptTrial(int iterations);
  /// A step of h, cut into halves (recursively) while a part fails.
  void advance(double h);
  /// Sets t_n + h, q = q_n + h N(q_n) u (quaternions normalised), u and z into trial_.
  void setTrial(const Iterate& it, double h);
  /// setTrial, then realizes trial_ to Acceleration.
  void evaluate(const Iterate& it, double h);
  /// Forms ∂r_u/∂u and the diagonal of ∂r_z/∂z at `it` (evaluated) by forward differences from
  /// its residuals, and with disks the coupled matrix (`at_predictor`: a step's first, see
  /// DiskBlock::kAnticipatedContactFraction). False when the matrix is unusable.
  bool updateJacobian(double h, Iterate* it, bool at_predictor);
  /// ∂r_u/∂u at `it` (evaluated) by forward differences, the disk velocities held; with
  /// `with_border` each perturbed state also gives the disk block its border column ∂r_v/∂u_j.
  /// The disks' forces in the perturbed states are the first-order expansion of their
  /// evaluation at `it` (DiskForces::setLinearized), so the columns hold their analytic contact
  /// and ligament Jacobians.
  Eigen::MatrixXd calcRigidJacobian(double h, const Iterate& it, bool with_border);
  /// After the linearised update: up to kMaxRigidCorrections Newton updates of u (the disks'
  /// velocities held), each kept only if it lowers the residual, ∂r_u/∂u formed afresh once when
  /// one does not. Leaves trial_ realized at `it`; returns the updates kept.
  int correctRigid(double h, Iterate* it);
  /// The Newton update (Δu, Δv) at `it` with the current matrix (Δz is diagonal, the caller's);
  /// false (last_failure_ says why) when the disk block's matrix could not be factorised.
  bool solveUpdate(const Iterate& it, Eigen::VectorXd* du, std::vector<Eigen::VectorXd>* dv);
  /// Makes the last disk inversion, if any, the failure message.
  void noteInversion();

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
  bool rigid_frozen_ = false;     ///< see setRigidFrozen
  std::unique_ptr<internal::DiskBlock> disk_block_;  ///< null without disks
  std::string last_failure_;    ///< why the last step failed (for the error past the floor)
  BackwardEulerStats stats_;
  std::vector<BackwardEulerStepRecord> records_;
};

}  // namespace jawsim::plugin::integrate
