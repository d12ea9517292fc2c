#pragma once
/// @file
/// Stress measures for output and reporting: Cauchy stress from the first Piola–Kirchhoff
/// stress, von Mises equivalent stress and principal stresses. All stresses in Pa.
///
/// Bad input: every function throws InputError when its argument holds a NaN or an infinity
/// (a diverged or inverted element must not turn into a quiet NaN in an output field), and
/// `calcCauchyStress` also when det F ≤ 0 (an inverted element has no Cauchy stress). The
/// messages name the function; a caller looping over elements should catch and add the element.

#include <Eigen/Core>

namespace jawsim::fem {

/// Cauchy (true) stress σ = P Fᵀ / J with J = det F [Pa], from the first Piola–Kirchhoff
/// stress P [Pa] and the deformation gradient F (dimensionless). (Holzapfel 2000, "Nonlinear
/// Solid Mechanics", eq. 3.8.) For a hyperelastic P = ∂W/∂F this σ is symmetric up to rounding;
/// it is returned as computed, not symmetrised, so an asymmetry reveals a wrong P.
/// @throws InputError if P or F is not finite or J ≤ 0.
Eigen::Matrix3d calcCauchyStress(const Eigen::Matrix3d& P, const Eigen::Matrix3d& F);

/// von Mises equivalent stress σ_vm = √(3/2 s:s) [Pa], s the deviator of sym(σ) =
/// (σ + σᵀ)/2, i.e. √(½[(σ11−σ22)² + (σ22−σ33)² + (σ33−σ11)²] + 3(σ12² + σ23² + σ31²)).
/// Uniaxial stress σ gives |σ|, pure shear τ gives √3 |τ|, a hydrostatic state gives 0.
/// @throws InputError if sigma is not finite.
double calcVonMisesStress(const Eigen::Matrix3d& sigma);

/// Principal stresses of sym(σ) [Pa], in descending order (σ1 ≥ σ2 ≥ σ3). Uses Eigen's
/// iterative symmetric eigen-solver (tridiagonalisation + implicit QR), which stays accurate to
/// about 1e-15 ‖σ‖ even for repeated eigenvalues, where the closed-form (trigonometric) solution
/// loses digits.
/// @throws InputError if sigma is not finite.
Eigen::Vector3d calcPrincipalStresses(const Eigen::Matrix3d& sigma);

/// The largest principal stress σ1 of sym(σ) [Pa] (tension positive), as reported for the
/// disk. @throws InputError if sigma is not finite.
double calcMaxPrincipalStress(const Eigen::Matrix3d& sigma);

/// The principal stress of sym(σ) with the largest magnitude, with its sign [Pa]: σ1 or σ3,
/// whichever has the larger |σ_i| (σ1 on a tie). This is ArtiSynth's "MAP stress" (maximum
/// absolute principal stress, FemNode3d.getMAPStress), the principal-stress colour map of the
/// lineage's software: in a compressed disk it is the largest compression, negative.
/// @throws InputError if sigma is not finite.
double calcMaxAbsPrincipalStress(const Eigen::Matrix3d& sigma);

/// The same from principal stresses already computed, in descending order
/// (calcPrincipalStresses) [Pa].
double calcMaxAbsOfPrincipalStresses(const Eigen::Vector3d& principal_descending);

}  // namespace jawsim::fem
