// SPDX-License-Identifier: Apache-2.0
// The plan IR: what the XML front end builds, what the binary reader
// rebuilds, and what lint, render and the executor read. Value types,
// index-linked (no pointers), so a Plan can be copied and compared.
//
// Ordering invariants (the front end and the binary reader both keep them):
//  - goals[0] is the root goal; goals[0, static_goal_count) is the static
//    goal tree in document pre-order. The target template's goals, if any,
//    follow in pre-order, starting at targets->root.
//  - A goal's children have larger indices than the goal; so do an Expr's
//    children. Iterating indices backwards visits children before parents,
//    which is how analyses avoid recursion on plan depth.
//
// Width (docs/performance.md, "Memory"): a plan of a million goals is held
// whole, so the per-goal records stay narrow. Fields that most goals leave
// empty are HeapOptional (compiler/compact.h: std::optional's interface, 8
// bytes when empty): a goal's operation, an operation's tolerances, a
// coordinate's lat/lon form. The texts of expressions and operations are
// ShortString (16 bytes, inline up to 15 characters), or HeapString (8
// bytes, on the heap) for those almost every record leaves empty; the index
// lists of goals and expressions are CompactVector (8 bytes). Readers use
// them as they would std::optional, std::string_view and std::vector. An
// operation's fields that few kinds or goals set are in its side record,
// read through Operation::extra() and written through mutable_extra().
#ifndef BIIMAPS_COMPILER_PLAN_H_
#define BIIMAPS_COMPILER_PLAN_H_

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "compiler/compact.h"
#include "compiler/diagnostic.h"
#include "compiler/geodesy.h"
#include "compiler/source_loc.h"

namespace biimaps {

inline constexpr uint32_t kNone = UINT32_MAX;

using GoalIndex = uint32_t;  // position in Plan::goals
using ExprIndex = uint32_t;  // position in Plan::exprs

struct Vec3 {
  double x = 0;
  double y = 0;
  double z = 0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

// ---------------------------------------------------------------- values

// The plan's anchor on the chart (<geo-origin>, docs/plan-language.md,
// "Coordinates on the chart"): the local frame's origin in WGS84 and the
// ellipsoidal height of the depth datum (z = 0).
struct GeoOrigin {
  double lat = 0;
  double lon = 0;
  double height = 0;
  SourceLoc loc;
};

// A point written as lat/lon keeps what the author wrote in `geo` (so
// writers give it back) next to the local metres in its Vec3, which is what
// every analysis and the executor read.

struct Definition {
  enum class Kind : uint8_t { kNumber, kCoordinate };
  Kind kind = Kind::kNumber;
  std::string name;
  double number = 0;           // kNumber
  Vec3 coordinate;             // kCoordinate
  HeapOptional<GeoPoint> geo;  // kCoordinate written as lat/lon
  SourceLoc loc;
};

// A number operand: its value with any definition already resolved.
struct Number {
  double value = 0;
  uint32_t definition = kNone;  // index in Plan::definitions, if by ref
  SourceLoc loc;
};

// A coordinate operand. target: the discovered target's position
// (ref="target", or an inspect without a coordinate, inside the template).
struct Coordinate {
  Vec3 value;
  HeapOptional<GeoPoint> geo;  // written inline as lat/lon
  uint32_t definition = kNone;
  bool target = false;
  SourceLoc loc;
};

// ---------------------------------------------------------- world, fleet

enum class VarType : uint8_t { kNumber, kBool };

struct WorldVariable {
  std::string name;
  VarType type = VarType::kNumber;
  std::optional<double> min;
  std::optional<double> max;
  std::optional<double> initial;  // bools: 0 or 1
  std::string source;             // publishing module; empty = none
  SourceLoc loc;
};

struct Vehicle {
  std::string name;
  uint32_t id = 0;
  double speed = 0;                       // m/s
  std::vector<std::string> capabilities;  // as written, duplicates removed
  Vec3 start;
  HeapOptional<GeoPoint> start_geo;  // start written as lat/lon
  SourceLoc loc;
};

// ----------------------------------------------------------- expressions

// The values are the kinds' numbers in binary plans (3 bits): explicit,
// never renumbered; a new kind takes the next number and raises
// kExprKindCount.
enum class ExprKind : uint8_t {
  kCompleted = 0,  // goal logic: goal `goal` (is_this: own operation) done
  kMessage = 1,    // goal logic: message `text` [from `source`] received
  kAnd = 2,        // both logics
  kOr = 3,         // both logics
  kAtLeast = 4,    // goal logic: n of the children
  kNot = 5,        // world logic
  kVar = 6,        // world logic: variables[variable] op value
};
inline constexpr uint32_t kExprKindCount = 7;

enum class CompareOp : uint8_t { kEq, kNe, kLt, kLe, kGt, kGe };

struct Expr {
  ExprKind kind = ExprKind::kAnd;
  CompareOp op = CompareOp::kEq;  // kVar (below)
  bool is_this = false;           // kCompleted (below)
  // Set on the expressions of the dependency ref="X" shorthand, which the
  // front end makes up, so writers can leave them implicit. (Default
  // conditions are no expressions at all: HasDefaultCondition.)
  bool implicit = false;
  SourceLoc loc;
  GoalIndex owner = kNone;            // the goal whose element holds it
  CompactVector<ExprIndex> children;  // kAnd, kOr, kAtLeast, kNot
  uint32_t n = 0;                     // kAtLeast
  // kCompleted: the name as written and what it resolved to. For
  // ref="this", is_this is set and goal == owner.
  GoalIndex goal = kNone;
  ShortString ref;
  // kMessage: text is the message type, source the module (may be empty).
  HeapString text;
  HeapString source;
  // kVar: variable index (kNone if undeclared), comparison (op), operand.
  // Bools compare 0/1. value_text is the operand as written.
  uint32_t variable = kNone;
  double value = 0;
  ShortString value_text;
};

// ------------------------------------------------------------ operations

// The kinds, their XML names, binary numbers, classes, capabilities and
// fields: one row each in compiler/operations.def.
enum class OpKind : uint8_t {
#define BIIMAPS_OPERATION(kind, element, number, op_class, caps, fields) \
  kind = (number),
#include "compiler/operations.def"
#undef BIIMAPS_OPERATION
};

// Every kind, in table (= number) order.
inline constexpr OpKind kOpKinds[] = {
#define BIIMAPS_OPERATION(kind, element, number, op_class, caps, fields) \
  OpKind::kind,
#include "compiler/operations.def"
#undef BIIMAPS_OPERATION
};
inline constexpr size_t kOpKindCount = std::size(kOpKinds);

// The table's rows are in number order with no gap, so arrays indexed by
// an OpKind (kOpFieldsByKind, the names) line up with the table, and a
// reordered or renumbered row fails here instead of changing binary bytes.
constexpr bool OpKindsNumberedInOrder() {
  for (size_t i = 0; i < kOpKindCount; ++i) {
    if (static_cast<size_t>(kOpKinds[i]) != i) return false;
  }
  return true;
}
static_assert(OpKindsNumberedInOrder(),
              "compiler/operations.def: rows must be numbered 0, 1, 2, ... "
              "in order; append new kinds, never renumber");

// "waypoint", "lawnmower", ... (the XML element name).
std::string_view OpKindName(OpKind kind);
// The kind whose element name is `element`; nullopt for none.
std::optional<OpKind> OpKindFromName(std::string_view element);
// Motion operations move the vehicle; payloads combine with sub-goals.
bool IsMotion(OpKind kind);
bool IsPayload(OpKind kind);

struct ActionParam {
  std::string name;
  std::string value;
};

// The fields of an operation that few kinds or few goals set (a
// waypoint's heading tolerance, enable mask, absolute, local and mode; a
// payload's range; an action's type, capability and params): one side
// record, on the heap, allocated only for an operation that sets one.
struct OperationExtra {
  HeapOptional<Number> heading_tolerance;
  HeapString enable;
  std::optional<bool> absolute;
  std::optional<bool> local;
  std::optional<uint32_t> mode;
  std::optional<double> range;
  HeapString action_type;
  HeapString capability;
  std::vector<ActionParam> params;
};

// One operation. Which fields apply depends on kind: the fields column of
// compiler/operations.def (waypoint's position is its request coordinate,
// lawnmower's its origin; inspect's position is optional inside the
// template).
//
// Width (docs/performance.md, "Memory"): the fields the common kinds use
// (waypoint, lawnmower, loiter: position, heading, speed, position
// tolerance, legs, leg length, spacing, duration, radius) are members; the
// rest are in an OperationExtra behind one pointer. Readers read those
// through extra() (a shared empty record when none is set, so an unset
// field reads as its default, as a member would); writers write through
// mutable_extra(), which allocates the record on first use. Write through
// mutable_extra() only to set a value: an allocated record of defaults
// reads the same as none, it only costs memory.
struct Operation {
  OpKind kind = OpKind::kSurface;
  uint32_t legs = 0;
  SourceLoc loc;
  std::optional<Coordinate> position;
  std::optional<Number> heading;
  std::optional<Number> speed;
  HeapOptional<Coordinate> position_tolerance;
  double leg_length = 0;
  double spacing = 0;
  std::optional<double> duration;
  std::optional<double> radius;

  [[nodiscard]] const OperationExtra& extra() const;
  [[nodiscard]] OperationExtra& mutable_extra();
  [[nodiscard]] bool has_extra() const { return extra_.has_value(); }

 private:
  HeapOptional<OperationExtra> extra_;
};

// Capabilities an operation needs: its kind's capabilities column in
// compiler/operations.def, plus op.capability when the kind has that field
// (action) and it is set.
std::vector<std::string> RequiredCapabilities(const Operation& op);

// ----------------------------------------------------------------- goals

struct Goal {
  std::string name;
  SourceLoc loc;
  GoalIndex parent = kNone;
  uint32_t depth = 0;  // root: 0
  CompactVector<GoalIndex> children;
  // Static goals: the allocated id (docs/design.md, "Goal ids"). Template
  // goals: the offset of the goal inside its target's id block (0 for the
  // template root).
  uint32_t id = 0;
  int priority = 5;
  SourceLoc id_loc;
  bool explicit_id = false;
  bool floating = false;
  bool execution_lock = false;
  bool completion_lock = false;
  bool in_template = false;
  // The written condition; kNone when there is none. A non-floating goal
  // without one has the default condition (HasDefaultCondition, its
  // meaning ForEachDefaultConditionGoal), which is no expression: plans
  // have a goal's worth of them, so none is made. Floating goals: kNone
  // or a written condition (which lint reports, BIM405).
  ExprIndex condition = kNone;
  CompactVector<ExprIndex> dependencies;  // each a goal-logic root; ANDed
  CompactVector<ExprIndex> constraints;   // each a world-logic root; ANDed
  HeapOptional<Operation> operation;  // on the heap: most goals' one allocation
  CompactVector<Code> suppressed;     // the suppress attribute
  SourceLoc suppress_loc;
};

struct TargetTemplate {
  uint32_t max_per_vehicle = 16;
  int priority = 10;
  GoalIndex root = kNone;   // first template goal in Plan::goals
  uint32_t goal_count = 0;  // T: goals in the template
  SourceLoc loc;
};

// ------------------------------------------------------------------ plan

// Goal name -> the first goal (in index order) of that name, without a
// copy of any name: an open-addressing table of goal indices, looked up
// against the goals themselves. A plan of a million goals builds it with
// no allocation per name (IndexPlan was a tenth of reading such a plan).
class GoalNameIndex {
 public:
  void Build(const std::vector<Goal>& goals);
  [[nodiscard]] GoalIndex Find(const std::vector<Goal>& goals,
                               std::string_view name) const;

 private:
  struct Slot {
    uint32_t hash = 0;
    GoalIndex goal = kNone;  // kNone: empty
  };
  std::vector<Slot> slots_;  // a power of two, at most half full
};

struct Plan {
  std::string file;  // the path diagnostics name
  std::string name;
  uint32_t format = 1;
  uint32_t id_bits = 16;
  SourceLoc loc;
  std::optional<GeoOrigin> geo_origin;

  std::vector<Definition> definitions;
  bool has_world = false;
  std::vector<WorldVariable> variables;
  bool has_fleet = false;  // a <fleet> element was present
  std::vector<Vehicle> fleet;
  std::optional<TargetTemplate> targets;

  std::vector<Goal> goals;
  uint32_t static_goal_count = 0;
  std::vector<Expr> exprs;

  // One past the highest static id (S of docs/design.md, "Goal ids").
  uint32_t static_id_end = 0;

  // Lookups built by the front end / binary reader (see IndexPlan).
  GoalNameIndex goal_by_name;                          // use FindGoal
  std::unordered_map<uint32_t, GoalIndex> goal_by_id;  // static goals
};

// Rebuilds goal_by_name and goal_by_id from goals.
void IndexPlan(Plan& plan);

// Name lookup; kNone when absent.
GoalIndex FindGoal(const Plan& plan, std::string_view name);
uint32_t FindDefinition(const Plan& plan, std::string_view name);
uint32_t FindVariable(const Plan& plan, std::string_view name);

inline bool IsLeaf(const Goal& goal) { return goal.children.empty(); }

// docs/design.md, "Conditions": a non-floating goal without a written
// condition completes by the default one.
inline bool HasDefaultCondition(const Goal& goal) {
  return goal.condition == kNone && !goal.floating;
}

// The one definition of what the default condition means: the goals it
// waits for, all of them (an `and`), in order. A leaf waits for itself,
// that is its own operation (`completed this`: fn(g)); a goal with
// sub-goals for each non-floating sub-goal (`completed` each: fn(child)),
// so one whose sub-goals all float holds as soon as it is ready. Every
// reader that gives the default its meaning goes through here.
// REQUIRES: HasDefaultCondition(plan.goals[g]).
template <typename Fn>
void ForEachDefaultConditionGoal(const Plan& plan, GoalIndex g, Fn&& fn) {
  const Goal& goal = plan.goals[g];
  if (IsLeaf(goal)) {
    fn(g);
    return;
  }
  for (GoalIndex child : goal.children) {
    if (!plan.goals[child].floating) fn(child);
  }
}

// True when `ancestor` is a strict ancestor of `goal`. O(depth).
bool IsAncestor(const Plan& plan, GoalIndex ancestor, GoalIndex goal);

// The id allocation of docs/design.md, "Goal ids", shared by the front end and
// the binary reader: each static goal without an explicit id takes the lowest
// id not in `explicit_ids` (which holds the plan's explicit ids), in pre-order;
// each template goal takes its offset in the template. Sets
// plan.static_id_end and returns S, one past the highest static id, as a
// 64-bit value (it may be 2^32). Explicit ids at or above `counted_below`
// are left out of S: the front end has already reported them (BIM102) and
// passes 2^id-bits; the reader, which must refuse them, passes UINT64_MAX.
uint64_t AllocateGoalIds(Plan& plan,
                         const std::unordered_set<uint32_t>& explicit_ids,
                         uint64_t counted_below);

// Number of ids the target blocks need: fleet size * M * T (0 without
// targets or fleet). 64-bit: it can exceed any id-bits.
uint64_t TargetIdCount(const Plan& plan);
// First id of vehicle i's k-th target block: S + (i*M + k)*T.
uint64_t TargetBlockStart(const Plan& plan, uint32_t vehicle_index, uint32_t k);

// The instantiated name of a target goal: "Target [x,y,z]", numbers in
// shortest round-trip form.
std::string TargetGoalName(std::string_view template_name, const Vec3& at);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_PLAN_H_
