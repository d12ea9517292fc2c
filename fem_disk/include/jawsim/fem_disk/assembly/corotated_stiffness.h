#pragma once
/// @file
/// The corotated linear stiffness of an FEM body: each element's small-strain stiffness,
/// turned with the element's polar rotation. Always positive semi-definite and objective,
/// whatever the deformation, so it serves as the stiffness of Rayleigh damping D = αM + βK_c
/// where the tangent of a compressed nonlinear material would make D indefinite.

#include <Eigen/Core>

#include "jawsim/fem_disk/assembly/fem_model.h"

namespace jawsim::fem {

/// K_c(x) = Σ_e R̂_e K0_e R̂_eᵀ [N/m] on the model's stiffness pattern (upper triangle), with
/// R_e the rotation of F_e = R_e U_e (calcPolarRotation), R̂_e = diag(R_e, R_e, R_e, R_e), and
/// K0_e the linear isotropic element stiffness of the material's small-strain moduli μ and
/// λ = κ − 2μ/3. Node blocks: K_ab = V [μ (g_a·g_b) I + μ ĝ_b ĝ_aᵀ + λ ĝ_a ĝ_bᵀ], g_a = ∇N_a at
/// rest and ĝ_a = R_e g_a (Müller & Gross 2004, "Interactive virtual materials", for the
/// corotated form). At rest (x = X) it equals the small-strain tangent. Its null space holds the
/// rigid translations and, for an undeformed body, the infinitesimal rotations.
/// Returns the first element with det F ≤ 0 (K_c is then not usable), or −1.
int calcCorotatedLinearStiffness(const FemModel& model, const Eigen::VectorXd& x, SparseMatrix* K_c);

}  // namespace jawsim::fem
