#include "jawsim/fem_disk/assembly/corotated_stiffness.h"

#include "jawsim/fem_disk/core/error.h"
#include "jawsim/fem_disk/element/linear_tet.h"
#include "jawsim/fem_disk/element/polar_rotation.h"

namespace jawsim::fem {

int calcCorotatedLinearStiffness(const FemModel& model, const Eigen::VectorXd& x, SparseMatrix* K_c) {
  JAWSIM_ASSERT(x.size() == model.numDofs());
  const SparseMatrix& pattern = model.getStiffnessPattern();
  if (K_c->nonZeros() != pattern.nonZeros()) *K_c = pattern;
  Eigen::Map<Eigen::VectorXd>(K_c->valuePtr(), K_c->nonZeros()).setZero();
  const double mu = model.getMaterial().getShearModulus();
  const double lambda = model.getMaterial().getBulkModulus() - 2 * mu / 3;
  const TetMesh& mesh = model.getRestMesh();
  const FemModel::ElementScatter& scatter = model.getElementScatter();
  double* values = K_c->valuePtr();
  Matrix12d K;  // upper node blocks (a ≤ b), the layout ElementScatter reads
  for (int e = 0; e < model.numElements(); ++e) {
    Eigen::Matrix<double, 3, 4> xe;
    for (int a = 0; a < 4; ++a) xe.col(a) = x.segment<3>(3 * mesh.tets(a, e));
    const Matrix43d& G = model.getShapeGradients()[e];
    const Eigen::Matrix3d F = calcTetDeformationGradient(xe, G);
    if (!F.allFinite() || !(F.determinant() > 0)) return e;
    const Eigen::Matrix<double, 3, 4> g_rotated = calcPolarRotation(F) * G.transpose();  // columns ĝ_a
    const double V = model.getRestVolumes()[e];
    for (int b = 0; b < 4; ++b) {
      for (int a = 0; a <= b; ++a) {
        const double g_ab = G.row(a).dot(G.row(b));
        K.block<3, 3>(3 * a, 3 * b) =
            V * (mu * g_ab * Eigen::Matrix3d::Identity() + mu * g_rotated.col(b) * g_rotated.col(a).transpose() +
                 lambda * g_rotated.col(a) * g_rotated.col(b).transpose());
      }
    }
    const int* local = scatter.local.data() + 78 * static_cast<size_t>(e);
    const int* dest = scatter.dest.data() + 78 * static_cast<size_t>(e);
    for (int k = 0; k < 78; ++k) values[dest[k]] += K.data()[local[k]];
  }
  return -1;
}

}  // namespace jawsim::fem
