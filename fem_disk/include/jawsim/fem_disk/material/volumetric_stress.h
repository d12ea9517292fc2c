#pragma once
/// @file
/// The volumetric (pressure) part of the first Piola stress and of its tangent, for any
/// energy term U(J) with J = det F. Shared by the uncoupled materials, the compressible
/// neo-Hookean material, and the element layer's nodal-averaged pressure, which evaluates
/// U'(J̄) at a nodal-averaged volume ratio J̄ and adds the resulting pressure through here.
///
/// Everything is written with the cofactor cof F = ∂J/∂F = J F⁻ᵀ (Holzapfel 2000, eq. 1.241;
/// Bonet & Wood 2008, eq. 2.119) instead of the inverse, so the formulas stay finite and
/// exact for every F, including J ≤ 0; deciding what an inverted element means is the
/// caller's job. All functions are inline: they sit on the assembly hot path.

#include <cassert>
#include <cmath>

#include <Eigen/Core>

#include "jawsim/fem_disk/material/material.h"

namespace jawsim::fem {

/// cof F = J F⁻ᵀ = ∂(det F)/∂F [-]: its columns are the cross products of F's columns,
/// cof F = [F₁ × F₂, F₂ × F₀, F₀ × F₁]. Then det F = F₀ · (cof F)₀.
inline Eigen::Matrix3d calcCofactor(const Eigen::Matrix3d& F) {
  Eigen::Matrix3d H;
  H.col(0) = F.col(1).cross(F.col(2));
  H.col(1) = F.col(2).cross(F.col(0));
  H.col(2) = F.col(0).cross(F.col(1));
  return H;
}

/// A += scale · ∂(cof F)/∂F = scale · ∂²J/∂F∂F, in the layout of `vecIndex`.
/// Uses ∂(cof F)_ij/∂F_kl = ε_ikm ε_jln F_mn (Levi-Civita ε): 36 non-zero entries, linear in
/// F, no inverse. `scale` has the units of A (Pa) when the caller passes a pressure.
inline void addCofactorDerivative(const Eigen::Matrix3d& F, double scale, Matrix9d* A) {
  // For distinct (i, k) the third index is m = 3 − i − k and ε_ikm = +1 exactly when
  // (i, k, m) is a cyclic permutation of (0, 1, 2), i.e. when k = i + 1 (mod 3).
  for (int l = 0; l < 3; ++l) {
    for (int j = 0; j < 3; ++j) {
      if (j == l) continue;
      const int n = 3 - j - l;
      const double sign_jl = (l == (j + 1) % 3) ? scale : -scale;
      for (int k = 0; k < 3; ++k) {
        for (int i = 0; i < 3; ++i) {
          if (i == k) continue;
          const int m = 3 - i - k;
          const double sign_ik = (k == (i + 1) % 3) ? sign_jl : -sign_jl;
          (*A)(vecIndex(i, j), vecIndex(k, l)) += sign_ik * F(m, n);
        }
      }
    }
  }
}

/// Adds the stress and tangent of a volumetric energy U(J), J = det F:
///   P += U'(J) · J F⁻ᵀ                              (= dUdJ · cof F)            [Pa]
///   A += U''(J) · J² (F⁻ᵀ ⊗ F⁻ᵀ) + U'(J) · ∂(J F⁻ᵀ)/∂F
///      = d2UdJ2 · cof F ⊗ cof F + dUdJ · ∂(cof F)/∂F                           [Pa]
/// with (X ⊗ Y)(i+3j, k+3l) = X_ij Y_kl (layout of `vecIndex`); cf. Bonet & Wood 2008,
/// §6.6 (the volumetric elasticity tensor), written here in the two-point (∂P/∂F) form.
///
/// @param F       deformation gradient [-]
/// @param J       det F, which the caller already has [-]; it must be det F (checked in
///                debug builds). The formulas use cof F, so they stay finite for J ≤ 0.
/// @param dUdJ    U'(J) [Pa], the pressure; the element layer may pass U' evaluated at its
///                nodal-averaged J̄ instead (then it adds the non-local U'' coupling itself
///                and passes whatever local d2UdJ2 it wants, possibly 0).
/// @param d2UdJ2  U''(J) [Pa]
/// @param P, A    accumulated into (not overwritten); must not be null.
inline void addVolumetricStressAndTangent(const Eigen::Matrix3d& F, double J, double dUdJ,
                                          double d2UdJ2, Eigen::Matrix3d* P, Matrix9d* A) {
  const Eigen::Matrix3d H = calcCofactor(F);
  assert(std::abs(J - F.col(0).dot(H.col(0))) <= 1e-10 * (1 + F.squaredNorm() * F.norm()) &&
         "addVolumetricStressAndTangent: J must be det F");
  static_cast<void>(J);  // only the debug check reads it: cof F carries the J-dependence
  *P += dUdJ * H;
  const Eigen::Map<const Eigen::Matrix<double, 9, 1>> h(H.data());
  A->noalias() += (d2UdJ2 * h) * h.transpose();
  addCofactorDerivative(F, dUdJ, A);
}

}  // namespace jawsim::fem
