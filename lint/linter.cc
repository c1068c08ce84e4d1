// SPDX-License-Identifier: Apache-2.0
// lint::Lint: the table of checks, the shared analyses, and the filters
// (--disable, suppress attributes) applied by the Reporter.
#include "lint/linter.h"

#include <algorithm>
#include <array>

#include "lint/achievability.h"
#include "lint/check.h"
#include "lint/checks.h"
#include "lint/constraint_domain.h"
#include "lint/cycle_check.h"
#include "lint/dependency_graph.h"

namespace biimaps::lint {
namespace {

constexpr std::array kCycleCodes = {Code::kDeadlockCycle, Code::kBreakableCycle,
                                    Code::kDependsOnLineage};
constexpr std::array kAchievabilityCodes = {Code::kNeverCompletes};
constexpr std::array kGoalCodes = {
    Code::kNothingToDo, Code::kConditionNotSubgoal, Code::kUnneededSubgoal,
    Code::kBadLogicArity};
constexpr std::array kConstraintCodes = {Code::kConstraintsNeverTrue,
                                         Code::kFloatingNeverTrue};
constexpr std::array kFloatingCodes = {
    Code::kFloatingWithoutConstraint, Code::kFloatingUnpublished,
    Code::kFloatingShadowed, Code::kFloatingHasCondition};
constexpr std::array kLockCodes = {Code::kLockOnLeaf, Code::kLockedWaitsOutside,
                                   Code::kFloatingInExecutionLock,
                                   Code::kRepeatedLock};
constexpr std::array kOperationCodes = {
    Code::kMissingCapability, Code::kBadOperationParameter,
    Code::kMotionOnNonLeaf, Code::kTargetTemplateProblem};

// What each check reads, to release it after the last reader. The
// achievability analysis and its explainer read the wait graph and the
// constraint chains too.
constexpr uint8_t kReachReads =
    kWaitGraphAnalysis | kConstraintAnalysis | kAchievabilityAnalysis;

constexpr std::array kChecks = {
    Check{"goal-structure", kGoalCodes, RunGoalRules, 0},
    Check{"cycles", kCycleCodes, RunCycleCheck,
          kWaitGraphAnalysis | kCycleAnalysis},
    Check{"achievability", kAchievabilityCodes, RunAchievabilityCheck,
          kReachReads | kCycleAnalysis},
    Check{"constraint-domains", kConstraintCodes, RunConstraintCheck,
          kConstraintAnalysis},
    Check{"floating-goals", kFloatingCodes, RunFloatingRules, kReachReads},
    Check{"locks", kLockCodes, RunLockRules, 0},
    Check{"operations", kOperationCodes, RunOperationRules, 0},
};

// Of kChecks, those that read Goal::priority: "floating-goals" ranks
// shadowing goals by effective priority (BIM404). See linter.h.
constexpr std::array<std::string_view, 1> kReadPriority = {"floating-goals"};

bool Selected(const Check& check, const LintOptions& options) {
  return options.only.empty() ||
         std::find(options.only.begin(), options.only.end(), check.name) !=
             options.only.end();
}

bool AllDisabled(const Check& check, const Reporter& reporter) {
  return std::all_of(check.codes.begin(), check.codes.end(),
                     [&](Code code) { return reporter.Disabled(code); });
}

}  // namespace

LintContext::LintContext(const Plan& plan) : plan_(plan), facts_(plan) {}
LintContext::~LintContext() = default;

const ConstraintChains& LintContext::constraints() const {
  if (!constraints_) {
    constraints_ = std::make_unique<ConstraintChains>(plan_, facts_);
  }
  return *constraints_;
}

const WaitGraph& LintContext::wait_graph() const {
  if (!wait_graph_) wait_graph_ = std::make_unique<WaitGraph>(plan_, facts_);
  return *wait_graph_;
}

const Achievability& LintContext::achievability() const {
  if (!achievability_) {
    achievability_ = std::make_unique<Achievability>(
        ComputeAchievability(plan_, wait_graph(), constraints()));
  }
  return *achievability_;
}

const CycleAnalysis& LintContext::cycles() const {
  if (!cycles_) {
    cycles_ =
        std::make_unique<CycleAnalysis>(AnalyzeCycles(plan_, wait_graph()));
  }
  return *cycles_;
}

void LintContext::Release(uint8_t analyses) {
  // The derived analyses first: they were computed from the others.
  if ((analyses & kCycleAnalysis) != 0) cycles_.reset();
  if ((analyses & kAchievabilityAnalysis) != 0) achievability_.reset();
  if ((analyses & kWaitGraphAnalysis) != 0) wait_graph_.reset();
  if ((analyses & kConstraintAnalysis) != 0) constraints_.reset();
}

std::span<const Check> AllChecks() { return kChecks; }

std::span<const std::string_view> ChecksReadingPriority() {
  return kReadPriority;
}

LintSummary Lint(const Plan& plan, const LintOptions& options,
                 DiagnosticSink& sink) {
  Reporter reporter(plan, options.disabled, sink);
  LintSummary summary;
  if (plan.goals.empty()) return summary;
  LintContext context(plan);
  std::array<bool, kChecks.size()> runs{};
  for (size_t i = 0; i < kChecks.size(); ++i) {
    runs[i] =
        Selected(kChecks[i], options) && !AllDisabled(kChecks[i], reporter);
  }
  for (size_t i = 0; i < kChecks.size(); ++i) {
    if (!runs[i]) continue;
    kChecks[i].run(context, reporter);
    uint8_t read_later = 0;
    for (size_t j = i + 1; j < kChecks.size(); ++j) {
      if (runs[j]) read_later |= kChecks[j].reads;
    }
    context.Release(kChecks[i].reads & ~read_later);
  }
  summary.suppressed = reporter.suppressed();
  return summary;
}

}  // namespace biimaps::lint
