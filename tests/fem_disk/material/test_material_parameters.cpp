// Bad material parameters are rejected with an InputError that names the parameter, shows
// the value and says what to give; good ones give the documented moduli.

#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/material/lame.h"
#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/neo_hookean.h"

namespace jawsim::test {
namespace {

using fem::InputError;
using fem::VolumetricEnergy;
using fem::VolumetricLaw;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Runs `make`, expects an InputError, and checks that its message contains every fragment.
void expectInputError(const std::function<void()>& make,
                      const std::vector<std::string>& fragments) {
  try {
    make();
    ADD_FAILURE() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const std::string& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "'" << fragment << "' missing from: " << message;
    }
    EXPECT_FALSE(e.fix().empty()) << message;
  }
}

template <class Material>
void expectYoungPoissonChecks(const std::string& class_name) {
  expectInputError([] { Material(-1.0, 0.3); },
                   {class_name, "Young's modulus E", "E = -1 Pa", "E > 0"});
  expectInputError([] { Material(0.0, 0.3); }, {class_name, "E = 0 Pa"});
  expectInputError([] { Material(kNaN, 0.3); }, {class_name, "E = nan Pa"});
  expectInputError([] { Material(kInf, 0.3); }, {class_name, "E = inf Pa"});
  expectInputError([] { Material(1e6, 0.5); },
                   {class_name, "Poisson's ratio ν", "ν = 0.5", "(−1, 0.5)", "ν = 0.49"});
  expectInputError([] { Material(1e6, 0.7); }, {"ν = 0.7"});
  expectInputError([] { Material(1e6, -1.0); }, {"ν = -1"});
  expectInputError([] { Material(1e6, kNaN); }, {"ν = nan"});
}

TEST(MaterialParameters, LinearElasticRejectsBadYoungsModulusAndPoissonRatio) {
  expectYoungPoissonChecks<fem::LinearElasticMaterial>("LinearElasticMaterial");
}

TEST(MaterialParameters, NeoHookeanRejectsBadYoungsModulusAndPoissonRatio) {
  expectYoungPoissonChecks<fem::NeoHookeanMaterial>("NeoHookeanMaterial");
}

TEST(MaterialParameters, MooneyRivlinRejectsBadCoefficients) {
  const VolumetricEnergy U(VolumetricLaw::kLogarithmic, 9e7);
  expectInputError([&] { fem::MooneyRivlinMaterial(-9e5, 9e2, U); },
                   {"MooneyRivlinMaterial: C1", "C1 = -900000 Pa", "C1 ≥ 0"});
  expectInputError([&] { fem::MooneyRivlinMaterial(9e5, -1.5, U); },
                   {"MooneyRivlinMaterial: C2", "C2 = -1.5 Pa", "C2 ≥ 0"});
  expectInputError([&] { fem::MooneyRivlinMaterial(0.0, 0.0, U); },
                   {"C1 + C2", "zero shear modulus", "C1 + C2 > 0"});
  expectInputError([&] { fem::MooneyRivlinMaterial(kNaN, 9e2, U); }, {"C1 = nan Pa"});
  expectInputError([&] { fem::MooneyRivlinMaterial(9e5, kInf, U); }, {"C2 = inf Pa"});
  expectInputError([&] { fem::MooneyRivlinMaterial(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 0.0)); },
                   {"bulk modulus κ", "κ = 0 Pa", "κ > 0"});
  expectInputError([&] { fem::MooneyRivlinMaterial(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, -9e7)); },
                   {"κ = -90000000 Pa"});
}

TEST(MaterialParameters, ValidParametersGiveTheDocumentedModuli) {
  const fem::MooneyRivlinMaterial disk(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
  EXPECT_EQ(disk.getC1(), 9e5);
  EXPECT_EQ(disk.getC2(), 9e2);
  EXPECT_DOUBLE_EQ(disk.getShearModulus(), 2 * (9e5 + 9e2));
  EXPECT_EQ(disk.getBulkModulus(), 9e7);
  EXPECT_EQ(disk.getName(), "mooney-rivlin");
  // Boundary values that are allowed: one coefficient zero.
  EXPECT_NO_THROW(fem::MooneyRivlinMaterial(0.0, 1.0, VolumetricEnergy(VolumetricLaw::kQuadratic, 1.0)));
  EXPECT_NO_THROW(fem::MooneyRivlinMaterial(1.0, 0.0, VolumetricEnergy(VolumetricLaw::kQuadratic, 1.0)));

  const fem::NeoHookeanMaterial nh(2.6e6, 0.3);
  EXPECT_DOUBLE_EQ(nh.getShearModulus(), 1e6);
  EXPECT_DOUBLE_EQ(nh.getLameLambda(), 1.5e6);
  EXPECT_DOUBLE_EQ(nh.getBulkModulus(), 2.6e6 / (3 * 0.4));
  EXPECT_EQ(nh.getName(), "neo-hookean");
  const fem::LinearElasticMaterial le(2.6e6, 0.3);
  EXPECT_DOUBLE_EQ(le.getShearModulus(), 1e6);
  EXPECT_EQ(le.getYoungsModulus(), 2.6e6);
  EXPECT_EQ(le.getPoissonRatio(), 0.3);
  EXPECT_EQ(le.getName(), "linear-elastic");
  // Auxetic and nearly incompressible ν are fine.
  EXPECT_NO_THROW(fem::LinearElasticMaterial(1.0, -0.99));
  EXPECT_NO_THROW(fem::NeoHookeanMaterial(1.0, 0.4999));
}

TEST(LameConversions, RoundTripAndKnownValues) {
  const fem::LameParameters lame = fem::calcLameParameters(2.6e6, 0.3);
  EXPECT_DOUBLE_EQ(lame.shear_modulus_pa, 1e6);
  EXPECT_DOUBLE_EQ(lame.lambda_pa, 1.5e6);
  EXPECT_DOUBLE_EQ(lame.bulk_modulus_pa, lame.lambda_pa + 2 * lame.shear_modulus_pa / 3);
  for (double nu : {-0.9, -0.2, 0.0, 0.25, 0.45, 0.49, 0.4999}) {
    const fem::LameParameters p = fem::calcLameParameters(7.0, nu);
    EXPECT_NEAR(fem::calcYoungsModulus(p.shear_modulus_pa, p.bulk_modulus_pa), 7.0, 1e-12);
    EXPECT_NEAR(fem::calcPoissonRatio(p.shear_modulus_pa, p.bulk_modulus_pa), nu, 1e-12);
  }
  // The paper's disk: μ = 2(C1 + C2) = 1.8018e6 Pa, κ = 9e7 Pa → ν ≈ 0.49.
  EXPECT_NEAR(fem::calcPoissonRatio(1.8018e6, 9e7), 0.4901, 1e-4);
}

TEST(LameConversions, RejectBadInput) {
  expectInputError([] { fem::calcLameParameters(-3.0, 0.3); }, {"E = -3 Pa"});
  expectInputError([] { fem::calcLameParameters(3.0, 0.5); }, {"ν = 0.5"});
  expectInputError([] { fem::calcYoungsModulus(0.0, 1.0); }, {"shear modulus μ", "μ = 0 Pa"});
  expectInputError([] { fem::calcPoissonRatio(1.0, kNaN); }, {"bulk modulus κ", "κ = nan Pa"});
}

}  // namespace
}  // namespace jawsim::test
