// SPDX-License-Identifier: Apache-2.0
// The registry of lint checks: one table (linter.cc) of named checks, each
// with the codes it may produce and a run function. `Lint` runs them in
// table order; a check whose codes are all disabled is skipped.
//
// Checks share analyses through the LintContext, which computes each one
// on first use (all linear or n log n in plan size, none recursive).
#ifndef BIIMAPS_LINT_CHECK_H_
#define BIIMAPS_LINT_CHECK_H_

#include <memory>
#include <span>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lint/plan_facts.h"
#include "lint/reporter.h"

namespace biimaps::lint {

class ConstraintChains;
class WaitGraph;
struct Achievability;
struct CycleAnalysis;

class LintContext {
 public:
  explicit LintContext(const Plan& plan);
  ~LintContext();
  LintContext(const LintContext&) = delete;
  LintContext& operator=(const LintContext&) = delete;

  [[nodiscard]] const Plan& plan() const { return plan_; }
  [[nodiscard]] const PlanFacts& facts() const { return facts_; }
  // Per goal, what its constraints and its ancestors' allow
  // (constraint_domain.h).
  [[nodiscard]] const ConstraintChains& constraints() const;
  // The wait graph of readiness and completion (dependency_graph.h).
  [[nodiscard]] const WaitGraph& wait_graph() const;
  // Which goals can ever be ready and complete (achievability.h).
  [[nodiscard]] const Achievability& achievability() const;
  // The cycles of the wait graph (cycle_check.h).
  [[nodiscard]] const CycleAnalysis& cycles() const;

 private:
  const Plan& plan_;
  PlanFacts facts_;
  mutable std::unique_ptr<ConstraintChains> constraints_;
  mutable std::unique_ptr<WaitGraph> wait_graph_;
  mutable std::unique_ptr<Achievability> achievability_;
  mutable std::unique_ptr<CycleAnalysis> cycles_;
};

struct Check {
  std::string_view name;        // e.g. "cycles"
  std::span<const Code> codes;  // every code it may report
  void (*run)(const LintContext& context, Reporter& reporter);
};

// Every check, in the order Lint runs them.
std::span<const Check> AllChecks();

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CHECK_H_
