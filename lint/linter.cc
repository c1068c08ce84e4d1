#include "lint/linter.h"

#include <algorithm>
#include <array>

#include "lint/check.h"
#include "lint/checks.h"

namespace biimaps::lint {
namespace {

constexpr std::array kLockCodes = {Code::kLockOnLeaf, Code::kLockedWaitsOutside,
                                   Code::kFloatingInExecutionLock,
                                   Code::kRepeatedLock};

constexpr std::array kChecks = {
    Check{"lock-rules", kLockCodes, RunLockRules},
};

bool AllDisabled(const Check& check, const Reporter& reporter) {
  return std::all_of(check.codes.begin(), check.codes.end(),
                     [&](Code code) { return reporter.Disabled(code); });
}

}  // namespace

LintContext::LintContext(const Plan& plan) : plan_(plan), facts_(plan) {}
LintContext::~LintContext() = default;

std::span<const Check> AllChecks() { return kChecks; }

LintSummary Lint(const Plan& plan, const LintOptions& options,
                 DiagnosticSink& sink) {
  Reporter reporter(plan, options.disabled, sink);
  LintSummary summary;
  if (plan.goals.empty()) return summary;
  LintContext context(plan);
  for (const Check& check : kChecks) {
    if (AllDisabled(check, reporter)) continue;
    check.run(context, reporter);
  }
  summary.suppressed = reporter.suppressed();
  return summary;
}

}  // namespace biimaps::lint
