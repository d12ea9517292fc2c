#include "supernodal_solve.h"

#include "jawsim/fem_disk/core/error.h"

// The backward solve's sums are dot products: let them vectorise in a fixed order (the same
// result on every run).
#ifdef JAWSIM_HAVE_OPENMP
#define JAWSIM_SIMD_SUM _Pragma("omp simd reduction(+ : sum)")
#else
#define JAWSIM_SIMD_SUM
#endif

namespace jawsim::fem::internal {

bool isSupernodalLlt(const cholmod_factor* L) {
  return L != nullptr && L->is_super && L->is_ll && L->xtype == CHOLMOD_REAL && L->dtype == CHOLMOD_DOUBLE &&
         L->itype == CHOLMOD_INT && L->minor == L->n;
}

void solveSupernodalSinglePrecision(const cholmod_factor* L, const float* values, const Eigen::VectorXd& b,
                                    Eigen::VectorXd* x, Eigen::VectorXd* work) {
  JAWSIM_ASSERT(isSupernodalLlt(L) && static_cast<size_t>(b.size()) == L->n);
  const int n = static_cast<int>(L->n);
  const int num_super = static_cast<int>(L->nsuper);
  const int* perm = static_cast<const int*>(L->Perm);        // [n]: row k of L is row perm[k] of A
  const int* first_col = static_cast<const int*>(L->super);  // [nsuper + 1]
  const int* row_start = static_cast<const int*>(L->pi);     // [nsuper + 1], into rows
  const int* value_start = static_cast<const int*>(L->px);   // [nsuper + 1], into values
  const int* rows = static_cast<const int*>(L->s);

  work->resize(n);
  double* y = work->data();
  for (int k = 0; k < n; ++k) y[k] = b[perm[k]];  // b is read only here, so x may be b
  // Until the last loop x holds one supernode's off-diagonal rows at a time (fewer than n).
  x->resize(n);
  double* below = x->data();

  for (int s = 0; s < num_super; ++s) {
    const int k1 = first_col[s], num_cols = first_col[s + 1] - k1;
    const int num_rows = row_start[s + 1] - row_start[s], num_below = num_rows - num_cols;
    const float* block = values + value_start[s];  // column j at block + j·num_rows
    double* y_k = y + k1;
    for (int i = 0; i < num_below; ++i) below[i] = 0;
    for (int j = 0; j < num_cols; ++j) {
      const float* column = block + static_cast<size_t>(j) * num_rows;
      const double y_j = y_k[j] /= static_cast<double>(column[j]);
      for (int i = j + 1; i < num_cols; ++i) y_k[i] -= static_cast<double>(column[i]) * y_j;
      const float* off = column + num_cols;
      for (int i = 0; i < num_below; ++i) below[i] += static_cast<double>(off[i]) * y_j;
    }
    const int* r = rows + row_start[s] + num_cols;
    for (int i = 0; i < num_below; ++i) y[r[i]] -= below[i];
  }
  for (int s = num_super - 1; s >= 0; --s) {
    const int k1 = first_col[s], num_cols = first_col[s + 1] - k1;
    const int num_rows = row_start[s + 1] - row_start[s], num_below = num_rows - num_cols;
    const float* block = values + value_start[s];
    double* y_k = y + k1;
    const int* r = rows + row_start[s] + num_cols;
    for (int i = 0; i < num_below; ++i) below[i] = y[r[i]];
    for (int j = num_cols - 1; j >= 0; --j) {
      const float* column = block + static_cast<size_t>(j) * num_rows;
      double sum = 0;  // L_kk(j+1:, j)ᵀ x_k(j+1:) + L_bk(:, j)ᵀ x_below
      JAWSIM_SIMD_SUM
      for (int i = j + 1; i < num_cols; ++i) sum += static_cast<double>(column[i]) * y_k[i];
      const float* off = column + num_cols;
      JAWSIM_SIMD_SUM
      for (int i = 0; i < num_below; ++i) sum += static_cast<double>(off[i]) * below[i];
      y_k[j] = (y_k[j] - sum) / static_cast<double>(column[j]);
    }
  }
  for (int k = 0; k < n; ++k) below[perm[k]] = y[k];
}

}  // namespace jawsim::fem::internal
