#include "lint/reporter.h"

#include <algorithm>
#include <utility>

namespace biimaps::lint {

Reporter::Reporter(const Plan& plan, std::span<const Code> disabled,
                   DiagnosticSink& sink)
    : plan_(plan), disabled_(disabled), sink_(sink) {}

bool Reporter::Disabled(Code code) const {
  return std::find(disabled_.begin(), disabled_.end(), code) != disabled_.end();
}

void Reporter::Report(GoalIndex owner, Diagnostic diagnostic) {
  if (Disabled(diagnostic.code)) return;
  if (owner != kNone && owner < plan_.goals.size()) {
    const std::vector<Code>& silenced = plan_.goals[owner].suppressed;
    if (std::find(silenced.begin(), silenced.end(), diagnostic.code) !=
        silenced.end()) {
      ++suppressed_;
      return;
    }
  }
  ++reported_;
  sink_.Report(std::move(diagnostic));
}

}  // namespace biimaps::lint
