#pragma once
/// @file
/// x ≈ A⁻¹ b on a supernodal Cholesky factor A = Pᵀ L Lᵀ P laid out as CHOLMOD stores it, with
/// the factor's values in single precision.
///
/// Why: the preconditioner applications of the coupled step's GMRES are the largest part of a
/// step, and each is a triangular solve pair that streams the whole factor from memory (the two
/// disks' factors together, in double, are about the size of the 2-core machine's 16 MB L3
/// cache). CHOLMOD 3 solves in double only; with the values in float the solve reads half the
/// bytes (the measurements: docs/coupling.md). Vectors and sums stay double.
/// Arithmetic per supernode k (columns k1..k2, off-diagonal rows listed in L->s):
///   forward   x_k ← L_kk⁻¹ x_k,   x_below −= L_bk x_k;
///   backward  x_k ← L_kk⁻ᵀ (x_k − L_bkᵀ x_below),
/// with x permuted by L->Perm before and after.
/// Internal to fem_disk (it reads CHOLMOD's factor layout).

#include <Eigen/Core>

#include <cholmod.h>

namespace jawsim::fem::internal {

/// Whether `solveSupernodalSinglePrecision` can use this factor: numeric, supernodal, L Lᵀ, real
/// double, int indices, and no failed column.
bool isSupernodalLlt(const cholmod_factor* L);

/// x = A⁻¹ b with the factor's structure from `L` and its values from `values` ([L->xsize], L->x
/// rounded to float: per supernode an nsrow × nscol column-major block). `work` is resized and
/// overwritten; x may be b.
void solveSupernodalSinglePrecision(const cholmod_factor* L, const float* values, const Eigen::VectorXd& b,
                                    Eigen::VectorXd* x, Eigen::VectorXd* work);

}  // namespace jawsim::fem::internal
