// SPDX-License-Identifier: Apache-2.0
// The scripts of the stoplight baseline (docs/stoplight.md): what each
// vehicle does, planned before the mission, as a user of a script-based
// system plans it. Either the default rule's (DefaultStoplightScript) or a
// user's file (compiler/stoplight_script_file.h) resolved against the plan
// (ResolveStoplightScript, which reports BIM701-BIM706).
//
// The default rule, for N vehicles:
//   roles: k = floor(N/2) vehicles inspect and N - k survey: the survey is
//   the known, bulk work and never gets fewer vehicles than the
//   inspection, whose amount nobody knows in advance (2: one surveyor, one
//   investigator, as in the paper's 2-AUV runs; 3: 2 + 1; 4: 2 + 2).
//   Inspectors must be able to do every leaf of the target template.
//   Every vehicle that can inspect but can do no survey leaf inspects
//   (even past k: it has nothing else to do); the rest of the k are the
//   slowest of the vehicles that can do both (a hovering vehicle is slow;
//   a fast one should mow), ties to the higher fleet index. One vehicle
//   alone does both. When nobody can inspect, everybody surveys and the
//   targets are never inspected.
//   legs: the survey's leaves (static, not floating) go in document order,
//   a locked goal (execution or completion lock) always as one unit with
//   all its leaves, to the surveyors that can do the unit (when none can,
//   to any vehicle that can, then an inspector also runs steps), split in
//   contiguous runs in proportion to speed: a unit goes to the vehicle
//   whose share of the run holds the unit's middle leaf.
//   stoplights: a <stoplight/> point before each locked unit and before a
//   goal whose dependencies another vehicle's script completes.
// Every vehicle also waits at the implicit start stoplight until it has
// heard every other vehicle; a goal never starts before its dependencies
// are known complete.
#ifndef BIIMAPS_EXECUTOR_SIM_STOPLIGHT_SCRIPT_H_
#define BIIMAPS_EXECUTOR_SIM_STOPLIGHT_SCRIPT_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/stoplight_script_file.h"
#include "executor/goal_graph.h"

namespace biimaps::executor::sim {

struct StoplightStep {
  bool stoplight = false;  // a stoplight point; else goal `goal` (a leaf)
  NodeIndex goal = kNone;
  friend bool operator==(const StoplightStep&, const StoplightStep&) = default;
};

struct VehicleScript {
  ScriptRole role = ScriptRole::kSurvey;
  std::vector<StoplightStep> steps;  // in order
  friend bool operator==(const VehicleScript&, const VehicleScript&) = default;
};

struct StoplightScript {
  std::vector<VehicleScript> vehicles;  // fleet index 0 .. N-1
  [[nodiscard]] bool Inspects(uint32_t v) const {
    return vehicles[v].role != ScriptRole::kSurvey;
  }
  // Vehicle v's goal steps, in order.
  [[nodiscard]] std::vector<NodeIndex> Goals(uint32_t v) const;
  friend bool operator==(const StoplightScript&,
                         const StoplightScript&) = default;
};

// The default rule's scripts (above) for the first `vehicles` of the
// fleet. REQUIRES: the plan checks clean (front end and lint).
StoplightScript DefaultStoplightScript(const Plan& plan, uint32_t vehicles);

// The user's script for a run of `vehicles` (0: as many as it scripts),
// checked against `plan`: every finding goes to `sink` with its BIM7xx
// code, located in script.file. nullopt when any is an error.
std::optional<StoplightScript> ResolveStoplightScript(
    const Plan& plan, const StoplightScriptFile& script, uint32_t vehicles,
    DiagnosticSink& sink);

// The script as a stoplight script file (docs/stoplight.md) that
// ResolveStoplightScript reads back into the same script: one <goal> per
// leaf step, names XML-escaped.
std::string WriteStoplightScript(const Plan& plan,
                                 const StoplightScript& script);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_STOPLIGHT_SCRIPT_H_
