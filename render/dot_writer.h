// SPDX-License-Identifier: Apache-2.0
// The plan as a Graphviz DOT graph, in the style of the paper's Figure 1
// and more: goals as nodes with their name, id and priority; the goal
// hierarchy; each goal's operation in a white box inside it; dependencies
// as dotted arrows from the goal that must complete first; how each
// non-leaf completes (and / or / at least k); locks; floating goals drawn
// dashed with their constraint; the target template as its own cluster;
// and a legend. docs/render.md describes the picture.
//
// The output is deterministic (goal order, no hash order) and every plan
// string is escaped, so any Plan the front end returns gives DOT that
// Graphviz accepts, including plans with errors.
#ifndef BIIMAPS_RENDER_DOT_WRITER_H_
#define BIIMAPS_RENDER_DOT_WRITER_H_

#include <ostream>

#include "compiler/plan.h"
#include "render/render_options.h"

namespace biimaps::render {

// REQUIRES: options.focus is kNone or a goal of `plan`.
void WriteDot(const Plan& plan, const RenderOptions& options,
              std::ostream& out);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_DOT_WRITER_H_
