// Which goals can ever become ready and ever complete: the least fixed
// point of the wait graph (dependency_graph.h), with readiness also
// needing satisfiable constraints (constraint_domain.h). Linear time.
//
// "Can" is optimistic about the world and the fleet: messages may arrive,
// constraints that can be true will be, some vehicle takes every ready
// goal. So "cannot" is a proof: no run of the plan gets there.
#ifndef BIIMAPS_LINT_ACHIEVABILITY_H_
#define BIIMAPS_LINT_ACHIEVABILITY_H_

#include <cstdint>
#include <vector>

#include "compiler/diagnostic.h"
#include "lint/constraint_domain.h"
#include "lint/dependency_graph.h"

namespace biimaps::lint {

struct Achievability {
  std::vector<uint8_t> blocked;  // per goal: its constraint chain is empty
  std::vector<uint8_t> holds;    // per wait-graph node
  uint32_t goal_count = 0;

  [[nodiscard]] bool CanBeReady(GoalIndex g) const { return holds[g] != 0; }
  [[nodiscard]] bool CanComplete(GoalIndex g) const {
    return holds[goal_count + g] != 0;
  }
};

class LintContext;

// Notes that explain why `node` of the wait graph never holds: each
// failing requirement in turn, down to its cause.
std::vector<Note> ExplainNeverHolds(const LintContext& context, NodeId node);

Achievability ComputeAchievability(const Plan& plan, const WaitGraph& graph,
                                   const ConstraintChains& constraints);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_ACHIEVABILITY_H_
