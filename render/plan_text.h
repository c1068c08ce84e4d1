// SPDX-License-Identifier: Apache-2.0
// Short human-readable text for the parts of a goal the diagram shows:
// operations, constraints, conditions and dependency expressions. Plain
// text (not yet escaped for DOT); expressions are walked without
// recursion and cut at kMaxExprText code points.
#ifndef BIIMAPS_RENDER_PLAN_TEXT_H_
#define BIIMAPS_RENDER_PLAN_TEXT_H_

#include <cstddef>
#include <cstdint>
#include <string>

#include "compiler/plan.h"

namespace biimaps::render {

inline constexpr size_t kMaxExprText = 160;

// "1.5", "20", "-0.25": shortest round-trip form.
std::string NumberText(double value);

// "(0, 20, 0)", "home (-40, -30, 0)" for a definition, "target".
std::string CoordinateText(const Plan& plan, const Coordinate& coordinate);

struct OperationText {
  std::string summary;  // "waypoint (0, 20, 0)", "lawnmower 4×200 m"
  std::string detail;  // "from (0, 0, 3), 25 m apart, heading 0°"; may be empty
};
// in_template: the goal is in the target template, where an inspect
// without a coordinate looks at the target.
OperationText DescribeOperation(const Plan& plan, const Operation& op,
                                bool in_template);

// An expression as text: world logic ("battery < 20 and not leak = true")
// or goal logic ("at least 2 of (A, B, C) or D", "message mine from cad").
std::string ExprText(const Plan& plan, ExprIndex root);

// The goal's condition as text: ExprText of the written one, or the
// default (plan.h, HasDefaultCondition) as it would read written out
// ("this"; "A and B" of the non-floating sub-goals). "?" for none.
// REQUIRES: g < plan.goals.size().
std::string ConditionText(const Plan& plan, GoalIndex g);

// The goal's constraints ANDed, "" when it has none.
std::string ConstraintText(const Plan& plan, const Goal& goal);

// How a goal finishes. kDefault: a leaf's plain default (its operation
// finished) or a floating goal. Non-leaf goals whose condition combines
// completed sub-goals give the kind (text "and", "or", "at least 2 of 3");
// anything else gives the expression ("message mine-detected").
struct ConditionSummary {
  enum class Kind : uint8_t { kDefault, kAnd, kOr, kAtLeast, kExpression };
  Kind kind = Kind::kDefault;
  std::string text;
};
// REQUIRES: index < plan.goals.size().
ConditionSummary DescribeCondition(const Plan& plan, GoalIndex index);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_PLAN_TEXT_H_
