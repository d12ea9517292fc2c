#include "jawsim/fem_disk/solver/umfpack_solver.h"

#include <stdexcept>
#include <string>

#include <umfpack.h>

#include "jawsim/fem_disk/core/error.h"

namespace jawsim::fem {

UmfpackSolver::~UmfpackSolver() {
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
  if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
}

void UmfpackSolver::analyzePattern(const GeneralSparseMatrix& A) {
  JAWSIM_ASSERT(A.isCompressed() && A.rows() == A.cols());
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
  if (symbolic_ != nullptr) umfpack_di_free_symbolic(&symbolic_);
  rows_ = A.rows();
  const int n = static_cast<int>(A.rows());
  const int status = umfpack_di_symbolic(n, n, A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(),
                                         &symbolic_, nullptr, nullptr);
  if (status != UMFPACK_OK) {
    throw std::runtime_error("UMFPACK symbolic analysis failed (status " + std::to_string(status) + ")");
  }
}

bool UmfpackSolver::factorize(const GeneralSparseMatrix& A) {
  JAWSIM_ASSERT(symbolic_ != nullptr && A.rows() == rows_);
  if (numeric_ != nullptr) umfpack_di_free_numeric(&numeric_);
  const int status = umfpack_di_numeric(A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), symbolic_,
                                        &numeric_, nullptr, nullptr);
  if (status == UMFPACK_WARNING_singular_matrix) return false;
  if (status != UMFPACK_OK) {
    throw std::runtime_error("UMFPACK numeric factorisation failed (status " + std::to_string(status) + ")");
  }
  factored_ = &A;
  return true;
}

void UmfpackSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) const {
  JAWSIM_ASSERT(numeric_ != nullptr && factored_ != nullptr && b.size() == rows_);
  x->resize(b.size());
  const int status = umfpack_di_solve(UMFPACK_A, factored_->outerIndexPtr(), factored_->innerIndexPtr(),
                                      factored_->valuePtr(), x->data(), b.data(), numeric_, nullptr, nullptr);
  if (status != UMFPACK_OK) throw std::runtime_error("UMFPACK solve failed (status " + std::to_string(status) + ")");
}

}  // namespace jawsim::fem
