#include "jawsim/fem_disk/solver/cholmod_solver.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <vector>

#include <cholmod.h>

#ifdef JAWSIM_HAVE_OPENMP
#include <omp.h>
#endif

#include "jawsim/fem_disk/core/error.h"
#include "supernodal_solve.h"

namespace jawsim::fem {
namespace {

// OpenBLAS's own threads make CHOLMOD slower, not faster, on FEM systems of this size (≈10k
// DOF) with 2 cores: the supernodes are small, and the threads spin on futexes (measured:
// the disk demo ran 3.5× slower with 2 OpenBLAS threads on this machine). jawsim parallelises
// over elements and disks instead, so it asks the BLAS for one thread, unless the user set
// OPENBLAS_NUM_THREADS. Found at run time: the BLAS behind libblas.so.3 may not be OpenBLAS.
void useSingleThreadedBlas() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("OPENBLAS_NUM_THREADS") != nullptr) return;
    using SetThreads = void (*)(int);
    if (auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(1);
  });
}

// Debian's CHOLMOD 3 runs its supernodal loops on a compile-time team of 4 OpenMP threads,
// whatever OMP_NUM_THREADS says. On 2 cores they spin against each other: a numeric
// factorisation of the 12k-DOF disk took 117 ms, and 58 ms with OpenMP serialised. While a
// CHOLMOD call runs, this guard makes every parallel region inactive (max-active-levels 0),
// then restores the caller's setting.
class SerialOpenMpScope {
 public:
#ifdef JAWSIM_HAVE_OPENMP
  SerialOpenMpScope() : saved_(omp_get_max_active_levels()) { omp_set_max_active_levels(0); }
  ~SerialOpenMpScope() { omp_set_max_active_levels(saved_); }

 private:
  int saved_;
#endif
};

}  // namespace

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  cholmod_dense* solution = nullptr;
  cholmod_dense* workspace_y = nullptr;
  cholmod_dense* workspace_e = nullptr;
  // The many-column solve keeps its own buffers: cholmod_solve2 reallocates one whose shape changes.
  cholmod_dense* block_solution = nullptr;
  cholmod_dense* block_workspace_y = nullptr;
  cholmod_dense* block_workspace_e = nullptr;
  int failed_column = -1;
  Eigen::VectorXd permuted;              // the supernodal solves' workspace [n]
  std::vector<float> single_values;      // L->x in float [L->xsize], made by the first solveSinglePrecision
  bool single_values_current = false;   // false from each factorisation until then

  Impl() {
    useSingleThreadedBlas();
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;  // errors are reported through common.status
    common.supernodal = CHOLMOD_AUTO;
    common.final_ll = 1;  // keep L Lᵀ form
  }
  ~Impl() {
    cholmod_free_dense(&solution, &common);
    cholmod_free_dense(&workspace_y, &common);
    cholmod_free_dense(&workspace_e, &common);
    cholmod_free_dense(&block_solution, &common);
    cholmod_free_dense(&block_workspace_y, &common);
    cholmod_free_dense(&block_workspace_e, &common);
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }

  // A non-owning CHOLMOD view of an Eigen upper-triangular CSC matrix (no copy).
  static cholmod_sparse view(const SparseMatrix& upper) {
    JAWSIM_ASSERT(upper.isCompressed() && upper.rows() == upper.cols());
    cholmod_sparse A{};
    A.nrow = static_cast<size_t>(upper.rows());
    A.ncol = static_cast<size_t>(upper.cols());
    A.nzmax = static_cast<size_t>(upper.nonZeros());
    A.p = const_cast<int*>(upper.outerIndexPtr());
    A.i = const_cast<int*>(upper.innerIndexPtr());
    A.x = const_cast<double*>(upper.valuePtr());
    A.stype = 1;  // symmetric, upper triangle stored
    A.itype = CHOLMOD_INT;
    A.xtype = CHOLMOD_REAL;
    A.dtype = CHOLMOD_DOUBLE;
    A.sorted = 1;
    A.packed = 1;
    return A;
  }

  // A non-owning CHOLMOD view of a column-major dense matrix.
  static cholmod_dense view(const double* values, Eigen::Index rows, Eigen::Index cols) {
    cholmod_dense B{};
    B.nrow = static_cast<size_t>(rows);
    B.ncol = static_cast<size_t>(cols);
    B.nzmax = B.nrow * B.ncol;
    B.d = B.nrow;
    B.x = const_cast<double*>(values);
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    return B;
  }
};

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::analyzePattern(const SparseMatrix& upper) {
  cholmod_free_factor(&impl_->factor, &impl_->common);
  impl_->single_values_current = false;
  cholmod_sparse A = Impl::view(upper);
  const SerialOpenMpScope serial;
  impl_->factor = cholmod_analyze(&A, &impl_->common);
  if (impl_->factor == nullptr || impl_->common.status < CHOLMOD_OK) {
    throw std::runtime_error("CHOLMOD symbolic analysis failed (status " +
                             std::to_string(impl_->common.status) + "), probably out of memory");
  }
}

bool CholmodSolver::factorize(const SparseMatrix& upper) {
  JAWSIM_ASSERT(impl_->factor != nullptr);
  JAWSIM_ASSERT(static_cast<size_t>(upper.rows()) == impl_->factor->n);
  cholmod_sparse A = Impl::view(upper);
  const SerialOpenMpScope serial;
  cholmod_factorize(&A, impl_->factor, &impl_->common);
  impl_->single_values_current = false;
  if (impl_->common.status == CHOLMOD_NOT_POSDEF) {
    impl_->failed_column = static_cast<int>(impl_->factor->minor);
    return false;
  }
  if (impl_->common.status < CHOLMOD_OK) {
    throw std::runtime_error("CHOLMOD numeric factorisation failed (status " +
                             std::to_string(impl_->common.status) + ")");
  }
  impl_->failed_column = -1;
  return true;
}

void CholmodSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  JAWSIM_ASSERT(impl_->factor != nullptr && impl_->failed_column < 0);
  JAWSIM_ASSERT(static_cast<size_t>(b.size()) == impl_->factor->n);
  cholmod_dense B = Impl::view(b.data(), b.size(), 1);
  // solve2 reuses the solution and workspace buffers between calls (no allocation per solve).
  const SerialOpenMpScope serial;
  const int ok = cholmod_solve2(CHOLMOD_A, impl_->factor, &B, nullptr, &impl_->solution, nullptr,
                                &impl_->workspace_y, &impl_->workspace_e, &impl_->common);
  if (!ok) throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(impl_->common.status) + ")");
  *x = Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(impl_->solution->x), b.size());
}

void CholmodSolver::solve(const Eigen::MatrixXd& b, Eigen::MatrixXd* x) {
  JAWSIM_ASSERT(impl_->factor != nullptr && impl_->failed_column < 0);
  JAWSIM_ASSERT(static_cast<size_t>(b.rows()) == impl_->factor->n);
  if (b.cols() == 0) {
    x->resize(b.rows(), 0);
    return;
  }
  cholmod_dense B = Impl::view(b.data(), b.rows(), b.cols());
  const SerialOpenMpScope serial;
  const int ok = cholmod_solve2(CHOLMOD_A, impl_->factor, &B, nullptr, &impl_->block_solution, nullptr,
                                &impl_->block_workspace_y, &impl_->block_workspace_e, &impl_->common);
  if (!ok) throw std::runtime_error("CHOLMOD solve failed (status " + std::to_string(impl_->common.status) + ")");
  *x = Eigen::Map<const Eigen::MatrixXd>(static_cast<const double*>(impl_->block_solution->x), b.rows(), b.cols());
}

void CholmodSolver::solveSinglePrecision(const Eigen::VectorXd& b, Eigen::VectorXd* x) {
  JAWSIM_ASSERT(impl_->factor != nullptr && impl_->failed_column < 0);
  JAWSIM_ASSERT(static_cast<size_t>(b.size()) == impl_->factor->n);
  const cholmod_factor* L = impl_->factor;
  if (!internal::isSupernodalLlt(L)) {  // a simplicial factor (small matrices): the exact solve
    solve(b, x);
    return;
  }
  if (!impl_->single_values_current) {
    const double* values = static_cast<const double*>(L->x);
    impl_->single_values.assign(values, values + L->xsize);
    impl_->single_values_current = true;
  }
  internal::solveSupernodalSinglePrecision(L, impl_->single_values.data(), b, x, &impl_->permuted);
}

bool CholmodSolver::isAnalyzed() const { return impl_->factor != nullptr; }
int CholmodSolver::getFailedColumn() const { return impl_->failed_column; }

long CholmodSolver::getFactorNonZeros() const {
  const cholmod_factor* L = impl_->factor;
  if (L == nullptr) return 0;
  if (L->is_super) return static_cast<long>(L->xsize);
  long nnz = 0;
  const int* count = static_cast<const int*>(L->nz);
  for (size_t j = 0; j < L->n; ++j) nnz += count[j];
  return nnz;
}

bool CholmodSolver::isSupernodal() const { return impl_->factor != nullptr && impl_->factor->is_super; }

}  // namespace jawsim::fem
