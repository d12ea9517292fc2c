#pragma once
/// @file
/// The FEM-disk block of the coupled backward-Euler step (DESIGN.md, "The coupled implicit step").
///
/// Per disk d with lumped mass M, internal force f_int(x), Rayleigh damping αM + βK, weight f_g
/// and the contact and ligament forces f_ext(x, v, q, u) (disk::DiskForces), the step's unknown
/// is v = v_{n+1}, with x = x_n + h v and the residual (force form, N·s)
///
///   r_v = M (v − v_n) − h [f_int(x) + f_g + f_ext − (αM + βK) v].
///
/// Its Newton matrix blocks, for the bordered solve with the rigid mobilities u:
///   A = ∂r_v/∂v = (1 + hα) M + (h² + hβ) K − h² ∂f_ext/∂x − h ∂f_ext/∂v    (sparse, SPD;
///                                   plus the predicted contacts, see kAnticipatedContactFraction)
///   B = ∂r_v/∂u = −h ∂f_ext/∂u     by forward differences of f_ext through Simbody's realize
///                                   (the same perturbed realizations that form ∂r_u/∂u, whose
///                                   disk forces expand the iterate's analytically:
///                                   DiskForces::setLinearized)
///   E = ∂r_u/∂v = −h M_r⁻¹ J_bᵀ (∂W_b/∂v + h ∂W_b/∂x)   (analytic: W_b the disk's spatial
///                                   force on rigid body b, J_b its frame Jacobian, M_r the
///                                   rigid mass matrix)
/// where r_u = u − u_n − h u̇ is the rigid residual of BackwardEulerStepper. βK is the damping
/// βK_β (fem::StiffnessDamping: the corotated stiffness at the step's predictor, or the material
/// tangent held from the last matrix).
///
/// The lagged tangent. With a corotated K_β and β ≥ kTangentLagDampingSteps·h, A's elastic term
/// h²K is at most 1/kTangentLagDampingSteps of its damping term hβK_β (the lineage's β = 10 s at
/// h = 1 ms: 10⁻⁴), so a matrix whose factorisation is kept takes h²K from the last tangent
/// assembled instead of assembling one (at most kMaxTangentLagMatrices matrices old): A then
/// differs from the exact Jacobian by h²ΔK, a relative 10⁻⁴·‖ΔK‖/‖K‖, below GMRES's tolerance
/// for a K that changes by under 1 % between factorisations. The residual stays exact, so a full
/// Newton converges to the same step; a linearised step's update moves by that fraction of itself,
/// O(h/β), which keeps the method first order. A matrix that endMatrix factorises has its own
/// tangent; one factorised only in solve (GMRES failed, or a second solve) keeps its lagged one.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Simbody.h>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/coupling/bordered_gmres.h"
#include "jawsim/fem_disk/coupling/bordered_solver.h"
#include "jawsim/plugin/disk/disk_forces.h"

namespace jawsim::plugin::integrate::internal {

/// The disks' part of BackwardEulerStepper's coupled Newton step (see the file comment).

/// Wall times of the disk block's stages [s], accumulated.
struct DiskBlockTimes {
  double assembly_s = 0;       ///< material force and tangent (calcFemState)
  double contact_s = 0;        ///< contacts and ligaments (DiskForces evaluations)
  double factorization_s = 0;  ///< CHOLMOD factorisations and the border (A⁻¹B, S)
  double solve_s = 0;          ///< bordered solves, direct or by GMRES
  /// Counted at each evaluateContacts (the stepper calls it once per fresh trial state):
  long long contact_pairs_computed = 0;  ///< disk–layer contacts computed
  long long contact_pairs_kept = 0;      ///< ... kept from the previous evaluation (inputs unchanged)
  long long contact_pairs_linearized = 0;  ///< ... expanded from it (DiskForces::setLinearized)
};

class DiskBlock {
 public:
  /// With `anticipate_contacts`, nodes closer to a layer than this fraction of its thickness, not
  /// yet touching it, get the law's first-contact stiffness K/h·A·nnᵀ in A (a predicted active
  /// set; the residual stays exact, so only the convergence path changes). The stepper asks for
  /// it in a step's first matrix only, formed at the explicit predictor, which has not seen the
  /// contacts the step will make; a refresh later in the step is the exact tangent, since the
  /// predicted stiffness of a node that stays clear slows its convergence.
  static constexpr double kAnticipatedContactFraction = 0.25;

  /// Without `reuse_factorization` every matrix is factorised and solved directly; without
  /// `lag_tangent` every matrix assembles its material tangent (see the file comment).
  DiskBlock(const SimTK::MultibodySystem& system, const disk::DiskForces& disks, bool reuse_factorization = true,
            bool lag_tangent = true);

  int numDisks() const { return static_cast<int>(fem_data_.size()); }
  const disk::DiskForces& getDiskForces() const { return disks_; }
  /// At the start of a step h from `state_n`: the corotated damping stiffness K_β of the disks
  /// that use one, at the predictor x_n + h v_n and held for the step, so that the damping force
  /// −βK_β v is linear in v and A holds its exact Jacobian hβK_β. (Held from x_n it would read the
  /// turn hω of a spinning disk's velocity within the step as a contraction rate, and damp the
  /// spin: fem_disk's BackwardEuler tests.) Returns false (getInvertedElement names it) for an
  /// inverted tet.
  bool beginStep(const SimTK::State& state_n, double h);
  /// The disks' velocities in `state` (the predictor of a step).
  std::vector<Eigen::VectorXd> getVelocities(const SimTK::State& state) const;
  /// Writes x = x_n + h v and v into `trial` (x_n from `state_n`).
  void setTrial(const SimTK::State& state_n, const std::vector<Eigen::VectorXd>& v, double h,
                SimTK::State* trial) const;
  /// Evaluates the contacts of `trial` (realized to Velocity); returns the wall time it took [s].
  double evaluateContacts(const SimTK::State& trial);
  /// r_v per disk at the realized `trial`; returns Σ_d r_vᵀ M⁻¹ r_v [kg·m²/s²], the squared
  /// kinetic-energy norm of the residual (comparable to the rigid r_uᵀ M_r r_u), or +∞ for a
  /// non-finite value or an inverted element (then getInvertedElement names it). With
  /// `with_tangent` the material tangent is assembled with the force, for a beginMatrix at the
  /// same iterate to use.
  double calcResidual(const SimTK::State& state_n, const SimTK::State& trial, const std::vector<Eigen::VectorXd>& v,
                      double h, std::vector<Eigen::VectorXd>* r_v, bool with_tangent = false);

  /// At the realized Newton iterate `trial`: forms A and E and keeps the node forces that the
  /// border columns are differenced against.
  void beginMatrix(const SimTK::State& trial, double h, bool anticipate_contacts);
  /// Column j of B from `perturbed` (the iterate with u_j + du, realized to Velocity).
  void setBorderColumn(const SimTK::State& perturbed, int j, double du, double h);
  /// Zeroes B and E (the rigid unknowns held fixed).
  void clearBorder();
  /// Completes the matrix with the rigid block C = ∂r_u/∂u. The factorisation of an earlier
  /// matrix with the same h is kept as the preconditioner of solve's GMRES unless the last solve
  /// needed more than kRefactorAfterIterations; otherwise every A is factorised and the Schur
  /// complement formed. False when an A is not positive definite or S is singular.
  bool endMatrix(const Eigen::MatrixXd& C);
  /// The Newton update: solves [A B; E C] (dv, du) = −(r_v, r_u), directly with a factorisation
  /// of this matrix, or by GMRES preconditioned with an earlier one (to kGmresTolerance; one that
  /// does not converge in kGmresMaxIterations is redone directly after a factorisation). GMRES
  /// serves a matrix's first solve only: one that is solved again (a full Newton keeping its
  /// matrix) is factorised. False when a factorisation fails (as endMatrix).
  bool solve(const std::vector<Eigen::VectorXd>& r_v, const Eigen::VectorXd& r_u, std::vector<Eigen::VectorXd>* dv,
             Eigen::VectorXd* du);

  /// GMRES's tolerance on the preconditioned residual, relative (fem::BorderedGmresOptions): the
  /// update is then the direct solve's to about this fraction.
  static constexpr double kGmresTolerance = 1e-6;
  static constexpr int kGmresMaxIterations = 12;
  /// The preconditioner's triangular solves read float copies of the factors (half the bytes;
  /// the same GMRES iteration counts on the anatomical opening, docs/coupling.md).
  static constexpr bool kSinglePrecisionPreconditioner = true;
  /// A solve that took more GMRES iterations than this has the next matrix factorised: the
  /// factorisation and its border cost about as much as 12–14 iterations, and this threshold gave
  /// the lowest total (measured on the anatomical disks, docs/coupling.md).
  static constexpr int kRefactorAfterIterations = 8;
  /// The lagged tangent (file comment): allowed for a disk whose β is at least this many steps h.
  static constexpr double kTangentLagDampingSteps = 100;
  /// ... and for at most this many matrices after the last tangent assembled.
  static constexpr int kMaxTangentLagMatrices = 16;

  /// The disk and element of the last residual's first inverted element, or −1.
  int getInvertedDisk() const { return inverted_disk_; }
  int getInvertedElement() const { return inverted_element_; }
  /// "disk 'name' (mesh): tet e inverted (J <= 0)" for the last inversion.
  std::string describeInversion() const;
  /// Penetrating contact nodes at the last evaluated trial, over all contacts.
  int getContactCount() const { return contact_count_; }
  long long getFactorizations() const { return factorizations_; }
  /// Matrices of a disk that took the lagged tangent instead of assembling one, over all disks.
  long long getLaggedTangents() const { return lagged_tangents_; }
  /// Solves done by GMRES, and their iterations, in all.
  long long getGmresSolves() const { return gmres_solves_; }
  long long getGmresIterations() const { return gmres_iterations_; }
  const DiskBlockTimes& getTimes() const { return times_; }
  /// The blocks of the last matrix (for diagnostics and tests): A (upper triangle), B, E.
  const fem::SparseMatrix& getMatrixA(int disk) const { return matrix_[disk]; }
  const Eigen::MatrixXd& getBorderB(int disk) const { return border_B_[disk]; }
  const Eigen::MatrixXd& getBorderE(int disk) const { return border_E_[disk]; }

 private:
  void addContactBlocks(int disk, const SimTK::State& trial, const disk::DiskEvaluation& evaluation, double h,
                        bool anticipate);
  void addLigamentBlocks(int disk, const disk::DiskEvaluation& evaluation, double h);
  /// G = M_r⁻¹ J_bᵀ (nu × 6): the rigid accelerations per unit spatial force (moment; force) on
  /// model body `body` at its origin; empty for Ground.
  Eigen::MatrixXd calcBodyMobility(const SimTK::State& trial, int body) const;
  /// The material force, and the tangent `with_tangent`, of disk `disk` at x into fem_data_
  /// (nothing to do for a tangent that is there already at the same x).
  void assemble(int disk, const Eigen::VectorXd& x, bool with_tangent);
  /// Factorises the current matrix into solver_ (its border included); false as endMatrix.
  bool factorizeMatrix();
  /// Whether the next matrix at step h keeps the factorisation (endMatrix's test).
  bool keepsFactorization(double h) const;
  /// Whether disk `disk`'s next matrix at step h takes the lagged tangent (the file comment).
  bool lagsTangent(int disk, double h) const;

  const SimTK::MultibodySystem& system_;
  const disk::DiskForces& disks_;
  const bool reuse_factorization_;
  const bool lag_tangent_;
  std::vector<fem::FemData> fem_data_;          ///< [disks] scratch of calcFemState
  std::vector<Eigen::VectorXd> tangent_x_;      ///< [disks] x of the tangent in fem_data_ (empty: none)
  /// [disks] matrices that have taken fem_data_'s tangent since it was assembled whole;
  /// kMaxTangentLagMatrices: none to take (none yet, or the last one met an inverted element).
  std::vector<int> tangent_lag_;
  /// [disks] K_β of the damping βK_β v: the tangent held from the last matrix, or the corotated
  /// stiffness at the step's predictor (fem::StiffnessDamping).
  std::vector<fem::SparseMatrix> damping_stiffness_;
  std::vector<fem::SparseMatrix> matrix_;       ///< [disks] A
  std::vector<std::vector<int>> diagonal_;      ///< [disks][3N] value positions of A's diagonal
  /// [ligaments][(3k)² upper entries] value positions in A of each ligament's node-node block (k
  /// attachment nodes; row-major over (a, i, b, j), entries with row ≤ col only), found once.
  std::vector<std::vector<int>> ligament_entries_;
  std::vector<Eigen::MatrixXd> border_B_;       ///< [disks] 3N × nu
  std::vector<Eigen::MatrixXd> border_E_;       ///< [disks] nu × 3N
  std::vector<Eigen::VectorXd> base_force_;     ///< [disks] f_ext at the iterate
  Eigen::MatrixXd rigid_block_;                 ///< C of the current matrix
  double matrix_h_ = 0;                         ///< h of the current matrix
  /// The factorisation in solver_: whether there is one, of which h, whether it is the current
  /// matrix's (else the preconditioner), and whether the next matrix must be factorised.
  bool factor_usable_ = false, factor_current_ = false, refactor_requested_ = false;
  bool matrix_solved_ = false;  ///< whether solve has used the current matrix
  double factor_h_ = 0;
  fem::BorderedSolver solver_;
  int inverted_disk_ = -1, inverted_element_ = -1;
  int contact_count_ = 0;
  long long factorizations_ = 0, gmres_solves_ = 0, gmres_iterations_ = 0, lagged_tangents_ = 0;
  DiskBlockTimes times_;
};

}  // namespace jawsim::plugin::integrate::internal
