// Derivative checks for every material: P = ∂W/∂F and A = ∂P/∂F by central differences at
// 24 deformation gradients (J from 1e-2 to 3, random large rotations), symmetry of A, and the
// combined call against the separate ones. The uncoupled materials' isochoric parts are
// checked on their own as well, since the element layer uses them separately.

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/volumetric_stress.h"
#include "support/finite_difference.h"

namespace jawsim::test {
namespace {

using fem::Matrix9d;

// Central differences with step h (relative to max(1, |F_ij|)) have truncation error
// ~ h² |f'''| / 6 and rounding error ~ ε |f| / h. For these samples the smallest principal
// stretch is ≳ 0.05, so the derivatives vary on a scale ≳ 0.05 and the truncation part is
// ≲ (1e-6 / 0.05)² ≈ 4e-10 relative; the rounding part is ≈ 1e-16 · |W| / (1e-6 |P|) ≲ 1e-9
// since |W| / |P| ~ |F| = O(1). The largest error measured over all materials and samples is
// ≈ 2e-8 (stiff near-incompressible cases, where W is dominated by λ(ln J)²). A tolerance of
// 1e-6 leaves a margin of 50 over that and still catches any wrong term: a missing term of
// the tangent is O(1) relative somewhere in the sample set, and even a 1e-4 error in a single
// entry pair is caught (see DerivativeCheckDetectsAPerturbedTangent).
constexpr double kFdStep = 1e-6;
constexpr double kFdRelativeTolerance = 1e-6;

Eigen::VectorXd numericalStress(const fem::Material& m, const Eigen::Matrix3d& F) {
  return calcNumericalGradient(
      [&](const Eigen::VectorXd& x) { return m.calcEnergyDensity(fromVec(x)); }, toVec(F),
      kFdStep);
}

Eigen::MatrixXd numericalTangent(const std::function<Eigen::Matrix3d(const Eigen::Matrix3d&)>& P,
                                 const Eigen::Matrix3d& F) {
  return calcNumericalJacobian([&](const Eigen::VectorXd& x) { return toVec(P(fromVec(x))); },
                               toVec(F), kFdStep);
}

class MaterialDerivatives : public ::testing::TestWithParam<MaterialCase> {
 protected:
  void SetUp() override {
    material_ = GetParam().make();
    samples_ = makeDeformationSamples();
    checks_before_ = derivativeChecksRun();
  }
  // Every test asserts that each of its FD checks really ran.
  void expectChecksRan(int expected) const {
    EXPECT_EQ(derivativeChecksRun() - checks_before_, expected);
  }
  std::shared_ptr<const fem::Material> material_;
  std::vector<Eigen::Matrix3d> samples_;
  int checks_before_ = 0;
};

TEST_P(MaterialDerivatives, SamplesCoverTheRequiredRange) {
  ASSERT_GE(samples_.size(), 20u);
  double min_J = 1e300, max_J = 0, max_rotation_angle = 0;
  for (const Eigen::Matrix3d& F : samples_) {
    min_J = std::min(min_J, F.determinant());
    max_J = std::max(max_J, F.determinant());
    // Rotation part of F (polar decomposition via SVD).
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(F, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
    max_rotation_angle = std::max(max_rotation_angle, Eigen::AngleAxisd(R).angle());
  }
  EXPECT_NEAR(min_J, 1e-2, 1e-12);
  EXPECT_NEAR(max_J, 3.0, 1e-12);
  EXPECT_GT(max_rotation_angle, 2.0);  // rad: large rotations are in the set
}

TEST_P(MaterialDerivatives, StressIsEnergyGradient) {
  for (const Eigen::Matrix3d& F : samples_) {
    const Eigen::Matrix3d P = material_->calcFirstPiolaStress(F);
    EXPECT_LT(relativeError(toVec(P), numericalStress(*material_, F)), kFdRelativeTolerance)
        << "J = " << F.determinant() << "\nF =\n" << F;
  }
  expectChecksRan(static_cast<int>(samples_.size()));
}

TEST_P(MaterialDerivatives, TangentIsStressJacobian) {
  for (const Eigen::Matrix3d& F : samples_) {
    const Matrix9d A = material_->calcFirstPiolaTangent(F);
    const Eigen::MatrixXd A_fd = numericalTangent(
        [&](const Eigen::Matrix3d& G) { return material_->calcFirstPiolaStress(G); }, F);
    EXPECT_LT(relativeError(A, A_fd), kFdRelativeTolerance)
        << "J = " << F.determinant() << "\nF =\n" << F;
  }
  expectChecksRan(static_cast<int>(samples_.size()));
}

TEST_P(MaterialDerivatives, TangentIsSymmetric) {
  for (const Eigen::Matrix3d& F : samples_) {
    const Matrix9d A = material_->calcFirstPiolaTangent(F);
    // A = ∂²W/∂F² is symmetric; the implementations are symmetric up to rounding.
    EXPECT_LE((A - A.transpose()).norm(), 1e-13 * A.norm()) << "J = " << F.determinant();
  }
}

TEST_P(MaterialDerivatives, CombinedCallMatchesSeparateCalls) {
  for (const Eigen::Matrix3d& F : samples_) {
    Eigen::Matrix3d P;
    Matrix9d A;
    material_->calcStressAndTangent(F, &P, &A);
    // The stress-only path may share fewer intermediate results: equal up to rounding.
    EXPECT_LE(relativeError(P, material_->calcFirstPiolaStress(F)), 1e-13);
    EXPECT_LE(relativeError(A, material_->calcFirstPiolaTangent(F)), 1e-13);
  }
}

// calcEnergyStressAndTangent, the assembly's one call per element: its W is the energy of
// calcEnergyDensity, its P the gradient of that energy and its A the Jacobian of its own P
// (central differences), and both equal the separate calls up to rounding.
TEST_P(MaterialDerivatives, EnergyStressAndTangentAreConsistentDerivatives) {
  const auto combined_stress = [&](const Eigen::Matrix3d& G) {
    Eigen::Matrix3d P;
    Matrix9d A;
    material_->calcEnergyStressAndTangent(G, &P, &A);
    return P;
  };
  for (const Eigen::Matrix3d& F : samples_) {
    Eigen::Matrix3d P;
    Matrix9d A;
    const double W = material_->calcEnergyStressAndTangent(F, &P, &A);
    const double W_ref = material_->calcEnergyDensity(F);
    EXPECT_LE(std::abs(W - W_ref), 1e-14 * std::max(1.0, std::abs(W_ref))) << "J = " << F.determinant();
    EXPECT_LT(relativeError(toVec(P), numericalStress(*material_, F)), kFdRelativeTolerance)
        << "J = " << F.determinant();
    EXPECT_LT(relativeError(A, numericalTangent(combined_stress, F)), kFdRelativeTolerance)
        << "J = " << F.determinant();
    EXPECT_LE(relativeError(P, material_->calcFirstPiolaStress(F)), 1e-13);
    EXPECT_LE(relativeError(A, material_->calcFirstPiolaTangent(F)), 1e-13);
    EXPECT_LE((A - A.transpose()).norm(), 1e-13 * A.norm()) << "J = " << F.determinant();
  }
  expectChecksRan(2 * static_cast<int>(samples_.size()));
}

TEST_P(MaterialDerivatives, ValuesAreFiniteOverTheSampleRange) {
  for (const Eigen::Matrix3d& F : samples_) {
    Eigen::Matrix3d P;
    Matrix9d A;
    material_->calcStressAndTangent(F, &P, &A);
    EXPECT_TRUE(std::isfinite(material_->calcEnergyDensity(F)));
    EXPECT_TRUE(P.allFinite());
    EXPECT_TRUE(A.allFinite());
  }
}

// The check must be able to fail: a tangent that is wrong by a small amount in one entry
// pair is caught, for every material.
TEST_P(MaterialDerivatives, DerivativeCheckDetectsAPerturbedTangent) {
  const Eigen::Matrix3d& F = samples_[5];
  Matrix9d A = material_->calcFirstPiolaTangent(F);
  const double perturbation = 1e-4 * A.norm();
  A(fem::vecIndex(0, 1), fem::vecIndex(2, 0)) += perturbation;
  A(fem::vecIndex(2, 0), fem::vecIndex(0, 1)) += perturbation;
  const Eigen::MatrixXd A_fd = numericalTangent(
      [&](const Eigen::Matrix3d& G) { return material_->calcFirstPiolaStress(G); }, F);
  EXPECT_GT(relativeError(A, A_fd), kFdRelativeTolerance);
  expectChecksRan(1);
}

INSTANTIATE_TEST_SUITE_P(AllMaterials, MaterialDerivatives, ::testing::ValuesIn(allMaterials()),
                         caseName);

// --- UncoupledMaterial: the isochoric part on its own, and the assembled finals -------------

class UncoupledParts : public ::testing::TestWithParam<MaterialCase> {
 protected:
  void SetUp() override {
    material_ = std::dynamic_pointer_cast<const fem::UncoupledMaterial>(GetParam().make());
    ASSERT_NE(material_, nullptr);
    samples_ = makeDeformationSamples();
    checks_before_ = derivativeChecksRun();
  }
  std::shared_ptr<const fem::UncoupledMaterial> material_;
  std::vector<Eigen::Matrix3d> samples_;
  int checks_before_ = 0;
};

TEST_P(UncoupledParts, IsochoricStressAndTangentAreDerivatives) {
  for (const Eigen::Matrix3d& F : samples_) {
    Eigen::Matrix3d P_iso;
    Matrix9d A_iso;
    material_->calcIsochoricStressAndTangent(F, &P_iso, &A_iso);
    const Eigen::VectorXd P_fd = calcNumericalGradient(
        [&](const Eigen::VectorXd& x) { return material_->calcIsochoricEnergyDensity(fromVec(x)); },
        toVec(F), kFdStep);
    const Eigen::MatrixXd A_fd = numericalTangent(
        [&](const Eigen::Matrix3d& G) { return material_->calcIsochoricStress(G); }, F);
    EXPECT_LT(relativeError(toVec(P_iso), P_fd), kFdRelativeTolerance) << "J = " << F.determinant();
    EXPECT_LT(relativeError(A_iso, A_fd), kFdRelativeTolerance) << "J = " << F.determinant();
    EXPECT_LE(relativeError(material_->calcIsochoricStress(F), P_iso), 1e-13);
    EXPECT_LE((A_iso - A_iso.transpose()).norm(), 1e-13 * A_iso.norm());
  }
  EXPECT_EQ(derivativeChecksRun() - checks_before_, 2 * static_cast<int>(samples_.size()));
}

// calcIsochoricEnergyStressAndTangent with a prescribed pressure p and pressure stiffness
// dp/dJ: W̄ bitwise equal to calcIsochoricEnergyDensity, P = P̄ + p cof F the gradient of
// W̄ + p (J − J₀) + ½ dp/dJ (J − J₀)² at F (J₀ = det F), and A the Jacobian of
// G ↦ P̄(G) + (p + dp/dJ (det G − J₀)) cof G; it also matches the composition of the
// separate isochoric calls with addVolumetricStressAndTangent.
TEST_P(UncoupledParts, IsochoricEnergyStressAndTangentWithPressureAreDerivatives) {
  const double kappa = material_->getBulkModulus();
  for (const Eigen::Matrix3d& F : samples_) {
    const double J0 = F.determinant();
    for (const auto& [p, dp] : {std::pair{0.0, 0.0}, std::pair{-0.37 * kappa, 1.3 * kappa},
                                std::pair{0.8 * kappa, 0.0}}) {
      Eigen::Matrix3d P;
      Matrix9d A;
      const double W = material_->calcIsochoricEnergyStressAndTangent(F, p, dp, &P, &A);
      EXPECT_EQ(W, material_->calcIsochoricEnergyDensity(F));
      const Eigen::VectorXd P_fd = calcNumericalGradient(
          [&](const Eigen::VectorXd& x) {
            const Eigen::Matrix3d G = fromVec(x);
            const double dJ = G.determinant() - J0;
            return material_->calcIsochoricEnergyDensity(G) + p * dJ + 0.5 * dp * dJ * dJ;
          },
          toVec(F), kFdStep);
      const Eigen::MatrixXd A_fd = numericalTangent(
          [&](const Eigen::Matrix3d& G) {
            return Eigen::Matrix3d(material_->calcIsochoricStress(G) +
                                   (p + dp * (G.determinant() - J0)) * fem::calcCofactor(G));
          },
          F);
      EXPECT_LT(relativeError(toVec(P), P_fd), kFdRelativeTolerance) << "J = " << J0 << ", p = " << p;
      EXPECT_LT(relativeError(A, A_fd), kFdRelativeTolerance) << "J = " << J0 << ", p = " << p;
      Eigen::Matrix3d P_ref;
      Matrix9d A_ref;
      material_->calcIsochoricStressAndTangent(F, &P_ref, &A_ref);
      fem::addVolumetricStressAndTangent(F, J0, p, dp, &P_ref, &A_ref);
      EXPECT_LE(relativeError(P, P_ref), 1e-12) << "J = " << J0 << ", p = " << p;
      EXPECT_LE(relativeError(A, A_ref), 1e-12) << "J = " << J0 << ", p = " << p;
      EXPECT_EQ(A, A.transpose());  // exactly symmetric
    }
  }
  EXPECT_EQ(derivativeChecksRun() - checks_before_, 2 * 3 * static_cast<int>(samples_.size()));
}

TEST_P(UncoupledParts, IsochoricPartDependsOnTheIsochoricDeformationOnly) {
  for (const Eigen::Matrix3d& F : samples_) {
    const double W_iso = material_->calcIsochoricEnergyDensity(F);
    for (double alpha : {0.2, 0.9, 2.5}) {
      EXPECT_NEAR(material_->calcIsochoricEnergyDensity(alpha * F), W_iso,
                  1e-12 * std::max(1.0, std::abs(W_iso)));
    }
    // d/dα W̄(αF) at α = 1 is P̄ : F, which must vanish.
    const Eigen::Matrix3d P_iso = material_->calcIsochoricStress(F);
    EXPECT_LE(std::abs((P_iso.array() * F.array()).sum()), 1e-12 * P_iso.norm() * F.norm());
  }
}

TEST_P(UncoupledParts, TotalIsIsochoricPlusVolumetric) {
  const fem::VolumetricEnergy& U = material_->getVolumetricEnergy();
  for (const Eigen::Matrix3d& F : samples_) {
    const double J = F.determinant();
    EXPECT_NEAR(material_->calcEnergyDensity(F),
                material_->calcIsochoricEnergyDensity(F) + U.calcEnergy(J),
                1e-13 * std::abs(material_->calcEnergyDensity(F)));
    const Eigen::Matrix3d P_expected =
        material_->calcIsochoricStress(F) + U.calcPressure(J) * J * F.inverse().transpose();
    EXPECT_LE(relativeError(material_->calcFirstPiolaStress(F), P_expected), 1e-12);
  }
}

std::vector<MaterialCase> uncoupledMaterials() {
  std::vector<MaterialCase> cases;
  for (const MaterialCase& c : allMaterials()) {
    if (std::dynamic_pointer_cast<const fem::UncoupledMaterial>(c.make())) cases.push_back(c);
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllUncoupledMaterials, UncoupledParts,
                         ::testing::ValuesIn(uncoupledMaterials()),
                         caseName);

// --- Inversion: J ≤ 0 gives non-finite values (the element layer reports the element) ----

TEST(MaterialInversion, HyperelasticMaterialsReturnNonFiniteValuesForJAtMostZero) {
  const Eigen::Matrix3d inverted = Eigen::Vector3d(1.0, 1.0, -0.5).asDiagonal();
  Eigen::Matrix3d collapsed = Eigen::Matrix3d::Identity();
  collapsed(2, 2) = 0;
  for (const MaterialCase& c : allMaterials()) {
    const auto material = c.make();
    if (dynamic_cast<const fem::LinearElasticMaterial*>(material.get())) continue;
    for (const Eigen::Matrix3d& F : {inverted, collapsed}) {
      Eigen::Matrix3d P;
      Matrix9d A;
      material->calcStressAndTangent(F, &P, &A);
      EXPECT_FALSE(std::isfinite(material->calcEnergyDensity(F))) << c.name;
      EXPECT_FALSE(P.allFinite()) << c.name;
      EXPECT_FALSE(A.allFinite()) << c.name;
      EXPECT_FALSE(material->calcFirstPiolaStress(F).allFinite()) << c.name;
    }
  }
}

TEST(MaterialInversion, LinearElasticityIsDefinedForEveryF) {
  const fem::LinearElasticMaterial material(3.0, 0.3);
  const Eigen::Matrix3d inverted = Eigen::Vector3d(1.0, 1.0, -0.5).asDiagonal();
  EXPECT_TRUE(std::isfinite(material.calcEnergyDensity(inverted)));
  EXPECT_TRUE(material.calcFirstPiolaStress(inverted).allFinite());
}

}  // namespace
}  // namespace jawsim::test
