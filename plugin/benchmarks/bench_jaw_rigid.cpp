// Wall time of the musculoskeletal jaw in rigid-TMJ mode (issue 3's performance figure): one
// simulated second of the maximum-opening scenario on the converted anatomical model, with
// each integrator, on one core, nothing written. The model is generated into the build tree
// from ../shared/anatomy (the `fem_jaw_model` target); without it the benchmark is skipped.
//
//   build/bin/bench_jaw_rigid --benchmark_counters_tabular=true
// The counter real_time_factor is simulated seconds per wall second (≥ 50 is the target).

#include <filesystem>

#include <benchmark/benchmark.h>

#include "jawsim/plugin/run/scenario_run.h"
#include "jawsim/plugin/scenario/scenario_reader.h"

namespace {

namespace fs = std::filesystem;
using jawsim::plugin::scenario::IntegratorType;

const fs::path kModel = fs::path(JAWSIM_BINARY_DIR) / "models/fem_jaw/fem_jaw_rigid.urdf";

void runOpening(benchmark::State& state, IntegratorType integrator) {
  if (!fs::exists(kModel)) {
    state.SkipWithError("no converted model: build the fem_jaw_model target (needs ../shared)");
    return;
  }
  jawsim::plugin::scenario::Scenario scenario =
      jawsim::plugin::scenario::readScenario(fs::path(JAWSIM_SOURCE_DIR) / "scenarios/open.xml");
  scenario.duration_s = 1.0;
  scenario.integrator.type = integrator;
  jawsim::plugin::run::RunOptions options;
  options.model_file = kModel;
  options.write_files = false;
  double steps = 0, simulated_s = 0;
  for (auto _ : state) {
    const jawsim::plugin::run::RunResult result = jawsim::plugin::run::runScenario(scenario, options);
    if (!result.completed) {
      state.SkipWithError("the opening run failed");
      return;
    }
    steps = result.summary.find("steps")->asNumber();
    simulated_s = result.summary.find("simulated_time_s")->asNumber();
  }
  state.counters["steps"] = steps;
  state.counters["real_time_factor"] =
      benchmark::Counter(simulated_s * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void BM_OpeningBackwardEuler(benchmark::State& state) {
  runOpening(state, IntegratorType::kBackwardEuler);
}
void BM_OpeningRungeKuttaMerson(benchmark::State& state) {
  runOpening(state, IntegratorType::kRungeKuttaMerson);
}
void BM_OpeningCPodes(benchmark::State& state) { runOpening(state, IntegratorType::kCPodes); }

BENCHMARK(BM_OpeningBackwardEuler)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OpeningRungeKuttaMerson)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_OpeningCPodes)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
