// SPDX-License-Identifier: Apache-2.0
// Constraint domains: what values of the world variables a constraint
// allows, as a bounded disjunction of boxes (one interval per variable).
// Numbers use real intervals with open or closed ends and, when asked, the
// variable's declared min/max; bools are the points 0 and 1. Negations are
// pushed down to the comparisons (not lt = ge, not and = or of nots, ...).
//
// The domain over-approximates: a conjunction is exact per box, an `or`
// keeps up to kMaxBoxes alternatives and merges the rest into their hull.
// So an empty domain proves the constraint can never be true; a non-empty
// one does not prove it can (correlations between variables are not seen).
#ifndef BIIMAPS_LINT_CONSTRAINT_DOMAIN_H_
#define BIIMAPS_LINT_CONSTRAINT_DOMAIN_H_

#include <cstdint>
#include <limits>
#include <vector>

#include "compiler/plan.h"
#include "lint/plan_facts.h"

namespace biimaps::lint {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  [[nodiscard]] bool Empty() const {
    return lo > hi || (lo == hi && (lo_open || hi_open));
  }
};

struct Bound {
  uint32_t variable = 0;
  Interval range;
};

// A conjunction: sorted by variable; an absent variable is unconstrained.
using Box = std::vector<Bound>;

// A disjunction of boxes. No box: never true. One empty box: always true.
struct Domain {
  std::vector<Box> boxes;

  [[nodiscard]] bool Never() const { return boxes.empty(); }
  [[nodiscard]] bool Always() const {
    return boxes.size() == 1 && boxes[0].empty();
  }
};

inline constexpr size_t kMaxBoxes = 8;

Domain AlwaysDomain();
Domain Meet(const Domain& a, const Domain& b);
Domain Join(Domain a, Domain b);

// The domain of one constraint tree. With use_ranges, every comparison is
// also bounded by its variable's declared min/max. Iterative.
Domain EvaluateConstraint(const Plan& plan, ExprIndex root, bool use_ranges);

// The conjunction of all of a goal's constraints.
Domain OwnDomain(const Plan& plan, GoalIndex g, bool use_ranges);

// For every goal, the domain of its own constraints and of the chain of
// its own and all its ancestors' constraints (what readiness needs), with
// declared ranges. Chains are shared between a goal and its descendants
// that add no constraint, so memory stays linear in the constraints.
class ConstraintChains {
 public:
  ConstraintChains(const Plan& plan, const PlanFacts& facts);

  [[nodiscard]] const Domain& Own(GoalIndex g) const { return pool_[own_[g]]; }
  [[nodiscard]] const Domain& Chain(GoalIndex g) const {
    return pool_[chain_[g]];
  }
  // Chains of equal id are the same domain.
  [[nodiscard]] uint32_t ChainId(GoalIndex g) const { return chain_[g]; }
  // The readiness constraints of g and of its ancestors can all be true.
  [[nodiscard]] bool Satisfiable(GoalIndex g) const {
    return !Chain(g).Never();
  }
  // Both goals' chains can be true at the same time.
  [[nodiscard]] bool Compatible(GoalIndex a, GoalIndex b) const;

 private:
  std::vector<Domain> pool_;  // [0] is the always-true domain
  std::vector<uint32_t> own_;
  std::vector<uint32_t> chain_;
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CONSTRAINT_DOMAIN_H_
