// SPDX-License-Identifier: Apache-2.0
// Seeded dry runs summarised for an operator (executor/sim/estimate.h).
// Each trial is its own cluster of one observation, so ClusteredMeanCi's
// interval is the ordinary t interval over the trials.
#include "executor/sim/estimate.h"

#include <algorithm>

#include "executor/sim/sweep.h"

namespace biimaps::executor::sim {

namespace {

struct Samples {
  std::vector<std::vector<double>> time;
  std::vector<std::vector<std::vector<double>>> busy, distance, goals;
};

void Record(const RunResult& run, Samples& s) {
  s.time.push_back({run.time_s});
  if (s.busy.empty()) {  // the first run: Simulate has checked the fleet
    s.busy.resize(run.work.size());
    s.distance.resize(run.work.size());
    s.goals.resize(run.work.size());
  }
  for (size_t v = 0; v < run.work.size() && v < s.busy.size(); ++v) {
    s.busy[v].push_back({run.work[v].busy_s});
    s.distance[v].push_back({run.work[v].distance_m});
    s.goals[v].push_back({static_cast<double>(run.work[v].goals)});
  }
}

}  // namespace

StatusOr<MissionEstimate> EstimateMission(const Plan& plan,
                                          const EstimateSpec& spec) {
  if (spec.trials == 0) {
    return Status(StatusCode::kInvalidArgument, "at least one trial is needed");
  }
  const uint32_t n = spec.base.vehicles == 0
                         ? static_cast<uint32_t>(plan.fleet.size())
                         : spec.base.vehicles;
  Samples s;
  MissionEstimate out;
  for (uint32_t trial = 1; trial <= spec.trials; ++trial) {
    SimConfig c = spec.base;
    c.vehicles = n;
    c.seed = TrialSeed(spec.seed, trial);
    const StatusOr<RunResult> run = Simulate(plan, c, nullptr);
    if (!run.ok()) return run.status();
    Record(*run, s);
    out.min_time_s =
        trial == 1 ? run->time_s : std::min(out.min_time_s, run->time_s);
    out.max_time_s = std::max(out.max_time_s, run->time_s);
    if (run->timed_out) ++out.timed_out;
    ++out.runs;
  }
  out.time_s = ClusteredMeanCi(s.time);
  for (size_t v = 0; v < s.busy.size(); ++v) {
    out.vehicles.push_back(VehicleEstimate{
        plan.fleet[v].name, ClusteredMeanCi(s.busy[v]),
        ClusteredMeanCi(s.distance[v]), ClusteredMeanCi(s.goals[v])});
  }
  return out;
}

}  // namespace biimaps::executor::sim
