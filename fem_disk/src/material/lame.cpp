#include "jawsim/fem_disk/material/lame.h"

#include "parameter_checks.h"

namespace jawsim::fem {

LameParameters calcLameParameters(double youngs_modulus_pa, double poisson_ratio) {
  internal::requirePositiveFinite(youngs_modulus_pa, "Young's modulus E", "E", " Pa",
                                  "give E > 0 in Pa");
  internal::requirePoissonRatio(poisson_ratio, "Poisson's ratio ν");
  const double E = youngs_modulus_pa;
  const double nu = poisson_ratio;
  LameParameters lame{};
  lame.shear_modulus_pa = E / (2 * (1 + nu));
  lame.lambda_pa = E * nu / ((1 + nu) * (1 - 2 * nu));
  lame.bulk_modulus_pa = E / (3 * (1 - 2 * nu));
  return lame;
}

namespace {
void checkShearAndBulk(double shear_modulus_pa, double bulk_modulus_pa) {
  internal::requirePositiveFinite(shear_modulus_pa, "shear modulus μ", "μ", " Pa",
                                  "give μ > 0 in Pa");
  internal::requirePositiveFinite(bulk_modulus_pa, "bulk modulus κ", "κ", " Pa",
                                  "give κ > 0 in Pa");
}
}  // namespace

double calcYoungsModulus(double shear_modulus_pa, double bulk_modulus_pa) {
  checkShearAndBulk(shear_modulus_pa, bulk_modulus_pa);
  const double mu = shear_modulus_pa;
  const double kappa = bulk_modulus_pa;
  return 9 * kappa * mu / (3 * kappa + mu);
}

double calcPoissonRatio(double shear_modulus_pa, double bulk_modulus_pa) {
  checkShearAndBulk(shear_modulus_pa, bulk_modulus_pa);
  const double mu = shear_modulus_pa;
  const double kappa = bulk_modulus_pa;
  return (3 * kappa - 2 * mu) / (2 * (3 * kappa + mu));
}

}  // namespace jawsim::fem
