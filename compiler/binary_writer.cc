#include "compiler/binary_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <map>
#include <set>

#include "compiler/binary_format.h"
#include "compiler/bit_stream.h"
#include "compiler/fingerprint.h"

namespace biimaps {
namespace {

using bpl::IndexBits;
using bpl::ValueBits;

// A double that survives the trip through float32 unchanged.
bool IsFloat32Exact(double d) {
  if (std::isnan(d)) return false;
  if (std::isfinite(d) && std::fabs(d) > FLT_MAX) return false;
  auto f = static_cast<float>(d);
  return std::bit_cast<uint64_t>(static_cast<double>(f)) ==
         std::bit_cast<uint64_t>(d);
}

// Writes the sections twice: a first pass only collects the symbols,
// numbers and largest count that the second pass then indexes with widths
// sized to them. One code path for both, so the tables always match.
class Encoder {
 public:
  Encoder(const Plan& plan, const BinaryWriteOptions& options)
      : plan_(plan), options_(options) {}

  BinaryWriteResult Run();

 private:
  void Check();
  void Finalise();
  std::string Section(bpl::Tag tag);
  void PlanSection(BitWriter& w);
  void NamesSection(BitWriter& w);
  void SymbolsSection(BitWriter& w);
  void NumbersSection(BitWriter& w);
  void DefinitionsSection(BitWriter& w);
  void WorldSection(BitWriter& w);
  void FleetSection(BitWriter& w);
  void TargetsSection(BitWriter& w);
  void GoalsSection(BitWriter& w);
  void ExpressionsSection(BitWriter& w);
  void OperationsSection(BitWriter& w);
  void Dependency(BitWriter& w, ExprIndex root);
  void Tree(BitWriter& w, ExprIndex root);
  void Node(BitWriter& w, const Expr& e);
  void Operation(BitWriter& w, const biimaps::Operation& op);
  void OpField(BitWriter& w, const biimaps::Operation& op, bpl::OpField f);
  bool HasField(const biimaps::Operation& op, bpl::OpField f) const;
  void Coord(BitWriter& w, const Coordinate& c);
  void Num(BitWriter& w, const Number& n);

  void WSym(BitWriter& w, const std::string& s);
  void WNum(BitWriter& w, double v);
  void WCount(BitWriter& w, uint64_t n);
  void WIndex(BitWriter& w, uint64_t i, uint64_t size, uint32_t bits,
              std::string_view what);
  void Fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }

  const Plan& plan_;
  BinaryWriteOptions options_;
  bool collecting_ = true;
  std::set<std::string> symbol_set_;
  std::set<uint64_t> number_set_;
  uint64_t max_count_ = 0;
  std::map<std::string, uint32_t, std::less<>> symbols_;
  std::map<uint64_t, uint32_t> numbers_;
  std::vector<uint64_t> pool32_;
  std::vector<uint64_t> pool64_;
  bpl::Widths widths_;
  std::string error_;
};

BinaryWriteResult Encoder::Run() {
  BinaryWriteResult result;
  Check();
  std::vector<std::pair<bpl::Tag, std::string>> sections;
  for (int pass = 0; pass < 2 && error_.empty(); ++pass) {
    if (pass == 1) Finalise();
    sections.clear();
    for (uint8_t t = bpl::kFirstTag; t <= bpl::kLastTag; ++t) {
      auto tag = static_cast<bpl::Tag>(t);
      if (tag == bpl::Tag::kNames && options_.strip_names) continue;
      if (tag == bpl::Tag::kWorld && !plan_.has_world) continue;
      if (tag == bpl::Tag::kFleet && !plan_.has_fleet) continue;
      if (tag == bpl::Tag::kTargets && !plan_.targets) continue;
      sections.emplace_back(tag, Section(tag));
    }
  }
  if (!error_.empty()) {
    result.error = error_;
    return result;
  }
  result.fingerprint = PlanFingerprint(plan_);
  BitWriter table;
  table.Write(sections.size(), 8);
  for (const auto& [tag, body] : sections) {
    table.Write(static_cast<uint8_t>(tag), 8);
    table.WriteVarint(body.size());
  }
  std::string file(bpl::kMagic.begin(), bpl::kMagic.end());
  BitWriter fixed;
  fixed.WriteLittleEndian(bpl::kVersion, 2);
  fixed.WriteLittleEndian(options_.strip_names ? 0 : bpl::kFlagNames, 2);
  fixed.WriteLittleEndian(result.fingerprint, 8);
  uint64_t length =
      file.size() + 16 + table.bytes().size() + bpl::kChecksumSize;
  for (const auto& [tag, body] : sections) length += body.size();
  if (length > UINT32_MAX) {
    result.error =
        fmt::format("the binary would be {} bytes, over 4 GiB", length);
    return result;
  }
  fixed.WriteLittleEndian(length, 4);
  file += fixed.str() + table.str();
  for (const auto& [tag, body] : sections) file += body;
  BitWriter crc;
  crc.WriteLittleEndian(bpl::Crc32(file), 4);
  result.bytes = file + crc.str();
  return result;
}

// What the format cannot hold, checked once up front.
void Encoder::Check() {
  const uint64_t n = plan_.goals.size();
  if (n == 0 || plan_.static_goal_count == 0 || plan_.static_goal_count > n) {
    return Fail("the plan has no root goal");
  }
  const uint64_t template_goals = n - plan_.static_goal_count;
  if (plan_.targets.has_value() != (template_goals > 0) ||
      (plan_.targets && (plan_.targets->root != plan_.static_goal_count ||
                         plan_.targets->goal_count != template_goals))) {
    return Fail(
        "the target template does not match the goals after the static tree");
  }
  if (plan_.id_bits < 1 || plan_.id_bits > 32 || plan_.format == 0) {
    return Fail(fmt::format("id-bits {} is outside 1..32", plan_.id_bits));
  }
  if (plan_.targets &&
      (plan_.targets->priority < 1 || plan_.targets->priority > 10 ||
       plan_.targets->max_per_vehicle == 0)) {
    return Fail(
        "the target template's priority or max-per-vehicle is out of range");
  }
  // The id space in 64 bits: Plan::static_id_end saturates at 2^32-1.
  uint64_t id_end = 0;
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    id_end = std::max<uint64_t>(id_end, uint64_t{plan_.goals[i].id} + 1);
  }
  if (id_end + TargetIdCount(plan_) > (uint64_t{1} << plan_.id_bits)) {
    return Fail(fmt::format("the plan needs {} ids but id-bits={} allows {}",
                            id_end + TargetIdCount(plan_), plan_.id_bits,
                            uint64_t{1} << plan_.id_bits));
  }
  for (GoalIndex i = 0; i < n; ++i) {
    const Goal& g = plan_.goals[i];
    if (g.priority < 1 || g.priority > 10) {
      return Fail(fmt::format("goal '{}' has priority {} outside 1..10", g.name,
                              g.priority));
    }
    if (g.explicit_id &&
        (i >= plan_.static_goal_count ||
         (plan_.id_bits < 32 && (g.id >> plan_.id_bits) != 0))) {
      return Fail(fmt::format(
          "goal '{}' has an explicit id the format cannot hold", g.name));
    }
    if (g.condition != kNone && g.condition >= plan_.exprs.size()) {
      return Fail(
          fmt::format("goal '{}' has a condition out of range", g.name));
    }
    if (g.condition == kNone && !g.floating) {
      return Fail(fmt::format("goal '{}' has no condition", g.name));
    }
  }
}

void Encoder::Finalise() {
  collecting_ = false;
  uint32_t i = 0;
  for (const std::string& s : symbol_set_) symbols_.emplace(s, i++);
  for (uint64_t bits : number_set_) {
    (IsFloat32Exact(std::bit_cast<double>(bits)) ? pool32_ : pool64_)
        .push_back(bits);
  }
  i = 0;
  for (uint64_t bits : pool32_) numbers_.emplace(bits, i++);
  for (uint64_t bits : pool64_) numbers_.emplace(bits, i++);
  widths_.goal = IndexBits(plan_.goals.size());
  widths_.symbol = IndexBits(symbols_.size());
  widths_.number = IndexBits(numbers_.size());
  widths_.definition = IndexBits(plan_.definitions.size());
  widths_.variable = IndexBits(plan_.variables.size());
  widths_.count = ValueBits(max_count_);
  uint32_t max_id = 0;
  for (const Vehicle& v : plan_.fleet) max_id = std::max(max_id, v.id);
  widths_.vehicle_id = ValueBits(max_id);
}

std::string Encoder::Section(bpl::Tag tag) {
  BitWriter w;
  switch (tag) {
    case bpl::Tag::kPlan:
      PlanSection(w);
      break;
    case bpl::Tag::kNames:
      NamesSection(w);
      break;
    case bpl::Tag::kSymbols:
      SymbolsSection(w);
      break;
    case bpl::Tag::kNumbers:
      NumbersSection(w);
      break;
    case bpl::Tag::kDefinitions:
      DefinitionsSection(w);
      break;
    case bpl::Tag::kWorld:
      WorldSection(w);
      break;
    case bpl::Tag::kFleet:
      FleetSection(w);
      break;
    case bpl::Tag::kTargets:
      TargetsSection(w);
      break;
    case bpl::Tag::kGoals:
      GoalsSection(w);
      break;
    case bpl::Tag::kExpressions:
      ExpressionsSection(w);
      break;
    case bpl::Tag::kOperations:
      OperationsSection(w);
      break;
  }
  w.Align();
  return w.str();
}

// ------------------------------------------------------------ helpers

void Encoder::WSym(BitWriter& w, const std::string& s) {
  if (collecting_) {
    if (!bpl::IsCleanText(s, nullptr)) {
      Fail(fmt::format("'{}' holds a control character or invalid UTF-8", s));
    }
    symbol_set_.insert(s);
    return;
  }
  w.Write(symbols_.find(s)->second, widths_.symbol);
}

void Encoder::WNum(BitWriter& w, double v) {
  auto bits = std::bit_cast<uint64_t>(v);
  if (collecting_) {
    number_set_.insert(bits);
    return;
  }
  w.Write(numbers_.find(bits)->second, widths_.number);
}

void Encoder::WCount(BitWriter& w, uint64_t n) {
  if (n > UINT32_MAX) return Fail("a list is longer than 2^32 entries");
  max_count_ = std::max(max_count_, n);
  if (!collecting_) w.Write(n, widths_.count);
}

void Encoder::WIndex(BitWriter& w, uint64_t i, uint64_t size, uint32_t bits,
                     std::string_view what) {
  if (i >= size) return Fail(fmt::format("unresolved reference to a {}", what));
  if (!collecting_) w.Write(i, bits);
}

// ----------------------------------------------------------- sections

void Encoder::PlanSection(BitWriter& w) {
  w.WriteVarint(plan_.format);
  w.Write(plan_.id_bits - 1, bpl::kIdBitsFieldBits);
  for (uint32_t width :
       {widths_.goal, widths_.symbol, widths_.number, widths_.definition,
        widths_.variable, widths_.count, widths_.vehicle_id}) {
    w.Write(width - 1, bpl::kWidthFieldBits);
  }
  w.WriteVarint(plan_.static_goal_count);
  w.WriteVarint(plan_.goals.size() - plan_.static_goal_count);
}

void Encoder::NamesSection(BitWriter& w) {
  auto name = [&](const std::string& s) {
    if (!bpl::IsName(s)) {
      Fail(fmt::format(
          "the name '{}' is blank, too long, or holds a control character", s));
    }
    w.WriteVarint(s.size());
    w.WriteBytes(s);
  };
  w.WriteVarint(1 + plan_.definitions.size() + plan_.fleet.size() +
                plan_.goals.size());
  name(plan_.name);
  for (const Definition& d : plan_.definitions) name(d.name);
  for (const Vehicle& v : plan_.fleet) name(v.name);
  for (const Goal& g : plan_.goals) name(g.name);
}

void Encoder::SymbolsSection(BitWriter& w) {
  w.WriteVarint(symbols_.size());
  for (const auto& [s, index] : symbols_) {
    w.WriteVarint(s.size());
    w.WriteBytes(s);
  }
}

void Encoder::NumbersSection(BitWriter& w) {
  w.WriteVarint(pool32_.size());
  w.WriteVarint(pool64_.size());
  for (uint64_t bits : pool32_) {
    auto f = static_cast<float>(std::bit_cast<double>(bits));
    w.WriteLittleEndian(std::bit_cast<uint32_t>(f), 4);
  }
  for (uint64_t bits : pool64_) w.WriteLittleEndian(bits, 8);
}

void Encoder::DefinitionsSection(BitWriter& w) {
  w.WriteVarint(plan_.definitions.size());
  for (const Definition& d : plan_.definitions) {
    bool coordinate = d.kind == Definition::Kind::kCoordinate;
    w.WriteBool(coordinate);
    if (coordinate) {
      WNum(w, d.coordinate.x);
      WNum(w, d.coordinate.y);
      WNum(w, d.coordinate.z);
    } else {
      WNum(w, d.number);
    }
  }
}

void Encoder::WorldSection(BitWriter& w) {
  w.WriteVarint(plan_.variables.size());
  for (const WorldVariable& v : plan_.variables) {
    WSym(w, v.name);
    w.WriteBool(v.type == VarType::kBool);
    for (const std::optional<double>* o : {&v.min, &v.max, &v.initial}) {
      w.WriteBool(o->has_value());
      if (*o) WNum(w, **o);
    }
    w.WriteBool(!v.source.empty());
    if (!v.source.empty()) WSym(w, v.source);
  }
}

void Encoder::FleetSection(BitWriter& w) {
  w.WriteVarint(plan_.fleet.size());
  for (const Vehicle& v : plan_.fleet) {
    if (!collecting_) w.Write(v.id, widths_.vehicle_id);
    WNum(w, v.speed);
    WNum(w, v.start.x);
    WNum(w, v.start.y);
    WNum(w, v.start.z);
    WCount(w, v.capabilities.size());
    for (const std::string& c : v.capabilities) WSym(w, c);
  }
}

void Encoder::TargetsSection(BitWriter& w) {
  w.WriteVarint(plan_.targets->max_per_vehicle);
  w.Write(static_cast<uint32_t>(plan_.targets->priority), bpl::kPriorityBits);
}

void Encoder::GoalsSection(BitWriter& w) {
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    const Goal& g = plan_.goals[i];
    WCount(w, g.children.size());
    w.Write(static_cast<uint32_t>(g.priority), bpl::kPriorityBits);
    w.WriteBool(g.floating);
    w.WriteBool(g.execution_lock);
    w.WriteBool(g.completion_lock);
    w.WriteBool(g.explicit_id);
    if (g.explicit_id) w.Write(g.id, plan_.id_bits);
    WCount(w, g.dependencies.size());
    WCount(w, g.constraints.size());
    bpl::ConditionMode mode = g.condition == kNone ? bpl::ConditionMode::kNone
                              : IsDefaultCondition(plan_, i)
                                  ? bpl::ConditionMode::kDefault
                                  : bpl::ConditionMode::kExplicit;
    w.Write(static_cast<uint32_t>(mode), 2);
    w.WriteBool(g.operation.has_value());
    WCount(w, g.suppressed.size());
    for (Code c : g.suppressed) {
      if (static_cast<uint32_t>(c) > 999)
        Fail("a suppressed code is above 999");
      w.Write(static_cast<uint32_t>(c), bpl::kCodeBits);
    }
  }
}

void Encoder::ExpressionsSection(BitWriter& w) {
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    const Goal& g = plan_.goals[i];
    for (ExprIndex e : g.dependencies) Dependency(w, e);
    for (ExprIndex e : g.constraints) Tree(w, e);
    if (g.condition != kNone && !IsDefaultCondition(plan_, i)) {
      Tree(w, g.condition);
    }
  }
}

void Encoder::OperationsSection(BitWriter& w) {
  for (const Goal& g : plan_.goals) {
    if (g.operation) Operation(w, *g.operation);
  }
}

// -------------------------------------------------------- expressions

// <dependency ref="X"/> is kept as such: 1, then X's index.
void Encoder::Dependency(BitWriter& w, ExprIndex root) {
  if (root >= plan_.exprs.size()) return Fail("a dependency is out of range");
  const Expr& e = plan_.exprs[root];
  bool shorthand = e.implicit && e.kind == ExprKind::kCompleted && !e.is_this &&
                   e.children.empty();
  w.WriteBool(shorthand);
  if (!shorthand) return Tree(w, root);
  WIndex(w, e.goal, plan_.goals.size(), widths_.goal, "goal");
}

// Pre-order, iteratively; children must come after their parent (plan.h).
void Encoder::Tree(BitWriter& w, ExprIndex root) {
  std::vector<std::pair<ExprIndex, ExprIndex>> stack = {{root, kNone}};
  while (!stack.empty() && error_.empty()) {
    auto [i, parent] = stack.back();
    stack.pop_back();
    if (i >= plan_.exprs.size() || (parent != kNone && i <= parent)) {
      return Fail("an expression breaks the children-after-parent invariant");
    }
    const Expr& e = plan_.exprs[i];
    Node(w, e);
    for (auto it = e.children.rbegin(); it != e.children.rend(); ++it) {
      stack.emplace_back(*it, i);
    }
  }
}

void Encoder::Node(BitWriter& w, const Expr& e) {
  w.Write(static_cast<uint32_t>(e.kind), bpl::kExprKindBits);
  size_t want_children = e.children.size();
  switch (e.kind) {
    case ExprKind::kCompleted:
      w.WriteBool(e.is_this);
      if (!e.is_this)
        WIndex(w, e.goal, plan_.goals.size(), widths_.goal, "goal");
      want_children = 0;
      break;
    case ExprKind::kMessage:
      WSym(w, e.text);
      w.WriteBool(!e.source.empty());
      if (!e.source.empty()) WSym(w, e.source);
      want_children = 0;
      break;
    case ExprKind::kAtLeast:
      WCount(w, e.n);
      [[fallthrough]];
    case ExprKind::kAnd:
    case ExprKind::kOr:
      WCount(w, e.children.size());
      break;
    case ExprKind::kNot:
      want_children = 1;
      break;
    case ExprKind::kVar:
      WIndex(w, e.variable, plan_.variables.size(), widths_.variable,
             "world variable");
      w.Write(static_cast<uint32_t>(e.op), bpl::kCompareOpBits);
      WNum(w, e.value);
      want_children = 0;
      break;
  }
  if (e.children.size() != want_children) {
    Fail(fmt::format("a '{}' expression has {} children",
                     static_cast<int>(e.kind), e.children.size()));
  }
}

// --------------------------------------------------------- operations

bool Encoder::HasField(const biimaps::Operation& op, bpl::OpField f) const {
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      return op.position.has_value();
    case F::kHeading:
      return op.heading.has_value();
    case F::kSpeed:
      return op.speed.has_value();
    case F::kPositionTolerance:
      return op.position_tolerance.has_value();
    case F::kHeadingTolerance:
      return op.heading_tolerance.has_value();
    case F::kEnable:
      return !op.enable.empty();
    case F::kAbsolute:
      return op.absolute.has_value();
    case F::kLocal:
      return op.local.has_value();
    case F::kMode:
      return op.mode.has_value();
    case F::kLegs:
      return op.legs != 0;
    case F::kLegLength:
      return std::bit_cast<uint64_t>(op.leg_length) != 0;
    case F::kSpacing:
      return std::bit_cast<uint64_t>(op.spacing) != 0;
    case F::kDuration:
      return op.duration.has_value();
    case F::kRadius:
      return op.radius.has_value();
    case F::kRange:
      return op.range.has_value();
    case F::kActionType:
      return !op.action_type.empty();
    case F::kCapability:
      return !op.capability.empty();
    case F::kParams:
      return !op.params.empty();
  }
  return false;
}

void Encoder::Operation(BitWriter& w, const biimaps::Operation& op) {
  auto kind = static_cast<uint32_t>(op.kind);
  if (kind >= bpl::kOpFieldsByKind.size())
    return Fail("unknown operation kind");
  w.Write(kind, bpl::kOpKindBits);
  uint32_t allowed = bpl::kOpFieldsByKind[kind];
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    auto field = static_cast<bpl::OpField>(f);
    if (allowed & bpl::Bit(field)) {
      w.WriteBool(HasField(op, field));
    } else if (HasField(op, field)) {
      Fail(fmt::format("a {} operation cannot hold field {}",
                       OpKindName(op.kind), f));
    }
  }
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    auto field = static_cast<bpl::OpField>(f);
    if ((allowed & bpl::Bit(field)) && HasField(op, field))
      OpField(w, op, field);
  }
}

void Encoder::OpField(BitWriter& w, const biimaps::Operation& op,
                      bpl::OpField f) {
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      return Coord(w, *op.position);
    case F::kHeading:
      return Num(w, *op.heading);
    case F::kSpeed:
      return Num(w, *op.speed);
    case F::kPositionTolerance:
      return Coord(w, *op.position_tolerance);
    case F::kHeadingTolerance:
      return Num(w, *op.heading_tolerance);
    case F::kEnable:
      if (op.enable.size() > 16 ||
          op.enable.find_first_not_of("01") != std::string::npos) {
        return Fail(fmt::format("enable '{}' is not 1 to 16 of '0' and '1'",
                                op.enable));
      }
      w.Write(op.enable.size() - 1, bpl::kEnableLengthBits);
      for (char c : op.enable) w.WriteBool(c == '1');
      return;
    case F::kAbsolute:
      return w.WriteBool(*op.absolute);
    case F::kLocal:
      return w.WriteBool(*op.local);
    case F::kMode:
      return w.WriteVarint(*op.mode);
    case F::kLegs:
      return w.WriteVarint(op.legs);
    case F::kLegLength:
      return WNum(w, op.leg_length);
    case F::kSpacing:
      return WNum(w, op.spacing);
    case F::kDuration:
      return WNum(w, *op.duration);
    case F::kRadius:
      return WNum(w, *op.radius);
    case F::kRange:
      return WNum(w, *op.range);
    case F::kActionType:
      return WSym(w, op.action_type);
    case F::kCapability:
      return WSym(w, op.capability);
    case F::kParams:
      WCount(w, op.params.size());
      for (const ActionParam& p : op.params) {
        WSym(w, p.name);
        WSym(w, p.value);
      }
      return;
  }
}

void Encoder::Coord(BitWriter& w, const Coordinate& c) {
  bpl::CoordMode mode = c.target                ? bpl::CoordMode::kTarget
                        : c.definition != kNone ? bpl::CoordMode::kDefinition
                                                : bpl::CoordMode::kValue;
  w.Write(static_cast<uint32_t>(mode), 2);
  if (mode == bpl::CoordMode::kDefinition) {
    WIndex(w, c.definition, plan_.definitions.size(), widths_.definition,
           "definition");
    if (c.definition < plan_.definitions.size() &&
        plan_.definitions[c.definition].kind != Definition::Kind::kCoordinate) {
      Fail("a coordinate refers to a number definition");
    }
  } else if (mode == bpl::CoordMode::kValue) {
    WNum(w, c.value.x);
    WNum(w, c.value.y);
    WNum(w, c.value.z);
  }
}

void Encoder::Num(BitWriter& w, const Number& n) {
  bool by_ref = n.definition != kNone;
  w.WriteBool(by_ref);
  if (!by_ref) return WNum(w, n.value);
  WIndex(w, n.definition, plan_.definitions.size(), widths_.definition,
         "definition");
  if (n.definition < plan_.definitions.size() &&
      plan_.definitions[n.definition].kind != Definition::Kind::kNumber) {
    Fail("a number refers to a coordinate definition");
  }
}

}  // namespace

bool IsDefaultCondition(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  const Expr& root = plan.exprs[goal.condition];
  if (!root.implicit || goal.floating) return false;
  if (IsLeaf(goal)) {
    return root.kind == ExprKind::kCompleted && root.is_this &&
           root.children.empty();
  }
  if (root.kind != ExprKind::kAnd) return false;
  size_t next = 0;
  for (GoalIndex child : goal.children) {
    if (plan.goals[child].floating) continue;
    if (next >= root.children.size()) return false;
    ExprIndex c = root.children[next++];
    if (c >= plan.exprs.size()) return false;
    const Expr& e = plan.exprs[c];
    if (e.kind != ExprKind::kCompleted || e.is_this || e.goal != child ||
        !e.children.empty()) {
      return false;
    }
  }
  return next == root.children.size();
}

BinaryWriteResult WriteBinaryPlan(const Plan& plan,
                                  const BinaryWriteOptions& options) {
  return Encoder(plan, options).Run();
}

}  // namespace biimaps
