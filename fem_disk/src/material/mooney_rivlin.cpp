#include "jawsim/fem_disk/material/mooney_rivlin.h"

#include <cmath>
#include <limits>
#include <utility>

#include "jawsim/fem_disk/material/volumetric_stress.h"
#include "parameter_checks.h"

namespace jawsim::fem {

namespace {

constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();

// The kinematics and the partial derivatives of W̄(I1, I2, J) = C1 J^(−2/3) I1 +
// C2 J^(−4/3) I2 − 3(C1 + C2) that the energy, the stress and the tangent need. W̄_I1I1,
// W̄_I2I2 and W̄_I1I2 vanish: W̄ is linear in I1 and I2. Every entry point evaluates the
// energy from these same expressions, so they agree bitwise.
struct IsochoricKinematics {
  Eigen::Matrix3d C;    // FᵀF
  Eigen::Matrix3d H;    // cof F = ∂J/∂F
  double J, I1, I2;
  double j_m23;         // J^(−2/3)
  double W1, W2;        // ∂W̄/∂I1 = C1 J^(−2/3), ∂W̄/∂I2 = C2 J^(−4/3)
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
  const double j_m13 = 1 / std::cbrt(k->J);  // cbrt, not pow: several times cheaper
  k->j_m23 = j_m13 * j_m13;
  k->W1 = c1 * k->j_m23;
  k->W2 = c2 * k->j_m23 * k->j_m23;
  return true;
}

// W̄ = C1 (Ī1 − 3) + C2 (Ī2 − 3) from the kinematics.
double isochoricEnergy(const IsochoricKinematics& k, double c1, double c2) {
  return c1 * (k.j_m23 * k.I1 - 3) + c2 * (k.j_m23 * k.j_m23 * k.I2 - 3);
}

// ∂W̄/∂J = −(2 W̄_I1 I1 + 4 W̄_I2 I2) / (3J).
double isochoricWJ(const IsochoricKinematics& k) {
  return -(2 * k.W1 * k.I1 + 4 * k.W2 * k.I2) / (3 * k.J);
}

// What one entry of the tangent needs (see calcIsochoricEnergyStressAndTangent).
struct TangentTerms {
  Eigen::Matrix3d F, H, U, V, F4, B;
  double two_W2, diagonal, c_J;
  Eigen::Matrix3d C;
};

// Entry (i + 3j, k + 3l) of A and its mirror; every index is a compile-time constant, so
// the branches and the index arithmetic vanish.
template <int j, int l, int i, int k>
inline void fillEntry(const TangentTerms& t, double* A) {
  if constexpr (j == l && i > k) {
    return;  // the lower triangle of a diagonal block: mirrored from the upper one
  } else {
    double a = t.U(i, j) * t.H(k, l) + t.H(i, j) * t.V(k, l) + t.F4(i, j) * t.F(k, l) -
               t.two_W2 * (t.F(i, l) * t.F(k, j));
    if constexpr (i == k) a -= t.two_W2 * t.C(l, j);
    if constexpr (j == l) a -= t.two_W2 * t.B(i, k);
    if constexpr (i == k && j == l) a += t.diagonal;
    if constexpr (i != k && j != l) {
      // c_J ∂²J/∂F∂F = c_J ε_ikm ε_jln F_mn (addCofactorDerivative): one term for distinct
      // (i, k) and (j, l); ε = +1 for cyclic (i, k, m).
      constexpr int m = 3 - i - k, n = 3 - j - l;
      constexpr bool positive = (k == (i + 1) % 3) == (l == (j + 1) % 3);
      a += positive ? t.c_J * t.F(m, n) : -(t.c_J * t.F(m, n));
    }
    constexpr int p = i + 3 * j, q = k + 3 * l;
    A[p + 9 * q] = a;
    A[q + 9 * p] = a;
  }
}

template <int j, int l, int... e>
inline void fillBlock(const TangentTerms& t, double* A, std::integer_sequence<int, e...>) {
  (fillEntry<j, l, e % 3, e / 3>(t, A), ...);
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
  IsochoricKinematics k;
  if (!calcIsochoricKinematics(F, c1_, c2_, &k)) return kNotANumber;
  return isochoricEnergy(k, c1_, c2_);
}

Eigen::Matrix3d MooneyRivlinMaterial::calcIsochoricStress(const Eigen::Matrix3d& F) const {
  IsochoricKinematics k;
  if (!calcIsochoricKinematics(F, c1_, c2_, &k)) return Eigen::Matrix3d::Constant(kNotANumber);
  // P̄ = 2 W̄_I1 F + W̄_I2 ∂I2/∂F + W̄_J cof F with ∂I2/∂F = 2 (I1 F − F C).
  return (2 * k.W1 + 2 * k.W2 * k.I1) * F - (2 * k.W2) * (F * k.C) + isochoricWJ(k) * k.H;
}

void MooneyRivlinMaterial::calcIsochoricStressAndTangent(const Eigen::Matrix3d& F,
                                                         Eigen::Matrix3d* P, Matrix9d* A) const {
  calcIsochoricEnergyStressAndTangent(F, 0, 0, P, A);
}

double MooneyRivlinMaterial::calcIsochoricEnergyStressAndTangent(const Eigen::Matrix3d& F,
                                                                 double pressure,
                                                                 double pressure_derivative,
                                                                 Eigen::Matrix3d* P,
                                                                 Matrix9d* A) const {
  IsochoricKinematics k;
  if (!calcIsochoricKinematics(F, c1_, c2_, &k)) {
    P->setConstant(kNotANumber);
    A->setConstant(kNotANumber);
    return kNotANumber;
  }
  const double WJ = isochoricWJ(k);
  const Eigen::Matrix3d FC = F * k.C;
  // P = P̄ + p cof F.
  *P = (2 * k.W1 + 2 * k.W2 * k.I1) * F - (2 * k.W2) * FC + (WJ + pressure) * k.H;

  // Second partials of W̄(I1, I2, J) that do not vanish.
  const double inv_J = 1 / k.J;
  const double W1J = -(2.0 / 3.0) * k.W1 * inv_J;
  const double W2J = -(4.0 / 3.0) * k.W2 * inv_J;
  const double WJJ = ((10.0 / 9.0) * k.W1 * k.I1 + (28.0 / 9.0) * k.W2 * k.I2) * inv_J * inv_J;

  // A = Σ_ab W̄_ab (∂a/∂F ⊗ ∂b/∂F) + W̄_I1 ∂²I1 + W̄_I2 ∂²I2 + (W̄_J + p) ∂²J + dp/dJ h ⊗ h
  // with a, b ∈ {I1, I2, J} and h = cof F:
  //  - the gradient products: u ⊗ h + h ⊗ u + (W̄_JJ + dp/dJ) h ⊗ h with
  //    u = W̄_I1J ∂I1/∂F + W̄_I2J ∂I2/∂F, ∂I1/∂F = 2F, ∂I2/∂F = 2 (I1 F − F C);
  //  - ∂²I1 = 2 δ_ik δ_jl;
  //  - ∂²I2_ijkl = 2 (2 F_ij F_kl + I1 δ_ik δ_jl − δ_ik C_lj − F_il F_kj − B_ik δ_jl),
  //    from ∂C_mj/∂F_kl = δ_ml F_kj + F_km δ_jl;
  //  - ∂²J = ∂cof F/∂F = ε_ikm ε_jln F_mn.
  // Every term is symmetric under (ij) ↔ (kl): the upper 3×3 blocks (j ≤ l) are filled
  // entry by entry (the upper triangle of the diagonal ones) and mirrored, which makes A
  // exactly symmetric.
  TangentTerms t;
  t.F = F;
  t.H = k.H;
  t.C = k.C;
  t.U = (2 * W1J + 2 * W2J * k.I1) * F - (2 * W2J) * FC;
  t.V = t.U + (WJJ + pressure_derivative) * k.H;
  t.F4 = (4 * k.W2) * F;
  t.B.noalias() = F * F.transpose();
  t.two_W2 = 2 * k.W2;
  t.diagonal = 2 * k.W1 + 2 * k.W2 * k.I1;
  t.c_J = WJ + pressure;
  double* a = A->data();
  constexpr auto kBlock = std::make_integer_sequence<int, 9>{};
  fillBlock<0, 0>(t, a, kBlock);
  fillBlock<0, 1>(t, a, kBlock);
  fillBlock<0, 2>(t, a, kBlock);
  fillBlock<1, 1>(t, a, kBlock);
  fillBlock<1, 2>(t, a, kBlock);
  fillBlock<2, 2>(t, a, kBlock);
  return isochoricEnergy(k, c1_, c2_);
}

}  // namespace jawsim::fem
