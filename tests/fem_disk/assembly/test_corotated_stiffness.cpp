// The corotated linear stiffness: at rest it is the small-strain tangent of the material's
// moduli, it turns with a rigid rotation, it stays positive semi-definite under compression
// (where the Mooney-Rivlin tangent does not), and rigid translations are in its null space.
#include "jawsim/fem_disk/assembly/corotated_stiffness.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/material/lame.h"
#include "jawsim/fem_disk/material/linear_elastic.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"

namespace jawsim::fem {
namespace {

constexpr double kC1 = 9e5, kC2 = 9e2, kKappa = 9e7;

FemModel block(std::shared_ptr<const Material> material) {
  return FemModel(makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(4e-3, 3e-3, 2e-3), Eigen::Vector3i(2, 2, 1)),
                  std::move(material), {}, "block");
}

FemModel diskBlock() {
  return block(std::make_shared<MooneyRivlinMaterial>(kC1, kC2, VolumetricEnergy(VolumetricLaw::kQuadratic, kKappa)));
}

Eigen::MatrixXd dense(const SparseMatrix& upper) { return Eigen::MatrixXd(SparseMatrix(upper.selfadjointView<Eigen::Upper>())); }

Eigen::MatrixXd corotated(const FemModel& model, const Eigen::VectorXd& x) {
  SparseMatrix K;
  EXPECT_EQ(calcCorotatedLinearStiffness(model, x, &K), -1);
  return dense(K);
}

TEST(CorotatedStiffness, AtRestIsTheSmallStrainTangentOfTheMaterialModuli) {
  const FemModel model = diskBlock();
  const double mu = 2 * (kC1 + kC2);
  ASSERT_DOUBLE_EQ(model.getMaterial().getShearModulus(), mu);
  const FemModel linear = block(std::make_shared<LinearElasticMaterial>(calcYoungsModulus(mu, kKappa),
                                                                        calcPoissonRatio(mu, kKappa)));
  FemData data(linear);
  calcFemState(linear, linear.getRestPositions(), AssemblyOutput::kForceAndStiffness, &data);
  const Eigen::MatrixXd K_linear = dense(data.stiffness);
  EXPECT_LT((corotated(model, model.getRestPositions()) - K_linear).norm(), 1e-9 * K_linear.norm());
  // ... and the Mooney-Rivlin tangent at rest, to the rounding of its own evaluation.
  FemData mr(model);
  calcFemState(model, model.getRestPositions(), AssemblyOutput::kForceAndStiffness, &mr);
  EXPECT_LT((dense(mr.stiffness) - K_linear).norm(), 1e-8 * K_linear.norm());
}

TEST(CorotatedStiffness, TurnsWithARigidRotationOfADeformedBody) {
  const FemModel model = diskBlock();
  Eigen::VectorXd x = model.getRestPositions();
  for (Eigen::Index n = 0; n < x.size() / 3; ++n) x.segment<3>(3 * n) = Eigen::Vector3d(0.8, 1.1, 0.9).asDiagonal() * x.segment<3>(3 * n);
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(1.3, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.01, -0.02, 0.005);
  Eigen::VectorXd x_turned = x;
  Eigen::MatrixXd Q_hat = Eigen::MatrixXd::Zero(x.size(), x.size());
  for (Eigen::Index n = 0; n < x.size() / 3; ++n) {
    x_turned.segment<3>(3 * n) = Q * x.segment<3>(3 * n) + t;
    Q_hat.block<3, 3>(3 * n, 3 * n) = Q;
  }
  const Eigen::MatrixXd K = corotated(model, x);
  const Eigen::MatrixXd expected = Q_hat * K * Q_hat.transpose();
  EXPECT_LT((corotated(model, x_turned) - expected).norm(), 1e-10 * K.norm());
}

TEST(CorotatedStiffness, AnUndeformedTurnedBodyDoesNotResistSpinning) {
  const FemModel model = diskBlock();
  const Eigen::Matrix3d Q = Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.3, 1, -0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d omega(2, -1, 3);  // rad/s
  Eigen::VectorXd x = model.getRestPositions(), v(x.size());
  for (Eigen::Index n = 0; n < x.size() / 3; ++n) {
    x.segment<3>(3 * n) = Q * x.segment<3>(3 * n);
    v.segment<3>(3 * n) = omega.cross(x.segment<3>(3 * n));
  }
  const Eigen::MatrixXd K = corotated(model, x);
  EXPECT_LT((K * v).norm(), 1e-10 * K.norm() * v.norm());
}

TEST(CorotatedStiffness, StaysPositiveSemiDefiniteWhereTheTangentIsIndefinite) {
  const FemModel model = diskBlock();
  // 40 % axial compression with a shear: the geometric stiffness of the compressive stress
  // makes the Mooney-Rivlin tangent indefinite.
  Eigen::VectorXd x = model.getRestPositions();
  for (Eigen::Index n = 0; n < x.size() / 3; ++n) {
    const Eigen::Vector3d X = x.segment<3>(3 * n);
    x.segment<3>(3 * n) = Eigen::Vector3d(0.6 * X.x() + 0.3 * X.z(), 1.25 * X.y(), 1.25 * X.z());
  }
  FemData data(model);
  calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
  ASSERT_EQ(data.first_invalid_element, -1);
  const Eigen::MatrixXd K_tangent = dense(data.stiffness);
  const double tangent_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K_tangent).eigenvalues().minCoeff();
  EXPECT_LT(tangent_min, -1e-6 * K_tangent.norm()) << "the test's deformation should make the tangent indefinite";
  const Eigen::MatrixXd K = corotated(model, x);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(K).eigenvalues().minCoeff(), -1e-12 * K.norm());
  // Rigid translations are in its null space.
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(x.size());
    for (Eigen::Index n = 0; n < x.size() / 3; ++n) v[3 * n + axis] = 1;
    EXPECT_LT((K * v).norm(), 1e-12 * K.norm() * v.norm());
  }
}

TEST(CorotatedStiffness, NamesAnInvertedElement) {
  const FemModel model = diskBlock();
  Eigen::VectorXd x = model.getRestPositions();
  for (Eigen::Index n = 0; n < x.size() / 3; ++n) x[3 * n + 2] *= -1;  // a mirror inverts every tet
  SparseMatrix K;
  EXPECT_EQ(calcCorotatedLinearStiffness(model, x, &K), 0);
}

}  // namespace
}  // namespace jawsim::fem
