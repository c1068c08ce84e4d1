#include "cli/lint_pipeline.h"

#include <algorithm>
#include <chrono>
#include <utility>

#include "executor/explorer.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

// Drops disabled codes and keeps the rest.
class DisabledFilter : public DiagnosticSink {
 public:
  DisabledFilter(std::span<const Code> disabled, std::vector<Diagnostic>& out)
      : disabled_(disabled), out_(out) {}

  void Report(Diagnostic diagnostic) override {
    if (std::find(disabled_.begin(), disabled_.end(), diagnostic.code) !=
        disabled_.end()) {
      return;
    }
    out_.push_back(std::move(diagnostic));
  }

 private:
  std::span<const Code> disabled_;
  std::vector<Diagnostic>& out_;
};

bool Disabled(std::span<const Code> disabled, Code code) {
  return std::find(disabled.begin(), disabled.end(), code) != disabled.end();
}

// The deep check on a plan the linter accepted (see LintFile).
void RunDeepCheck(const Plan& plan, std::span<const Code> disabled,
                  const DeepCheckOptions& deep, FileResult& result) {
  if (!deep.enabled || plan.fleet.empty() ||
      Disabled(disabled, Code::kLockDeadlock)) {
    return;
  }
  DeepCheckSummary summary;
  summary.budget = deep.budget;
  const bool errors = std::any_of(
      result.diagnostics.begin(), result.diagnostics.end(),
      [](const Diagnostic& d) { return d.severity == Severity::kError; });
  if (errors) {
    summary.status = DeepCheckSummary::Status::kSkipped;
    result.deep = summary;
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
    summary.status = DeepCheckSummary::Status::kSkipped;
    summary.too_large = true;
    summary.size = static_cast<uint64_t>(plan.goals.size()) * plan.fleet.size();
    result.deep = summary;
    return;
  }
  summary.status = explored.complete
                       ? DeepCheckSummary::Status::kComplete
                       : DeepCheckSummary::Status::kBudgetExhausted;
  summary.work_limited = explored.work_limited;
  summary.states = explored.states;
  summary.transitions = explored.transitions;
  summary.depth = explored.depth;
  summary.deadlocks = explored.deadlocks.size();
  for (const executor::Deadlock& d : explored.deadlocks) {
    const std::vector<Code>& quiet = plan.goals[d.blame].suppressed;
    if (std::find(quiet.begin(), quiet.end(), Code::kLockDeadlock) !=
        quiet.end()) {
      ++result.suppressed;
      ++summary.suppressed;
      continue;
    }
    result.diagnostics.push_back(executor::DeadlockDiagnostic(plan, d));
  }
  result.deep = summary;
}

void RunLinter(const std::optional<Plan>& plan, const ErrorCounter& counter,
               std::span<const Code> disabled, const DeepCheckOptions& deep,
               DisabledFilter& filter, FileResult& result) {
  if (!plan || counter.errors() > 0) return;
  lint::LintOptions options;
  options.disabled.assign(disabled.begin(), disabled.end());
  result.suppressed = lint::Lint(*plan, options, filter).suppressed;
  result.linted = true;
  RunDeepCheck(*plan, disabled, deep, result);
}

}  // namespace

FileResult LintFile(const std::string& path, std::span<const Code> disabled,
                    const DeepCheckOptions& deep) {
  FileResult result;
  DisabledFilter filter(disabled, result.diagnostics);
  ErrorCounter counter(filter);  // counts before filtering
  LoadResult loaded = schema::LoadPlan(path, counter);
  if (loaded.io_error) {
    result.io_error = std::move(loaded.io_error);
    result.diagnostics.clear();
    return result;
  }
  RunLinter(loaded.plan, counter, disabled, deep, filter, result);
  return result;
}

FileResult LintXml(std::string_view xml, const std::string& path,
                   std::span<const Code> disabled,
                   const DeepCheckOptions& deep) {
  FileResult result;
  DisabledFilter filter(disabled, result.diagnostics);
  ErrorCounter counter(filter);
  std::optional<Plan> plan =
      ParsePlan(xml, path, schema::ValidatingOptions(), counter);
  RunLinter(plan, counter, disabled, deep, filter, result);
  return result;
}

}  // namespace biimaps::cli
