#include "compiler/plan_builder.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "compiler/binary_format.h"
#include "compiler/memory_hint.h"
#include "compiler/spelling.h"

namespace biimaps {
namespace {

// Where an element sits, as far as the builder cares.
enum class Ctx : uint8_t {
  kDocument,
  kPlan,
  kDefinitions,
  kWorld,
  kFleet,
  kTargets,
  kGoal,
  kDependency,
  kConstraint,
  kCondition,
  kExpr,
  kOperation,
  kOpBody,  // inside waypoint, lawnmower, loiter, inspect, action
  kRequest,
  kTolerance,
  kIgnore,  // content the schema reports on, or leaf values
};

struct Frame {
  Ctx ctx = Ctx::kDocument;
  uint32_t goal = kNone;  // enclosing goal (document-order index)
  uint32_t expr = kNone;  // kExpr: this node; kDependency: its shorthand
  bool has_expr = false;  // kDependency/kConstraint/kCondition: got one
  SourceLoc loc;
};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' ||
                        s.front() == '\n' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' ||
                        s.back() == '\n' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// A decimal literal that std::from_chars found out of range: ±infinity
// when its magnitude is at least 1, else ±0 (XML Schema 1.1 rounds a
// lexical double to the nearest value, infinities included).
double OutOfRangeDouble(std::string_view text) {
  const bool negative = text.front() == '-';
  if (negative) text.remove_prefix(1);
  size_t e = text.find_first_of("eE");
  std::string_view mantissa = text.substr(0, e);
  int64_t exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = text.substr(e + 1);
    bool minus = !digits.empty() && digits.front() == '-';
    if (!digits.empty() && (digits.front() == '-' || digits.front() == '+'))
      digits.remove_prefix(1);
    uint64_t magnitude = 0;
    auto [ptr, ec] = std::from_chars(digits.data(),
                                     digits.data() + digits.size(), magnitude);
    (void)ptr;
    if (ec != std::errc() || magnitude > (uint64_t{1} << 40))
      magnitude = uint64_t{1} << 40;
    exponent = minus ? -static_cast<int64_t>(magnitude)
                     : static_cast<int64_t>(magnitude);
  }
  // The power of ten of the first non-zero digit.
  size_t point = mantissa.find('.');
  if (point == std::string_view::npos) point = mantissa.size();
  size_t first = mantissa.find_first_of("123456789");
  int64_t order =
      first < point ? static_cast<int64_t>(point - first) - 1
                    : static_cast<int64_t>(point) - static_cast<int64_t>(first);
  const bool overflow =
      first != std::string_view::npos && order + exponent >= 0;
  const double magnitude = overflow ? HUGE_VAL : 0.0;
  return negative ? -magnitude : magnitude;
}

// xs:double: decimal or scientific notation, INF, -INF, NaN.
std::optional<double> ParseDouble(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text == "INF") return HUGE_VAL;
  if (text == "-INF") return -HUGE_VAL;
  if (text == "NaN") return std::nan("");
  double value = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(),
                                   value, std::chars_format::general);
  if (end != text.data() + text.size() || text.empty()) return std::nullopt;
  // A literal beyond the range of doubles (1e400, 1e-400) is a valid
  // xs:double; it means the nearest one, not "absent" (which would
  // silently give the attribute its default).
  if (ec == std::errc::result_out_of_range) return OutOfRangeDouble(text);
  if (ec != std::errc()) return std::nullopt;
  // from_chars also takes "inf"/"nan" spelled otherwise; xs:double does not.
  if (!std::isfinite(value) &&
      text.find_first_of("iInN") != std::string_view::npos) {
    return std::nullopt;
  }
  return value;
}

std::optional<uint64_t> ParseUnsigned(std::string_view text) {
  text = Trim(text);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  uint64_t value = 0;
  auto [end, ec] =
      std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) {
    return std::nullopt;
  }
  return value;
}

std::optional<bool> ParseBool(std::string_view text) {
  text = Trim(text);
  if (text == "true" || text == "1") return true;
  if (text == "false" || text == "0") return false;
  return std::nullopt;
}

std::optional<CompareOp> ParseOp(std::string_view text) {
  static constexpr std::pair<std::string_view, CompareOp> kOps[] = {
      {"eq", CompareOp::kEq}, {"ne", CompareOp::kNe}, {"lt", CompareOp::kLt},
      {"le", CompareOp::kLe}, {"gt", CompareOp::kGt}, {"ge", CompareOp::kGe}};
  for (const auto& [name, op] : kOps) {
    if (text == name) return op;
  }
  return std::nullopt;
}

std::optional<OpKind> ParseOpKind(std::string_view name) {
  static constexpr OpKind kKinds[] = {
      OpKind::kWaypoint, OpKind::kLawnmower, OpKind::kLoiter, OpKind::kInspect,
      OpKind::kSidescan, OpKind::kCamera,    OpKind::kVideo,  OpKind::kSurface,
      OpKind::kAbort,    OpKind::kAction};
  for (OpKind kind : kKinds) {
    if (OpKindName(kind) == name) return kind;
  }
  return std::nullopt;
}

// The attributes of one element, looked up by name.
class Attributes {
 public:
  explicit Attributes(std::span<const XmlAttribute> attrs) : attrs_(attrs) {}
  [[nodiscard]] std::optional<std::string_view> Get(
      std::string_view name) const {
    for (const XmlAttribute& a : attrs_) {
      if (a.name == name) return a.value;
    }
    return std::nullopt;
  }
  [[nodiscard]] std::span<const XmlAttribute> all() const { return attrs_; }
  [[nodiscard]] std::string String(std::string_view name) const {
    return std::string(Get(name).value_or(""));
  }
  [[nodiscard]] std::optional<double> Double(std::string_view name) const {
    auto v = Get(name);
    return v ? ParseDouble(*v) : std::nullopt;
  }
  [[nodiscard]] std::optional<uint64_t> Unsigned(std::string_view name) const {
    auto v = Get(name);
    return v ? ParseUnsigned(*v) : std::nullopt;
  }
  [[nodiscard]] bool Bool(std::string_view name, bool fallback) const {
    auto v = Get(name);
    return v ? ParseBool(*v).value_or(fallback) : fallback;
  }

 private:
  std::span<const XmlAttribute> attrs_;
};

}  // namespace

class PlanBuilder::Impl {
 public:
  Impl(std::string file, const FrontEndLimits& limits, DiagnosticSink& sink)
      : limits_(limits), sink_(sink) {
    plan_.file = std::move(file);
    frames_.push_back(Frame{});
  }

  Status Start(std::string_view name, const Attributes& attrs,
               const ElementSite& site);
  void End();
  std::optional<Plan> Finish(bool phase1_clean);
  // Typical plans spend ~200 bytes of XML per goal and ~70 per expression
  // node; reserving for that avoids moving the big vectors as they grow.
  // The reserved storage is filled front to back; huge pages make that
  // one page fault per 2 MiB (compiler/memory_hint.h).
  void Reserve(size_t bytes) {
    size_t goals = std::min<size_t>(bytes / 200, limits_.max_goals);
    plan_.goals.reserve(goals);
    plan_.exprs.reserve(bytes / 70);
    AdviseHugePages(plan_.goals.data(), plan_.goals.capacity() * sizeof(Goal));
    AdviseHugePages(plan_.exprs.data(), plan_.exprs.capacity() * sizeof(Expr));
  }
  bool unsupported_format = false;

 private:
  // Element handlers, one per construct.
  Status StartPlan(const Attributes& attrs, const ElementSite& site);
  void StartDefinition(std::string_view name, const Attributes& attrs,
                       const ElementSite& site);
  void StartVariable(const Attributes& attrs, const ElementSite& site);
  void StartVehicle(const Attributes& attrs, const ElementSite& site);
  void StartTargets(const Attributes& attrs, const ElementSite& site);
  Status StartGoal(const Attributes& attrs, const ElementSite& site);
  void StartDependency(const Attributes& attrs, const ElementSite& site);
  Status StartExpr(std::string_view name, const Attributes& attrs,
                   const ElementSite& site);
  void StartOperation(std::string_view name, const Attributes& attrs,
                      const ElementSite& site);
  void StartOperand(std::string_view name, const Attributes& attrs,
                    const ElementSite& site);
  void StartParam(const Attributes& attrs);

  // Phase 2 helpers.
  void AppendTemplateGoals();
  void CheckGoalNames();
  void ResolveGoalRefs();
  void CheckThisRefs();
  void AllocateIds();
  void CheckIdSpace();
  void CheckVehicles();
  void CheckUnusedDefinitions();
  void MaterializeDefaultConditions();

  void Push(Ctx ctx, const ElementSite& site, uint32_t expr = kNone) {
    Frame f;
    f.ctx = ctx;
    f.goal = frames_.back().goal;
    f.expr = expr;
    f.loc = site.loc();
    frames_.push_back(f);
  }
  // Template goals are built apart (they come before the root goal in the
  // document but after the static tree in the IR); their refs carry this
  // bit until AppendTemplateGoals.
  static constexpr uint32_t kTemplateBit = 0x80000000u;
  Goal& GoalAt(uint32_t ref) {
    return (ref & kTemplateBit) != 0 ? template_goals_[ref & ~kTemplateBit]
                                     : plan_.goals[ref];
  }
  Goal& CurrentGoal() { return GoalAt(frames_.back().goal); }
  Operation& CurrentOp() { return *CurrentGoal().operation; }
  template <Code C, typename... Args>
  void Later(SourceLoc loc, Args&&... args) {
    phase2_.Report(
        MakeDiagnostic<C>(plan_.file, loc, std::forward<Args>(args)...));
  }
  std::optional<Number> ParseNumber(std::string_view element,
                                    const Attributes& attrs,
                                    const ElementSite& site);
  Coordinate ParseCoordinate(std::string_view element, const Attributes& attrs,
                             const ElementSite& site);
  uint32_t ResolveDefinition(std::string_view ref, Definition::Kind want,
                             SourceLoc loc);
  // An operand that is wrong in another way still uses its definition: no
  // second finding (BIM107) for the same slip.
  void MarkUsed(std::string_view ref) {
    auto it = definition_by_name_.find(std::string(Trim(ref)));
    if (it != definition_by_name_.end()) definition_used_[it->second] = true;
  }

  void CheckText(std::string_view element, const Attributes& attrs,
                 const ElementSite& site);
  void CheckNameLengths(std::string_view element, const Attributes& attrs,
                        const ElementSite& site);

  FrontEndLimits limits_;
  DiagnosticSink& sink_;
  DiagnosticList phase2_;
  Plan plan_;
  std::vector<Frame> frames_;
  std::vector<Goal> template_goals_;
  uint32_t expr_nodes_ = 0;  // in the current goal, for the expression limit
  std::unordered_map<std::string, uint32_t> definition_by_name_;
  std::unordered_map<std::string, uint32_t> variable_by_name_;
  std::vector<bool> definition_used_;
  bool seen_root_goal_ = false;
  uint64_t static_end_ = 0;  // S of DESIGN §3, unclamped
};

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
  const Ctx ctx = frames_.back().ctx;
  switch (ctx) {
    case Ctx::kDocument:
      if (name == "plan") return StartPlan(attrs, site);
      break;
    case Ctx::kPlan:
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
      if (name == "targets")
        return StartTargets(attrs, site), Status::kContinue;
      if (name == "goal") return StartGoal(attrs, site);
      break;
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
    case Ctx::kGoal:
      if (name == "goal") return StartGoal(attrs, site);
      if (ctx == Ctx::kTargets) break;
      if (name == "dependency")
        return StartDependency(attrs, site), Status::kContinue;
      if (name == "constraint")
        return Push(Ctx::kConstraint, site), Status::kContinue;
      if (name == "condition")
        return Push(Ctx::kCondition, site), Status::kContinue;
      if (name == "operation")
        return Push(Ctx::kOperation, site), Status::kContinue;
      break;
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
      if (name == "request")
        return Push(Ctx::kRequest, site), Status::kContinue;
      if (name == "tolerance")
        return Push(Ctx::kTolerance, site), Status::kContinue;
      if (name == "param") {
        StartParam(attrs);
        return Push(Ctx::kIgnore, site), Status::kContinue;
      }
      return StartOperand(name, attrs, site), Status::kContinue;
    case Ctx::kIgnore:
      break;
  }
  // Not part of the language here: the schema validator reports it.
  Push(Ctx::kIgnore, site);
  return Status::kContinue;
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
    def.coordinate = {attrs.Double("x").value_or(0),
                      attrs.Double("y").value_or(0),
                      attrs.Double("z").value_or(0)};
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
  v.start = {attrs.Double("x").value_or(0), attrs.Double("y").value_or(0),
             attrs.Double("z").value_or(0)};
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
  goal.in_template = in_template;
  if (auto suppress = attrs.Get("suppress")) {
    goal.suppress_loc = site.AttributeLoc("suppress");
    std::string_view list = *suppress;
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
  expr_nodes_ = 0;
  Push(Ctx::kGoal, site);
  frames_.back().goal = index;
  return Status::kContinue;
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
    e.op = ParseOp(attrs.String("op")).value_or(CompareOp::kEq);
    e.value_text = attrs.String("value");
    std::string var_name = attrs.String("name");
    e.ref = var_name;
    auto it = variable_by_name_.find(var_name);
    if (it == variable_by_name_.end()) {
      Later<Code::kBadWorldVariable>(
          e.loc, fmt::format("constraint reads undeclared world variable '{}'",
                             var_name));
    } else {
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
      } else {
        auto d = ParseDouble(e.value_text);
        if (!d) {
          Later<Code::kBadWorldVariable>(
              site.AttributeLoc("value"),
              fmt::format(
                  "value '{}' is not a number, as world variable '{}' needs",
                  e.value_text, var_name));
        }
        e.value = d.value_or(0);
      }
    }
  } else {
    Push(Ctx::kIgnore, site);
    return Status::kContinue;
  }
  if (++expr_nodes_ > limits_.max_expr_nodes) {
    sink_.Report(MakeDiagnostic<Code::kLimitExceeded>(
        plan_.file, site.loc(), "number of expression nodes in one goal",
        limits_.max_expr_nodes));
    return Status::kStop;
  }
  auto index = static_cast<uint32_t>(plan_.exprs.size());
  plan_.exprs.push_back(std::move(e));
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
  Push(Ctx::kExpr, site, index);
  return Status::kContinue;
}

// ----------------------------------------------------------- operations

void PlanBuilder::Impl::StartOperation(std::string_view name,
                                       const Attributes& attrs,
                                       const ElementSite& site) {
  auto kind = ParseOpKind(name);
  if (!kind || CurrentGoal().operation) {
    Push(Ctx::kIgnore, site);
    return;
  }
  Operation op;
  op.kind = *kind;
  op.loc = site.loc();
  switch (op.kind) {
    case OpKind::kWaypoint:
      op.enable = attrs.String("enable");
      if (auto v = attrs.Get("absolute")) op.absolute = ParseBool(*v);
      if (auto v = attrs.Get("local")) op.local = ParseBool(*v);
      if (auto v = attrs.Unsigned("mode"); v && *v <= UINT32_MAX) {
        op.mode = static_cast<uint32_t>(*v);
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
      op.range = attrs.Double("range");
      break;
    case OpKind::kAction:
      op.action_type = attrs.String("type");
      // An xs:token, which the schema trims (its pattern has no spaces).
      op.capability = std::string(Trim(attrs.Get("capability").value_or("")));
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
                                              const ElementSite& site) {
  Coordinate c;
  c.loc = site.loc();
  auto ref = attrs.Get("ref");
  bool has_xyz = attrs.Get("x") || attrs.Get("y") || attrs.Get("z");
  if (ref && has_xyz) {
    Later<Code::kAmbiguousOperand>(
        c.loc, fmt::format("'{}' has both x/y/z and a ref", element));
    MarkUsed(*ref);
  } else if (ref && Trim(*ref) == "target") {
    c.target = true;
  } else if (ref) {
    c.definition = ResolveDefinition(*ref, Definition::Kind::kCoordinate,
                                     site.AttributeLoc("ref"));
    if (c.definition != kNone)
      c.value = plan_.definitions[c.definition].coordinate;
  } else {
    c.value = {attrs.Double("x").value_or(0), attrs.Double("y").value_or(0),
               attrs.Double("z").value_or(0)};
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
    Coordinate c = ParseCoordinate(name, attrs, site);
    if (ctx == Ctx::kTolerance) {
      op.position_tolerance = c;
    } else {
      op.position = c;
    }
  } else if (name == "heading") {
    auto n = ParseNumber(name, attrs, site);
    if (ctx == Ctx::kTolerance) {
      op.heading_tolerance = n;
    } else {
      op.heading = n;
    }
  } else if (name == "speed") {
    op.speed = ParseNumber(name, attrs, site);
  }
}

void PlanBuilder::Impl::StartParam(const Attributes& attrs) {
  CurrentOp().params.push_back(
      ActionParam{attrs.String("name"), attrs.String("value")});
}

// -------------------------------------------------------------- phase 2

std::optional<Plan> PlanBuilder::Impl::Finish(bool phase1_clean) {
  if (!phase1_clean || plan_.goals.empty()) return std::nullopt;
  AppendTemplateGoals();
  IndexPlan(plan_);
  CheckGoalNames();
  ResolveGoalRefs();
  CheckThisRefs();
  AllocateIds();
  CheckIdSpace();
  CheckVehicles();
  CheckUnusedDefinitions();
  MaterializeDefaultConditions();
  for (Diagnostic& d : phase2_.Take()) sink_.Report(std::move(d));
  return std::move(plan_);
}

// The template's goals follow the static tree (plan.h), keeping their
// document order.
void PlanBuilder::Impl::AppendTemplateGoals() {
  const auto base = static_cast<uint32_t>(plan_.goals.size());
  plan_.static_goal_count = base;
  auto remap = [base](uint32_t ref) {
    return (ref & kTemplateBit) != 0 ? base + (ref & ~kTemplateBit) : ref;
  };
  if (plan_.targets) {
    plan_.targets->root = template_goals_.empty() ? kNone : base;
    plan_.targets->goal_count = static_cast<uint32_t>(template_goals_.size());
  }
  if (template_goals_.empty()) return;
  for (Goal& g : template_goals_) {
    if (g.parent != kNone) g.parent = remap(g.parent);
    for (GoalIndex& c : g.children) c = remap(c);
    plan_.goals.push_back(std::move(g));
  }
  template_goals_.clear();
  for (Expr& e : plan_.exprs) {
    if (e.owner != kNone) e.owner = remap(e.owner);
  }
}

void PlanBuilder::Impl::CheckGoalNames() {
  // In document order: the target template precedes the root goal.
  const auto n = static_cast<GoalIndex>(plan_.goals.size());
  const GoalIndex s = plan_.static_goal_count;
  // goal_by_name (IndexPlan) holds the first goal of each name in index
  // order: a goal it does not hold shares its name. Only such names are
  // looked at again, so a plan without duplicates builds no second table.
  std::unordered_set<std::string_view> shared;
  for (GoalIndex i = 0; i < n; ++i) {
    if (FindGoal(plan_, plan_.goals[i].name) != i) {
      shared.insert(plan_.goals[i].name);
    }
  }
  if (shared.empty()) return;
  std::unordered_map<std::string_view, GoalIndex> seen;
  for (GoalIndex k = 0; k < n; ++k) {
    const GoalIndex i = k < n - s ? s + k : k - (n - s);
    const Goal& g = plan_.goals[i];
    if (shared.count(g.name) == 0) continue;
    auto [it, fresh] = seen.emplace(g.name, i);
    if (fresh) continue;
    const GoalIndex first = it->second;
    Diagnostic d =
        MakeDiagnostic<Code::kDuplicateGoalName>(plan_.file, g.loc, g.name);
    d.notes.push_back(
        Note{"", plan_.goals[first].loc,
             fmt::format("previous goal named '{}' is here", g.name)});
    d.help = "give every goal its own name: references use names";
    phase2_.Report(std::move(d));
  }
}

}  // namespace biimaps

namespace biimaps {
namespace {

// Suggestions are only looked for among this many goals, so a plan full of
// typos stays linear.
constexpr size_t kMaxSuggestionScan = 20'000;

std::string SuggestGoal(const Plan& plan, std::string_view name) {
  if (plan.goals.size() > kMaxSuggestionScan) return {};
  ClosestName closest(name);
  for (const Goal& g : plan.goals) closest.Consider(g.name);
  return closest.best();
}

}  // namespace

void PlanBuilder::Impl::ResolveGoalRefs() {
  for (Expr& e : plan_.exprs) {
    if (e.kind != ExprKind::kCompleted) continue;
    if (e.is_this) {
      e.goal = e.owner;
      continue;
    }
    e.goal = FindGoal(plan_, e.ref);
    if (e.goal != kNone) continue;
    Diagnostic d = MakeDiagnostic<Code::kUnknownGoal>(plan_.file, e.loc, e.ref);
    if (std::string similar = SuggestGoal(plan_, e.ref); !similar.empty()) {
      d.help = fmt::format("did you mean '{}'?", similar);
    }
    phase2_.Report(std::move(d));
  }
}

// ref="this" means "my own operation finished": only a leaf's condition
// can say that.
void PlanBuilder::Impl::CheckThisRefs() {
  std::vector<ExprIndex> stack;
  auto check = [&](ExprIndex root, bool allowed, std::string_view where) {
    stack.assign(1, root);
    while (!stack.empty()) {
      const Expr& e = plan_.exprs[stack.back()];
      stack.pop_back();
      if (e.kind == ExprKind::kCompleted && e.is_this && !allowed) {
        Diagnostic d = MakeDiagnostic<Code::kMisplacedThis>(
            plan_.file, e.loc,
            fmt::format("ref=\"this\" in {}; only a leaf goal's condition can "
                        "refer to its own operation",
                        where));
        d.help = "name the goal the expression waits for instead";
        phase2_.Report(std::move(d));
      }
      stack.insert(stack.end(), e.children.begin(), e.children.end());
    }
  };
  for (const Goal& g : plan_.goals) {
    for (ExprIndex dep : g.dependencies) check(dep, false, "a dependency");
    if (g.condition != kNone) {
      check(g.condition, IsLeaf(g), "the condition of a goal with sub-goals");
    }
  }
}

// How many ids a plan may use: 2^id-bits, but never 2^32, since status
// frames (compiler/status_frame.h) count the id space in 32 bits. One
// rule for explicit ids and the whole id space, so that what the front
// end accepts, `sim` and `inspect --frames` accept too.
namespace {
uint64_t IdLimit(uint32_t id_bits) {
  return std::min<uint64_t>(uint64_t{1} << id_bits, UINT32_MAX);
}
}  // namespace

void PlanBuilder::Impl::AllocateIds() {
  const uint64_t id_limit = IdLimit(plan_.id_bits);
  std::unordered_map<uint32_t, GoalIndex> explicit_ids;
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    const Goal& g = plan_.goals[i];
    if (!g.explicit_id) continue;
    if (g.id >= id_limit) {
      Diagnostic d = MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, g.id_loc,
          fmt::format("goal id {} does not fit in id-bits={} (ids go up to {})",
                      g.id, plan_.id_bits, id_limit - 1));
      d.help = "raise id-bits on <plan> or choose a smaller id";
      phase2_.Report(std::move(d));
      continue;
    }
    auto [it, inserted] = explicit_ids.emplace(g.id, i);
    if (!inserted) {
      Diagnostic d = MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, g.id_loc, fmt::format("duplicate goal id {}", g.id));
      const Goal& first = plan_.goals[it->second];
      d.notes.push_back(Note{
          "", first.id_loc,
          fmt::format("id {} is also given to '{}' here", g.id, first.name)});
      phase2_.Report(std::move(d));
    }
  }
  for (GoalIndex i = plan_.static_goal_count; i < plan_.goals.size(); ++i) {
    if (plan_.goals[i].explicit_id) {
      phase2_.Report(MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, plan_.goals[i].id_loc,
          "a target template goal cannot have an explicit id: its id comes "
          "from the target's id block"));
    }
  }
  std::unordered_set<uint32_t> taken;
  taken.reserve(explicit_ids.size());
  for (const auto& [id, goal] : explicit_ids) taken.insert(id);
  // S may be 2^32 - 1, one past the largest id a plan may use.
  static_end_ = AllocateGoalIds(plan_, taken, id_limit);
  plan_.goal_by_id.clear();
  plan_.goal_by_id.reserve(plan_.static_goal_count);
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    plan_.goal_by_id.emplace(plan_.goals[i].id, i);
  }
}

void PlanBuilder::Impl::CheckIdSpace() {
  const uint64_t id_limit = IdLimit(plan_.id_bits);
  const uint64_t needed = static_end_ + TargetIdCount(plan_);
  if (needed <= id_limit) return;
  std::string detail;
  if (plan_.targets && !plan_.fleet.empty()) {
    detail = fmt::format(
        "{} static ids + {} vehicles x {} targets x {} goals = {} ids",
        static_end_, plan_.fleet.size(), plan_.targets->max_per_vehicle,
        plan_.targets->goal_count, needed);
  } else {
    detail = fmt::format("{} static ids", needed);
  }
  Diagnostic d = MakeDiagnostic<Code::kIdSpaceExhausted>(
      plan_.file, plan_.loc,
      fmt::format("the plan needs {}, but id-bits={} allows {}", detail,
                  plan_.id_bits, id_limit));
  d.help = plan_.targets ? "raise id-bits or lower max-per-vehicle"
                         : "raise id-bits";
  phase2_.Report(std::move(d));
}

void PlanBuilder::Impl::CheckVehicles() {
  std::unordered_map<std::string, size_t> by_name;
  std::unordered_map<uint32_t, size_t> by_id;
  for (size_t i = 0; i < plan_.fleet.size(); ++i) {
    const Vehicle& v = plan_.fleet[i];
    if (auto [it, fresh] = by_name.emplace(v.name, i); !fresh) {
      Diagnostic d = MakeDiagnostic<Code::kDuplicateVehicle>(plan_.file, v.loc,
                                                             "name", v.name);
      d.notes.push_back(
          Note{"", plan_.fleet[it->second].loc,
               fmt::format("previous vehicle named '{}' is here", v.name)});
      phase2_.Report(std::move(d));
    }
    if (auto [it, fresh] = by_id.emplace(v.id, i); !fresh) {
      Diagnostic d = MakeDiagnostic<Code::kDuplicateVehicle>(
          plan_.file, v.loc, "id", fmt::format("{}", v.id));
      d.notes.push_back(Note{"", plan_.fleet[it->second].loc,
                             fmt::format("vehicle '{}' already has id {}",
                                         plan_.fleet[it->second].name, v.id)});
      phase2_.Report(std::move(d));
    }
  }
}

void PlanBuilder::Impl::CheckUnusedDefinitions() {
  for (size_t i = 0; i < plan_.definitions.size(); ++i) {
    if (definition_used_[i]) continue;
    const Definition& def = plan_.definitions[i];
    Diagnostic d =
        MakeDiagnostic<Code::kUnusedDefinition>(plan_.file, def.loc, def.name);
    d.help = "remove it, or refer to it with ref=\"" + def.name + "\"";
    phase2_.Report(std::move(d));
  }
}

// DESIGN §2: a leaf completes when its operation finishes; a non-leaf when
// all its non-floating sub-goals complete. Floating goals have none.
void PlanBuilder::Impl::MaterializeDefaultConditions() {
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    Goal& g = plan_.goals[i];
    if (g.condition != kNone || g.floating) continue;
    auto make = [&](ExprKind kind, GoalIndex ref) {
      Expr e;
      e.kind = kind;
      e.loc = g.loc;
      e.owner = i;
      e.implicit = true;
      if (kind == ExprKind::kCompleted) {
        e.goal = ref;
        e.is_this = ref == i;
        e.ref = e.is_this ? "this" : plan_.goals[ref].name;
      }
      plan_.exprs.push_back(std::move(e));
      return static_cast<ExprIndex>(plan_.exprs.size() - 1);
    };
    if (IsLeaf(g)) {
      g.condition = make(ExprKind::kCompleted, i);
      continue;
    }
    ExprIndex all = make(ExprKind::kAnd, kNone);
    g.condition = all;
    for (GoalIndex child : plan_.goals[i].children) {
      if (plan_.goals[child].floating) continue;
      ExprIndex c = make(ExprKind::kCompleted, child);
      plan_.exprs[all].children.push_back(c);
    }
  }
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
