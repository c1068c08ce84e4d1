// SPDX-License-Identifier: Apache-2.0
// Helpers for the linter's tests: lint an XML plan through the real front
// end (with the embedded schema) and print the findings compactly, or
// build a Plan in code for plans the XML front end would refuse (100,000
// levels deep).
#ifndef BIIMAPS_TESTS_LINT_LINT_TEST_UTIL_H_
#define BIIMAPS_TESTS_LINT_LINT_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lint/linter.h"
#include "tests/test_plan_parse.h"

namespace biimaps::lint::testing {

// "L:C: severity: message [BIMnnn]" then "  L:C: note: ..." per note and
// "  help: ..." for each diagnostic, sorted as the CLI sorts them.
inline std::string Format(std::vector<Diagnostic> diagnostics) {
  SortDiagnostics(diagnostics);
  std::string text;
  for (const Diagnostic& d : diagnostics) {
    text += fmt::format("{}:{}: {}: {} [{}]\n", d.loc.line, d.loc.column,
                        SeverityName(d.severity), d.message, CodeName(d.code));
    for (const Note& note : d.notes) {
      text += fmt::format("  {}:{}: note: {}\n", note.loc.line, note.loc.column,
                          note.message);
    }
    if (!d.help.empty()) text += fmt::format("  help: {}\n", d.help);
  }
  return text;
}

// The plan of `xml`, which the front end must accept without errors.
using ::biimaps::testing::ParseOk;

struct LintRun {
  std::vector<Diagnostic> diagnostics;
  LintSummary summary;
  [[nodiscard]] std::string Text() const { return Format(diagnostics); }
};

inline LintRun RunLint(const Plan& plan, const LintOptions& options = {}) {
  DiagnosticList sink;
  LintRun run;
  run.summary = Lint(plan, options, sink);
  run.diagnostics = sink.Take();
  return run;
}

// The formatted findings of linting `xml`.
inline std::string LintText(std::string_view xml,
                            const LintOptions& options = {}) {
  return RunLint(ParseOk(xml, "plan.xml"), options).Text();
}

// Only the findings of code `code`, formatted.
inline std::string LintText(std::string_view xml, Code code) {
  std::vector<Diagnostic> kept;
  for (Diagnostic& d : RunLint(ParseOk(xml, "plan.xml")).diagnostics) {
    if (d.code == code) kept.push_back(std::move(d));
  }
  return Format(std::move(kept));
}

// Builds a Plan in code, as the front end would: goals in pre-order,
// goals without a condition keep the default one (plan.h,
// HasDefaultCondition); Finish() gives every leaf without an operation a
// <surface/> (something to do).
class PlanMaker {
 public:
  // `goals`: how many goals will be added (saves reallocating big plans).
  explicit PlanMaker(size_t goals = 0) {
    plan_.goals.reserve(goals);
    plan_.exprs.reserve(3 * goals);
  }

  GoalIndex Goal(std::string name, GoalIndex parent = kNone) {
    biimaps::Goal goal;
    goal.name = std::move(name);
    goal.parent = parent;
    goal.loc = {static_cast<uint32_t>(plan_.goals.size() + 1), 1};
    if (parent != kNone) {
      goal.depth = plan_.goals[parent].depth + 1;
      plan_.goals[parent].children.push_back(
          static_cast<GoalIndex>(plan_.goals.size()));
    }
    plan_.goals.push_back(std::move(goal));
    return static_cast<GoalIndex>(plan_.goals.size() - 1);
  }

  // Adds <dependency ref="target"/> to goal g.
  void Depend(GoalIndex g, GoalIndex target) {
    plan_.goals[g].dependencies.push_back(Completed(g, target, true));
  }

  ExprIndex Completed(GoalIndex owner, GoalIndex target, bool implicit) {
    Expr e;
    e.kind = ExprKind::kCompleted;
    e.owner = owner;
    e.goal = target;
    e.ref = plan_.goals[target].name;
    e.implicit = implicit;
    e.loc = plan_.goals[owner].loc;
    plan_.exprs.push_back(std::move(e));
    return static_cast<ExprIndex>(plan_.exprs.size() - 1);
  }

  biimaps::Goal& operator[](GoalIndex g) { return plan_.goals[g]; }

  Plan Finish() {
    for (biimaps::Goal& goal : plan_.goals) {
      if (goal.children.empty() && !goal.operation) {
        goal.operation = Operation{};
      }
    }
    plan_.static_goal_count = static_cast<uint32_t>(plan_.goals.size());
    plan_.file = "made.xml";
    IndexPlan(plan_);
    return std::move(plan_);
  }

 private:
  Plan plan_;
};

}  // namespace biimaps::lint::testing

#endif  // BIIMAPS_TESTS_LINT_LINT_TEST_UTIL_H_
