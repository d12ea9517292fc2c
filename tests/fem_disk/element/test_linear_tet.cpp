// The linear tetrahedron: shape gradients, force = −∂(V W)/∂x and stiffness = ∂²(V W)/∂x², by
// finite differences.
#include "jawsim/fem_disk/element/linear_tet.h"

#include <random>

#include <gtest/gtest.h>

#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/material/neo_hookean.h"
#include "support/finite_difference.h"

namespace jawsim::fem {
namespace {

using Matrix34d = Eigen::Matrix<double, 3, 4>;

Matrix34d restTet() {
  Matrix34d X;
  X << 0, 1e-3, 0.2e-3, 0.1e-3,  //
      0, 0.1e-3, 1.1e-3, 0.3e-3,  //
      0, 0, 0.1e-3, 0.9e-3;
  return X;
}

Matrix34d deformed(const Matrix34d& X, unsigned seed, double amplitude) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Matrix34d x = X;
  for (int k = 0; k < 12; ++k) x.data()[k] += amplitude * 1e-3 * u(rng);
  return x;
}

Eigen::VectorXd flat(const Matrix34d& x) { return Eigen::Map<const Eigen::VectorXd>(x.data(), 12); }
Matrix34d unflat(const Eigen::VectorXd& v) { return Eigen::Map<const Matrix34d>(v.data()); }

TEST(LinearTet, ShapeGradientsReproduceLinearFields) {
  const Matrix34d X = restTet();
  Matrix43d G;
  const double V = calcTetShapeGradients(X.col(0), X.col(1), X.col(2), X.col(3), &G);
  EXPECT_NEAR(V, (X.col(1) - X.col(0)).dot((X.col(2) - X.col(0)).cross(X.col(3) - X.col(0))) / 6, 1e-24);
  // x = A X + b must give F = A exactly (the element passes the patch test).
  Eigen::Matrix3d A;
  A << 1.1, 0.2, -0.1, 0.05, 0.9, 0.3, -0.2, 0.1, 1.3;
  const Eigen::Vector3d b(0.3, -0.2, 0.1);
  const Matrix34d x = (A * X).colwise() + b;
  EXPECT_LT((calcTetDeformationGradient(x, G) - A).norm(), 1e-12);
  // An inverted tet reports a negative volume.
  EXPECT_LT(calcTetShapeGradients(X.col(0), X.col(2), X.col(1), X.col(3), &G), 0);
}

TEST(LinearTet, ForceIsNegativeEnergyGradientAndStiffnessIsForceJacobian) {
  const Matrix34d X = restTet();
  Matrix43d G;
  const double V = calcTetShapeGradients(X.col(0), X.col(1), X.col(2), X.col(3), &G);
  const MooneyRivlinMaterial mr(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7));
  const NeoHookeanMaterial nh(2.7e6, 0.45);
  const int checks_before = test::derivativeChecksRun();
  for (const Material* material : {static_cast<const Material*>(&mr), static_cast<const Material*>(&nh)}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const Matrix34d x = deformed(X, seed, 0.15);
      const auto energy = [&](const Eigen::VectorXd& q) {
        return V * material->calcEnergyDensity(calcTetDeformationGradient(unflat(q), G));
      };
      const auto force = [&](const Eigen::VectorXd& q) -> Eigen::VectorXd {
        const Eigen::Matrix3d F = calcTetDeformationGradient(unflat(q), G);
        return calcTetInternalForce(material->calcFirstPiolaStress(F), G, V);
      };
      const Eigen::Matrix3d F = calcTetDeformationGradient(x, G);
      Eigen::Matrix3d P;
      Matrix9d A;
      material->calcStressAndTangent(F, &P, &A);
      const Vector12d f = calcTetInternalForce(P, G, V);
      const Matrix12d K = calcTetStiffness(A, G, V);
      EXPECT_LT(test::relativeError(f, -test::calcNumericalGradient(energy, flat(x), 1e-9)), 1e-6) << material->getName();
      EXPECT_LT(test::relativeError(K, -test::calcNumericalJacobian(force, flat(x), 1e-9)), 1e-5) << material->getName();
      EXPECT_LT((K - K.transpose()).norm(), 1e-9 * K.norm());
      // Translation invariance: the nodal forces sum to zero.
      EXPECT_LT((f.segment<3>(0) + f.segment<3>(3) + f.segment<3>(6) + f.segment<3>(9)).norm(), 1e-9 * f.norm());
    }
  }
  EXPECT_EQ(test::derivativeChecksRun() - checks_before, 2 * 2 * 5);
}

}  // namespace
}  // namespace jawsim::fem
