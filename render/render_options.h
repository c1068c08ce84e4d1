// SPDX-License-Identifier: Apache-2.0
// What `WriteDot` draws: which part of the plan, how much detail, and the
// lint findings to mark on it. Plain data; the cli fills it from flags.
#ifndef BIIMAPS_RENDER_RENDER_OPTIONS_H_
#define BIIMAPS_RENDER_RENDER_OPTIONS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps::render {

enum class RankDir : uint8_t { kTopToBottom, kLeftToRight };

// One finding drawn on the diagram.
struct Mark {
  Severity severity = Severity::kError;
  Code code{};
  std::string message;
};

// Findings by goal, e.g. from lint (see MarksFromDiagnostics).
struct Marks {
  std::map<GoalIndex, std::vector<Mark>> goals;
  std::vector<Mark> plan;  // findings that belong to no goal
};

// The node budget of a drawing of the whole plan: above it FoldToBudget
// (plan_view.h) folds the tree (docs/render.md, "Big plans", says how it
// was chosen). `biimaps render --max-nodes` overrides it.
inline constexpr uint32_t kDefaultMaxNodes = 1000;

struct RenderOptions {
  // Draw only this goal's subtree, its ancestors, and the goals that its
  // subtree's dependencies touch (either way). Default: the whole plan.
  GoalIndex focus = kNone;
  // Goals more than `depth` levels below a drawn root (the plan root, the
  // target template's root, or the focus goal) are folded into one node
  // per subtree that says how many goals it holds. Default: no folding.
  std::optional<uint32_t> depth;
  // `depth` was chosen by FoldToBudget (plan_view.h) to keep a big plan
  // readable, not asked for; the title block says so.
  bool auto_folded = false;
  bool operations = true;  // show each goal's operation
  RankDir rankdir = RankDir::kTopToBottom;
  bool legend = true;
  // Present: draw lint findings (errors red, warnings amber, codes in a
  // label and the tooltip) and a lint summary, even when it is empty.
  std::optional<Marks> marks;
};

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_RENDER_OPTIONS_H_
