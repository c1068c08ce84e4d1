// SPDX-License-Identifier: Apache-2.0
#include "compiler/plan_builder.h"

#include <fmt/format.h>

#include <algorithm>

#include "compiler/attribute_values.h"
#include "compiler/binary_format.h"
#include "compiler/plan_builder_impl.h"

namespace biimaps {

// ------------------------------------------------------------- dispatch

namespace {
// Whether `attribute` of `element` holds a name: name, ref, source and
// type (but <variable type="..."> is an enumeration).
bool IsNameAttribute(std::string_view element, std::string_view attribute) {
  if (attribute == "type") return element != "variable";
  return attribute == "name" || attribute == "ref" || attribute == "source";
}
}  // namespace

// Every name (the attributes CheckNameLengths reads) is text a binary
// plan can hold (bpl::IsCleanText: no control character below U+0020, tab
// included, no U+FFFE/U+FFFF), so what lints clean also compiles: XML 1.1
// character references (&#x1B;) and &#9; would otherwise pass here and
// fail in the encoder. Other attributes are numbers, tokens and lists,
// whose tabs the schema's whitespace rules collapse.
void PlanBuilder::Impl::CheckText(std::string_view element,
                                  const Attributes& attrs,
                                  const ElementSite& site) {
  for (const XmlAttribute& a : attrs.all()) {
    if (!IsNameAttribute(element, a.name)) continue;
    // Nearly every value is plain: look for the two bytes that can start
    // a refused character (< 0x20, or 0xEF of U+FFFE/U+FFFF) first.
    const bool suspect =
        std::any_of(a.value.begin(), a.value.end(), [](char c) {
          const auto b = static_cast<unsigned char>(c);
          return b < 0x20 || b == 0xEF;
        });
    if (!suspect || bpl::IsCleanText(a.value, nullptr)) continue;
    uint32_t bad = a.value.find("\xEF\xBF\xBE") != std::string_view::npos
                       ? 0xFFFE
                       : 0xFFFF;
    for (char c : a.value) {
      if (static_cast<unsigned char>(c) < 0x20) {
        bad = static_cast<unsigned char>(c);
        break;
      }
    }
    sink_.Report(MakeDiagnostic<Code::kSchemaViolation>(
        plan_.file, site.AttributeLoc(a.name),
        fmt::format("the value of '{}' holds the character U+{:04X}: a "
                    "plan's text holds no control characters",
                    a.name, bad)));
  }
}

// The attributes that hold a name (the XSD's Name type). Their length is a
// front-end limit (BIM004, docs/limits.md), counted in characters.
void PlanBuilder::Impl::CheckNameLengths(std::string_view element,
                                         const Attributes& attrs,
                                         const ElementSite& site) {
  for (std::string_view attribute : {"name", "ref", "source", "type"}) {
    if (!IsNameAttribute(element, attribute)) continue;
    std::optional<std::string_view> value = attrs.Get(attribute);
    if (!value || value->size() <= limits_.max_name_length) continue;
    size_t characters = 0;
    for (char c : *value) {
      if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++characters;
    }
    if (characters <= limits_.max_name_length) continue;
    sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
        plan_.file, site.AttributeLoc(attribute),
        fmt::format("the length of '{}' ({} characters)", attribute,
                    characters),
        fmt::format("{} characters", limits_.max_name_length)));
  }
}

PlanBuilder::Status PlanBuilder::Impl::Start(std::string_view name,
                                             const Attributes& attrs,
                                             const ElementSite& site) {
  if (frames_.size() > limits_.max_depth) {
    sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
        plan_.file, site.loc(), "element nesting depth", limits_.max_depth));
    return Status::kStop;
  }
  CheckText(name, attrs, site);
  CheckNameLengths(name, attrs, site);
  return Dispatch(frames_.back().ctx, name, attrs, site);
}

PlanBuilder::Status PlanBuilder::Impl::Ignore(const ElementSite& site) {
  // Not part of the language here: the schema validator reports it.
  Push(Ctx::kIgnore, site);
  return Status::kContinue;
}

PlanBuilder::Status PlanBuilder::Impl::Dispatch(Ctx ctx, std::string_view name,
                                                const Attributes& attrs,
                                                const ElementSite& site) {
  switch (ctx) {
    case Ctx::kDocument:
      if (name == "plan") return StartPlan(attrs, site);
      break;
    case Ctx::kPlan:
      return StartInPlan(name, attrs, site);
    case Ctx::kDefinitions:
      return StartDefinition(name, attrs, site), Status::kContinue;
    case Ctx::kWorld:
      if (name == "variable")
        return StartVariable(attrs, site), Status::kContinue;
      break;
    case Ctx::kFleet:
      if (name == "vehicle")
        return StartVehicle(attrs, site), Status::kContinue;
      break;
    case Ctx::kTargets:
      if (name == "goal") return StartGoal(attrs, site);
      break;
    case Ctx::kGoal:
      return StartInGoal(name, attrs, site);
    case Ctx::kDependency:
    case Ctx::kConstraint:
    case Ctx::kCondition:
    case Ctx::kExpr:
      return StartExpr(name, attrs, site);
    case Ctx::kOperation:
      return StartOperation(name, attrs, site), Status::kContinue;
    case Ctx::kOpBody:
    case Ctx::kRequest:
    case Ctx::kTolerance:
      return StartInOperation(name, attrs, site);
    case Ctx::kIgnore:
      break;
  }
  return Ignore(site);
}

PlanBuilder::Status PlanBuilder::Impl::StartInPlan(std::string_view name,
                                                   const Attributes& attrs,
                                                   const ElementSite& site) {
  if (name == "geo-origin") {
    StartGeoOrigin(attrs, site);
    return Push(Ctx::kIgnore, site), Status::kContinue;
  }
  if (name == "definitions")
    return Push(Ctx::kDefinitions, site), Status::kContinue;
  if (name == "world") {
    plan_.has_world = true;
    return Push(Ctx::kWorld, site), Status::kContinue;
  }
  if (name == "fleet") {
    plan_.has_fleet = true;
    return Push(Ctx::kFleet, site), Status::kContinue;
  }
  if (name == "targets") return StartTargets(attrs, site), Status::kContinue;
  if (name == "goal") return StartGoal(attrs, site);
  return Ignore(site);
}

PlanBuilder::Status PlanBuilder::Impl::StartInGoal(std::string_view name,
                                                   const Attributes& attrs,
                                                   const ElementSite& site) {
  if (name == "goal") return StartGoal(attrs, site);
  if (name == "dependency")
    return StartDependency(attrs, site), Status::kContinue;
  if (name == "constraint")
    return Push(Ctx::kConstraint, site), Status::kContinue;
  if (name == "condition")
    return Push(Ctx::kCondition, site), Status::kContinue;
  if (name == "operation")
    return Push(Ctx::kOperation, site), Status::kContinue;
  return Ignore(site);
}

PlanBuilder::Status PlanBuilder::Impl::StartInOperation(
    std::string_view name, const Attributes& attrs, const ElementSite& site) {
  if (name == "request") return Push(Ctx::kRequest, site), Status::kContinue;
  if (name == "tolerance")
    return Push(Ctx::kTolerance, site), Status::kContinue;
  if (name == "param") {
    StartParam(attrs);
    return Push(Ctx::kIgnore, site), Status::kContinue;
  }
  return StartOperand(name, attrs, site), Status::kContinue;
}

void PlanBuilder::Impl::End() {
  Frame frame = frames_.back();
  frames_.pop_back();
  if (frame.ctx == Ctx::kDependency && !frame.has_expr && frame.expr == kNone) {
    Later<Code::kAmbiguousOperand>(
        frame.loc, "dependency needs either a ref or an expression");
  }
}

// ------------------------------------------------------------- sections

PlanBuilder::Status PlanBuilder::Impl::StartPlan(const Attributes& attrs,
                                                 const ElementSite& site) {
  plan_.loc = site.loc();
  plan_.name = attrs.String("name");
  std::string_view format = Trim(attrs.Get("format").value_or(""));
  // A plan of another format may use constructs this schema does not know,
  // so its schema errors would only mislead: stop here. The value is an
  // xs:integer, so "01" and "+1" are format 1 too.
  if (attrs.Get("format") && ParseUnsigned(format) != uint64_t{1}) {
    unsupported_format = true;
    sink_.Report(MakeDiagnostic<Code::kUnsupportedFormat>(
        plan_.file, site.AttributeLoc("format"), format));
    return Status::kStop;
  }
  if (auto bits = attrs.Unsigned("id-bits");
      bits && *bits >= 1 && *bits <= 32) {
    plan_.id_bits = static_cast<uint32_t>(*bits);
  }
  Push(Ctx::kPlan, site);
  return Status::kContinue;
}

void PlanBuilder::Impl::StartDefinition(std::string_view name,
                                        const Attributes& attrs,
                                        const ElementSite& site) {
  Push(Ctx::kIgnore, site);
  Definition def;
  if (name == "number") {
    def.kind = Definition::Kind::kNumber;
    def.number = attrs.Double("value").value_or(0);
  } else if (name == "coordinate") {
    def.kind = Definition::Kind::kCoordinate;
    ReadPoint(name, attrs, site, /*tolerance=*/false, def.coordinate, def.geo);
  } else {
    return;
  }
  def.name = attrs.String("name");
  def.loc = site.loc();
  auto index = static_cast<uint32_t>(plan_.definitions.size());
  definition_by_name_.emplace(def.name, index);
  plan_.definitions.push_back(std::move(def));
  definition_used_.push_back(false);
}

void PlanBuilder::Impl::StartVariable(const Attributes& attrs,
                                      const ElementSite& site) {
  Push(Ctx::kIgnore, site);
  WorldVariable var;
  var.name = attrs.String("name");
  var.type = attrs.Get("type") == "bool" ? VarType::kBool : VarType::kNumber;
  var.min = attrs.Double("min");
  var.max = attrs.Double("max");
  var.source = attrs.String("source");
  var.loc = site.loc();
  if (auto initial = attrs.Get("initial")) {
    if (var.type == VarType::kBool) {
      auto b = ParseBool(*initial);
      if (b) var.initial = *b ? 1.0 : 0.0;
    } else {
      var.initial = ParseDouble(*initial);
    }
    if (!var.initial) {
      Later<Code::kBadWorldVariable>(
          site.AttributeLoc("initial"),
          fmt::format("initial value '{}' is not a {} for world variable '{}'",
                      *initial, var.type == VarType::kBool ? "bool" : "number",
                      var.name));
    } else if (!std::isfinite(*var.initial)) {
      // NaN compares false with everything, and a vehicle's state starts
      // from real numbers.
      Later<Code::kBadWorldVariable>(
          site.AttributeLoc("initial"),
          fmt::format("initial value '{}' of world variable '{}' is not a "
                      "finite number",
                      *initial, var.name));
      var.initial.reset();
    }
  }
  for (auto [bound, value] : {std::pair{"min", var.min}, {"max", var.max}}) {
    if (value && std::isnan(*value)) {
      Later<Code::kBadWorldVariable>(
          site.AttributeLoc(bound),
          fmt::format("{} 'NaN' of world variable '{}' is not a number", bound,
                      var.name));
    }
  }
  variable_by_name_.emplace(var.name,
                            static_cast<uint32_t>(plan_.variables.size()));
  plan_.variables.push_back(std::move(var));
}

void PlanBuilder::Impl::StartVehicle(const Attributes& attrs,
                                     const ElementSite& site) {
  Push(Ctx::kIgnore, site);
  Vehicle v;
  v.name = attrs.String("name");
  v.id = static_cast<uint32_t>(attrs.Unsigned("id").value_or(0));
  v.speed = attrs.Double("speed").value_or(0);
  ReadPoint("vehicle", attrs, site, /*tolerance=*/false, v.start, v.start_geo);
  v.loc = site.loc();
  std::string_view caps = attrs.Get("capabilities").value_or("");
  while (!caps.empty()) {
    size_t skip = caps.find_first_not_of(" \t\r\n");
    if (skip == std::string_view::npos) break;
    caps.remove_prefix(skip);
    size_t end = caps.find_first_of(" \t\r\n");
    std::string cap(caps.substr(0, end));
    if (std::find(v.capabilities.begin(), v.capabilities.end(), cap) ==
        v.capabilities.end()) {
      v.capabilities.push_back(std::move(cap));
    }
    caps.remove_prefix(end == std::string_view::npos ? caps.size() : end);
  }
  plan_.fleet.push_back(std::move(v));
}

void PlanBuilder::Impl::StartTargets(const Attributes& attrs,
                                     const ElementSite& site) {
  TargetTemplate t;
  if (auto m = attrs.Unsigned("max-per-vehicle");
      m && *m >= 1 && *m <= 1'000'000) {
    t.max_per_vehicle = static_cast<uint32_t>(*m);
  }
  if (auto p = attrs.Unsigned("priority"); p && *p >= 1 && *p <= 10) {
    t.priority = static_cast<int>(*p);
  }
  t.loc = site.loc();
  plan_.targets = t;
  Push(Ctx::kTargets, site);
}

// ---------------------------------------------------------------- goals

PlanBuilder::Status PlanBuilder::Impl::StartGoal(const Attributes& attrs,
                                                 const ElementSite& site) {
  const Frame& parent = frames_.back();
  if (plan_.goals.size() + template_goals_.size() >= limits_.max_goals) {
    sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
        plan_.file, site.loc(), "number of goals", limits_.max_goals));
    return Status::kStop;
  }
  if (parent.ctx == Ctx::kPlan) {
    if (seen_root_goal_) return Push(Ctx::kIgnore, site), Status::kContinue;
    seen_root_goal_ = true;
  }
  bool in_template =
      parent.ctx == Ctx::kTargets ||
      (parent.ctx == Ctx::kGoal && (parent.goal & kTemplateBit) != 0);
  uint32_t index =
      in_template ? kTemplateBit | static_cast<uint32_t>(template_goals_.size())
                  : static_cast<uint32_t>(plan_.goals.size());
  // Built in place: a Goal is wide, and moving one into the vector would
  // cost about as much as building it.
  Goal& goal = (in_template ? template_goals_ : plan_.goals).emplace_back();
  goal.name = attrs.String("name");
  goal.loc = site.loc();
  if (parent.ctx == Ctx::kGoal) {
    Goal& up = GoalAt(parent.goal);
    goal.parent = parent.goal;
    goal.depth = up.depth + 1;
    up.children.push_back(index);
  }
  goal.in_template = in_template;
  ReadGoalAttributes(attrs, site, goal);
  expr_nodes_ = 0;
  Push(Ctx::kGoal, site);
  frames_.back().goal = index;
  return Status::kContinue;
}

void PlanBuilder::Impl::ReadGoalAttributes(const Attributes& attrs,
                                           const ElementSite& site,
                                           Goal& goal) {
  if (auto id = attrs.Unsigned("id"); id && *id <= UINT32_MAX) {
    goal.explicit_id = true;
    goal.id = static_cast<uint32_t>(*id);
    goal.id_loc = site.AttributeLoc("id");
  }
  if (auto p = attrs.Unsigned("priority"); p && *p >= 1 && *p <= 10) {
    goal.priority = static_cast<int>(*p);
  }
  goal.floating = attrs.Bool("floating", false);
  goal.execution_lock = attrs.Bool("execution-lock", false);
  goal.completion_lock = attrs.Bool("completion-lock", false);
  if (auto suppress = attrs.Get("suppress")) {
    goal.suppress_loc = site.AttributeLoc("suppress");
    ReadSuppress(*suppress, goal);
  }
}

void PlanBuilder::Impl::ReadSuppress(std::string_view list, Goal& goal) {
  while (!list.empty()) {
    size_t skip = list.find_first_not_of(" \t\r\n");
    if (skip == std::string_view::npos) break;
    list.remove_prefix(skip);
    size_t end = std::min(list.find_first_of(" \t\r\n"), list.size());
    if (auto code = ParseCode(list.substr(0, end))) {
      goal.suppressed.push_back(*code);
    } else {
      Later<Code::kSchemaViolation>(
          goal.suppress_loc,
          fmt::format("unknown diagnostic code '{}' in suppress",
                      list.substr(0, end)));
    }
    list.remove_prefix(end);
  }
}

void PlanBuilder::Impl::StartDependency(const Attributes& attrs,
                                        const ElementSite& site) {
  uint32_t shorthand = kNone;
  if (auto ref = attrs.Get("ref")) {
    Expr e;
    e.kind = ExprKind::kCompleted;
    e.loc = site.AttributeLoc("ref");
    e.owner = frames_.back().goal;
    e.ref = std::string(Trim(*ref));
    e.is_this = e.ref == "this";
    e.implicit = true;
    shorthand = static_cast<uint32_t>(plan_.exprs.size());
    plan_.exprs.push_back(std::move(e));
    CurrentGoal().dependencies.push_back(shorthand);
  }
  Push(Ctx::kDependency, site, shorthand);
}

PlanBuilder::Status PlanBuilder::Impl::StartExpr(std::string_view name,
                                                 const Attributes& attrs,
                                                 const ElementSite& site) {
  Expr e;
  e.loc = site.loc();
  e.owner = frames_.back().goal;
  if (!ReadExpr(name, attrs, site, e)) return Ignore(site);
  if (++expr_nodes_ > limits_.max_expr_nodes) {
    sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
        plan_.file, site.loc(), "number of expression nodes in one goal",
        limits_.max_expr_nodes));
    return Status::kStop;
  }
  auto index = static_cast<uint32_t>(plan_.exprs.size());
  plan_.exprs.push_back(std::move(e));
  AttachExpr(index);
  Push(Ctx::kExpr, site, index);
  return Status::kContinue;
}

bool PlanBuilder::Impl::ReadExpr(std::string_view name, const Attributes& attrs,
                                 const ElementSite& site, Expr& e) {
  if (name == "completed") {
    e.kind = ExprKind::kCompleted;
    e.ref = attrs.String("ref");
    e.is_this = e.ref == "this";
  } else if (name == "message") {
    e.kind = ExprKind::kMessage;
    e.text = attrs.String("type");
    e.source = attrs.String("source");
  } else if (name == "and" || name == "or") {
    e.kind = name == "and" ? ExprKind::kAnd : ExprKind::kOr;
  } else if (name == "atleast") {
    e.kind = ExprKind::kAtLeast;
    e.n = static_cast<uint32_t>(
        std::min<uint64_t>(attrs.Unsigned("n").value_or(0), UINT32_MAX));
  } else if (name == "not") {
    e.kind = ExprKind::kNot;
  } else if (name == "var") {
    e.kind = ExprKind::kVar;
    ReadVarComparison(attrs, site, e);
  } else {
    return false;
  }
  return true;
}

void PlanBuilder::Impl::ReadVarComparison(const Attributes& attrs,
                                          const ElementSite& site, Expr& e) {
  e.op = ParseOp(attrs.String("op")).value_or(CompareOp::kEq);
  e.value_text = attrs.String("value");
  std::string var_name = attrs.String("name");
  e.ref = var_name;
  auto it = variable_by_name_.find(var_name);
  if (it == variable_by_name_.end()) {
    Later<Code::kBadWorldVariable>(
        e.loc, fmt::format("constraint reads undeclared world variable '{}'",
                           var_name));
    return;
  }
  e.variable = it->second;
  const WorldVariable& var = plan_.variables[it->second];
  if (var.type == VarType::kBool) {
    auto b = ParseBool(e.value_text);
    if (e.op != CompareOp::kEq && e.op != CompareOp::kNe) {
      Later<Code::kBadWorldVariable>(
          e.loc,
          fmt::format(
              "bool world variable '{}' can only be compared with eq or ne",
              var_name));
    } else if (!b) {
      Later<Code::kBadWorldVariable>(
          site.AttributeLoc("value"),
          fmt::format("value '{}' is not true or false, as bool world "
                      "variable '{}' needs",
                      e.value_text, var_name));
    }
    e.value = b.value_or(false) ? 1 : 0;
    return;
  }
  auto d = ParseDouble(e.value_text);
  if (!d) {
    Later<Code::kBadWorldVariable>(
        site.AttributeLoc("value"),
        fmt::format("value '{}' is not a number, as world variable '{}' needs",
                    e.value_text, var_name));
  }
  e.value = d.value_or(0);
}

void PlanBuilder::Impl::AttachExpr(ExprIndex index) {
  Frame& parent = frames_.back();
  Goal& goal = CurrentGoal();
  switch (parent.ctx) {
    case Ctx::kDependency:
      if (parent.expr != kNone) {
        Later<Code::kAmbiguousOperand>(
            parent.loc, "dependency has both a ref and an expression");
      } else if (!parent.has_expr) {
        goal.dependencies.push_back(index);
      }
      break;
    case Ctx::kConstraint:
      if (!parent.has_expr) goal.constraints.push_back(index);
      break;
    case Ctx::kCondition:
      if (!parent.has_expr) goal.condition = index;
      break;
    default:
      plan_.exprs[parent.expr].children.push_back(index);
      break;
  }
  parent.has_expr = true;
}

// ----------------------------------------------------------- operations

void PlanBuilder::Impl::StartOperation(std::string_view name,
                                       const Attributes& attrs,
                                       const ElementSite& site) {
  auto kind = OpKindFromName(name);
  if (!kind || CurrentGoal().operation) {
    Push(Ctx::kIgnore, site);
    return;
  }
  Operation op;
  op.kind = *kind;
  op.loc = site.loc();
  switch (op.kind) {
    case OpKind::kWaypoint:
      // The side record only for a waypoint that sets one of its fields.
      if (auto v = attrs.Get("enable"); v && !v->empty()) {
        op.mutable_extra().enable = *v;
      }
      if (auto v = attrs.Get("absolute")) {
        op.mutable_extra().absolute = ParseBool(*v);
      }
      if (auto v = attrs.Get("local")) op.mutable_extra().local = ParseBool(*v);
      if (auto v = attrs.Unsigned("mode"); v && *v <= UINT32_MAX) {
        op.mutable_extra().mode = static_cast<uint32_t>(*v);
      }
      break;
    case OpKind::kLawnmower:
      op.legs = static_cast<uint32_t>(
          std::min<uint64_t>(attrs.Unsigned("legs").value_or(0), UINT32_MAX));
      op.leg_length = attrs.Double("leg-length").value_or(0);
      op.spacing = attrs.Double("spacing").value_or(0);
      op.heading = Number{attrs.Double("heading").value_or(0), kNone,
                          site.AttributeLoc("heading")};
      break;
    case OpKind::kLoiter:
      op.duration = attrs.Double("duration");
      op.radius = attrs.Double("radius").value_or(5);
      break;
    case OpKind::kInspect:
      op.duration = attrs.Double("duration").value_or(30);
      break;
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo:
      if (auto v = attrs.Double("range")) op.mutable_extra().range = v;
      break;
    case OpKind::kAction:
      op.mutable_extra().action_type = attrs.String("type");
      // An xs:token, which the schema trims (its pattern has no spaces).
      op.mutable_extra().capability =
          std::string(Trim(attrs.Get("capability").value_or("")));
      op.duration = attrs.Double("duration");
      break;
    case OpKind::kSurface:
    case OpKind::kAbort:
      break;
  }
  CurrentGoal().operation = std::move(op);
  Push(Ctx::kOpBody, site);
}

uint32_t PlanBuilder::Impl::ResolveDefinition(std::string_view ref,
                                              Definition::Kind want,
                                              SourceLoc loc) {
  auto it = definition_by_name_.find(std::string(ref));
  std::string_view wanted =
      want == Definition::Kind::kNumber ? "number" : "coordinate";
  if (it == definition_by_name_.end()) {
    Later<Code::kBadDefinitionRef>(
        loc,
        fmt::format("reference to unknown {} definition '{}'", wanted, ref));
    return kNone;
  }
  const Definition& def = plan_.definitions[it->second];
  definition_used_[it->second] = true;
  if (def.kind != want) {
    Diagnostic d = MakeDiagnostic<Code::kBadDefinitionRef>(
        plan_.file, loc,
        fmt::format(
            "'{}' is a {} definition, but a {} is needed here", ref,
            def.kind == Definition::Kind::kNumber ? "number" : "coordinate",
            wanted));
    d.notes.push_back(
        Note{"", def.loc, fmt::format("'{}' is defined here", ref)});
    phase2_.Report(std::move(d));
    return kNone;
  }
  return it->second;
}

std::optional<Number> PlanBuilder::Impl::ParseNumber(std::string_view element,
                                                     const Attributes& attrs,
                                                     const ElementSite& site) {
  Number n;
  n.loc = site.loc();
  auto ref = attrs.Get("ref");
  auto value = attrs.Get("value");
  if (ref && value) {
    Later<Code::kAmbiguousOperand>(
        n.loc, fmt::format("'{}' has both a value and a ref", element));
    MarkUsed(*ref);
  } else if (!ref && !value) {
    Later<Code::kAmbiguousOperand>(
        n.loc, fmt::format("'{}' needs a value or a ref", element));
  } else if (ref) {
    n.definition = ResolveDefinition(*ref, Definition::Kind::kNumber,
                                     site.AttributeLoc("ref"));
    if (n.definition != kNone) n.value = plan_.definitions[n.definition].number;
  } else {
    n.value = ParseDouble(*value).value_or(0);
  }
  return n;
}

Coordinate PlanBuilder::Impl::ParseCoordinate(std::string_view element,
                                              const Attributes& attrs,
                                              const ElementSite& site,
                                              bool tolerance) {
  Coordinate c;
  c.loc = site.loc();
  auto ref = attrs.Get("ref");
  bool has_xyz = attrs.Get("x") || attrs.Get("y") || attrs.Get("z") ||
                 attrs.Get("lat") || attrs.Get("lon");
  if (ref && has_xyz) {
    Later<Code::kAmbiguousOperand>(
        c.loc, fmt::format(
                   "'{}' has both {} and a ref", element,
                   attrs.Get("lat") || attrs.Get("lon") ? "lat/lon" : "x/y/z"));
    MarkUsed(*ref);
  } else if (ref && Trim(*ref) == "target") {
    c.target = true;
  } else if (ref) {
    c.definition = ResolveDefinition(*ref, Definition::Kind::kCoordinate,
                                     site.AttributeLoc("ref"));
    if (c.definition != kNone)
      c.value = plan_.definitions[c.definition].coordinate;
  } else {
    ReadPoint(element, attrs, site, tolerance, c.value, c.geo);
  }
  return c;
}

void PlanBuilder::Impl::StartOperand(std::string_view name,
                                     const Attributes& attrs,
                                     const ElementSite& site) {
  const Ctx ctx = frames_.back().ctx;
  Push(Ctx::kIgnore, site);
  Operation& op = CurrentOp();
  if (name == "coordinate" || name == "origin") {
    Coordinate c = ParseCoordinate(name, attrs, site, ctx == Ctx::kTolerance);
    if (ctx == Ctx::kTolerance) {
      op.position_tolerance = c;
    } else {
      op.position = c;
    }
  } else if (name == "heading") {
    auto n = ParseNumber(name, attrs, site);
    if (ctx == Ctx::kTolerance) {
      op.mutable_extra().heading_tolerance = n;
    } else {
      op.heading = n;
    }
  } else if (name == "speed") {
    op.speed = ParseNumber(name, attrs, site);
  }
}

void PlanBuilder::Impl::StartParam(const Attributes& attrs) {
  CurrentOp().mutable_extra().params.push_back(
      ActionParam{attrs.String("name"), attrs.String("value")});
}

// ------------------------------------------------------------ interface

PlanBuilder::PlanBuilder(std::string file, const FrontEndLimits& limits,
                         DiagnosticSink& sink)
    : impl_(std::make_unique<Impl>(std::move(file), limits, sink)) {}

void PlanBuilder::ReserveFor(size_t document_bytes) {
  impl_->Reserve(document_bytes);
}
PlanBuilder::~PlanBuilder() = default;

PlanBuilder::Status PlanBuilder::StartElement(
    std::string_view name, std::span<const XmlAttribute> attributes,
    const ElementSite& site) {
  return impl_->Start(name, Attributes(attributes), site);
}

void PlanBuilder::EndElement() { impl_->End(); }

bool PlanBuilder::unsupported_format() const {
  return impl_->unsupported_format;
}

std::optional<Plan> PlanBuilder::Finish(bool phase1_clean) {
  return impl_->Finish(phase1_clean);
}

}  // namespace biimaps
