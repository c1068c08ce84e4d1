// SPDX-License-Identifier: Apache-2.0
// Which goal a diagnostic is about, so lint findings can be drawn on the
// diagram. Diagnostics carry a location, not a goal: a finding belongs to
// the goal whose element starts last at or before its location (a goal's
// own dependencies, constraints, condition and operation come before its
// sub-goals in the XML, so this is the innermost enclosing goal).
#ifndef BIIMAPS_RENDER_MARKS_H_
#define BIIMAPS_RENDER_MARKS_H_

#include <span>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "render/render_options.h"

namespace biimaps::render {

// Findings before the first goal (definitions, world, fleet), without a
// location, or in another file go to Marks::plan. Keeps input order.
Marks MarksFromDiagnostics(const Plan& plan,
                           std::span<const Diagnostic> diagnostics);

// The worst severity among `marks`. REQUIRES: !marks.empty().
Severity WorstSeverity(std::span<const Mark> marks);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_MARKS_H_
