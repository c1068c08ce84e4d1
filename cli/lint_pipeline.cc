// SPDX-License-Identifier: Apache-2.0
#include "cli/lint_pipeline.h"

#include <chrono>
#include <utility>

#include "executor/explorer.h"
#include "lint/filter.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

// What the linter and the deep check add for one plan.
struct LintPart {
  size_t suppressed = 0;
  std::vector<Diagnostic> deep_diagnostics;
  std::optional<report::DeepCheckSummary> deep;
};

// Counts the errors that pass through and are not disabled.
class EnabledErrors : public DiagnosticSink {
 public:
  EnabledErrors(const lint::Filter& filter, DiagnosticSink& next)
      : filter_(filter), next_(next) {}
  void Report(Diagnostic diagnostic) override {
    if (diagnostic.severity == Severity::kError &&
        !filter_.Disabled(diagnostic.code)) {
      ++errors_;
    }
    next_.Report(std::move(diagnostic));
  }
  [[nodiscard]] size_t errors() const { return errors_; }

 private:
  const lint::Filter& filter_;
  DiagnosticSink& next_;
  size_t errors_ = 0;
};

// The deep check on a plan the linter accepted (see LintFile).
void RunDeepCheck(const Plan& plan, const lint::Filter& filter,
                  const DeepCheckOptions& deep, bool lint_errors,
                  LintPart& part) {
  if (!deep.enabled || plan.fleet.empty() ||
      filter.DisablesPhase(Phase::kDeep)) {
    return;
  }
  report::DeepCheckSummary summary;
  summary.budget = deep.budget;
  if (lint_errors) {
    summary.status = report::DeepCheckSummary::Status::kSkipped;
    part.deep = summary;
    return;
  }
  executor::ExploreOptions options;
  options.state_budget = deep.budget;
  const auto start = std::chrono::steady_clock::now();
  const executor::ExploreResult explored = executor::Explore(plan, options);
  if (deep.timing) {
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
  }
  if (explored.too_large) {
    summary.status = report::DeepCheckSummary::Status::kSkipped;
    summary.too_large = true;
    summary.size = executor::FleetSize(plan);
    part.deep = summary;
    return;
  }
  summary.status = explored.complete
                       ? report::DeepCheckSummary::Status::kComplete
                       : report::DeepCheckSummary::Status::kBudgetExhausted;
  summary.work_limited = explored.work_limited;
  summary.states = explored.states;
  summary.transitions = explored.transitions;
  summary.depth = explored.depth;
  summary.deadlocks = explored.deadlocks.size();
  for (const executor::Deadlock& d : explored.deadlocks) {
    Diagnostic diagnostic = executor::DeadlockDiagnostic(plan, d);
    switch (filter.Judge(plan, d.blame, diagnostic.code)) {
      case lint::Filter::Verdict::kDrop:
        break;
      case lint::Filter::Verdict::kSuppress:
        ++part.suppressed;
        ++summary.suppressed;
        break;
      case lint::Filter::Verdict::kReport:
        part.deep_diagnostics.push_back(std::move(diagnostic));
        break;
    }
  }
  part.deep = summary;
}

// The linter, then the deep check, on a plan the front end accepted.
LintPart LintPlan(const Plan& plan, std::span<const Code> disabled,
                  const DeepCheckOptions& deep, DiagnosticSink& sink) {
  LintPart part;
  const lint::Filter filter(disabled);
  lint::LintOptions options;
  options.disabled.assign(disabled.begin(), disabled.end());
  EnabledErrors errors(filter, sink);
  part.suppressed = lint::Lint(plan, options, errors).suppressed;
  RunDeepCheck(plan, filter, deep, errors.errors() > 0, part);
  return part;
}

// Folds the linter's part into the file's result.
void Add(std::optional<LintPart> part, FileResult& result) {
  if (!part) return;
  result.linted = true;
  result.suppressed += part->suppressed;
  for (Diagnostic& d : part->deep_diagnostics) {
    result.diagnostics.push_back(std::move(d));
  }
  result.deep = part->deep;
}

}  // namespace

FileResult LintFile(const std::string& path, std::span<const Code> disabled,
                    const DeepCheckOptions& deep) {
  FileResult result;
  const lint::Filter filter(disabled);
  DiagnosticList kept;
  lint::DropDisabled drop(filter, kept);
  ErrorCounter counter(drop);  // counts before filtering
  // On a big plan the linter runs while the schema validation is still
  // going (LoadPlanFileThen).
  std::optional<LintPart> part;
  LoadResult loaded =
      LoadPlanFileThen(path, schema::ValidatingOptions(), counter,
                       [&](const Plan& plan, DiagnosticSink& sink) {
                         part = LintPlan(plan, disabled, deep, sink);
                       });
  if (!loaded.status.ok()) {
    result.status = std::move(loaded.status);
    return result;
  }
  result.diagnostics = kept.Take();
  if (loaded.then_ran) Add(std::move(part), result);
  return result;
}

FileResult LintXml(std::string_view xml, const std::string& path,
                   std::span<const Code> disabled,
                   const DeepCheckOptions& deep) {
  FileResult result;
  const lint::Filter filter(disabled);
  DiagnosticList kept;
  lint::DropDisabled drop(filter, kept);
  ErrorCounter counter(drop);
  std::optional<Plan> plan =
      ParsePlan(xml, path, schema::ValidatingOptions(), counter);
  std::optional<LintPart> part;
  if (plan && counter.errors() == 0) {
    part = LintPlan(*plan, disabled, deep, counter);
  }
  result.diagnostics = kept.Take();
  Add(std::move(part), result);
  return result;
}

}  // namespace biimaps::cli
