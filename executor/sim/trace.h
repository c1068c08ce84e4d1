// SPDX-License-Identifier: Apache-2.0
// What a simulated run did, as it happens, for whoever draws it (map/'s
// replays, docs/executor.md, "Replays"): the mines placed, where every
// vehicle is after each step, the mines found, leaks, and every event of
// the timeline with the blackboard event behind it. A sink the simulator
// calls (SimConfig::trace); it changes nothing in the run, which is the
// same with or without it, byte for byte.
#ifndef BIIMAPS_EXECUTOR_SIM_TRACE_H_
#define BIIMAPS_EXECUTOR_SIM_TRACE_H_

#include <cstddef>
#include <cstdint>
#include <span>

#include "compiler/plan.h"
#include "executor/blackboard.h"
#include "executor/sim/controller.h"

namespace biimaps::executor::sim {

class SimTrace {
 public:
  virtual ~SimTrace() = default;
  // Once, before the first step: the mines over the operating area.
  virtual void MinesPlaced(std::span<const Vec3> mines) = 0;
  // The run's vehicles' positions (by fleet index) at time t: once at 0,
  // then at the end of every step.
  virtual void Positions(double t, std::span<const Vec3> positions) = 0;
  // Vehicle v's sonar found mine `mine` (an index into MinesPlaced), the
  // first time any vehicle did.
  virtual void MineFound(double t, uint32_t vehicle, size_t mine) = 0;
  // Vehicle v's leak detector went off.
  virtual void Leak(double t, uint32_t vehicle) = 0;
  // A timeline event, in time order; `board` is the board of the vehicle
  // it happened on (line.event's nodes index its goal graph). Valid for
  // the call only.
  virtual void Happened(const LogLine& line, const Blackboard& board) = 0;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_TRACE_H_
