// SPDX-License-Identifier: Apache-2.0
// The executor's invariants, checked after every step of a simulated run
// (`sim`/`sweep --check-invariants`, docs/executor.md, "Invariants"):
//
//   1. no vehicle runs a goal whose dependencies or constraints, as its
//      own blackboard believes them, do not hold (for the goal and every
//      ancestor), or that its board believes complete;
//   2. no vehicle runs a goal inside an execution-locked goal while its
//      board has a confirmed report of a lower-indexed vehicle executing
//      inside the same lock, and none committed to completion-locked goals
//      runs an ordinary goal outside the innermost of them;
//   3. no goal id is allocated twice on any board;
//   4. memory is bounded whatever frames arrive: no board holds more than
//      vehicles x max-per-vehicle target instances;
//   5. beliefs converge once every frame gets through: from the time comms
//      return to 100 % (SimConfig::comm_restore_s), each completion and
//      target a vehicle has reported for longer than ConvergenceBound() is
//      confirmed on every other vehicle's board.
//
// The first violation is returned as one line naming the step, the time,
// the vehicle and the goal.
#ifndef BIIMAPS_EXECUTOR_SIM_INVARIANTS_H_
#define BIIMAPS_EXECUTOR_SIM_INVARIANTS_H_

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <unordered_set>
#include <vector>

#include "compiler/plan.h"
#include "compiler/status_frame.h"
#include "executor/blackboard.h"

namespace biimaps::executor::sim {

class InvariantChecker {
 public:
  // `boards[v]` is vehicle v's board, for the whole run. restore_s < 0:
  // comms never return to 100 %, so convergence is not checked.
  // REQUIRES: every board is of `plan` with boards.size() vehicles.
  InvariantChecker(const Plan& plan, const FrameLayout& layout,
                   double broadcast_period_s, double step_s, double restore_s);

  // The time within which an item of a report of `items` items reaches
  // every board once every frame is delivered: a frame per period, every
  // item carried in every ceil(items / w) consecutive frames
  // (docs/binary-format.md, "Rotation"), plus a period for the slot offset
  // and two steps (a receiver acts at its next step).
  [[nodiscard]] double ConvergenceBound(size_t items) const;

  // Checks every invariant on the boards as they are after step `step`
  // (time t). nullopt when all hold; else the first violation.
  std::optional<std::string> Check(std::span<const Blackboard* const> boards,
                                   uint64_t step, double t);

 private:
  [[nodiscard]] std::optional<std::string> CheckRunning(
      const Blackboard& board) const;
  [[nodiscard]] std::optional<std::string> CheckLocks(
      const Blackboard& board, std::span<const Blackboard* const> boards) const;
  std::optional<std::string> CheckIds(const Blackboard& board);
  std::optional<std::string> CheckConvergence(
      std::span<const Blackboard* const> boards, double t);
  [[nodiscard]] std::string Goal(const Blackboard& board, NodeIndex n) const;

  const Plan& plan_;
  uint32_t per_frame_ = 1;  // w
  double period_s_ = 0;
  double step_s_ = 0;
  double restore_s_ = -1;
  uint64_t max_instances_ = 0;
  // Per board: how many nodes have had their ids checked, and the ids.
  std::vector<size_t> checked_nodes_;
  std::vector<std::unordered_set<uint32_t>> seen_ids_;
  std::vector<size_t> largest_report_;  // per sender, since the restore
  // (sender, kind 0 completion / 1 target, id or k) -> since when it has
  // been in the sender's report without a break.
  std::map<std::tuple<uint32_t, int, uint32_t>, double> reported_since_;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_INVARIANTS_H_
