// SPDX-License-Identifier: Apache-2.0
#include "report/lint_run.h"

#include <chrono>
#include <future>
#include <utility>

#include "executor/explorer.h"
#include "lint/filter.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::report {
namespace {

// What the linter and the deep check add for one plan.
struct LintPart {
  size_t suppressed = 0;  // the linter's
  DeepResult deep;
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

// Counts the explorer's findings into the summary and keeps those to
// report.
void Judge(const Plan& plan, const lint::Filter& filter,
           const executor::ExploreResult& explored, DeepResult& out) {
  DeepCheckSummary& summary = *out.summary;
  summary.status = explored.complete
                       ? DeepCheckSummary::Status::kComplete
                       : DeepCheckSummary::Status::kBudgetExhausted;
  summary.work_limited = explored.work_limited;
  summary.stopped = explored.stopped;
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
        ++out.suppressed;
        ++summary.suppressed;
        break;
      case lint::Filter::Verdict::kReport:
        out.diagnostics.push_back(std::move(diagnostic));
        break;
    }
  }
}

// The deep check on a plan the linter accepted (see LintFile).
DeepResult RunDeepCheck(const Plan& plan, const lint::Filter& filter,
                        const DeepCheckOptions& deep, bool lint_errors) {
  DeepResult out;
  if (!deep.enabled || plan.fleet.empty() ||
      filter.DisablesPhase(Phase::kDeep)) {
    return out;
  }
  out.summary.emplace();
  DeepCheckSummary& summary = *out.summary;
  summary.budget = deep.budget;
  if (lint_errors) {
    summary.status = DeepCheckSummary::Status::kSkipped;
    return out;
  }
  executor::ExploreOptions options;
  options.state_budget = deep.budget;
  options.stop = deep.stop;
  const auto start = std::chrono::steady_clock::now();
  const executor::ExploreResult explored = executor::Explore(plan, options);
  if (deep.timing) {
    summary.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
            .count();
  }
  if (explored.too_large) {
    summary.status = DeepCheckSummary::Status::kSkipped;
    summary.too_large = true;
    summary.size = executor::FleetSize(plan);
    return out;
  }
  Judge(plan, filter, explored, out);
  return out;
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
  part.deep = RunDeepCheck(plan, filter, deep, errors.errors() > 0);
  return part;
}

// Folds the linter's part into the file's result.
void Add(std::optional<LintPart> part, FileResult& result) {
  if (!part) return;
  result.linted = true;
  result.suppressed += part->suppressed + part->deep.suppressed;
  for (Diagnostic& d : part->deep.diagnostics) {
    result.diagnostics.push_back(std::move(d));
  }
  result.deep = part->deep.summary;
}

using FrontEnd = std::optional<Plan> (*)(std::string_view, std::string,
                                         const FrontEndOptions&,
                                         DiagnosticSink&);

// The chain on a text, with `front_end` (ParsePlan, or BuildAccepted
// beside a validation) as its first phase.
FileResult Chain(std::string_view xml, const std::string& path,
                 std::span<const Code> disabled, const DeepCheckOptions& deep,
                 FrontEnd front_end) {
  FileResult result;
  const lint::Filter filter(disabled);
  DiagnosticList kept;
  lint::DropDisabled drop(filter, kept);
  ErrorCounter counter(drop);
  std::optional<Plan> plan =
      front_end(xml, path, schema::ValidatingOptions(), counter);
  std::optional<LintPart> part;
  if (plan && counter.errors() == 0) {
    part = LintPlan(*plan, disabled, deep, counter);
  }
  result.diagnostics = kept.Take();
  Add(std::move(part), result);
  if (plan) result.plan = std::make_shared<const Plan>(std::move(*plan));
  return result;
}

}  // namespace

FileResult LintFile(const std::string& path, std::span<const Code> disabled,
                    const DeepCheckOptions& deep, SourceCache* sources) {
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
                         if (sources == nullptr) {
                           part = LintPlan(plan, disabled, deep, sink);
                           return;
                         }
                         DiagnosticList found;
                         part = LintPlan(plan, disabled, deep, found);
                         std::vector<Diagnostic> list = found.Take();
                         WantLinesOf(list, *sources);
                         for (Diagnostic& d : list) sink.Report(std::move(d));
                       });
  if (!loaded.status.ok()) {
    result.status = std::move(loaded.status);
    return result;
  }
  result.diagnostics = kept.Take();
  if (loaded.then_ran) Add(std::move(part), result);
  if (loaded.plan) {
    result.plan = std::make_shared<const Plan>(std::move(*loaded.plan));
  }
  return result;
}

FileResult LintXml(std::string_view xml, const std::string& path,
                   std::span<const Code> disabled, const DeepCheckOptions& deep,
                   const XmlLintOptions& how) {
  if (how.known_valid) return Chain(xml, path, disabled, deep, BuildAccepted);
  if (xml.size() < how.overlap_min_bytes) {
    return Chain(xml, path, disabled, deep, ParsePlan);
  }
  const FrontEndOptions options = schema::ValidatingOptions();
  std::future<bool> accepted = std::async(
      std::launch::async, [&] { return SchemaAccepts(xml, options); });
  FileResult result = Chain(xml, path, disabled, deep, BuildAccepted);
  if (accepted.get()) return result;
  // BuildAccepted means nothing on a text the schema rejects.
  return Chain(xml, path, disabled, deep, ParsePlan);
}

DeepResult DeepCheck(const Plan& plan, std::span<const Code> disabled,
                     const DeepCheckOptions& deep) {
  return RunDeepCheck(plan, lint::Filter(disabled), deep, false);
}

}  // namespace biimaps::report
