// SPDX-License-Identifier: Apache-2.0
// Cycles of the wait graph (dependency_graph.h): strongly connected
// components by an iterative Tarjan, each classified by evaluating it on
// its own with everything outside it assumed achievable. If some node of
// the component still never holds, the cycle deadlocks by itself
// (BIM201); if all of it can hold, an or/atleast alternative leading out
// of the cycle breaks it (BIM202).
#ifndef BIIMAPS_LINT_CYCLE_CHECK_H_
#define BIIMAPS_LINT_CYCLE_CHECK_H_

#include <vector>

#include "lint/dependency_graph.h"

namespace biimaps::lint {

struct Cycle {
  std::vector<NodeId> members;  // the component, ascending
  bool deadlocks = false;
  // One cycle, as nodes n0 -> n1 -> ... -> n0 (each waits on the next):
  // through nodes that never hold when it deadlocks, else through
  // `breaker`.
  std::vector<NodeId> path;
  NodeId breaker = kNever;  // an or/atleast node with a way out
};

struct CycleAnalysis {
  std::vector<Cycle> cycles;         // components of more than one node
  std::vector<uint8_t> in_deadlock;  // per goal: R or C in a deadlock
};

CycleAnalysis AnalyzeCycles(const Plan& plan, const WaitGraph& graph);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CYCLE_CHECK_H_
