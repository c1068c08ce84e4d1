// SPDX-License-Identifier: Apache-2.0
// The HTML-like labels and tooltips of goal nodes and folded groups.
// Internal to render/; returned labels exclude the enclosing < >.
#ifndef BIIMAPS_RENDER_GOAL_LABEL_H_
#define BIIMAPS_RENDER_GOAL_LABEL_H_

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/plan.h"
#include "render/render_options.h"

namespace biimaps::render {

// "id 3 · priority 5", "id +0 · priority 10" (template: offset in the
// target's id block), with " · floating" for floating goals.
std::string MetaText(const Plan& plan, GoalIndex g);

struct GoalLabelOptions {
  bool operations = true;
  bool context = false;  // greyed, outside the focus
};

// REQUIRES: g < plan.goals.size().
std::string GoalLabel(const Plan& plan, GoalIndex g,
                      const GoalLabelOptions& options,
                      std::span<const Mark> marks);
// Plain text (not yet quoted): the goal in full, one fact a line.
std::string GoalTooltip(const Plan& plan, GoalIndex g,
                        std::span<const Mark> marks);

// A folded subtree: "12 goals", "(3 floating)", and its findings.
std::string FoldedLabel(uint32_t goals, uint32_t floating,
                        std::span<const Mark> marks);
// The folded goals' names (the first ones) and findings.
std::string FoldedTooltip(const Plan& plan, std::span<const GoalIndex> goals,
                          std::span<const Mark> marks);

// "✖ BIM205 BIM301" in the colour of the worst finding, as a label row;
// "" without marks.
std::string MarkRow(std::span<const Mark> marks);

// Small text in a colour: <FONT POINT-SIZE=".." COLOR="..">html</FONT>.
std::string Font(std::string_view html, int point_size, std::string_view color);
// Clean text wrapped at `width` and escaped, lines joined by <BR/>.
std::string WrappedHtml(std::string_view text, size_t width);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_GOAL_LABEL_H_
