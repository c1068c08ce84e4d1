// SPDX-License-Identifier: Apache-2.0
// The registry of lint checks: one table (linter.cc) of named checks, each
// with the codes it may produce and a run function. `Lint` runs them in
// table order; a check whose codes are all disabled is skipped.
//
// Checks share analyses through the LintContext, which computes each one
// on first use (all linear or n log n in plan size, none recursive). Each
// check lists the analyses it reads; `Lint` releases an analysis after the
// last check of the run that reads it, so the passes after it do not hold
// its memory (docs/performance.md, "Memory"). A check that reads an
// analysis it does not list still works (the analysis is computed again),
// it only costs time.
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

// The analyses of a LintContext that can be released, as bits.
enum Analysis : uint8_t {
  kWaitGraphAnalysis = 1U << 0,
  kConstraintAnalysis = 1U << 1,
  kAchievabilityAnalysis = 1U << 2,
  kCycleAnalysis = 1U << 3,
};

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

  // Frees the analyses of `analyses` (Analysis bits); a later use
  // computes them again. References taken before are invalidated.
  void Release(uint8_t analyses);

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
  uint8_t reads = 0;  // the Analysis bits of what it reads
};

// Every check, in the order Lint runs them.
std::span<const Check> AllChecks();

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CHECK_H_
