// SPDX-License-Identifier: Apache-2.0
// The deep check (BIM305): explores the abstract executions of a plan for
// its declared fleet and finds lock deadlocks, reachable states where the
// mission is incomplete and no vehicle can make progress.
//
// The model is the reference executor itself: one Blackboard per vehicle
// (prediction off), every change a vehicle makes broadcast to all the
// others at once (perfect communication, so every board holds the same
// facts: one shared blackboard in effect). What a vehicle may do next is
// asked of its own board (Blackboard::Selectable, the test SelectGoal
// applies: availability, needed, enabled, capabilities, execution locks
// held by others, completion-lock commitments), so the deep check has no
// second copy of the semantics. A move is one of
//   - an idle vehicle starts any goal its board lets it select among the
//     highest effective priority (Node::rank, compiler/effective_priority.h)
//     it can select from (the travel-time tie-break
//     needs positions and times the abstraction does not track, so every
//     goal of that level is tried),
//   - a vehicle's current operation finishes (in any order across
//     vehicles),
//   - a vehicle whose current goal carries a sidescan payload (its own or an
//     ancestor's) and that has the sidescan capability discovers a target
//     (at most targets_per_vehicle per vehicle).
// After each move, a vehicle whose current goal is no longer its to do
// (Blackboard::ShouldKeep) abandons it, as executor::Agent does.
//
// Abstraction of the world (docs/executor.md, "Deep check"): constraints
// are taken to hold (BIM305 is about locks; a goal whose constraints can
// never hold is BIM209's business), every message a condition waits for has
// arrived, and floating goals are left out (they preempt, are exempt from
// completion locks and give control back, so they cannot cause a lock
// deadlock unless the world stays abnormal forever).
//
// A state is the completed goals, each vehicle's current goal (and whether
// its operation is done), its completion-lock commitments and the targets it
// has reported. States are keyed by a canonical encoding that identifies
// symmetric states: vehicles with the same capabilities and speed are
// interchangeable, so their parts are sorted; and sibling leaves that
// nothing tells apart (same parent with its default condition, same
// effective priority and capabilities, no dependencies, named by no expression,
// a default condition, the same sidescan payload) are interchangeable, so a
// state records only how many of them are complete and which vehicles
// execute one (the twelve legs of an unlocked survey are one class).
// Breadth-first, so the first deadlock found has a shortest trace;
// iterative; bounded by a budget of distinct states.
#ifndef BIIMAPS_EXECUTOR_EXPLORER_H_
#define BIIMAPS_EXECUTOR_EXPLORER_H_

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "executor/blackboard.h"

namespace biimaps::executor {

// Distinct states explored before the deep check gives up. Every plan in
// plans/ needs far fewer; at this budget an exhausted search takes about a
// second on a small plan (docs/executor.md has the measurements).
inline constexpr uint64_t kDefaultDeepBudget = 20000;

// Work the deep check may spend, in goal-copies: building or copying a
// state costs vehicles x (goals tracked + vehicles), each board holding
// its goals and a view of every vehicle, and a large plan stops early
// rather than run for hours (about 1-2 s of copying on this machine).
// The largest plan in plans/ (mcm-4auv) needs about two thirds of it.
inline constexpr uint64_t kDeepWorkBudget = 30'000'000;

// Plans whose FleetSize exceeds this are not explored at all: each state
// would copy that much, so the budget would buy almost nothing (and 2,000
// vehicles would need gigabytes per state).
inline constexpr uint64_t kDeepSizeLimit = 20'000;

struct ExploreOptions {
  uint64_t state_budget = kDefaultDeepBudget;  // distinct states, >= 1
  uint32_t max_deadlocks = 3;        // distinct stuck situations reported
  bool symmetry = true;              // identify interchangeable vehicles
  bool goal_symmetry = true;         // identify interchangeable sibling leaves
  uint32_t targets_per_vehicle = 1;  // discoveries per vehicle (<= M)
  uint64_t work_budget = kDeepWorkBudget;  // goal-copies, see above
  uint64_t size_limit = kDeepSizeLimit;    // FleetSize, see above
  // When set, read before each state: once true, the search ends there
  // (a caller that no longer wants the answer, the language server after
  // a newer edit). Must outlive the call.
  const std::atomic<bool>* stop = nullptr;
};

// One move of the abstract fleet.
struct Move {
  enum class Kind : uint8_t { kStart, kFinish, kDiscover };
  Kind kind = Kind::kStart;
  uint32_t vehicle = 0;
  NodeIndex node = kNone;  // kStart: the goal; others: unused
  friend bool operator==(const Move&, const Move&) = default;
};

// A line of a trace or of the explanation, at a goal's element.
struct TraceNote {
  GoalIndex goal = 0;  // IR goal (the template goal for target instances)
  std::string text;
};

struct Deadlock {
  std::vector<Move> moves;        // from the initial state
  std::vector<TraceNote> trace;   // what happened, vehicle by vehicle
  std::vector<TraceNote> stuck;   // why nothing can move any more
  GoalIndex blame = 0;            // the element most responsible
  std::string committed_vehicle;  // who is stuck in `blame`; "" for root
};

struct ExploreResult {
  bool complete = false;      // every reachable state was explored
  bool work_limited = false;  // stopped by the work budget, not the states
  bool too_large = false;     // not explored: FleetSize > size_limit
  bool stopped = false;       // ended by options.stop; not complete
  uint64_t states = 0;        // distinct states reached
  uint64_t transitions = 0;   // moves tried
  uint32_t depth = 0;         // longest shortest-path in moves
  std::vector<Deadlock> deadlocks;  // shortest first, distinct blame
};

// The fleet of the abstraction: one board per vehicle, kept in step.
// Copyable (a state of the search). REQUIRES: plan has a fleet; the plan
// must outlive the fleet.
class AbstractFleet {
 public:
  AbstractFleet(const Plan& plan, uint32_t targets_per_vehicle);

  [[nodiscard]] uint32_t vehicles() const {
    return static_cast<uint32_t>(boards_.size());
  }
  [[nodiscard]] const Blackboard& board(uint32_t v) const { return boards_[v]; }
  [[nodiscard]] bool MissionComplete() const;
  // Every move the rules permit now, in a fixed order.
  [[nodiscard]] std::vector<Move> Moves() const;
  // Applies a move from Moves() and what follows from it; appends what
  // happened to `log` when given.
  void Apply(const Move& move, std::vector<TraceNote>* log = nullptr);
  // The canonical encoding of the state. class_of[v]: vehicles with the
  // same class are interchangeable (all distinct: no symmetry reduction);
  // leaf_class[n] for static node n: its class of interchangeable leaves,
  // or kNone (an empty vector: none).
  [[nodiscard]] std::string Key(const std::vector<uint32_t>& class_of,
                                const std::vector<uint32_t>& leaf_class) const;
  // Why no vehicle can move (for a state without moves), and the goal to
  // blame: the innermost completion-locked goal a stuck vehicle is
  // committed to, else the root.
  void Explain(Deadlock& out) const;

 private:
  void Broadcast(uint32_t from);
  // Apply's parts: the move itself, then the goals vehicles give up.
  void Perform(const Move& move, std::vector<TraceNote>* log);
  void GiveUpStaleGoals(std::vector<TraceNote>* log);
  // Explain's parts: one vehicle, and the leaves [first, end) it cannot
  // select (at most four listed; returns how many there were).
  void ExplainVehicle(uint32_t v, Deadlock& out) const;
  size_t ListStuckLeaves(uint32_t v, NodeIndex first, NodeIndex end,
                         Deadlock& out) const;
  [[nodiscard]] bool CanDiscover(uint32_t v) const;
  [[nodiscard]] std::string Name(uint32_t v) const;
  [[nodiscard]] std::string GoalText(const Blackboard& b, NodeIndex n) const;
  [[nodiscard]] std::string WhyNot(uint32_t v, NodeIndex n) const;
  void Note(std::vector<TraceNote>* log, NodeIndex n, std::string text) const;
  void Ref(const Blackboard& b, NodeIndex n, const std::vector<uint32_t>& perm,
           const std::vector<uint32_t>& leaf_class, uint32_t self,
           std::vector<uint32_t>& out) const;

  const Plan* plan_;
  uint32_t targets_per_vehicle_;
  std::vector<Blackboard> boards_;
  double now_ = 0;
  uint32_t step_ = 0;
};

// The plan as the deep check sees it: constraints dropped (see above).
[[nodiscard]] Plan DeepCheckPlan(const Plan& plan);

// Vehicle classes for symmetry: same capabilities and speed.
[[nodiscard]] std::vector<uint32_t> VehicleClasses(const Plan& plan,
                                                   bool symmetry);
// Classes of interchangeable static leaves (see above), by goal: the
// lowest goal index of the class, or kNone for a goal in no class.
[[nodiscard]] std::vector<uint32_t> LeafClasses(const Plan& plan);

// What one state of the search costs to copy, in words: vehicles x
// (goals + vehicles). The size limit applies to it.
[[nodiscard]] uint64_t FleetSize(const Plan& plan);

// Explores `plan` (the plan as written; DeepCheckPlan is applied inside).
// An empty fleet gives a complete result with no states.
[[nodiscard]] ExploreResult Explore(const Plan& plan,
                                    const ExploreOptions& options = {});

// BIM305 for one deadlock: at the blamed goal, the trace and the reason in
// notes (long traces keep their first and last steps).
[[nodiscard]] Diagnostic DeadlockDiagnostic(const Plan& plan,
                                            const Deadlock& deadlock);

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_EXPLORER_H_
