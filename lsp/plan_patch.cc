// SPDX-License-Identifier: Apache-2.0
#include "lsp/plan_patch.h"

#include <algorithm>
#include <string_view>
#include <utility>

#include "lint/check.h"
#include "lint/filter.h"
#include "lint/linter.h"

namespace biimaps::lsp {
namespace {

constexpr size_t kNoCheck = static_cast<size_t>(-1);

// The index in lint::AllChecks() of the check that may report `code`.
size_t CheckOf(Code code) {
  const std::span<const lint::Check> checks = lint::AllChecks();
  for (size_t c = 0; c < checks.size(); ++c) {
    const std::span<const Code> codes = checks[c].codes;
    if (std::find(codes.begin(), codes.end(), code) != codes.end()) return c;
  }
  return kNoCheck;
}

bool ReadsPriority(const lint::Check& check) {
  const std::span<const std::string_view> names = lint::ChecksReadingPriority();
  return std::find(names.begin(), names.end(), check.name) != names.end();
}

// The last version's diagnostics split into the front end's and each
// check's, when they come in the order the chain reports them (front end,
// then the checks in table order); else false.
bool Split(std::span<const Diagnostic> diagnostics,
           std::vector<Diagnostic>& front_end,
           std::vector<std::vector<Diagnostic>>& by_check) {
  size_t last = 0;
  bool in_lint = false;
  for (const Diagnostic& d : diagnostics) {
    const Phase phase = RuleOf(d.code).phase;
    if (phase == Phase::kDocument || phase == Phase::kNames) {
      if (in_lint) return false;
      front_end.push_back(d);
      continue;
    }
    const size_t check = CheckOf(d.code);
    if (phase != Phase::kLint || check == kNoCheck || check < last) {
      return false;
    }
    in_lint = true;
    last = check;
    by_check[check].push_back(d);
  }
  return true;
}

// What `check` reports on `plan`, as the chain keeps it (report/lint_run.h:
// the codes in `disabled` dropped).
std::vector<Diagnostic> RunCheck(const Plan& plan, const lint::Check& check,
                                 std::span<const Code> disabled) {
  const lint::Filter filter(disabled);
  DiagnosticList kept;
  lint::DropDisabled drop(filter, kept);
  lint::LintOptions options;
  options.disabled.assign(disabled.begin(), disabled.end());
  options.only = {check.name};
  (void)lint::Lint(plan, options, drop);
  return kept.Take();
}

bool IsPriorityDigits(std::string_view value, int& priority) {
  if (value.empty() || value.size() > 2) return false;
  int p = 0;
  for (char c : value) {
    if (c < '0' || c > '9') return false;
    p = p * 10 + (c - '0');
  }
  priority = p;
  return p >= 1 && p <= 10;
}

}  // namespace

std::optional<PriorityEdit> FindPriorityEdit(
    const XmlOutline& old_outline, const ValueEdit& value_edit,
    const std::unordered_map<size_t, GoalIndex>& goal_at, const Plan& plan) {
  if (value_edit.edit.new_end != value_edit.edit.old_end) return std::nullopt;
  const XmlElement& element = old_outline.elements[value_edit.element];
  if (element.name != "goal" ||
      element.attributes[value_edit.attribute].name != "priority") {
    return std::nullopt;
  }
  PriorityEdit out;
  if (!IsPriorityDigits(value_edit.value, out.priority)) return std::nullopt;
  const auto it = goal_at.find(element.begin);
  if (it == goal_at.end() || it->second >= plan.goals.size()) {
    return std::nullopt;
  }
  out.goal = it->second;
  // goal_at keeps the first goal of a location; another goal built from
  // the same element would need the new priority too.
  const SourceLoc loc = plan.goals[out.goal].loc;
  const auto same =
      std::count_if(plan.goals.begin(), plan.goals.end(), [&](const Goal& g) {
        return g.loc.line == loc.line && g.loc.column == loc.column;
      });
  if (same != 1) return std::nullopt;
  return out;
}

std::optional<PatchedPlan> PatchPlan(const Plan& plan,
                                     std::span<const Diagnostic> diagnostics,
                                     std::span<const Code> disabled,
                                     const PriorityEdit& edit) {
  const std::span<const lint::Check> checks = lint::AllChecks();
  PatchedPlan out;
  std::vector<std::vector<Diagnostic>> by_check(checks.size());
  if (!Split(diagnostics, out.diagnostics, by_check)) return std::nullopt;
  auto next = std::make_shared<Plan>(plan);
  next->goals[edit.goal].priority = edit.priority;
  for (size_t c = 0; c < checks.size(); ++c) {
    std::vector<Diagnostic> found = ReadsPriority(checks[c])
                                        ? RunCheck(*next, checks[c], disabled)
                                        : std::move(by_check[c]);
    for (Diagnostic& d : found) out.diagnostics.push_back(std::move(d));
  }
  out.plan = std::move(next);
  return out;
}

}  // namespace biimaps::lsp
