// Speed of the FEM hot path on a disk-like mesh of about 14k tets: Mooney-Rivlin force + tangent
// assembly (1 and 2 threads, element and nodal volumetric formulations), CHOLMOD numeric
// refactorisation of the backward-Euler matrix M + h²K, and one solve.
//
// Mesh: the left TMJ disk of ../shared/anatomy/fem_jaw meshed through tetgen to ~14k tets
// when that data set is present; otherwise a 10 × 10 × 2 mm block of 14,400 tets.
// Run: build/bin/bench_fem_disk [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "jawsim/fem_disk/assembly/fem_assembly.h"
#include "jawsim/fem_disk/io/obj_io.h"
#include "jawsim/fem_disk/material/mooney_rivlin.h"
#include "jawsim/fem_disk/mesh/box_mesh.h"
#include "jawsim/fem_disk/mesh/mesh_transform.h"
#include "jawsim/fem_disk/mesh/tetgen_mesher.h"
#include "jawsim/fem_disk/solver/cholmod_solver.h"

namespace jawsim::fem {
namespace {

const TetMesh& benchmarkMesh() {
  static const TetMesh mesh = [] {
    const std::string disk = std::string(JAWSIM_SHARED_DIR) + "/anatomy/fem_jaw/disc_left.obj";
    if (std::filesystem::exists(disk)) {
      TriMesh surface = readObj(disk);
      scaleInPlace(surface, 1e-3);  // mm → m
      TetgenOptions options;
      options.max_volume = 0.07e-9;  // 0.07 mm³ per tet: ~14k tets for the 523 mm³ disk
      options.min_radius_edge_ratio = 1.5;
      TetMesh m = meshWithTetgen(surface, options, disk);
      std::printf("benchmark mesh: %s meshed by tetgen: %d nodes, %d tets\n", disk.c_str(), m.numNodes(), m.numTets());
      return m;
    }
    TetMesh m = makeBoxTetMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(10e-3, 10e-3, 2e-3), Eigen::Vector3i(20, 20, 6));
    std::printf("benchmark mesh: block (no ../shared): %d nodes, %d tets\n", m.numNodes(), m.numTets());
    return m;
  }();
  return mesh;
}

FemModel diskModel(VolumetricFormulation formulation, int threads) {
  FemModelOptions options;
  options.density_kg_per_m3 = 1150;
  options.volumetric = formulation;
  options.num_threads = threads;
  return FemModel(benchmarkMesh(),
                  std::make_shared<MooneyRivlinMaterial>(9e5, 9e2, VolumetricEnergy(VolumetricLaw::kQuadratic, 9e7)),
                  options, "benchmark disk");
}

// A mildly compressed state, so every element sits away from F = I.
Eigen::VectorXd compressed(const FemModel& model) {
  Eigen::VectorXd x = model.getRestPositions();
  for (int n = 0; n < model.numNodes(); ++n) x[3 * n + 2] *= 0.95;
  return x;
}

void BM_AssembleForceAndTangent(benchmark::State& state) {
  const auto formulation = state.range(0) == 0 ? VolumetricFormulation::kElement : VolumetricFormulation::kNodal;
  const FemModel model = diskModel(formulation, static_cast<int>(state.range(1)));
  const Eigen::VectorXd x = compressed(model);
  FemData data(model);
  for (auto _ : state) {
    calcFemState(model, x, AssemblyOutput::kForceAndStiffness, &data);
    benchmark::DoNotOptimize(data.stiffness.valuePtr());
  }
  state.counters["tets"] = model.numElements();
  state.counters["nnz"] = static_cast<double>(data.stiffness.nonZeros());
}
BENCHMARK(BM_AssembleForceAndTangent)
    ->ArgNames({"nodal", "threads"})
    ->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})
    ->Unit(benchmark::kMillisecond)->UseRealTime();

// The backward-Euler system S = M/h² + K (h = 1 ms), as the coupled stepper factorises it, at
// the rest shape: a free body's K is only positive semi-definite, and away from equilibrium the
// initial-stress terms make its rotation modes indefinite; M/h² regularises the rest state.
// The numeric factorisation costs the same for any values on the pattern.
SparseMatrix systemMatrix(const FemModel& model) {
  FemData data(model);
  calcFemState(model, model.getRestPositions(), AssemblyOutput::kForceAndStiffness, &data);
  SparseMatrix S = data.stiffness;
  const double h = 1e-3;
  for (int dof = 0; dof < model.numDofs(); ++dof) {
    S.coeffRef(dof, dof) += model.getLumpedMass()[dof / 3] / (h * h);
  }
  return S;
}

void BM_CholmodRefactorize(benchmark::State& state) {
  const FemModel model = diskModel(state.range(0) == 0 ? VolumetricFormulation::kElement : VolumetricFormulation::kNodal, 1);
  const SparseMatrix S = systemMatrix(model);
  CholmodSolver solver;
  solver.analyzePattern(S);
  for (auto _ : state) {
    if (!solver.factorize(S)) {
      state.SkipWithError("matrix not positive definite");
      break;
    }
  }
  state.counters["dofs"] = model.numDofs();
  state.counters["nnz_L"] = static_cast<double>(solver.getFactorNonZeros());
  state.counters["supernodal"] = solver.isSupernodal();
}
BENCHMARK(BM_CholmodRefactorize)->ArgName("nodal")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CholmodSolve(benchmark::State& state) {
  const FemModel model = diskModel(state.range(0) == 0 ? VolumetricFormulation::kElement : VolumetricFormulation::kNodal, 1);
  const SparseMatrix S = systemMatrix(model);
  CholmodSolver solver;
  solver.analyzePattern(S);
  if (!solver.factorize(S)) {
    state.SkipWithError("matrix not positive definite");
    return;
  }
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(model.numDofs());
  Eigen::VectorXd x;
  for (auto _ : state) {
    solver.solve(b, &x);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_CholmodSolve)->ArgName("nodal")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace jawsim::fem

BENCHMARK_MAIN();
