#include "jawsim/fem_disk/contact/elastic_foundation_law.h"

#include <cmath>
#include <limits>

#include "../material/parameter_checks.h"
#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

void validateElasticFoundationParameters(const ElasticFoundationParameters& parameters,
                                         const std::string& where) {
  internal::requirePositiveFinite(parameters.youngs_modulus_pa, where + ": Young's modulus",
                                  "E", " Pa", "give the cartilage's E in Pa (Sagl et al. 2019: 2.7e6)");
  internal::requirePoissonRatio(parameters.poissons_ratio, where + ": Poisson's ratio");
  internal::requirePositiveFinite(parameters.thickness_m, where + ": thickness", "h", " m",
                                  "give the layer thickness in m (Sagl et al. 2019: 0.4e-3)");
  internal::requireNonNegativeFinite(parameters.damping_n_s_per_m, where + ": damping", "D",
                                     " N·s/m", "give the damping per contact node in N·s/m (lineage: 175)");
  JAWSIM_THROW_UNLESS(std::isfinite(parameters.clamp_epsilon) && parameters.clamp_epsilon > 0 &&
                          parameters.clamp_epsilon < 1,
                      where + ": clamp ε",
                      "ε = " + internal::formatParameterValue(parameters.clamp_epsilon) +
                          " is outside the open interval (0, 1)",
                      "give 0 < ε < 1 (default 0.01: the log law holds up to d = 0.99 h)");
}

double calcFoundationModulus(double youngs_modulus_pa, double poissons_ratio) {
  internal::requirePositiveFinite(youngs_modulus_pa, "calcFoundationModulus: Young's modulus", "E",
                                  " Pa", "give E > 0 in Pa");
  internal::requirePoissonRatio(poissons_ratio, "calcFoundationModulus: Poisson's ratio");
  const double nu = poissons_ratio;
  return (1 - nu) * youngs_modulus_pa / ((1 + nu) * (1 - 2 * nu));
}

ElasticFoundationLaw::ElasticFoundationLaw(const ElasticFoundationParameters& parameters,
                                           const std::string& where)
    : parameters_(parameters) {
  validateElasticFoundationParameters(parameters, where);
  modulus_ = calcFoundationModulus(parameters.youngs_modulus_pa, parameters.poissons_ratio);
  const double h = parameters.thickness_m;
  const double eps = parameters.clamp_epsilon;
  clamp_penetration_ = (1 - eps) * h;
  clamp_pressure_ = -modulus_ * std::log(eps);
  clamp_slope_ = modulus_ / (eps * h);
}

double ElasticFoundationLaw::calcPressure(double d) const {
  if (!(d > 0)) return 0.0;
  if (d <= clamp_penetration_) return -modulus_ * std::log1p(-d / parameters_.thickness_m);
  return clamp_pressure_ + clamp_slope_ * (d - clamp_penetration_);
}

double ElasticFoundationLaw::calcPressureSlope(double d) const {
  if (!(d > 0)) return 0.0;
  if (d <= clamp_penetration_) return modulus_ / (parameters_.thickness_m - d);
  return clamp_slope_;
}

ElasticFoundationResponse ElasticFoundationLaw::calcResponse(double d, double area_m2) const {
  ElasticFoundationResponse r;
  r.pressure_pa = calcPressure(d);
  r.slope_pa_per_m = calcPressureSlope(d);
  r.force_n = area_m2 * r.pressure_pa;
  r.stiffness_n_per_m = area_m2 * r.slope_pa_per_m;
  r.compliance_m_per_n =
      r.stiffness_n_per_m > 0 ? 1.0 / r.stiffness_n_per_m : std::numeric_limits<double>::infinity();
  r.clamped = d > clamp_penetration_;
  return r;
}

double ElasticFoundationLaw::calcEnergyDensity(double d) const {
  if (!(d > 0)) return 0.0;
  const double h = parameters_.thickness_m;
  // ∫₀ˣ −K ln(1 − s/h) ds = K [(h − x) ln(1 − x/h) + x].
  auto log_energy = [&](double x) { return modulus_ * ((h - x) * std::log1p(-x / h) + x); };
  if (d <= clamp_penetration_) return log_energy(d);
  const double e = d - clamp_penetration_;
  return log_energy(clamp_penetration_) + clamp_pressure_ * e + 0.5 * clamp_slope_ * e * e;
}

}  // namespace jawsim::fem
