// SPDX-License-Identifier: Apache-2.0
// The decision loop of one vehicle around its blackboard: predictions,
// floating-goal preemption, giving up goals that are no longer its to do
// (or that are a lower alternative of an or/atleast whose higher one it can
// now work on: Blackboard::PreferredAlternative), and selection when idle. A
// vehicle integration calls, every tick:
//   agent.Receive(report, now)     for each status frame decoded
//   agent.OperationDone(now)       when the current operation finished
//   goal = agent.Decide(now, pos)  what to execute now (nullopt: idle)
// and broadcasts agent.board().OwnStatus() through its frame encoder.
#ifndef BIIMAPS_EXECUTOR_AGENT_H_
#define BIIMAPS_EXECUTOR_AGENT_H_

#include <optional>
#include <utility>

#include "executor/blackboard.h"

namespace biimaps::executor {

class Agent {
 public:
  Agent(const Plan& plan, BlackboardOptions options) : board_(plan, options) {}
  // Starts from a copy of a fresh goal state (Blackboard's REQUIRES).
  Agent(GoalState initial, BlackboardOptions options)
      : board_(std::move(initial), options) {}

  [[nodiscard]] Blackboard& board() { return board_; }
  [[nodiscard]] const Blackboard& board() const { return board_; }
  [[nodiscard]] uint32_t self() const { return board_.options().self; }

  void Receive(const StatusReport& report, double now, bool whole = false) {
    board_.Merge(report, now, whole);
  }
  // True when the current goal is complete now; false while it holds
  // (a floating goal, a condition still waiting).
  bool OperationDone(double now) { return board_.Finish(now); }
  // What to execute at `now` from `position`; see the file comment.
  std::optional<NodeIndex> Decide(double now, const Vec3& position);
  // The mission is complete as far as this vehicle knows and it has
  // nothing left to do.
  [[nodiscard]] bool Finished() const {
    return board_.MissionComplete() && !board_.CurrentOf(self());
  }

 private:
  Blackboard board_;
  uint64_t idle_revision_ = UINT64_MAX;  // a selection found nothing here
};

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_AGENT_H_
