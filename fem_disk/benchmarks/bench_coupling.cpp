// Speed of the bordered (Schur complement) solve of the coupled step, n ≈ 12k FEM DOF and m = 6
// (one free mandible) or 12 rigid DOF:
//  - BM_BorderedSetBorder: Z = A⁻¹B (m CHOLMOD solves) and the dense LU of S = C − E Z;
//  - BM_BorderedSolve: one right-hand side (one CHOLMOD solve and small dense products);
//  - BM_BorderedNewMatrix: numeric refactorisation of A + setBorder + solve, the cost of a step
//    with a fresh matrix; BM_FemRefactorize, the refactorisation alone, for comparison.
// A = K + M/h² (h = 1 ms) of a 10 × 10 × 2 mm Mooney-Rivlin block (the disk's material) of
// 25 × 25 × 5 hexes = 18,750 tets, 4,056 nodes, 12,168 DOF (disk-like: thin, like the 2 mm TMJ
// disk); B, E, C dense random.
// Run: build/bin/bench_coupling [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <random>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/coupling/bordered_solver.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"

namespace jawsim::fem {
namespace {

const SparseMatrix& femBlock() {
  static const SparseMatrix A = [] {
    FemModelOptions options;
    options.density_kg_per_m3 = 1150;
    options.num_threads = 1;
    const FemModel model(
        makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(10e-3, 10e-3, 2e-3), Eigen::Vector3i(25, 25, 5)),
        std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7)), options,
        "benchmark block");
    FemData data(model);
    calcFemState(model, model.getRestPositions(), AssemblyOutput::kForceAndStiffness, &data);
    SparseMatrix S = data.stiffness;
    const SparseMatrix& M = model.getConsistentMass();
    const double h = 1e-3;
    Eigen::Map<Eigen::VectorXd>(S.valuePtr(), S.nonZeros()) +=
        Eigen::Map<const Eigen::VectorXd>(M.valuePtr(), M.nonZeros()) / (h * h);
    return S;
  }();
  return A;
}

Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd M(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) M(i, j) = normal(rng);
  return M;
}

struct Border {
  Eigen::MatrixXd B, E, C;
  explicit Border(Eigen::Index n, Eigen::Index m)
      : B(randomMatrix(n, m, 1)), E(randomMatrix(m, n, 2)),
        C(randomMatrix(m, m, 3) + 1e3 * static_cast<double>(m) * Eigen::MatrixXd::Identity(m, m)) {}
};

void BM_FemRefactorize(benchmark::State& state) {
  const SparseMatrix& A = femBlock();
  BorderedSolver solver;
  solver.analyzePattern(A);
  for (auto _ : state) {
    if (!solver.factorize(A)) {
      state.SkipWithError("FEM block not positive definite");
      break;
    }
  }
  state.counters["dofs"] = static_cast<double>(A.rows());
  state.counters["nnz_L"] = static_cast<double>(solver.updFemSolver().getFactorNonZeros());
}
BENCHMARK(BM_FemRefactorize)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BorderedSetBorder(benchmark::State& state) {
  const SparseMatrix& A = femBlock();
  const Border border(A.rows(), state.range(0));
  BorderedSolver solver;
  if (!solver.factorize(A)) {
    state.SkipWithError("FEM block not positive definite");
    return;
  }
  for (auto _ : state) solver.setBorder(border.B, border.E, border.C);
  state.counters["dofs"] = static_cast<double>(A.rows());
}
BENCHMARK(BM_BorderedSetBorder)->ArgName("m")->Arg(6)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BorderedSolve(benchmark::State& state) {
  const SparseMatrix& A = femBlock();
  const Border border(A.rows(), state.range(0));
  BorderedSolver solver;
  if (!solver.factorize(A)) {
    state.SkipWithError("FEM block not positive definite");
    return;
  }
  solver.setBorder(border.B, border.E, border.C);
  const Eigen::VectorXd f = randomMatrix(A.rows(), 1, 4), g = randomMatrix(state.range(0), 1, 5);
  Eigen::VectorXd x, y;
  for (auto _ : state) {
    solver.solve(f, g, &x, &y);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_BorderedSolve)->ArgName("m")->Arg(6)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_BorderedNewMatrix(benchmark::State& state) {
  const SparseMatrix& A = femBlock();
  const Border border(A.rows(), state.range(0));
  BorderedSolver solver;
  solver.analyzePattern(A);
  const Eigen::VectorXd f = randomMatrix(A.rows(), 1, 4), g = randomMatrix(state.range(0), 1, 5);
  Eigen::VectorXd x, y;
  for (auto _ : state) {
    if (!solver.factorize(A)) {
      state.SkipWithError("FEM block not positive definite");
      break;
    }
    solver.setBorder(border.B, border.E, border.C);
    solver.solve(f, g, &x, &y);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_BorderedNewMatrix)->ArgName("m")->Arg(6)->Arg(12)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace jawsim::fem

BENCHMARK_MAIN();
