// SPDX-License-Identifier: Apache-2.0
#include "lint/reporter.h"

#include <utility>

namespace biimaps::lint {

Reporter::Reporter(const Plan& plan, std::span<const Code> disabled,
                   DiagnosticSink& sink)
    : plan_(plan), filter_(disabled), sink_(sink) {}

void Reporter::Report(GoalIndex owner, Diagnostic diagnostic) {
  switch (filter_.Judge(plan_, owner, diagnostic.code)) {
    case Filter::Verdict::kDrop:
      return;
    case Filter::Verdict::kSuppress:
      ++suppressed_;
      return;
    case Filter::Verdict::kReport:
      ++reported_;
      sink_.Report(std::move(diagnostic));
      return;
  }
}

}  // namespace biimaps::lint
