#pragma once
/// @file
/// The first-order (4-node, constant-strain) tetrahedron: kinematics, internal force and
/// tangent stiffness of one element. Shape functions N_a are linear, so F is constant per
/// element: F = D_s D_m⁻¹ with D = [x₁−x₀, x₂−x₀, x₃−x₀] (current: s, rest: m).

#include <Eigen/Core>

#include "jawsim/fem_disk/material/material.h"

namespace jawsim::fem {

using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix43d = Eigen::Matrix<double, 4, 3>;

/// Rest-shape gradients ∇N_a (rows a = 0..3, in 1/m) of a tet with rest nodes X₀..X₃, and its
/// rest volume V [m³]. Returns V; V ≤ 0 means an inverted or degenerate rest tet.
double calcTetShapeGradients(const Eigen::Vector3d& X0, const Eigen::Vector3d& X1,
                             const Eigen::Vector3d& X2, const Eigen::Vector3d& X3,
                             Matrix43d* grad_N);

/// Deformation gradient F = Σ_a x_a ⊗ ∇N_a for current nodes x (3×4, columns = nodes).
inline Eigen::Matrix3d calcTetDeformationGradient(const Eigen::Matrix<double, 3, 4>& x,
                                                  const Matrix43d& grad_N) {
  return x * grad_N;
}

/// Nodal internal forces f_a = −V P ∇N_a [N] (element vector, node-major: 3a + i).
/// This is −∂(V·W)/∂x: the force the element exerts on its nodes.
Vector12d calcTetInternalForce(const Eigen::Matrix3d& P, const Matrix43d& grad_N, double V);

/// Tangent stiffness K = ∂²(V·W)/∂x² [N/m], K(3a+i, 3b+k) = V Σ_jl A(i+3j, k+3l) ∇N_aj ∇N_bl.
/// Positive semi-definite where the material is stable.
Matrix12d calcTetStiffness(const Matrix9d& A, const Matrix43d& grad_N, double V);

/// The same K, with only the node blocks (a, b), a ≤ b, filled; the others are left
/// unspecified. The assembly's hot path: K is symmetric, and this skips 6 of the 16 blocks.
void calcTetStiffnessUpper(const Matrix9d& A, const Matrix43d& grad_N, double V, Matrix12d* K);


}  // namespace jawsim::fem
