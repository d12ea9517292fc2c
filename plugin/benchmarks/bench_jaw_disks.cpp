// Wall time of the musculoskeletal jaw with its FEM TMJ disks (issue 4's performance figure):
// the maximum-opening scenario (scenarios/open.xml) on the converted anatomical model with both
// disks, EF cartilage contact and disk ligaments, through the coupled linearised backward Euler
// at h = 1 ms, nothing written. The simulated duration (ms) is the benchmark argument: 100 ms
// (a quick check, about 10-20 s on two cores) and the full 1000 ms (1000 steps). The opening's
// excitation ramps over 0.5 s and is then held, so 1 s is 0.5 s of holding at maximum opening.
// The model is generated into the build tree from ../shared/anatomy (the `fem_jaw_model`
// target); without it the benchmark is skipped with an error message.
//
//   cmake --build build --target fem_jaw_model bench_jaw_disks
//   build/bin/bench_jaw_disks --benchmark_counters_tabular=true              # both durations
//   build/bin/bench_jaw_disks --benchmark_counters_tabular=true --benchmark_filter='BM_OpeningDisks/ms:100/'
//                                       # 0.1 s only ('BM_OpeningDisks/ms:1000/': 1 s); the same
//                                       # with the tangent assembled for every matrix:
//                                       # 'BM_OpeningDisksExactTangent/ms:1000/'
//
// Counters, from the run's summary.json (the benchmark's time is runScenario's whole call):
//   wall_per_sim_s     wall seconds per simulated second, model loading and the disk settle
//                      included. Sagl et al. 2019: 441 s; issue 4's target ≤ 30 s; goal ≤ 4.4 s.
//   opening_per_sim_s  the same for the opening's integration alone (no loading, no settle)
//   load_s             model loading and system set-up (wall time − integration wall time)
//   settle_sim_s, settle_wall_s, settle_steps, settle_cuts
//                      the disk settle before t = 0 (the scenario's disk_settle_time_s, bones
//                      held still): simulated and wall time, steps and step cuts. The counters
//                      below are the opening's alone.
//   steps, cuts, h_mean_ms          backward-Euler steps, step cuts, mean step (duration/steps)
//   newton_per_step, jacobians, factorizations_per_step, realizations_per_step
//                      Newton iterations, finite-difference Jacobians (total), CHOLMOD
//                      factorisations of the disk blocks, Simbody realizations
//   lagged_tangents_per_step
//                      disk matrices that took the lagged elastic tangent (integrate/disk_block.h)
//   gmres_per_step, gmres_iterations_mean
//                      Newton updates solved by GMRES on an earlier matrix's factorisation, and
//                      its iterations per such solve (integrate/disk_block.h)
//   assembly_ms, contact_ms, factorization_ms, solve_ms, rigid_ms
//                      per step, the wall time of each part (solver_time_breakdown_s / steps):
//                      disk material force and tangent; contacts and ligaments; factorisations
//                      and Schur complements; bordered solves; Simbody realizations
//   other_ms           per step, the rest of the opening's integration time (the stepper's own
//                      work, and each output sample's realization and recording)
//   contact_nodes_mean, contact_nodes_max   penetrating disk nodes per accepted step
//   omp_threads        omp_get_max_threads(): each disk's assembly runs on min(this, 2) threads,
//                      and the two disks are factorised and solved side by side when it is ≥ 2
// Speed is reported, never enforced; on the shared 2-core machine run it alone.

#include <algorithm>
#include <filesystem>
#include <string>

#include <benchmark/benchmark.h>
#include <omp.h>

#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::output::JsonValue;

const fs::path kModel = fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw.urdf";

/// The number `key` of `object`; 0 where it is absent (a run without that statistic).
double numberOf(const JsonValue* object, const std::string& key) {
  const JsonValue* value = object != nullptr ? object->find(key) : nullptr;
  return value != nullptr ? value->asNumber() : 0.0;
}

/// The opening with the disks' lagged elastic tangent (the default) or, with `exact_tangent`, the
/// tangent assembled for every matrix (the scenario's disk_tangent="exact"), for its saving.
void runOpening(benchmark::State& state, bool exact_tangent) {
  if (!fs::exists(kModel)) {
    state.SkipWithError(("no converted FEM-disk model " + kModel.string() +
                         ": build the fem_jaw_model target (needs ../shared/anatomy)").c_str());
    return;
  }
  jawsim::plugin::scenario::Scenario scenario =
      jawsim::plugin::scenario::readScenario(fs::path(JAWSIM_SOURCE_DIR) / "scenarios/open.xml");
  scenario.duration_s = static_cast<double>(state.range(0)) * 1e-3;
  scenario.integrator.lag_disk_tangent = !exact_tangent;
  jawsim::plugin::run::RunOptions options;
  options.model_file = kModel;
  options.write_files = false;
  JsonValue summary;
  for (auto _ : state) {
    jawsim::plugin::run::RunResult result = jawsim::plugin::run::runScenario(scenario, options);
    if (!result.completed) {
      const JsonValue* error = result.summary.find("error");
      state.SkipWithError(("the opening run failed: " + (error ? error->asString() : "?")).c_str());
      return;
    }
    summary = std::move(result.summary);
  }
  // The disk settle's statistics are its own; the summary's "steps" and integration wall time
  // count it with the opening's, the breakdown and iteration counts are the opening's alone.
  const JsonValue* settle = summary.find("disk_settle");
  const JsonValue* times = summary.find("solver_time_breakdown_s");
  const double simulated_s = numberOf(&summary, "simulated_time_s");
  const double wall_s = numberOf(&summary, "wall_time_s");
  const double integration_wall_s = numberOf(&summary, "integration_wall_time_s");
  const double settle_wall_s = numberOf(settle, "wall_time_s");
  const double steps = numberOf(&summary, "steps") - numberOf(settle, "steps");
  const double per_step = 1.0 / std::max(steps, 1.0);

  state.counters["wall_per_sim_s"] = simulated_s > 0 ? wall_s / simulated_s : 0.0;
  state.counters["opening_per_sim_s"] = simulated_s > 0 ? (integration_wall_s - settle_wall_s) / simulated_s : 0.0;
  state.counters["load_s"] = wall_s - integration_wall_s;
  state.counters["settle_sim_s"] = numberOf(&summary, "disk_settle_time_s");
  state.counters["settle_wall_s"] = settle_wall_s;
  state.counters["settle_steps"] = numberOf(settle, "steps");
  state.counters["settle_cuts"] = numberOf(settle, "step_cuts");
  state.counters["steps"] = steps;
  state.counters["cuts"] = numberOf(&summary, "step_cuts");
  state.counters["h_mean_ms"] = 1e3 * simulated_s * per_step;
  state.counters["newton_per_step"] = numberOf(&summary, "newton_iterations_total") * per_step;
  state.counters["jacobians"] = numberOf(&summary, "jacobian_updates");
  state.counters["factorizations_per_step"] = numberOf(&summary, "factorizations") * per_step;
  state.counters["gmres_per_step"] = numberOf(&summary, "gmres_solves") * per_step;
  const double gmres_solves = numberOf(&summary, "gmres_solves");
  state.counters["gmres_iterations_mean"] = gmres_solves > 0 ? numberOf(&summary, "gmres_iterations") / gmres_solves : 0;
  state.counters["lagged_tangents_per_step"] = numberOf(&summary, "lagged_tangents") * per_step;
  state.counters["realizations_per_step"] = numberOf(&summary, "realizations") * per_step;
  double parts_s = 0;
  for (const char* part : {"assembly", "contact", "factorization", "solve", "rigid"}) {
    const double part_s = numberOf(times, std::string(part) + "_s");
    parts_s += part_s;
    state.counters[std::string(part) + "_ms"] = 1e3 * part_s * per_step;
  }
  state.counters["other_ms"] = 1e3 * (integration_wall_s - settle_wall_s - parts_s) * per_step;
  state.counters["contact_nodes_mean"] = numberOf(&summary, "contact_nodes_mean");
  state.counters["contact_nodes_max"] = numberOf(&summary, "contact_nodes_max");
  state.counters["omp_threads"] = omp_get_max_threads();
}

void BM_OpeningDisks(benchmark::State& state) { runOpening(state, false); }
void BM_OpeningDisksExactTangent(benchmark::State& state) { runOpening(state, true); }

/// The two durations, one run each, in wall seconds.
void durations(benchmark::internal::Benchmark* family) {
  family->ArgName("ms")->Arg(100)->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
}

BENCHMARK(BM_OpeningDisks)->Apply(durations);
BENCHMARK(BM_OpeningDisksExactTangent)->Apply(durations);

}  // namespace

BENCHMARK_MAIN();
