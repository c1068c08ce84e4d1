// SPDX-License-Identifier: Apache-2.0
// The plan and the diagnostics of the next version of a document, made
// from the last version's instead of the front end and the whole linter,
// for the one edit where that is exact and cheap (docs/editors.md, "Edit
// speed"): a goal's `priority` value changed to another valid priority of
// the same length.
//
// Why that is exact: the front end reads a goal's `priority` attribute in
// one place (compiler/plan_builder.cc, ReadGoalAttributes), which sets
// Goal::priority when the value is an unsigned integer from 1 to 10, and
// nothing else it builds or reports reads the attribute or the field. A
// same-length edit moves no byte, so every SourceLoc of the plan, every
// front-end diagnostic and every offset the analysis holds stay where
// they were. The new plan is then the old one with that goal's priority
// replaced; of the linter's checks only those lint::ChecksReadingPriority
// (lint/linter.h) lists can report something else, so only they run again
// and their findings replace their old ones in the check order of
// lint::Lint. tests/lsp/lsp_plan_patch_test.cc compares the result with a
// from-scratch analysis after many random edits.
#ifndef BIIMAPS_LSP_PLAN_PATCH_H_
#define BIIMAPS_LSP_PLAN_PATCH_H_

#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lsp/incremental.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {

// A new priority for one goal of the plan.
struct PriorityEdit {
  GoalIndex goal = kNone;
  int priority = 5;
};

// The priority edit `value_edit` (on the text whose outline is
// `old_outline`, before PatchOutline) is, when it changes the `priority`
// value of a `<goal>` element, keeps its length, and the new value is the
// decimal digits of a priority from 1 to 10; `goal_at` (Analysis::goal_at
// of the old text's plan) must hold that element's offset, and `plan`
// must have exactly one goal at its location. Else nullopt.
[[nodiscard]] std::optional<PriorityEdit> FindPriorityEdit(
    const XmlOutline& old_outline, const ValueEdit& value_edit,
    const std::unordered_map<size_t, GoalIndex>& goal_at, const Plan& plan);

// The plan and the diagnostics after `edit`, from the last version's
// `plan` (which its front end accepted without error, so the linter ran)
// and `diagnostics` (its front end's, then its linter's, with the codes
// in `disabled` dropped). Nullopt when `diagnostics` are not in the order
// lint::Lint reports (front end, then check by check): the caller then
// runs the whole chain.
struct PatchedPlan {
  std::shared_ptr<const Plan> plan;
  std::vector<Diagnostic> diagnostics;
};
[[nodiscard]] std::optional<PatchedPlan> PatchPlan(
    const Plan& plan, std::span<const Diagnostic> diagnostics,
    std::span<const Code> disabled, const PriorityEdit& edit);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_PLAN_PATCH_H_
