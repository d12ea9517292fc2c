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

}  // namespace jawsim::fem
