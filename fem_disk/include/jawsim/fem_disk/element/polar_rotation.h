#pragma once
/// @file
/// The rotation of the polar decomposition F = R U (R proper orthogonal, U symmetric positive
/// definite): the rigid rotation of a deformed element, used by corotated formulations.

#include <Eigen/Core>

namespace jawsim::fem {

/// R of F = R U for det F > 0, by Higham's scaled Newton iteration
/// X ← ½(γX + γ⁻¹X⁻ᵀ), γ = |det X|^(−1/3) (N. J. Higham, "Computing the polar decomposition —
/// with applications", SIAM J. Sci. Stat. Comput. 7, 1986), to ‖ΔX‖_F ≤ 1e-14 ‖X‖_F.
/// Throws std::invalid_argument unless F is finite with det F > 0 (an inverted element has no
/// proper rotation).
Eigen::Matrix3d calcPolarRotation(const Eigen::Matrix3d& F);

}  // namespace jawsim::fem
