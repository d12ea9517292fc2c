#pragma once
/// @file
/// Solves the bordered (arrow) system of the coupled implicit step, with one or more sparse FEM
/// blocks (one per disk) sharing one border:
///
///   [ A_1          B_1 ] [x_1]   [f_1]
///   [      ⋱       ⋮   ] [ ⋮ ] = [ ⋮ ]
///   [          A_k B_k ] [x_k]   [f_k]
///   [ E_1  …   E_k C   ] [ y ]   [ g ]
///
/// Each A_i is a sparse SPD FEM block (n_i × n_i, n_i ~ 10⁴; upper-triangular storage, factorised
/// by CHOLMOD with its symbolic analysis reused); B_i (n_i × m) and E_i (m × n_i) couple it to the
/// m rigid unknowns (m ~ 6–12; E = Bᵀ in the symmetric case, but the rigid-body force derivatives
/// from finite differences are not symmetric, so E is free), and C (m × m) is the dense rigid
/// block, which need not be symmetric or definite. By block elimination (Schur complement):
///
///   Z_i = A_i⁻¹ B_i   (one m-column solve per block),   S = C − Σ E_i Z_i   (m × m, dense LU),
///   x⁰_i = A_i⁻¹ f_i,   y = S⁻¹ (g − Σ E_i x⁰_i),   x_i = x⁰_i − Z_i y.
///
/// The system is nonsingular iff S is (given every A_i SPD). The cost per new matrix is one
/// numeric factorisation per block and an m-column solve each; each right-hand side then costs one
/// solve per block — so a modified Newton that keeps the matrix reuses everything, and a stale
/// factorisation preconditions a Krylov solve with a newer matrix (bordered_gmres.h). The blocks
/// are independent: their factorisations, borders and solves run on up to two threads
/// (calcBlockThreads).

#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include "jawsim/fem_disk/solver/cholmod_solver.h"

namespace jawsim::fem {

class BorderedSolver {
 public:
  /// Relative size below which the Schur complement counts as singular (see setBorder).
  static constexpr double kSingularTolerance = 1e-12;

  /// A solver for `num_blocks` ≥ 1 FEM blocks.
  explicit BorderedSolver(int num_blocks = 1);
  int numBlocks() const { return static_cast<int>(blocks_.size()); }

  /// Symbolic analysis of block `block`'s pattern (upper triangle). Once per pattern.
  void analyzePattern(const SparseMatrix& A_upper, int block = 0);
  /// Numeric factorisation of A_block with the analysed pattern (analysing first if needed).
  /// Returns false if A is not positive definite (the border is then invalid until the next
  /// success).
  bool factorize(const SparseMatrix& A_upper, int block = 0);
  /// Factorises every block, A[i] for block i, on up to two threads (one block each; the blocks
  /// are independent). Returns false if any block is not positive definite.
  bool factorizeBlocks(const std::vector<const SparseMatrix*>& A_upper);
  /// Sets the border for the current factors: B_i (n_i×m), E_i (m×n_i) per block, C (m×m); forms
  /// Z_i = A_i⁻¹B_i (the blocks on up to two threads) and the LU of S = C − Σ E_i Z_i. Requires every block factorised. Throws
  /// std::runtime_error if S is numerically singular — its smallest singular value (estimated as
  /// rcond(S)·‖S‖₁) is at most kSingularTolerance·(‖C‖₁ + ‖Σ E_i Z_i‖₁) — since the coupled
  /// system then is.
  void setBorders(const std::vector<Eigen::MatrixXd>& B, const std::vector<Eigen::MatrixXd>& E,
                  const Eigen::Ref<const Eigen::MatrixXd>& C);
  /// One block: B (n×m), E (m×n), C (m×m).
  void setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& E,
                 const Eigen::Ref<const Eigen::MatrixXd>& C);
  /// One block, the symmetric case E = Bᵀ.
  void setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& C) {
    setBorder(B, B.transpose(), C);
  }
  /// One block, sparse couplings (e.g. only the few disk nodes touched by ligaments and contact):
  /// densified (Z = A⁻¹B is dense anyway).
  void setBorder(const Eigen::SparseMatrix<double>& B, const Eigen::SparseMatrix<double>& E,
                 const Eigen::Ref<const Eigen::MatrixXd>& C);

  /// Solves the bordered system for one right-hand side (f_i: n_i per block, g: m) with the
  /// current factors and border (the blocks on up to two threads).
  /// With `single_precision_blocks` the blocks' triangular solves read a float copy of their
  /// factors (CholmodSolver::solveSinglePrecision): an approximate inverse, for preconditioning.
  void solve(const std::vector<Eigen::VectorXd>& f, const Eigen::VectorXd& g, std::vector<Eigen::VectorXd>* x,
             Eigen::VectorXd* y, bool single_precision_blocks = false);
  /// One block.
  void solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd* x, Eigen::VectorXd* y);

  /// n, the FE unknowns of block `block`, and m, the border (rigid) unknowns, of the current border.
  int numFemDofs(int block = 0) const { return static_cast<int>(blocks_[block].n); }
  int numBorderDofs() const { return static_cast<int>(C_size_); }
  /// S = C − Σ E_i A_i⁻¹ B_i of the current border.
  const Eigen::MatrixXd& getSchurComplement() const { return S_; }
  /// LAPACK-style reciprocal condition estimate of S (1 for m = 0).
  double getSchurReciprocalCondition() const { return rcond_; }
  /// The sparse Cholesky factor of A_block (e.g. to solve with A alone between border updates).
  CholmodSolver& updFemSolver(int block = 0) { return *blocks_[block].cholmod; }

 private:
  /// factorize without touching the shared border state (safe on one thread per block).
  bool factorizeBlock(const SparseMatrix& A_upper, int block);

  struct Block {
    std::unique_ptr<CholmodSolver> cholmod = std::make_unique<CholmodSolver>();
    bool factorized = false;
    Eigen::Index n = 0;
    Eigen::MatrixXd Z;  ///< A⁻¹ B
    Eigen::MatrixXd E;
  };
  std::vector<Block> blocks_;
  bool bordered_ = false;
  Eigen::Index C_size_ = 0;
  Eigen::MatrixXd S_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 1;
};

}  // namespace jawsim::fem
