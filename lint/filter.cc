// SPDX-License-Identifier: Apache-2.0
#include "lint/filter.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace biimaps::lint {

bool Filter::Disabled(Code code) const {
  return std::find(disabled_.begin(), disabled_.end(), code) != disabled_.end();
}

bool Filter::DisablesPhase(Phase phase) const {
  const std::vector<Code> codes = CodesOf(phase);
  return std::all_of(codes.begin(), codes.end(),
                     [this](Code code) { return Disabled(code); });
}

Filter::Verdict Filter::Judge(const Plan& plan, GoalIndex owner,
                              Code code) const {
  if (Disabled(code)) return Verdict::kDrop;
  if (owner != kNone && owner < plan.goals.size()) {
    const CompactVector<Code>& silenced = plan.goals[owner].suppressed;
    if (std::find(silenced.begin(), silenced.end(), code) != silenced.end()) {
      return Verdict::kSuppress;
    }
  }
  return Verdict::kReport;
}

void DropDisabled::Report(Diagnostic diagnostic) {
  if (filter_.Disabled(diagnostic.code)) return;
  next_.Report(std::move(diagnostic));
}

}  // namespace biimaps::lint
