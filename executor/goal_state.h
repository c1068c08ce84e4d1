// SPDX-License-Identifier: Apache-2.0
// Incremental truth maintenance for one vehicle's view of a plan: goal
// completion, readiness (dependencies, constraints) and which leaves are
// available, kept up to date as inputs arrive. Nothing is recomputed over
// the whole tree: each input flips a few expression leaves and the change
// travels up through counters (an and/or/atleast node counts its true
// children), using an explicit queue, so deep plans cannot overflow the
// stack. When a goal completes or stops being ready, only the available
// leaves under it are touched (found by node range); only the rarer
// opposite changes (a rollback, a constraint becoming true again) walk
// the goal's subtree.
//
// Two layers are evaluated side by side: kBelieved counts predicted
// completions as complete, kConfirmed only reported ones. A goal is
// predicted when it is complete in the first and not in the second.
//
// Dirty sets (docs/executor.md, "Incremental evaluation"): an input
// re-evaluates only the expression leaves that read it and whose value it
// can change. A world variable's comparisons are indexed by their constant,
// so a change from a to b re-evaluates only those whose constant lies in
// [min(a, b), max(a, b)]; a message re-evaluates only the conditions on its
// type. The others would evaluate to the value they hold, so skipping them
// changes nothing, not even the order of what does change.
// EvaluationMode::kFull re-evaluates every reader of a changed input (the
// reference the dirty-set path is tested against).
#ifndef BIIMAPS_EXECUTOR_GOAL_STATE_H_
#define BIIMAPS_EXECUTOR_GOAL_STATE_H_

#include <array>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "executor/goal_graph.h"

namespace biimaps::executor {

enum Layer : uint8_t { kBelieved = 0, kConfirmed = 1 };

// Whether a goal was asserted complete from outside its condition: by a
// status report or an own completion (confirmed) or a prediction.
enum class Assertion : uint8_t { kNone, kPredicted, kConfirmed };

// Which readers of a changed world variable or a new message are
// re-evaluated: kDirty only those the change can flip, kFull all of them.
// Both give the same states, flips and versions, in the same order.
enum class EvaluationMode : uint8_t { kDirty, kFull };

// Available leaves, best first: highest effective priority (Node::rank,
// the high 32 bits of the key), then lowest id. Selection scans this and
// breaks ties of rank by cost.
using CandidateKey = std::pair<uint64_t, NodeIndex>;
using CandidateSet = std::set<CandidateKey>;

class GoalState {
 public:
  // REQUIRES: as GoalGraph. World variables start at their `initial`
  // value, else 0 clamped into [min, max].
  explicit GoalState(const Plan& plan,
                     EvaluationMode mode = EvaluationMode::kDirty);
  // Copies are independent states that go on exactly as the original
  // would from here. A copy of a fresh state is the same as a fresh one,
  // and much cheaper to make than building the graph and evaluating every
  // slot again: the simulator builds one per run and copies it into every
  // board and the truth (docs/executor.md, "The simulator's start-up").
  // Copies share the graph and the watcher tables, which only Instantiate
  // changes, until one of them instantiates a target: that one then takes
  // a copy of its own first (copy on write). So graph() of a state may
  // refer to a different object after its Instantiate; a reference taken
  // before must not be used after.
  GoalState(const GoalState&) = default;
  GoalState& operator=(const GoalState&) = default;
  GoalState(GoalState&&) noexcept = default;
  GoalState& operator=(GoalState&&) noexcept = default;
  ~GoalState() = default;

  [[nodiscard]] const GoalGraph& graph() const { return shape_->graph; }

  // ---- inputs; each one propagates before it returns
  void SetWorld(uint32_t variable, double value);
  [[nodiscard]] double World(uint32_t variable) const {
    return world_[variable];
  }
  // A message of `type` from module `source` (conditions' <message>).
  void PostMessage(std::string_view type, std::string_view source);
  // The local vehicle finished n's own operation (`completed ref="this"`).
  void SetOpDone(NodeIndex n);
  // Undoes SetOpDone: the local vehicle's completion of n was rolled back
  // (executor/blackboard.h) and it must do the operation again.
  void ClearOpDone(NodeIndex n);
  [[nodiscard]] bool OpDone(NodeIndex n) const { return op_done_[n]; }
  void SetAssertion(NodeIndex n, Assertion a);
  [[nodiscard]] Assertion assertion(NodeIndex n) const { return asserted_[n]; }
  // Instantiates the target template for (vehicle, k) under the root.
  // REQUIRES: graph().ValidBlock(vehicle, k), not yet instantiated.
  uint32_t Instantiate(uint32_t vehicle, uint32_t k, const Vec3& position);
  // Marks an instance as a duplicate of another (the same target reported
  // twice): its goals are never available and the root no longer needs
  // them. Irreversible.
  void SetDuplicate(uint32_t instance);
  [[nodiscard]] bool IsDuplicate(uint32_t instance) const {
    return duplicate_[instance];
  }

  // ---- state
  [[nodiscard]] bool Complete(NodeIndex n, Layer layer = kBelieved) const {
    return complete_[layer][n];
  }
  [[nodiscard]] bool Predicted(NodeIndex n) const {
    return complete_[kBelieved][n] && !complete_[kConfirmed][n];
  }
  // Dependencies and constraints hold for n and every ancestor. O(depth).
  [[nodiscard]] bool Enabled(NodeIndex n) const;
  // No ancestor is complete (an `or` satisfied by a sibling, ...). O(depth).
  [[nodiscard]] bool Needed(NodeIndex n) const;
  // A leaf that is enabled, needed and not complete.
  [[nodiscard]] bool Available(NodeIndex n) const;
  // The dependencies (not the constraints) of n and every ancestor hold
  // in the believed layer. O(depth + dependencies).
  [[nodiscard]] bool DependenciesHold(NodeIndex n) const;
  // Every available leaf (ordinary and floating), by node: a subtree's are
  // the range [n, graph().SubtreeEnd(n)).
  [[nodiscard]] const std::set<NodeIndex>& available() const {
    return available_;
  }
  [[nodiscard]] const CandidateSet& candidates() const { return candidates_; }
  [[nodiscard]] const CandidateSet& floating_candidates() const {
    return floating_;
  }
  // Believed-layer completion changes since the last call, in order.
  std::vector<std::pair<NodeIndex, bool>> TakeFlips();
  // Increases whenever completion, availability or the world changes.
  [[nodiscard]] uint64_t version() const { return version_; }
  [[nodiscard]] EvaluationMode mode() const { return mode_; }

 private:
  // What only Instantiate changes: the graph and which slots read what.
  // Shared by copies of a state until one of them changes it (Shape()).
  struct Shape {
    explicit Shape(const Plan& plan) : graph(plan) {}
    GoalGraph graph;
    std::vector<std::vector<SlotIndex>> completion_watchers;  // by node
    std::vector<std::vector<SlotIndex>> this_watchers;        // by node
    std::vector<std::vector<SlotIndex>> var_watchers;         // by variable
    std::vector<SlotIndex> message_slots;
    // message_slots by message type, each in message_slots order.
    std::map<std::string, std::vector<SlotIndex>, std::less<>> message_by_type;
  };
  // A world variable's comparisons by constant: (constant, position in
  // Shape::var_watchers), sorted; rebuilt when watchers were added. Comparisons
  // with a NaN constant never change value and are left out.
  struct ThresholdIndex {
    std::vector<std::pair<double, uint32_t>> entries;
    size_t indexed = 0;  // watchers covered by entries
  };
  struct Slot {
    uint32_t count[2] = {0, 0};
    bool value[2] = {false, false};
  };
  struct Work {
    bool goal;  // false: re-evaluate slot `index`; true: goal `index`
    uint8_t layer;
    uint32_t index;
  };

  // This state's own shape, copied first when another state shares it.
  Shape& MutableShape();
  void InitContext(uint32_t context, const std::vector<ExprIndex>& exprs);
  void InitNodes(NodeIndex first, NodeIndex end);
  void Watch(SlotIndex s);
  void Run();
  void UpdateSlot(SlotIndex s, uint8_t layer);
  [[nodiscard]] bool Evaluate(SlotIndex s, uint8_t layer) const;
  [[nodiscard]] bool Received(const std::string& type,
                              const std::string& source) const;
  void RootChanged(SlotIndex s, uint8_t layer, bool value);
  void UpdateCompletion(NodeIndex n, uint8_t layer);
  [[nodiscard]] bool ComputeComplete(NodeIndex n, uint8_t layer) const;
  // Leaves in [first, end) may have lost availability / may have gained it.
  void Withdraw(NodeIndex first, NodeIndex end);
  void Reconsider(NodeIndex first, NodeIndex end);
  void Refresh(NodeIndex n);
  void PushAll(const std::vector<SlotIndex>& slots, uint8_t layer);
  // The watchers of `variable` a change from `from` to `to` can flip, in
  // Shape::var_watchers order.
  std::vector<SlotIndex> VarDirty(uint32_t variable, double from, double to);

  std::shared_ptr<Shape> shape_;  // never null; written only via MutableShape
  std::vector<double> world_;
  std::set<std::pair<std::string, std::string>> messages_;
  std::vector<Slot> slots_;
  std::vector<ThresholdIndex> var_index_;  // by variable
  EvaluationMode mode_;
  std::vector<bool> op_done_;
  std::vector<Assertion> asserted_;
  // std::array rather than C arrays: clang names the index of an implicit
  // copy of a C array __i0, which bugprone-reserved-identifier reports.
  std::array<std::vector<bool>, 2> cond_;
  std::array<std::vector<bool>, 2> complete_;
  std::vector<uint32_t> unmet_;    // false dependency/constraint roots
  std::vector<uint8_t> in_set_;    // 0 none, 1 candidates_, 2 floating_
  std::set<NodeIndex> available_;  // the leaves in either set, by node
  uint32_t incomplete_targets_[2] = {0, 0};  // not counting duplicates
  std::vector<bool> duplicate_;              // by instance
  CandidateSet candidates_;
  CandidateSet floating_;
  std::deque<Work> queue_;
  std::vector<std::pair<NodeIndex, bool>> flips_;
  uint64_t version_ = 0;
};

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_GOAL_STATE_H_
