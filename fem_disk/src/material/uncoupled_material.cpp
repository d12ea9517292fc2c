#include "jawsim/fem_disk/material/uncoupled_material.h"

#include <limits>

#include "jawsim/fem_disk/material/volumetric_stress.h"

namespace jawsim::fem {

namespace {
constexpr double kNotANumber = std::numeric_limits<double>::quiet_NaN();
}  // namespace

Eigen::Matrix3d UncoupledMaterial::calcIsochoricStress(const Eigen::Matrix3d& F) const {
  Eigen::Matrix3d P;
  Matrix9d A;
  calcIsochoricStressAndTangent(F, &P, &A);
  return P;
}

double UncoupledMaterial::calcEnergyDensity(const Eigen::Matrix3d& F) const {
  const double J = F.determinant();
  if (!(J > 0)) return kNotANumber;
  return calcIsochoricEnergyDensity(F) + volumetric_.calcEnergy(J);
}

Eigen::Matrix3d UncoupledMaterial::calcFirstPiolaStress(const Eigen::Matrix3d& F) const {
  const Eigen::Matrix3d H = calcCofactor(F);
  const double J = F.col(0).dot(H.col(0));
  if (!(J > 0)) return Eigen::Matrix3d::Constant(kNotANumber);
  return calcIsochoricStress(F) + volumetric_.calcPressure(J) * H;
}

Matrix9d UncoupledMaterial::calcFirstPiolaTangent(const Eigen::Matrix3d& F) const {
  Eigen::Matrix3d P;
  Matrix9d A;
  calcStressAndTangent(F, &P, &A);
  return A;
}

double UncoupledMaterial::calcIsochoricEnergyStressAndTangent(const Eigen::Matrix3d& F,
                                                              double pressure,
                                                              double pressure_derivative,
                                                              Eigen::Matrix3d* P,
                                                              Matrix9d* A) const {
  const double J = F.determinant();
  if (!(J > 0)) {
    P->setConstant(kNotANumber);
    A->setConstant(kNotANumber);
    return kNotANumber;
  }
  calcIsochoricStressAndTangent(F, P, A);
  addVolumetricStressAndTangent(F, J, pressure, pressure_derivative, P, A);
  return calcIsochoricEnergyDensity(F);
}

void UncoupledMaterial::calcStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                             Matrix9d* A) const {
  calcEnergyStressAndTangent(F, P, A);
}

double UncoupledMaterial::calcEnergyStressAndTangent(const Eigen::Matrix3d& F, Eigen::Matrix3d* P,
                                                     Matrix9d* A) const {
  // J ≤ 0: the isochoric call returns NaN and fills P and A with NaN (U and U' are NaN too).
  const double J = F.determinant();
  // The same sum, in the same order, as calcEnergyDensity: equal bitwise.
  return calcIsochoricEnergyStressAndTangent(F, volumetric_.calcPressure(J),
                                             volumetric_.calcPressureDerivative(J), P, A) +
         volumetric_.calcEnergy(J);
}

}  // namespace jawsim::fem
