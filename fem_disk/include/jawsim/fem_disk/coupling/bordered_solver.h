#pragma once
/// @file
/// Solves the bordered (arrow) system of the coupled implicit step,
///
///   [ A  B ] [x]   [f]
///   [ E  C ] [y] = [g],
///
/// with A the sparse SPD FEM block (n × n, n ~ 10⁴; upper-triangular storage, factorised by
/// CHOLMOD with its symbolic analysis reused), B (n × m) and E (m × n) the couplings to the m
/// rigid unknowns (m ~ 6–12; E = Bᵀ in the symmetric case, but the rigid-body force derivatives
/// from finite differences are not symmetric, so E is free), and C (m × m) the dense rigid block,
/// which need not be symmetric or definite. By block elimination (Schur complement on A):
///
///   Z = A⁻¹ B                (m solves with A's factor),   S = C − E Z   (m × m, dense LU),
///   x₀ = A⁻¹ f,   y = S⁻¹ (g − E x₀),   x = x₀ − Z y        (one more solve per right-hand side).
///
/// The system is nonsingular iff S is (given A SPD). The cost per new matrix is one numeric
/// factorisation and m solves; each right-hand side then costs one solve — so a modified Newton
/// that keeps the matrix reuses everything.

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include "jawsim/fem_disk/solver/cholmod_solver.h"

namespace jawsim::fem {

class BorderedSolver {
 public:
  /// Relative size below which the Schur complement counts as singular (see setBorder).
  static constexpr double kSingularTolerance = 1e-12;

  /// Symbolic analysis of A's pattern (upper triangle). Once per pattern.
  void analyzePattern(const SparseMatrix& A_upper);
  /// Numeric factorisation of A with the analysed pattern (analysing first if needed). Returns
  /// false if A is not positive definite (the border is then invalid until the next success).
  bool factorize(const SparseMatrix& A_upper);
  /// Sets the border for the current factor of A: B (n×m), E (m×n), C (m×m); forms Z = A⁻¹B and
  /// the LU of S = C − E Z. Requires a successful `factorize`. Throws std::runtime_error if S is
  /// numerically singular — its smallest singular value (estimated as rcond(S)·‖S‖₁) is at most
  /// kSingularTolerance·(‖C‖₁ + ‖E Z‖₁) — since the coupled system then is.
  void setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& E,
                 const Eigen::Ref<const Eigen::MatrixXd>& C);
  /// The symmetric case E = Bᵀ.
  void setBorder(const Eigen::Ref<const Eigen::MatrixXd>& B, const Eigen::Ref<const Eigen::MatrixXd>& C) {
    setBorder(B, B.transpose(), C);
  }
  /// Sparse couplings (e.g. only the few disk nodes touched by ligaments and contact): densified
  /// (Z = A⁻¹B is dense anyway).
  void setBorder(const Eigen::SparseMatrix<double>& B, const Eigen::SparseMatrix<double>& E,
                 const Eigen::Ref<const Eigen::MatrixXd>& C);

  /// Solves the bordered system for one right-hand side (f: n, g: m) with the current factor and
  /// border.
  void solve(const Eigen::VectorXd& f, const Eigen::VectorXd& g, Eigen::VectorXd* x, Eigen::VectorXd* y);

  /// n, the FE unknowns, and m, the border (rigid) unknowns, of the current border.
  int numFemDofs() const { return static_cast<int>(Z_.rows()); }
  int numBorderDofs() const { return static_cast<int>(C_size_); }
  /// S = C − E A⁻¹ B of the current border.
  const Eigen::MatrixXd& getSchurComplement() const { return S_; }
  /// LAPACK-style reciprocal condition estimate of S (1 for m = 0).
  double getSchurReciprocalCondition() const { return rcond_; }
  /// The sparse Cholesky factor of A (e.g. to solve with A alone between border updates).
  CholmodSolver& updFemSolver() { return cholmod_; }

 private:
  CholmodSolver cholmod_;
  bool factorized_ = false;
  bool bordered_ = false;
  Eigen::Index n_ = 0;
  Eigen::Index C_size_ = 0;
  Eigen::MatrixXd Z_;  ///< A⁻¹ B
  Eigen::MatrixXd E_;
  Eigen::MatrixXd S_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  double rcond_ = 1;
};

}  // namespace jawsim::fem
