#include "jawsim/fem_disk/post/stress_measures.h"

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Eigenvalues>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

namespace {

void requireFinite(const Eigen::Matrix3d& m, const char* function, const char* name) {
  if (m.allFinite()) return;
  std::ostringstream problem;
  problem << name << " has a non-finite entry: [" << m.row(0) << "; " << m.row(1) << "; " << m.row(2)
          << "]";
  throw InputError(function, problem.str(),
                   "check the element this stress came from: it has diverged or inverted");
}

}  // namespace

Eigen::Matrix3d calcCauchyStress(const Eigen::Matrix3d& P, const Eigen::Matrix3d& F) {
  requireFinite(P, "calcCauchyStress", "P");
  requireFinite(F, "calcCauchyStress", "F");
  const double J = F.determinant();
  if (!(J > 0.0)) {
    std::ostringstream problem;
    problem << "det F = " << J << " ≤ 0: the element is inverted or degenerate";
    throw InputError("calcCauchyStress", problem.str(),
                     "only deformations with det F > 0 have a Cauchy stress; cut the step");
  }
  return P * F.transpose() / J;
}

double calcVonMisesStress(const Eigen::Matrix3d& sigma) {
  requireFinite(sigma, "calcVonMisesStress", "sigma");
  const Eigen::Matrix3d symmetric = 0.5 * (sigma + sigma.transpose());
  const Eigen::Matrix3d deviator = symmetric - symmetric.trace() / 3.0 * Eigen::Matrix3d::Identity();
  return std::sqrt(1.5 * deviator.squaredNorm());
}

Eigen::Vector3d calcPrincipalStresses(const Eigen::Matrix3d& sigma) {
  requireFinite(sigma, "calcPrincipalStresses", "sigma");
  const Eigen::Matrix3d symmetric = 0.5 * (sigma + sigma.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric, Eigen::EigenvaluesOnly);
  JAWSIM_ASSERT(solver.info() == Eigen::Success);
  const Eigen::Vector3d ascending = solver.eigenvalues();
  return Eigen::Vector3d(ascending[2], ascending[1], ascending[0]);
}

double calcMaxPrincipalStress(const Eigen::Matrix3d& sigma) { return calcPrincipalStresses(sigma)[0]; }

double calcMaxAbsPrincipalStress(const Eigen::Matrix3d& sigma) {
  return calcMaxAbsOfPrincipalStresses(calcPrincipalStresses(sigma));
}

double calcMaxAbsOfPrincipalStresses(const Eigen::Vector3d& principal_descending) {
  const Eigen::Vector3d& p = principal_descending;
  return std::abs(p[2]) > std::abs(p[0]) ? p[2] : p[0];
}

}  // namespace jawsim::fem
