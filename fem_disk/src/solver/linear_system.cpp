#include "jawsim/fem_disk/solver/linear_system.h"

#include <stdexcept>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

void eliminateFixedDofs(const std::vector<char>& is_fixed, SparseMatrix* upper) {
  JAWSIM_ASSERT(static_cast<Eigen::Index>(is_fixed.size()) == upper->rows());
  const int* outer = upper->outerIndexPtr();
  const int* inner = upper->innerIndexPtr();
  double* values = upper->valuePtr();
  for (Eigen::Index col = 0; col < upper->cols(); ++col) {
    for (int k = outer[col]; k < outer[col + 1]; ++k) {
      const int row = inner[k];
      if (is_fixed[col] || is_fixed[row]) values[k] = (row == col) ? 1.0 : 0.0;
    }
  }
}

void SymmetricSolver::solve(const SparseMatrix& upper, const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  if (!cholmod_.isAnalyzed()) cholmod_.analyzePattern(upper);
  if (cholmod_.factorize(upper)) {
    cholmod_.solve(b, x);
    return;
  }
  // Not positive definite: an LU of the full matrix still gives the Newton direction.
  ++fallbacks_;
  const GeneralSparseMatrix full = upper.selfadjointView<Eigen::Upper>();
  UmfpackSolver lu;
  lu.analyzePattern(full);
  if (!lu.factorize(full)) throw std::runtime_error("the system matrix is singular");
  lu.solve(b, x);
}

}  // namespace jawsim::fem
