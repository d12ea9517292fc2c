#include "jawsim/fem_disk/material/mooney_rivlin.h"

#include <cmath>
#include <limits>

#include "jawsim/fem_disk/material/volumetric_stress.h"
#include "parameter_checks.h"

namespace jawsim::fem {

namespace {

constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

// The kinematics and the partial derivatives of W̄(I1, I2, J) = C1 J^(−2/3) I1 +
// C2 J^(−4/3) I2 − 3(C1 + C2) that both the stress and the tangent need. W̄_I1I1, W̄_I2I2 and
// W̄_I1I2 vanish: W̄ is linear in I1 and I2.
struct IsochoricKinematics {
  Eigen::Matrix3d C;    // FᵀF
  Eigen::Matrix3d H;    // cof F = ∂J/∂F
  Eigen::Matrix3d dI2;  // ∂I2/∂F = 2 (I1 F − F C)
  double J, I1, I2;
  double W1, W2, WJ;    // ∂W̄/∂I1, ∂W̄/∂I2, ∂W̄/∂J
};

// Returns false (and leaves the rest unset) for J ≤ 0.
bool calcIsochoricKinematics(const Eigen::Matrix3d& F, double c1, double c2,
                             IsochoricKinematics* k) {
  k->H = calcCofactor(F);
  k->J = F.col(0).dot(k->H.col(0));
  if (!(k->J > 0)) return false;
  k->C.noalias() = F.transpose() * F;
  k->I1 = k->C.trace();
  k->I2 = 0.5 * (k->I1 * k->I1 - k->C.squaredNorm());  // tr(C²) = C : C, C symmetric
  k->dI2.noalias() = -2 * F * k->C;
  k->dI2 += (2 * k->I1) * F;
  const double j_m13 = 1 / std::cbrt(k->J);  // cbrt, not pow: several times cheaper
  const double j_m23 = j_m13 * j_m13;
  k->W1 = c1 * j_m23;
  k->W2 = c2 * j_m23 * j_m23;
  k->WJ = -(2 * k->W1 * k->I1 + 4 * k->W2 * k->I2) / (3 * k->J);
  return true;
}

}  // namespace

MooneyRivlinMaterial::MooneyRivlinMaterial(double c1_pa, double c2_pa, VolumetricEnergy volumetric)
    : UncoupledMaterial(volumetric), c1_(c1_pa), c2_(c2_pa) {
  const std::string fix_c = "give C1 ≥ 0 and C2 ≥ 0 in Pa with C1 + C2 > 0 (μ = 2(C1 + C2); the "
                            "paper's disk uses C1 = 9e5 Pa, C2 = 9e2 Pa)";
  internal::requireNonNegativeFinite(c1_pa, "MooneyRivlinMaterial: C1", "C1", " Pa", fix_c);
  internal::requireNonNegativeFinite(c2_pa, "MooneyRivlinMaterial: C2", "C2", " Pa", fix_c);
  JAWSIM_THROW_UNLESS(c1_pa + c2_pa > 0, "MooneyRivlinMaterial: C1 + C2",
                      "C1 + C2 = " + internal::formatParameterValue(c1_pa + c2_pa) +
                          " Pa gives a zero shear modulus μ = 2(C1 + C2)",
                      fix_c);
}

double MooneyRivlinMaterial::calcIsochoricEnergyDensity(const Eigen::Matrix3d& F) const {
  const double J = F.determinant();
  if (!(J > 0)) return kNotANumber;
  const Eigen::Matrix3d C = F.transpose() * F;
  const double I1 = C.trace();
  const double I2 = 0.5 * (I1 * I1 - C.squaredNorm());
  const double j_m23 = 1 / (std::cbrt(J) * std::cbrt(J));
  return c1_ * (j_m23 * I1 - 3) + c2_ * (j_m23 * j_m23 * I2 - 3);
}

Eigen::Matrix3d MooneyRivlinMaterial::calcIsochoricStress(const Eigen::Matrix3d& F) const {
  IsochoricKinematics k;
  if (!calcIsochoricKinematics(F, c1_, c2_, &k)) return Eigen::Matrix3d::Constant(kNotANumber);
  return (2 * k.W1) * F + k.W2 * k.dI2 + k.WJ * k.H;
}

void MooneyRivlinMaterial::calcIsochoricStressAndTangent(const Eigen::Matrix3d& F,
                                                         Eigen::Matrix3d* P, Matrix9d* A) const {
  IsochoricKinematics k;
  if (!calcIsochoricKinematics(F, c1_, c2_, &k)) {
    P->setConstant(kNotANumber);
    A->setConstant(kNotANumber);
    return;
  }
  *P = (2 * k.W1) * F + k.W2 * k.dI2 + k.WJ * k.H;

  // Second partials of W̄(I1, I2, J) that do not vanish.
  const double inv_J = 1 / k.J;
  const double W1J = -(2.0 / 3.0) * k.W1 * inv_J;
  const double W2J = -(4.0 / 3.0) * k.W2 * inv_J;
  const double WJJ = ((10.0 / 9.0) * k.W1 * k.I1 + (28.0 / 9.0) * k.W2 * k.I2) * inv_J * inv_J;

  // A = Σ_ab W̄_ab (∂a/∂F ⊗ ∂b/∂F) + W̄_I1 ∂²I1 + W̄_I2 ∂²I2 + W̄_J ∂²J with a, b ∈ {I1, I2, J}:
  //  - the gradient products: u ⊗ h + h ⊗ u + W̄_JJ h ⊗ h with u = W̄_I1J ∂I1/∂F + W̄_I2J ∂I2/∂F;
  //  - ∂²I1 = 2 δ_ik δ_jl;
  //  - ∂²I2_ijkl = 2 (2 F_ij F_kl + I1 δ_ik δ_jl − δ_ik C_lj − F_il F_kj − B_ik δ_jl),
  //    from ∂C_mj/∂F_kl = δ_ml F_kj + F_km δ_jl;
  //  - ∂²J = ∂cof F/∂F (added by addCofactorDerivative).
  // Every term is symmetric under (ij) ↔ (kl): fill one triangle and mirror, which halves
  // the work and makes A exactly symmetric.
  const Eigen::Matrix3d B = F * F.transpose();
  const Eigen::Matrix3d U = (2 * W1J) * F + W2J * k.dI2;
  const double diagonal = 2 * k.W1 + 2 * k.W2 * k.I1;
  const double four_W2 = 4 * k.W2;
  const double two_W2 = 2 * k.W2;
  for (int l = 0; l < 3; ++l) {
    for (int kk = 0; kk < 3; ++kk) {
      const int q = vecIndex(kk, l);
      const double h_q = k.H(kk, l);
      const double u_q = U(kk, l);
      const double v_q = u_q + WJJ * h_q;
      const double f_q = four_W2 * F(kk, l);
      for (int p = 0; p <= q; ++p) {
        const int i = p % 3;
        const int j = p / 3;
        double a = U(i, j) * h_q + k.H(i, j) * v_q + F(i, j) * f_q - two_W2 * F(i, l) * F(kk, j);
        if (i == kk) a -= two_W2 * k.C(l, j);
        if (j == l) a -= two_W2 * B(i, kk);
        if (p == q) a += diagonal;
        (*A)(p, q) = a;
        (*A)(q, p) = a;
      }
    }
  }
  addCofactorDerivative(F, k.WJ, A);  // keeps the symmetry: ∂²J is symmetric entry by entry
}

}  // namespace jawsim::fem
