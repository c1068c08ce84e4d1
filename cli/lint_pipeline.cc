#include "cli/lint_pipeline.h"

#include <algorithm>
#include <utility>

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

void RunLinter(const std::optional<Plan>& plan, const ErrorCounter& counter,
               std::span<const Code> disabled, DisabledFilter& filter,
               FileResult& result) {
  if (!plan || counter.errors() > 0) return;
  lint::LintOptions options;
  options.disabled.assign(disabled.begin(), disabled.end());
  result.suppressed = lint::Lint(*plan, options, filter).suppressed;
  result.linted = true;
}

}  // namespace

FileResult LintFile(const std::string& path, std::span<const Code> disabled) {
  FileResult result;
  DisabledFilter filter(disabled, result.diagnostics);
  ErrorCounter counter(filter);  // counts before filtering
  LoadResult loaded = schema::LoadPlan(path, counter);
  if (loaded.io_error) {
    result.io_error = std::move(loaded.io_error);
    result.diagnostics.clear();
    return result;
  }
  RunLinter(loaded.plan, counter, disabled, filter, result);
  return result;
}

FileResult LintXml(std::string_view xml, const std::string& path,
                   std::span<const Code> disabled) {
  FileResult result;
  DisabledFilter filter(disabled, result.diagnostics);
  ErrorCounter counter(filter);
  std::optional<Plan> plan =
      ParsePlan(xml, path, schema::ValidatingOptions(), counter);
  RunLinter(plan, counter, disabled, filter, result);
  return result;
}

}  // namespace biimaps::cli
