#pragma once
/// @file
/// The hyperelastic material interface: energy density W(F), first Piola–Kirchhoff stress
/// P(F) = ∂W/∂F and its tangent A(F) = ∂P/∂F. A material object holds only its (immutable)
/// parameters; the per-point kinematics are its argument F.

#include <memory>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>        // determinants and inverses

namespace jawsim::fem {

using Matrix9d = Eigen::Matrix<double, 9, 9>;

/// Index of F(i, j) in the column-major vectorisation vec(F) used by the 9×9 tangent:
/// A(vecIndex(i, j), vecIndex(k, l)) = ∂P_ij / ∂F_kl.
constexpr int vecIndex(int i, int j) { return i + 3 * j; }

/// A hyperelastic material. All quantities are per unit reference volume: W in J/m³ (= Pa),
/// P in Pa, A in Pa. Implementations are immutable and thread-safe.
class Material {
 public:
  virtual ~Material() = default;

  /// A short name for messages and output ("mooney-rivlin", ...).
  virtual std::string getName() const = 0;

  /// Strain energy density W(F) [J/m³]. F is the deformation gradient (dimensionless).
  virtual double calcEnergyDensity(const Eigen::Matrix3d& F) const = 0;

  /// First Piola–Kirchhoff stress P = ∂W/∂F [Pa].
  virtual Eigen::Matrix3d calcFirstPiolaStress(const Eigen::Matrix3d& F) const = 0;

  /// Tangent A = ∂P/∂F [Pa], laid out as documented at `vecIndex`. Symmetric (A = ∂²W/∂F²).
  virtual Matrix9d calcFirstPiolaTangent(const Eigen::Matrix3d& F) const = 0;

  /// P and A together; materials override this to share the kinematics (the hot path of
  /// assembly). The default calls the two functions above.
  virtual void calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                    Matrix9d* A) const {
    *P = calcFirstPiolaStress(F);
    *A = calcFirstPiolaTangent(F);
  }

  /// W, P and A together [J/m³, Pa, Pa]: the assembly's force-and-stiffness path, one
  /// material call per element. Returns W; P and A as `calcStressAndTangent`. Materials
  /// override it to share the kinematics (W then equals `calcEnergyDensity(F)` up to
  /// rounding; the uncoupled materials' energies agree bitwise). The default calls
  /// `calcStressAndTangent` and `calcEnergyDensity`.
  virtual double calcEnergyStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                            Matrix9d* A) const {
    calcStressAndTangent(F, P, A);
    return calcEnergyDensity(F);
  }

  /// Small-strain shear modulus μ [Pa] and bulk modulus κ [Pa] at F = I, for time-step and
  /// wave-speed estimates and for reporting.
  virtual double getShearModulus() const = 0;
  virtual double getBulkModulus() const = 0;
};

}  // namespace jawsim::fem
