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
//
// The distinct domains are stored flat (docs/performance.md, "Memory"): one
// array of bounds, one of box starts and one of domain starts, instead of a
// heap block per domain and per box; Own and Chain rebuild a Domain.
class ConstraintChains {
 public:
  ConstraintChains(const Plan& plan, const PlanFacts& facts);

  [[nodiscard]] Domain Own(GoalIndex g) const { return Stored(own_[g]); }
  [[nodiscard]] Domain Chain(GoalIndex g) const { return Stored(chain_[g]); }
  // Chains of equal id are the same domain; ids are below chain_id_count().
  [[nodiscard]] uint32_t ChainId(GoalIndex g) const { return chain_[g]; }
  [[nodiscard]] uint32_t chain_id_count() const {
    return static_cast<uint32_t>(domain_start_.size() - 1);
  }
  // The readiness constraints of g and of its ancestors can all be true.
  [[nodiscard]] bool Satisfiable(GoalIndex g) const {
    return BoxCount(chain_[g]) != 0;
  }
  // Both goals' chains can be true at the same time.
  [[nodiscard]] bool Compatible(GoalIndex a, GoalIndex b) const;

 private:
  // A Bound in 24 bytes instead of 32 (the variable sits beside the flags).
  struct StoredBound {
    double lo;
    double hi;
    uint32_t variable;
    bool lo_open;
    bool hi_open;
  };

  uint32_t Store(const Domain& domain);
  [[nodiscard]] Domain Stored(uint32_t id) const;
  // Boxes x and y (indices into box_start_) have a common point.
  [[nodiscard]] bool BoxesMeet(uint32_t x, uint32_t y) const;
  [[nodiscard]] uint32_t BoxCount(uint32_t id) const {
    return domain_start_[id + 1] - domain_start_[id];
  }

  std::vector<uint32_t> domain_start_;  // per domain: first box, then end
  std::vector<uint32_t> box_start_;     // per box: first bound, then end
  std::vector<StoredBound> bounds_;
  std::vector<uint32_t> own_;  // [0] is the always-true domain
  std::vector<uint32_t> chain_;
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CONSTRAINT_DOMAIN_H_
