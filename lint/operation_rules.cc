// SPDX-License-Identifier: Apache-2.0
// Fleet and operation rules: BIM501 capability no vehicle has (alone, or
// together with the payloads of the goal's ancestors), BIM502 bad
// operation parameter, BIM503 motion operation on a non-leaf goal, BIM504
// target template problem.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "lint/checks.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

// ------------------------------------------------------------ BIM501

class CapabilityCheck {
 public:
  CapabilityCheck(const LintContext& context, Reporter& reporter)
      : plan_(context.plan()), facts_(context.facts()), reporter_(reporter) {
    for (const Vehicle& vehicle : plan_.fleet) {
      uint64_t mask = 0;
      for (const std::string& cap : vehicle.capabilities) mask |= Bit(cap);
      vehicles_.push_back(mask);
    }
  }

  void Run() {
    std::vector<uint64_t> need(plan_.goals.size(), 0);
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      GoalIndex p = facts_.parent[g];
      uint64_t above = p != kNone && p < g ? need[p] : 0;
      need[g] = above;
      const HeapOptional<Operation>& op = plan_.goals[g].operation;
      if (!op) continue;
      uint64_t own = 0;
      for (const std::string& cap : RequiredCapabilities(*op)) {
        if (!Held(cap)) {
          ReportMissing(g, cap);
        } else {
          own |= Bit(cap);
        }
      }
      need[g] = above | own;
      if (overflow_ || (Served(own) && !Served(above))) continue;
      if (!Served(need[g])) ReportCombination(g, own, above);
    }
  }

 private:
  uint64_t Bit(const std::string& cap) {
    auto [it, added] = bits_.emplace(cap, static_cast<uint32_t>(bits_.size()));
    if (it->second >= 64) {
      overflow_ = true;
      return 0;
    }
    return uint64_t{1} << it->second;
  }

  bool Held(const std::string& cap) const {
    for (const Vehicle& vehicle : plan_.fleet) {
      for (const std::string& c : vehicle.capabilities) {
        if (c == cap) return true;
      }
    }
    return false;
  }

  bool Served(uint64_t mask) const {
    if (mask == 0) return true;
    for (uint64_t v : vehicles_) {
      if ((v & mask) == mask) return true;
    }
    return false;
  }

  std::string Names(uint64_t mask) const {
    std::vector<std::string> names;
    for (const auto& [name, bit] : bits_) {
      if (bit < 64 && (mask >> bit & 1) != 0) names.push_back(name);
    }
    std::sort(names.begin(), names.end());
    std::string text;
    for (size_t i = 0; i < names.size(); ++i) {
      if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
      text += "'" + names[i] + "'";
    }
    return text;
  }

  void ReportMissing(GoalIndex g, const std::string& cap) {
    const Operation& op = *plan_.goals[g].operation;
    Diagnostic d = MakeDiagnostic<Code::kMissingCapability>(
        plan_.file, op.loc,
        fmt::format("'{}' of '{}' needs capability '{}', which no vehicle in "
                    "the fleet has",
                    OpKindName(op.kind), plan_.goals[g].name, cap));
    d.help = fmt::format(
        "add '{}' to the capabilities of the vehicle that carries it, or "
        "change the operation",
        cap);
    reporter_.Report(g, std::move(d));
  }

  // The nearest ancestor whose operation needs a capability.
  GoalIndex PayloadAncestor(GoalIndex g) const {
    for (GoalIndex a = facts_.parent[g]; a != kNone; a = facts_.parent[a]) {
      const HeapOptional<Operation>& op = plan_.goals[a].operation;
      if (op && !RequiredCapabilities(*op).empty()) return a;
    }
    return kNone;
  }

  void ReportCombination(GoalIndex g, uint64_t own, uint64_t above) {
    const Goal& goal = plan_.goals[g];
    Diagnostic d = MakeDiagnostic<Code::kMissingCapability>(
        plan_.file, goal.operation->loc,
        fmt::format("no vehicle in the fleet has all of {} that '{}' needs",
                    Names(own | above), goal.name));
    GoalIndex a = Served(own) ? PayloadAncestor(g) : kNone;
    if (a != kNone) {
      const Operation& op = *plan_.goals[a].operation;
      d.notes.push_back(NoteAt(
          op.loc, fmt::format("'{}' runs '{}' during its sub-goals",
                              plan_.goals[a].name, OpKindName(op.kind))));
    }
    d.help =
        "give one vehicle all of these capabilities, or split the work "
        "so that each goal needs what one vehicle has";
    reporter_.Report(g, std::move(d));
  }

  const Plan& plan_;
  const PlanFacts& facts_;
  Reporter& reporter_;
  std::unordered_map<std::string, uint32_t> bits_;
  std::vector<uint64_t> vehicles_;
  bool overflow_ = false;  // more than 64 capabilities: skip combinations
};

// ------------------------------------------------------------ BIM502

class ParameterCheck {
 public:
  ParameterCheck(const Plan& plan, Reporter& reporter)
      : plan_(plan), reporter_(reporter) {
    for (uint32_t i = 0; i < plan.fleet.size(); ++i) {
      if (fastest_ == kNone || plan.fleet[i].speed > plan.fleet[fastest_].speed)
        fastest_ = i;
    }
  }

  void CheckVehicles() {
    for (const Vehicle& vehicle : plan_.fleet) {
      for (auto [axis, value] :
           {std::pair{"x", vehicle.start.x}, std::pair{"y", vehicle.start.y},
            std::pair{"z", vehicle.start.z}}) {
        if (std::isfinite(value)) continue;
        Diagnostic d = MakeDiagnostic<Code::kBadOperationParameter>(
            plan_.file, vehicle.loc,
            fmt::format("start position {} of vehicle '{}' must be a finite "
                        "number, not {}",
                        axis, vehicle.name, value));
        d.help = "give where the vehicle starts, in metres";
        reporter_.Report(kNone, std::move(d));
      }
      if (std::isfinite(vehicle.speed) && vehicle.speed > 0) continue;
      Diagnostic d = MakeDiagnostic<Code::kBadOperationParameter>(
          plan_.file, vehicle.loc,
          fmt::format("speed of vehicle '{}' must be a positive number, not "
                      "{}",
                      vehicle.name, vehicle.speed));
      d.help = "give the vehicle's cruise speed in m/s";
      reporter_.Report(kNone, std::move(d));
    }
  }

  void CheckGoal(GoalIndex g) {
    const HeapOptional<Operation>& op = plan_.goals[g].operation;
    if (!op) return;
    g_ = g;
    op_ = &*op;
    if (op->position) CheckCoordinate("coordinate", *op->position, false);
    if (op->position_tolerance) {
      CheckCoordinate("position tolerance", *op->position_tolerance, true);
    }
    if (op->heading)
      CheckFinite("heading", op->heading->value, Loc(*op->heading),
                  op->heading->definition);
    if (op->extra().heading_tolerance)
      CheckPositive("heading tolerance", op->extra().heading_tolerance->value,
                    Loc(*op->extra().heading_tolerance),
                    op->extra().heading_tolerance->definition);
    if (op->speed) CheckSpeed(*op->speed);
    CheckShape(*op);
  }

 private:
  [[nodiscard]] SourceLoc Loc(const Number& n) const {
    return n.loc.valid() ? n.loc : op_->loc;
  }

  void Report(SourceLoc loc, std::string message, std::string help,
              uint32_t definition) {
    Diagnostic d = MakeDiagnostic<Code::kBadOperationParameter>(
        plan_.file, loc, std::move(message));
    if (definition < plan_.definitions.size()) {
      const Definition& def = plan_.definitions[definition];
      d.notes.push_back(
          NoteAt(def.loc, fmt::format("'{}' is defined here", def.name)));
    }
    d.help = std::move(help);
    reporter_.Report(g_, std::move(d));
  }

  bool CheckFinite(std::string_view what, double value, SourceLoc loc,
                   uint32_t definition) {
    if (std::isfinite(value)) return true;
    Report(loc,
           fmt::format("{} of '{}' must be a finite number, not {}", what,
                       plan_.goals[g_].name, value),
           "write a finite number", definition);
    return false;
  }

  void CheckPositive(std::string_view what, double value, SourceLoc loc,
                     uint32_t definition) {
    if (!CheckFinite(what, value, loc, definition) || value > 0) return;
    Report(loc,
           fmt::format("{} of '{}' must be positive, not {}", what,
                       plan_.goals[g_].name, value),
           fmt::format("give a {} greater than 0", what), definition);
  }

  void CheckCoordinate(std::string_view what, const Coordinate& c,
                       bool positive) {
    if (c.target) return;
    SourceLoc loc = c.loc.valid() ? c.loc : op_->loc;
    const std::array<std::pair<const char*, double>, 3> parts = {
        {{"x", c.value.x}, {"y", c.value.y}, {"z", c.value.z}}};
    for (const auto& [axis, value] : parts) {
      std::string name = fmt::format("{} {}", what, axis);
      if (positive) {
        CheckPositive(name, value, loc, c.definition);
      } else {
        CheckFinite(name, value, loc, c.definition);
      }
    }
  }

  void CheckSpeed(const Number& speed) {
    SourceLoc loc = Loc(speed);
    if (!std::isfinite(speed.value) || speed.value <= 0) {
      CheckPositive("speed", speed.value, loc, speed.definition);
      return;
    }
    if (fastest_ == kNone || speed.value <= plan_.fleet[fastest_].speed) return;
    const Vehicle& fastest = plan_.fleet[fastest_];
    if (!std::isfinite(fastest.speed) || fastest.speed <= 0) return;
    Diagnostic d = MakeDiagnostic<Code::kBadOperationParameter>(
        plan_.file, loc,
        fmt::format("speed {} m/s of '{}' is above the fastest vehicle's {} "
                    "m/s",
                    speed.value, plan_.goals[g_].name, fastest.speed));
    d.notes.push_back(NoteAt(
        fastest.loc, fmt::format("the fastest vehicle, '{}', does {} m/s",
                                 fastest.name, fastest.speed)));
    d.help = fmt::format("ask for at most {} m/s, or add a faster vehicle",
                         fastest.speed);
    reporter_.Report(g_, std::move(d));
  }

  void CheckShape(const Operation& op) {
    if (op.kind == OpKind::kLawnmower) {
      CheckPositive("leg-length", op.leg_length, op.loc, kNone);
      if (CheckFinite("spacing", op.spacing, op.loc, kNone) && op.legs > 1 &&
          op.spacing <= 0) {
        Report(op.loc,
               fmt::format("spacing of '{}' must be positive with {} legs, "
                           "not {}",
                           plan_.goals[g_].name, op.legs, op.spacing),
               "give the distance between legs in metres", kNone);
      }
    }
    if (op.duration) CheckPositive("duration", *op.duration, op.loc, kNone);
    if (op.radius) CheckPositive("radius", *op.radius, op.loc, kNone);
    if (op.extra().range)
      CheckPositive("range", *op.extra().range, op.loc, kNone);
  }

  const Plan& plan_;
  Reporter& reporter_;
  uint32_t fastest_ = kNone;
  GoalIndex g_ = kNone;
  const Operation* op_ = nullptr;
};

// ------------------------------------------------------- BIM503, BIM504

void CheckMotionOnNonLeaf(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (IsLeaf(goal) || !goal.operation || !IsMotion(goal.operation->kind)) {
    return;
  }
  std::string_view op = OpKindName(goal.operation->kind);
  Diagnostic d = MakeDiagnostic<Code::kMotionOnNonLeaf>(
      plan.file, goal.operation->loc, op, goal.name);
  d.help = fmt::format(
      "move the '{}' into a sub-goal of its own; only payloads (sidescan, "
      "camera, video) run during sub-goals",
      op);
  reporter.Report(g, std::move(d));
}

void CheckTemplateRefs(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (goal.in_template) return;
  auto check = [&](ExprIndex e) {
    const Goal& target = plan.goals[plan.exprs[e].goal];
    if (!target.in_template) return;
    Diagnostic d = MakeDiagnostic<Code::kTargetTemplateProblem>(
        plan.file, ExprLoc(plan, e),
        fmt::format("'{}' refers to '{}', a goal of the target template",
                    goal.name, target.name));
    d.notes.push_back(NoteAt(
        target.loc, fmt::format("'{}' exists only as the copies made for each "
                                "discovered target",
                                target.name)));
    d.help =
        "refer to a static goal, such as the survey that discovers the "
        "targets";
    reporter.Report(g, std::move(d));
  };
  for (ExprIndex root : goal.dependencies) ForEachGoalRef(plan, root, check);
  if (goal.condition < plan.exprs.size()) {
    ForEachGoalRef(plan, goal.condition, check);
  }
}

void CheckTargetPosition(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (goal.in_template || !goal.operation) return;
  const Operation& op = *goal.operation;
  bool inspects_nothing = op.kind == OpKind::kInspect && !op.position;
  bool uses_target = op.position && op.position->target;
  if (!inspects_nothing && !uses_target) return;
  SourceLoc loc =
      uses_target && op.position->loc.valid() ? op.position->loc : op.loc;
  Diagnostic d = MakeDiagnostic<Code::kTargetTemplateProblem>(
      plan.file, loc,
      inspects_nothing
          ? fmt::format("'inspect' of '{}' has no coordinate, and only goals "
                        "of the target template inspect a discovered target",
                        goal.name)
          : fmt::format("'{}' uses the target's position, but it is not in "
                        "the target template",
                        goal.name));
  if (plan.targets && plan.targets->root < plan.goals.size()) {
    d.notes.push_back(NoteAt(plan.targets->loc, "the target template is here"));
  }
  d.help = fmt::format("give it a coordinate, or move '{}' into <targets>",
                       goal.name);
  reporter.Report(g, std::move(d));
}

}  // namespace

void RunOperationRules(const LintContext& context, Reporter& reporter) {
  const Plan& plan = context.plan();
  if (plan.has_fleet) CapabilityCheck(context, reporter).Run();
  ParameterCheck parameters(plan, reporter);
  parameters.CheckVehicles();
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    parameters.CheckGoal(g);
    CheckMotionOnNonLeaf(plan, g, reporter);
    CheckTemplateRefs(plan, g, reporter);
    CheckTargetPosition(plan, g, reporter);
  }
}

}  // namespace biimaps::lint
