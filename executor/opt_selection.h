// SPDX-License-Identifier: Apache-2.0
// The mission-cost goal selection (`biimaps-opt`, docs/executor.md,
// "Mission-cost selection"): among the goals the rules let a vehicle start
// now at its best effective priority, the one after which the whole
// remaining work of that priority and above is predicted to finish soonest.
// The remaining work is spread over the fleet by cheapest insertion into
// one route per vehicle, each starting where and when that vehicle is
// predicted to be free (from what the board believes: reported and
// predicted goals). The planner here is pure arithmetic on a problem the
// Blackboard builds (Blackboard::SelectGoal with
// BlackboardOptions::selection = kMissionCost); it decides nothing about
// rules: every job it may pick for the selecting vehicle was already
// checked by the same test greedy selection applies.
#ifndef BIIMAPS_EXECUTOR_OPT_SELECTION_H_
#define BIIMAPS_EXECUTOR_OPT_SELECTION_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "compiler/plan.h"
#include "executor/cost_model.h"

namespace biimaps::executor {

enum class SelectionPolicy : uint8_t {
  kGreedy,       // highest priority, then least travel time, then id
  kMissionCost,  // highest priority, then least predicted mission cost
};

// "greedy", "mission-cost".
std::string_view SelectionPolicyName(SelectionPolicy policy);
std::optional<SelectionPolicy> ParseSelectionPolicy(std::string_view name);

// Caps that bound one selection's work (docs/executor.md gives the
// complexity): candidates tried as the vehicle's next goal (the nearest by
// travel time), and jobs planned (in priority order, then id).
inline constexpr size_t kMaxPlannerCandidates = 8;
inline constexpr size_t kMaxPlannerJobs = 64;
// Vehicle 0 waits only when the others are predicted to finish the work
// this many seconds sooner without it (predictions err by about that).
inline constexpr double kPlannerWaitMarginS = 30;
// A candidate other than the nearest is chosen only when its plan finishes
// this many seconds sooner than the nearest's.
inline constexpr double kPlannerSwitchMarginS = 150;

struct PlannerVehicle {
  double free_at = 0;  // when it is predicted free of its current goal
  Vec3 at;             // where it is then
  double speed = 0;    // fleet speed; > 0
};

struct PlannerJob {
  OpPath path;        // the goal's operation (as seen from anywhere)
  bool here = false;  // the operation runs where the vehicle is
  uint64_t rank = 0;  // effective priority rank: lower goes first
  uint32_t id = 0;    // the goal's id (the last tie-break)
};

struct PlannerProblem {
  std::vector<PlannerVehicle> vehicles;   // [0]: the selecting vehicle
  std::vector<PlannerJob> jobs;           // every job, in any order
  std::vector<std::vector<uint8_t>> can;  // can[u][j]: u may do job j
  std::vector<size_t> candidates;         // jobs vehicle 0 may start now
};

struct PlannerChoice {
  size_t job = 0;       // index into jobs: one of the candidates
  double makespan = 0;  // predicted time the planned work is all done
  double total = 0;     // sum over vehicles of their predicted finish
  // Vehicle 0 should start nothing now: the others are predicted to finish
  // all the planned work sooner without it (then job means nothing).
  bool wait = false;
};

// Seconds for a vehicle at `from` cruising at `speed` to do the job, and
// where it is afterwards.
double JobDuration(const PlannerJob& job, const Vec3& from, double speed);
Vec3 JobEnd(const PlannerJob& job, const Vec3& from);

// For each candidate c (REQUIRES: at least one; each can[0][c]): vehicle
// 0 does c first, every other job is inserted, in rank then id order,
// where it raises the plan's makespan least (then the sum of finishes),
// into any route of a vehicle that may do it, keeping each route in rank
// order. Returns the candidate with the least (makespan, total, travel
// time of vehicle 0 to it, id). Deterministic: no randomness, every tie
// broken by index.
PlannerChoice PlanMission(const PlannerProblem& problem);

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_OPT_SELECTION_H_
