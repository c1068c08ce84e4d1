// SPDX-License-Identifier: Apache-2.0
// Mission-time estimates for operators (`biimaps estimate`,
// docs/cli.md): K seeded dry runs of one plan with one system, fleet size
// and comm level, and the mean mission time with its 95 % confidence
// interval (t distribution, K - 1 degrees of freedom, the trials being
// independent draws of mines, channel losses and currents), with each
// vehicle's workload. Trial k uses TrialSeed(seed, k), as `sweep` does, so
// an estimate and a sweep with the same seed meet the same worlds.
#ifndef BIIMAPS_EXECUTOR_SIM_ESTIMATE_H_
#define BIIMAPS_EXECUTOR_SIM_ESTIMATE_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "executor/sim/simulation.h"
#include "executor/sim/study.h"

namespace biimaps::executor::sim {

struct EstimateSpec {
  uint32_t trials = 20;
  uint64_t seed = 1;
  SimConfig base;  // system, vehicles, comm and the world; seed is ignored
};

struct VehicleEstimate {
  std::string name;
  ClusteredMean busy_s;      // seconds moving or holding for a goal
  ClusteredMean distance_m;  // metres travelled
  ClusteredMean goals;       // goals completed
};

struct MissionEstimate {
  uint32_t runs = 0;
  uint32_t timed_out = 0;  // runs that hit the time limit (time: the limit)
  // Over every run, one observation each (clusters = n = runs). With
  // timed-out runs the mean is a lower bound.
  ClusteredMean time_s;
  double min_time_s = 0;
  double max_time_s = 0;
  std::vector<VehicleEstimate> vehicles;  // the run's fleet, in order
};

// The estimate; Simulate's failure when the plan cannot be simulated with
// this configuration, kInvalidArgument when trials is 0.
StatusOr<MissionEstimate> EstimateMission(const Plan& plan,
                                          const EstimateSpec& spec);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_ESTIMATE_H_
