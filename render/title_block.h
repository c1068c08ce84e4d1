// SPDX-License-Identifier: Apache-2.0
// The diagram's title block: plan name, fleet, world, what the view
// shows, the lint summary, and a legend of exactly the symbols that the
// drawing uses. Written as the graph's HTML-like label so it never
// disturbs the layout of the goal tree. Internal to render/.
#ifndef BIIMAPS_RENDER_TITLE_BLOCK_H_
#define BIIMAPS_RENDER_TITLE_BLOCK_H_

#include <string>

#include "compiler/plan.h"
#include "render/render_options.h"

namespace biimaps::render {

// What the drawing holds.
struct Features {
  bool operations = false;
  bool non_leaf = false;
  bool dependencies = false;
  bool junctions = false;
  bool floating = false;
  bool constraints = false;
  bool execution_lock = false;
  bool completion_lock = false;
  bool template_cluster = false;
  bool folded = false;
  bool context = false;
  bool errors = false;
  bool warnings = false;
  bool notes = false;
  size_t drawn_goals = 0;
};

// A legend of the symbols `features` says the drawing uses (legend.cc).
std::string LegendTable(const Features& features);

// The label, without the enclosing < >.
std::string TitleBlock(const Plan& plan, const RenderOptions& options,
                       const Features& features);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_TITLE_BLOCK_H_
