// SPDX-License-Identifier: Apache-2.0
// Small helpers for building findings.
#ifndef BIIMAPS_LINT_FINDING_H_
#define BIIMAPS_LINT_FINDING_H_

#include <fmt/format.h>

#include <string>
#include <string_view>
#include <utility>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps::lint {

// "1 alternative", "2 alternatives".
inline std::string Counted(size_t n, std::string_view noun) {
  return fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s");
}

// A note in the same file as its diagnostic.
inline Note NoteAt(SourceLoc loc, std::string message) {
  return Note{std::string(), loc, std::move(message)};
}

// The location to point at for expression `e`: its own, or its owner
// goal's when the front end made it up (implicit expressions may carry
// no location).
inline SourceLoc ExprLoc(const Plan& plan, ExprIndex e) {
  const Expr& expr = plan.exprs[e];
  if (expr.loc.valid() || expr.owner >= plan.goals.size()) return expr.loc;
  return plan.goals[expr.owner].loc;
}

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_FINDING_H_
