// SPDX-License-Identifier: Apache-2.0
// Speed of the simulator (a benchmark, not a test; docs/experiment.md
// quotes it). Built with -DBIIMAPS_BUILD_BENCHMARKS=ON:
//   sweep_benchmark            one run, and the paper's 900-run sweep
// "sim_s_per_s" is simulated mission time per second of wall time.
#include <benchmark/benchmark.h>

#include <string>

#include "executor/sim/sweep.h"
#include "schema/plan_schema.h"

namespace biimaps::executor::sim {
namespace {

const Plan& Mcm() {
  static const Plan plan = [] {
    DiagnosticList sink;
    return schema::LoadPlan(
               std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml", sink)
        .plan.value_or(Plan{});
  }();
  return plan;
}

void BM_OneRun(benchmark::State& state) {
  SimConfig c;
  c.system = static_cast<System>(state.range(0));
  c.vehicles = 4;
  c.comm = 0.5;
  double simulated = 0;
  uint64_t seed = 1;
  for (auto _ : state) {
    c.seed = seed++;
    StatusOr<RunResult> r = Simulate(Mcm(), c, nullptr);
    simulated += r->time_s;
  }
  state.counters["sim_s_per_s"] =
      benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OneRun)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_PaperSweep(benchmark::State& state) {
  SweepSpec spec;
  spec.systems = {System::kBiimaps, System::kBiimaps2x, System::kStoplight};
  spec.vehicles = {2, 3, 4};
  spec.comms = {1.0, 0.9, 0.8, 0.7, 0.6, 0.5, 0.4, 0.3, 0.2, 0.1};
  spec.trials = 10;
  for (auto _ : state) {
    auto rows = RunSweep(Mcm(), spec, {}, static_cast<unsigned>(state.range(0)),
                         nullptr);
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_PaperSweep)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kSecond)
    ->Iterations(1);

}  // namespace
}  // namespace biimaps::executor::sim

BENCHMARK_MAIN();
