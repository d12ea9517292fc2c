#pragma once
/// @file
/// How many threads run per-block work side by side (the two TMJ disks' factorisations, border
/// solves, corotated stiffnesses): one per block, at most two, and no more than the process's
/// OpenMP limit (omp_get_max_threads(), so OMP_NUM_THREADS=1, which `jawsim sweep` gives its
/// parallel runs, keeps a run on one core). An explicit num_threads(2) would override that
/// limit, and two such runs on two cores then wait on each other's descheduled threads.

#include <algorithm>

#ifdef JAWSIM_HAVE_OPENMP
#include <omp.h>
#endif

namespace jawsim::fem {

inline int calcBlockThreads(int blocks) {
#ifdef JAWSIM_HAVE_OPENMP
  return std::max(1, std::min({2, blocks, omp_get_max_threads()}));
#else
  (void)blocks;
  return 1;
#endif
}

}  // namespace jawsim::fem
