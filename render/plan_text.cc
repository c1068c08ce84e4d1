// SPDX-License-Identifier: Apache-2.0
#include "render/plan_text.h"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/dot_text.h"

namespace biimaps::render {

std::string NumberText(double value) {
  if (value == 0) return "0";  // no "-0"
  return fmt::format("{}", value);
}

namespace {

// "(x, y, z)", or as the author wrote it in a georeferenced plan:
// "(56.3857962°N, 4.1995953°W, 3)".
std::string PointText(const Vec3& v, const HeapOptional<GeoPoint>& geo) {
  if (geo) {
    return fmt::format("({}°{}, {}°{}, {})", NumberText(std::fabs(geo->lat)),
                       geo->lat < 0 ? 'S' : 'N',
                       NumberText(std::fabs(geo->lon)),
                       geo->lon < 0 ? 'W' : 'E', NumberText(v.z));
  }
  return fmt::format("({}, {}, {})", NumberText(v.x), NumberText(v.y),
                     NumberText(v.z));
}

}  // namespace

std::string CoordinateText(const Plan& plan, const Coordinate& coordinate) {
  if (coordinate.target) return "target";
  if (coordinate.definition < plan.definitions.size()) {
    const Definition& d = plan.definitions[coordinate.definition];
    return d.name + " " + PointText(coordinate.value, d.geo);
  }
  return PointText(coordinate.value, coordinate.geo);
}

namespace {

// "a, b, c" of the non-empty parts.
std::string JoinParts(const std::vector<std::string>& parts) {
  std::string out;
  for (const std::string& part : parts) {
    if (part.empty()) continue;
    if (!out.empty()) out += ", ";
    out += part;
  }
  return out;
}

OperationText DescribeWaypoint(const Plan& plan, const Operation& op) {
  OperationText text{"waypoint", ""};
  if (op.position) text.summary += " " + CoordinateText(plan, *op.position);
  std::vector<std::string> detail;
  if (op.speed) detail.push_back(NumberText(op.speed->value) + " m/s");
  if (op.heading) {
    detail.push_back("heading " + NumberText(op.heading->value) + "°");
  }
  if (op.position_tolerance) {
    detail.push_back("± " + CoordinateText(plan, *op.position_tolerance));
  }
  text.detail = JoinParts(detail);
  return text;
}

OperationText DescribeLawnmower(const Plan& plan, const Operation& op) {
  OperationText text;
  text.summary =
      fmt::format("lawnmower {}×{} m", op.legs, NumberText(op.leg_length));
  std::vector<std::string> detail;
  if (op.position)
    detail.push_back("from " + CoordinateText(plan, *op.position));
  if (op.legs > 1) detail.push_back(NumberText(op.spacing) + " m apart");
  if (op.heading) {
    detail.push_back("heading " + NumberText(op.heading->value) + "°");
  }
  if (op.speed) detail.push_back(NumberText(op.speed->value) + " m/s");
  text.detail = JoinParts(detail);
  return text;
}

OperationText DescribeHold(const Plan& plan, const Operation& op) {
  OperationText text{std::string(OpKindName(op.kind)), ""};
  if (op.position) text.summary += " " + CoordinateText(plan, *op.position);
  std::vector<std::string> detail;
  if (op.duration) detail.push_back(NumberText(*op.duration) + " s");
  if (op.radius) detail.push_back("radius " + NumberText(*op.radius) + " m");
  text.detail = JoinParts(detail);
  return text;
}

OperationText DescribeAction(const Operation& op) {
  OperationText text{"action " + op.extra().action_type, ""};
  std::vector<std::string> detail;
  for (const ActionParam& param : op.extra().params) {
    detail.push_back(param.name + "=" + param.value);
  }
  if (!op.extra().capability.empty())
    detail.push_back("needs " + op.extra().capability);
  if (op.duration) detail.push_back(NumberText(*op.duration) + " s");
  text.detail = Truncate(JoinParts(detail), kMaxExprText);
  return text;
}

}  // namespace

OperationText DescribeOperation(const Plan& plan, const Operation& op,
                                bool in_template) {
  switch (op.kind) {
    case OpKind::kWaypoint:
      return DescribeWaypoint(plan, op);
    case OpKind::kLawnmower:
      return DescribeLawnmower(plan, op);
    case OpKind::kLoiter:
      return DescribeHold(plan, op);
    case OpKind::kInspect: {
      OperationText text = DescribeHold(plan, op);
      if (!op.position && in_template) text.summary += " target";
      return text;
    }
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo: {
      OperationText text{std::string(OpKindName(op.kind)), ""};
      if (op.extra().range)
        text.detail = "range " + NumberText(*op.extra().range) + " m";
      return text;
    }
    case OpKind::kAction:
      return DescribeAction(op);
    case OpKind::kSurface:
    case OpKind::kAbort:
      break;
  }
  return OperationText{std::string(OpKindName(op.kind)), ""};
}

namespace {

std::string_view CompareText(CompareOp op) {
  switch (op) {
    case CompareOp::kEq:
      return "=";
    case CompareOp::kNe:
      return "≠";
    case CompareOp::kLt:
      return "<";
    case CompareOp::kLe:
      return "≤";
    case CompareOp::kGt:
      return ">";
    case CompareOp::kGe:
      return "≥";
  }
  return "?";
}

// Text of an expression without children.
std::string LeafText(const Plan& plan, const Expr& e) {
  switch (e.kind) {
    case ExprKind::kCompleted:
      if (e.is_this) return "this";
      if (e.goal < plan.goals.size()) return plan.goals[e.goal].name;
      return e.ref.str();
    case ExprKind::kMessage:
      return "message " + e.text.str() +
             (e.source.empty() ? "" : " from " + e.source.str());
    case ExprKind::kVar: {
      std::string name = e.variable < plan.variables.size()
                             ? plan.variables[e.variable].name
                             : (e.ref.empty() ? "?" : e.ref.str());
      std::string value =
          e.value_text.empty() ? NumberText(e.value) : e.value_text.str();
      return fmt::format("{} {} {}", name, CompareText(e.op), value);
    }
    case ExprKind::kAnd:
      return "(empty and)";
    case ExprKind::kOr:
      return "(empty or)";
    case ExprKind::kAtLeast:
      return fmt::format("at least {} of ()", e.n);
    case ExprKind::kNot:
      return "not ?";
  }
  return "?";
}

bool IsCompound(const Expr& e) {
  return (e.kind == ExprKind::kAnd || e.kind == ExprKind::kOr) &&
         e.children.size() > 1;
}

// Text of an expression from its children's texts.
std::string CombineText(const Plan& plan, const Expr& e,
                        const std::vector<std::string>& parts) {
  if (parts.empty()) return LeafText(plan, e);
  if (e.kind == ExprKind::kAtLeast) {
    std::string list;
    for (const std::string& part : parts) {
      list += (list.empty() ? "" : ", ") + part;
    }
    return fmt::format("at least {} of ({})", e.n, list);
  }
  if (e.kind == ExprKind::kNot) return "not " + parts.front();
  const std::string_view op = e.kind == ExprKind::kOr ? " or " : " and ";
  std::string out;
  for (const std::string& part : parts) {
    if (!out.empty()) out += op;
    out += part;
  }
  return out;
}

}  // namespace

std::string ExprText(const Plan& plan, ExprIndex root) {
  if (root >= plan.exprs.size()) return "?";
  // Post-order walk with an explicit stack; children have larger indices
  // (plan.h), and a child that breaks that rule is shown as "?".
  std::unordered_map<ExprIndex, std::string> done;
  std::vector<std::pair<ExprIndex, bool>> stack{{root, false}};
  while (!stack.empty()) {
    auto [index, expanded] = stack.back();
    const Expr& e = plan.exprs[index];
    if (!expanded && !e.children.empty()) {
      stack.back().second = true;
      for (size_t k = e.children.size(); k-- > 0;) {
        const ExprIndex child = e.children[k];
        if (child > index && child < plan.exprs.size()) {
          stack.emplace_back(child, false);
        }
      }
      continue;
    }
    stack.pop_back();
    std::vector<std::string> parts;
    for (ExprIndex child : e.children) {
      auto it = done.find(child);
      if (child <= index || it == done.end()) {
        parts.emplace_back("?");
        continue;
      }
      // "not (x)"; "(a or b) and c"; at-least operands are a list already.
      const Expr& operand = plan.exprs[child];
      const bool wrap = e.kind == ExprKind::kNot ||
                        (IsCompound(operand) && operand.kind != e.kind &&
                         e.kind != ExprKind::kAtLeast);
      parts.push_back(wrap ? "(" + it->second + ")" : it->second);
      done.erase(it);
    }
    done[index] = Truncate(CombineText(plan, e, parts), kMaxExprText);
  }
  return done[root];
}

std::string ConditionText(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  if (!HasDefaultCondition(goal)) return ExprText(plan, goal.condition);
  if (IsLeaf(goal)) return "this";
  std::string out;
  ForEachDefaultConditionGoal(plan, g, [&](GoalIndex x) {
    if (!out.empty()) out += " and ";
    out += Truncate(plan.goals[x].name, kMaxExprText);
  });
  return out.empty() ? "(empty and)" : Truncate(out, kMaxExprText);
}

std::string ConstraintText(const Plan& plan, const Goal& goal) {
  std::vector<std::string> parts;
  for (ExprIndex c : goal.constraints) {
    std::string text = ExprText(plan, c);
    const bool wrap = goal.constraints.size() > 1 && c < plan.exprs.size() &&
                      plan.exprs[c].kind == ExprKind::kOr &&
                      plan.exprs[c].children.size() > 1;
    parts.push_back(wrap ? "(" + text + ")" : text);
  }
  std::string out;
  for (const std::string& part : parts)
    out += (out.empty() ? "" : " and ") + part;
  return Truncate(out, kMaxExprText);
}

namespace {

// True when every operand of `e` is "completed X" for a sub-goal X of
// `goal`: then the kind alone says how the goal finishes.
bool CombinesSubgoals(const Plan& plan, const Expr& e, GoalIndex goal) {
  for (ExprIndex child : e.children) {
    if (child >= plan.exprs.size()) return false;
    const Expr& c = plan.exprs[child];
    if (c.kind != ExprKind::kCompleted || c.is_this) return false;
    if (c.goal >= plan.goals.size() || plan.goals[c.goal].parent != goal) {
      return false;
    }
  }
  return !e.children.empty();
}

}  // namespace

ConditionSummary DescribeCondition(const Plan& plan, GoalIndex index) {
  using Kind = ConditionSummary::Kind;
  const Goal& goal = plan.goals[index];
  if (HasDefaultCondition(goal)) {
    // As CombinesSubgoals reads the `and` the default means.
    if (IsLeaf(goal)) return {};
    bool waits = false;
    ForEachDefaultConditionGoal(plan, index, [&](GoalIndex) { waits = true; });
    if (waits) return {Kind::kAnd, "and"};
    return {Kind::kExpression, ConditionText(plan, index)};
  }
  if (goal.condition >= plan.exprs.size()) return {};
  const Expr& e = plan.exprs[goal.condition];
  if (e.kind == ExprKind::kCompleted && e.is_this) return {};
  if (!IsLeaf(goal) && CombinesSubgoals(plan, e, index)) {
    if (e.kind == ExprKind::kAnd) return {Kind::kAnd, "and"};
    if (e.kind == ExprKind::kOr) return {Kind::kOr, "or"};
    if (e.kind == ExprKind::kAtLeast) {
      return {Kind::kAtLeast,
              fmt::format("at least {} of {}", e.n, e.children.size())};
    }
  }
  return {Kind::kExpression, ExprText(plan, goal.condition)};
}

}  // namespace biimaps::render
