#include "jawsim/fem_disk/element/linear_tet.h"

#include <Eigen/LU>

namespace jawsim::fem {

double calcTetShapeGradients(const Eigen::Vector3d& X0, const Eigen::Vector3d& X1,
                             const Eigen::Vector3d& X2, const Eigen::Vector3d& X3,
                             Matrix43d* grad_N) {
  Eigen::Matrix3d Dm;
  Dm << X1 - X0, X2 - X0, X3 - X0;
  const double det = Dm.determinant();
  const double volume = det / 6.0;
  if (!(volume > 0)) return volume;
  // F = Ds Dm⁻¹ = Σ_a x_a ⊗ ∇N_a: rows 1..3 of ∇N are the rows of Dm⁻¹, row 0 closes the sum.
  const Eigen::Matrix3d Dm_inv = Dm.inverse();
  grad_N->row(0) = -Dm_inv.colwise().sum();
  grad_N->bottomRows<3>() = Dm_inv;
  return volume;
}

Vector12d calcTetInternalForce(const Eigen::Matrix3d& P, const Matrix43d& grad_N, double V) {
  const Eigen::Matrix<double, 3, 4> f = -V * P * grad_N.transpose();
  return Eigen::Map<const Vector12d>(f.data());
}

void calcTetStiffnessUpper(const Matrix9d& A, const Matrix43d& grad_N, double V, Matrix12d* K) {
  // K(3a+i, 3b+k) = V Σ_j ∇N_aj Σ_l A(i+3j, k+3l) ∇N_bl. Column by column: ag(i+3j) =
  // Σ_l A(i+3j, k+3l) ∇N_bl is column 3b+k of A (I ⊗ ∇Nᵀ), and the rows 3a..3a+2 of column
  // 3b+k of K are Σ_j ag(3j..3j+2) V ∇N_aj, for the blocks a ≤ b only: ~600 multiply-adds
  // instead of the 2300 of Bᵀ A B with a dense B, all on contiguous memory.
  const Eigen::Matrix<double, 3, 4> VGt = V * grad_N.transpose();
  for (int b = 0; b < 4; ++b) {
    for (int k = 0; k < 3; ++k) {
      const Eigen::Matrix<double, 9, 1> ag =
          A.col(k) * grad_N(b, 0) + A.col(k + 3) * grad_N(b, 1) + A.col(k + 6) * grad_N(b, 2);
      double* column = K->data() + 12 * (3 * b + k);
      for (int a = 0; a <= b; ++a) {
        Eigen::Map<Eigen::Vector3d>(column + 3 * a) = VGt(0, a) * ag.segment<3>(0) +
                                                      VGt(1, a) * ag.segment<3>(3) +
                                                      VGt(2, a) * ag.segment<3>(6);
      }
    }
  }
}

Matrix12d calcTetStiffness(const Matrix9d& A, const Matrix43d& grad_N, double V) {
  Matrix12d K;
  calcTetStiffnessUpper(A, grad_N, V, &K);
  for (int a = 1; a < 4; ++a) {
    for (int b = 0; b < a; ++b) K.block<3, 3>(3 * a, 3 * b) = K.block<3, 3>(3 * b, 3 * a).transpose();
  }
  return K;
}

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}
}  // namespace

Vector12d calcTetVolumeGradient(const Eigen::Matrix<double, 3, 4>& x) {
  // v = (x1−x0)·((x2−x0)×(x3−x0))/6; ∂v/∂x_a is the outward area vector of the opposite face / 3.
  const Eigen::Vector3d e1 = x.col(1) - x.col(0), e2 = x.col(2) - x.col(0), e3 = x.col(3) - x.col(0);
  Vector12d g;
  g.segment<3>(3) = e2.cross(e3) / 6.0;
  g.segment<3>(6) = e3.cross(e1) / 6.0;
  g.segment<3>(9) = e1.cross(e2) / 6.0;
  g.segment<3>(0) = -(g.segment<3>(3) + g.segment<3>(6) + g.segment<3>(9));
  return g;
}

Matrix12d calcTetVolumeHessian(const Eigen::Matrix<double, 3, 4>& x) {
  // In the edge variables e_k = x_k − x0: v = e1·(e2×e3)/6 is trilinear, so
  // ∂²v/∂e1∂e2 = −[e3]×/6, ∂²v/∂e2∂e3 = −[e1]×/6, ∂²v/∂e3∂e1 = −[e2]×/6, and the x0 rows
  // follow from translation invariance (each row and column block sums to zero).
  const Eigen::Vector3d e1 = x.col(1) - x.col(0), e2 = x.col(2) - x.col(0), e3 = x.col(3) - x.col(0);
  Eigen::Matrix<double, 9, 9> He = Eigen::Matrix<double, 9, 9>::Zero();
  He.block<3, 3>(0, 3) = -skew(e3) / 6.0;
  He.block<3, 3>(3, 6) = -skew(e1) / 6.0;
  He.block<3, 3>(6, 0) = -skew(e2) / 6.0;
  He.block<3, 3>(3, 0) = He.block<3, 3>(0, 3).transpose();
  He.block<3, 3>(6, 3) = He.block<3, 3>(3, 6).transpose();
  He.block<3, 3>(0, 6) = He.block<3, 3>(6, 0).transpose();
  Matrix12d H = Matrix12d::Zero();
  H.bottomRightCorner<9, 9>() = He;
  for (int b = 1; b < 4; ++b) {
    Eigen::Matrix3d col_sum = Eigen::Matrix3d::Zero();
    for (int a = 1; a < 4; ++a) col_sum += H.block<3, 3>(3 * a, 3 * b);
    H.block<3, 3>(0, 3 * b) = -col_sum;
    H.block<3, 3>(3 * b, 0) = -col_sum.transpose();
  }
  Eigen::Matrix3d corner = Eigen::Matrix3d::Zero();
  for (int b = 1; b < 4; ++b) corner += H.block<3, 3>(0, 3 * b);
  H.block<3, 3>(0, 0) = -corner;
  return H;
}

}  // namespace jawsim::fem
