// SPDX-License-Identifier: Apache-2.0
#include "render/marks.h"

#include <algorithm>
#include <vector>

namespace biimaps::render {

Marks MarksFromDiagnostics(const Plan& plan,
                           std::span<const Diagnostic> diagnostics) {
  // Goals with a location, in document order. The template's goals come
  // before the root goal in the file but after it in Plan::goals.
  std::vector<GoalIndex> by_loc;
  for (GoalIndex i = 0; i < plan.goals.size(); ++i) {
    if (plan.goals[i].loc.valid()) by_loc.push_back(i);
  }
  std::stable_sort(by_loc.begin(), by_loc.end(), [&](GoalIndex a, GoalIndex b) {
    return plan.goals[a].loc < plan.goals[b].loc;
  });
  Marks marks;
  for (const Diagnostic& d : diagnostics) {
    Mark mark{d.severity, d.code, d.message};
    if (!d.loc.valid() || (!d.file.empty() && d.file != plan.file)) {
      marks.plan.push_back(std::move(mark));
      continue;
    }
    auto it = std::upper_bound(
        by_loc.begin(), by_loc.end(), d.loc,
        [&](SourceLoc loc, GoalIndex g) { return loc < plan.goals[g].loc; });
    if (it == by_loc.begin()) {
      marks.plan.push_back(std::move(mark));
    } else {
      marks.goals[*std::prev(it)].push_back(std::move(mark));
    }
  }
  return marks;
}

Severity WorstSeverity(std::span<const Mark> marks) {
  Severity worst = Severity::kNote;
  for (const Mark& mark : marks) worst = std::max(worst, mark.severity);
  return worst;
}

}  // namespace biimaps::render
