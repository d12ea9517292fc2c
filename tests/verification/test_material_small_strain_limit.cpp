// The finite-strain materials reduce to linear elasticity with the same μ and κ at small
// strain: their tangents at F = I equal Hooke's, and their stresses differ from Hooke's by
// O(δ²) for strains of size δ (so the relative difference falls linearly with δ).

#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "fem_disk/material/material_test_support.h"
#include "jawsim/fem_disk/material/lame.h"
#include "support/finite_difference.h"

namespace jawsim::test {
namespace {

std::vector<MaterialCase> finiteStrainMaterials() {
  std::vector<MaterialCase> cases;
  for (const MaterialCase& c : allMaterials()) {
    if (!dynamic_cast<const fem::LinearElasticMaterial*>(c.make().get())) cases.push_back(c);
  }
  return cases;
}

class SmallStrainLimit : public ::testing::TestWithParam<MaterialCase> {
 protected:
  void SetUp() override {
    material_ = GetParam().make();
    const double mu = material_->getShearModulus();
    const double kappa = material_->getBulkModulus();
    linear_ = std::make_unique<fem::LinearElasticMaterial>(fem::calcYoungsModulus(mu, kappa),
                                                           fem::calcPoissonRatio(mu, kappa));
  }
  std::shared_ptr<const fem::Material> material_;
  std::unique_ptr<fem::LinearElasticMaterial> linear_;
};

TEST_P(SmallStrainLimit, TangentAtRestIsHookes) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const fem::Matrix9d A = material_->calcFirstPiolaTangent(I);
  EXPECT_LE(relativeError(A, linear_->calcFirstPiolaTangent(I)), 1e-12);
  EXPECT_NEAR(linear_->getShearModulus(), material_->getShearModulus(),
              1e-12 * material_->getShearModulus());
  EXPECT_NEAR(linear_->getBulkModulus(), material_->getBulkModulus(),
              1e-12 * material_->getBulkModulus());
}

TEST_P(SmallStrainLimit, StressApproachesHookesLinearly) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  Eigen::Matrix3d direction;
  for (int i = 0; i < 9; ++i) direction(i) = uniform(rng);
  double previous = 0;
  for (double delta : {1e-2, 1e-3, 1e-4}) {
    const Eigen::Matrix3d F = Eigen::Matrix3d::Identity() + delta * direction;
    const double difference = relativeError(material_->calcFirstPiolaStress(F),
                                            linear_->calcFirstPiolaStress(F));
    EXPECT_LT(difference, 20 * delta) << "δ = " << delta;
    if (previous > 0) {
      // O(δ) relative: a tenfold smaller strain cuts the difference about tenfold.
      EXPECT_NEAR(previous / difference, 10.0, 1.5) << "δ = " << delta;
    }
    previous = difference;
  }
}

INSTANTIATE_TEST_SUITE_P(FiniteStrainMaterials, SmallStrainLimit,
                         ::testing::ValuesIn(finiteStrainMaterials()), caseName);

}  // namespace
}  // namespace jawsim::test
