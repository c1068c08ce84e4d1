// SPDX-License-Identifier: Apache-2.0
// What drives one simulated vehicle: the BIIMAPS agent (executor/agent.h)
// or the stoplight baseline (stoplight.h). Both keep their knowledge on a
// Blackboard, so ids, target instances and status frames are the same.
#ifndef BIIMAPS_EXECUTOR_SIM_CONTROLLER_H_
#define BIIMAPS_EXECUTOR_SIM_CONTROLLER_H_

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/status_frame.h"
#include "executor/blackboard.h"

namespace biimaps::executor::sim {

// A vehicle does not report a contact closer than this (horizontally) to
// a target it already knows: the same mine seen twice.
inline constexpr double kSameContactMetres = 10.0;

struct LogLine {
  double time = 0;
  uint32_t vehicle = 0;
  std::string text;
  // The blackboard event the text words, if it words one (for
  // executor/sim/trace.h's sinks).
  std::optional<Event> event;
};

class Controller {
 public:
  virtual ~Controller() = default;
  // Called at the start of each step; `transmits`: the vehicle's broadcast
  // slot ends this step, so what it decides now goes out at once.
  virtual void BeginStep(double now, bool transmits) {
    (void)now;
    (void)transmits;
  }
  [[nodiscard]] virtual const Blackboard& board() const = 0;
  [[nodiscard]] virtual Blackboard& mutable_board() = 0;
  virtual void SetWorld(uint32_t variable, double value, double now) = 0;
  void PostMessage(const std::string& type, const std::string& source,
                   double now) {
    mutable_board().PostMessage(type, source, now);
  }
  // `whole`: the frame carried everything the sender had to report.
  virtual void Receive(const StatusReport& report, bool whole, double now) = 0;
  // The operation of the current goal finished; true when it completed.
  virtual bool OperationDone(double now) = 0;
  // The goal to execute now (nullopt: wait where it is).
  virtual std::optional<NodeIndex> Decide(double now, const Vec3& at) = 0;
  // The sonar found a contact at `position` (already quantised).
  virtual void Discover(const Vec3& position, double now) = 0;
  [[nodiscard]] virtual StatusReport Status() const = 0;
  // Nothing left to do as far as this vehicle knows.
  [[nodiscard]] virtual bool Finished() const = 0;
  // Moves what happened since the last call to `out` (worded), or drops it
  // when out is null.
  virtual void TakeLog(std::vector<LogLine>* out) = 0;
};

// The BIIMAPS executor with prediction at `prediction_factor`, knowing
// that vehicles broadcast every `broadcast_period_s`, selecting by `policy`.
// Its board starts from a copy of `initial`, a goal state of the plan that
// has had no input yet (Blackboard's REQUIRES), evaluating in its mode.
std::unique_ptr<Controller> MakeBiimapsController(
    const GoalState& initial, uint32_t self, uint32_t vehicles,
    double prediction_factor, double broadcast_period_s,
    SelectionPolicy policy = SelectionPolicy::kGreedy);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_CONTROLLER_H_
