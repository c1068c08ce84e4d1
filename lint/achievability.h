// SPDX-License-Identifier: Apache-2.0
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
#include <memory>
#include <vector>

#include "compiler/diagnostic.h"
#include "lint/bit_vector.h"
#include "lint/constraint_domain.h"
#include "lint/dependency_graph.h"

namespace biimaps::lint {

struct Achievability {
  BitVector blocked;  // per goal: its constraint chain is empty
  BitVector holds;    // per wait-graph node
  uint32_t goal_count = 0;

  [[nodiscard]] bool CanBeReady(GoalIndex g) const { return holds[g]; }
  [[nodiscard]] bool CanComplete(GoalIndex g) const {
    return holds[goal_count + g];
  }
};

class LintContext;
class ReasonWalk;

// Explains why nodes of the wait graph never hold: the notes give each
// failing requirement in turn, down to its cause (at most 24 notes: the
// first 20, a count of the steps left out, the last 3). One explainer
// remembers what it walked, so explaining many goals stays linear.
class ReasonExplainer {
 public:
  explicit ReasonExplainer(const LintContext& context);
  ~ReasonExplainer();
  ReasonExplainer(const ReasonExplainer&) = delete;
  ReasonExplainer& operator=(const ReasonExplainer&) = delete;

  std::vector<Note> Explain(NodeId node);

 private:
  std::unique_ptr<ReasonWalk> walk_;
};

Achievability ComputeAchievability(const Plan& plan, const WaitGraph& graph,
                                   const ConstraintChains& constraints);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_ACHIEVABILITY_H_
