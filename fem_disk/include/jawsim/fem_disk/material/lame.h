#pragma once
/// @file
/// Conversions between the elastic constants of an isotropic linear solid: Young's modulus E,
/// Poisson's ratio ν, shear modulus μ, Lamé's first parameter λ and bulk modulus κ.
/// Formulas: e.g. Bonet & Wood, "Nonlinear Continuum Mechanics for Finite Element Analysis",
/// 2nd ed. 2008, §6.4; any linear-elasticity text table of conversions.

namespace jawsim::fem {

/// μ, λ and κ of one isotropic solid, all in Pa.
struct LameParameters {
  double shear_modulus_pa;  ///< μ = E / (2(1 + ν))
  double lambda_pa;         ///< λ = E ν / ((1 + ν)(1 − 2ν))
  double bulk_modulus_pa;   ///< κ = E / (3(1 − 2ν)) = λ + 2μ/3
};

/// (E [Pa], ν [-]) → (μ, λ, κ). Throws InputError unless E is finite and > 0 and
/// −1 < ν < 0.5 (the range where μ > 0 and κ > 0).
LameParameters calcLameParameters(double youngs_modulus_pa, double poisson_ratio);

/// E = 9κμ / (3κ + μ) [Pa] from μ [Pa] and κ [Pa]. Throws InputError unless both are finite
/// and > 0.
double calcYoungsModulus(double shear_modulus_pa, double bulk_modulus_pa);

/// ν = (3κ − 2μ) / (2(3κ + μ)) [-] from μ [Pa] and κ [Pa]. Throws InputError unless both
/// are finite and > 0. The result lies in (−1, 0.5).
double calcPoissonRatio(double shear_modulus_pa, double bulk_modulus_pa);

}  // namespace jawsim::fem
