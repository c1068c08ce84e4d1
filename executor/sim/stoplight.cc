// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/stoplight.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "executor/cost_model.h"

namespace biimaps::executor::sim {
namespace {

class StoplightController : public Controller {
 public:
  StoplightController(const GoalState& initial, uint32_t self,
                      uint32_t vehicles, const StoplightScript& script)
      : board_(initial,
               BlackboardOptions{.self = self,
                                 .vehicles = vehicles,
                                 .predict = false,
                                 .same_target_radius_m = kSameContactMetres,
                                 .evaluation = initial.mode()}),
        script_(script),
        steps_(script.vehicles[self].steps),
        role_(script.vehicles[self].role),
        self_(self),
        heard_at_(vehicles, -1) {}

  const Blackboard& board() const override { return board_; }
  Blackboard& mutable_board() override { return board_; }
  void SetWorld(uint32_t variable, double value, double now) override {
    board_.SetWorld(variable, value, now);
  }
  void Receive(const StatusReport& report, bool /*whole*/,
               double now) override {
    if (report.sender_index < heard_at_.size()) {
      heard_at_[report.sender_index] = now;
    }
    board_.Merge(report, now);
  }
  bool OperationDone(double now) override { return board_.Finish(now); }
  void BeginStep(double /*now*/, bool transmits) override {
    transmits_ = transmits;
  }
  std::optional<NodeIndex> Decide(double now, const Vec3& at) override;
  void Discover(const Vec3& position, double now) override {
    if (board_.KnowsTargetNear(position, kSameContactMetres)) return;
    board_.AddOwnTarget(position, now);
  }
  StatusReport Status() const override { return board_.OwnStatus(); }
  bool Finished() const override;
  void TakeLog(std::vector<LogLine>* out) override;

 private:
  std::optional<NodeIndex> Handler(double now, const Vec3& at);
  bool Started(double now);
  bool PassLight(double now);
  std::optional<NodeIndex> NextStep(double now);
  std::optional<NodeIndex> NearestTarget(const Vec3& at) const;
  std::string NextGoalName() const;
  bool Done(NodeIndex n) const {
    return board_.state().Complete(n) || !board_.state().Needed(n);
  }
  bool SameGoal(NodeIndex a, NodeIndex b) const;
  bool TakenByOther(NodeIndex n) const {
    for (uint32_t u = 0; u < heard_at_.size(); ++u) {
      if (u == self_) continue;
      const std::optional<NodeIndex> c = board_.CurrentOf(u);
      if (c && SameGoal(*c, n)) return true;
    }
    return false;
  }
  bool GoalsDone(uint32_t v) const {
    const std::vector<NodeIndex> goals = script_.Goals(v);
    return std::all_of(goals.begin(), goals.end(),
                       [&](NodeIndex n) { return Done(n); });
  }
  // Own script: every step from the cursor is a goal known done.
  bool ScriptDone() const {
    return std::all_of(
        steps_.begin() + static_cast<ptrdiff_t>(cursor_), steps_.end(),
        [&](const StoplightStep& s) { return !s.stoplight && Done(s.goal); });
  }
  // The board's events so far come first, so the log keeps the order in
  // which things happened.
  void Say(double now, std::string text) {
    DrainEvents();
    lines_.push_back(LogLine{now, self_, std::move(text), std::nullopt});
  }
  void DrainEvents() {
    for (const Event& e : board_.TakeEvents()) {
      lines_.push_back(LogLine{e.time, self_, board_.Describe(e), e});
    }
  }

  Blackboard board_;
  const StoplightScript& script_;
  const std::vector<StoplightStep>& steps_;
  ScriptRole role_;
  uint32_t self_;
  std::vector<double> heard_at_;  // by vehicle: the last report, -1: none
  size_t cursor_ = 0;             // the next step
  bool started_ = false;
  bool transmits_ = false;
  bool said_waiting_ = false;
  double light_reached_ = -1;  // at the stoplight step cursor_ since; -1: not
  NodeIndex waiting_on_ = kNone;
  std::vector<LogLine> lines_;
};

// Event handlers preempt the script, as in script systems.
std::optional<NodeIndex> StoplightController::Handler(double now,
                                                      const Vec3& at) {
  const std::optional<NodeIndex> current = board_.CurrentOf(self_);
  if (current && board_.graph().node(*current).in_floating) {
    if (board_.state().Available(*current)) return current;
    board_.Stop(now);
    return std::nullopt;
  }
  if (board_.state().floating_candidates().empty()) return std::nullopt;
  const std::optional<NodeIndex> pick = board_.SelectGoal(self_, at);
  if (!pick || !board_.graph().node(*pick).in_floating) return std::nullopt;
  if (current) board_.Stop(now);
  board_.Start(*pick, now, at);
  return pick;
}

bool StoplightController::Started(double now) {
  if (started_) return true;
  bool all = true;
  for (uint32_t u = 0; u < heard_at_.size(); ++u) {
    if (u != self_ && heard_at_[u] < 0) all = false;
  }
  if (all) {
    started_ = true;
    Say(now, "passed stoplight 'start'");
    return true;
  }
  if (!said_waiting_) Say(now, "waiting at stoplight 'start'");
  said_waiting_ = true;
  return false;
}

std::string StoplightController::NextGoalName() const {
  for (size_t i = cursor_; i < steps_.size(); ++i) {
    if (!steps_[i].stoplight) {
      return "before " + board_.graph().node(steps_[i].goal).name;
    }
  }
  return "at the end of the script";
}

// The stoplight at the cursor: passed once every other vehicle has been
// heard since this vehicle reached it (a report heard in the same step
// but before reaching it does not count).
bool StoplightController::PassLight(double now) {
  if (light_reached_ < 0) {
    light_reached_ = now;
    Say(now, "waiting at stoplight " + NextGoalName());
  }
  for (uint32_t u = 0; u < heard_at_.size(); ++u) {
    if (u != self_ && !(heard_at_[u] > light_reached_)) return false;
  }
  Say(now, "passed stoplight " + NextGoalName());
  light_reached_ = -1;
  return true;
}

std::optional<NodeIndex> StoplightController::NextStep(double now) {
  for (; cursor_ < steps_.size(); ++cursor_) {
    const StoplightStep& step = steps_[cursor_];
    if (step.stoplight) {
      if (!PassLight(now)) return std::nullopt;
      continue;
    }
    if (Done(step.goal)) continue;
    if (!board_.state().Enabled(step.goal)) {
      if (waiting_on_ != step.goal) {
        Say(now, fmt::format("waiting for the dependencies of {}",
                             board_.graph().node(step.goal).name));
      }
      waiting_on_ = step.goal;
      return std::nullopt;
    }
    return step.goal;
  }
  return std::nullopt;
}

// The same goal of the same mine: one node, or the same template goal of
// two instances within kSameContactMetres (duplicates not yet merged on
// this board, or whose claim names the other copy).
bool StoplightController::SameGoal(NodeIndex a, NodeIndex b) const {
  if (a == b) return true;
  const GoalGraph& graph = board_.graph();
  const Node& na = graph.node(a);
  const Node& nb = graph.node(b);
  if (na.instance == kNone || nb.instance == kNone || na.goal != nb.goal) {
    return false;
  }
  return HorizontalDistance(graph.instances()[na.instance].position,
                            graph.instances()[nb.instance].position) <=
         kSameContactMetres;
}

// Targets as they come: the nearest known one not known to be done or
// taken. There is no reconciliation: two inspectors that pick the same
// target before hearing of each other both see it through.
std::optional<NodeIndex> StoplightController::NearestTarget(
    const Vec3& at) const {
  const GoalGraph& graph = board_.graph();
  const double speed = graph.plan().fleet[self_].speed;
  std::optional<NodeIndex> best;
  double best_cost = 0;
  for (const Instance& inst : graph.instances()) {
    for (NodeIndex n = inst.first; n < graph.SubtreeEnd(inst.first); ++n) {
      if (!board_.state().Available(n) || !graph.CanDo(self_, n)) continue;
      if (TakenByOther(n)) continue;
      const double cost = TravelTime(graph.PathOfNode(n, at), at, speed);
      if (!best || cost < best_cost) {
        best = n;
        best_cost = cost;
      }
    }
  }
  return best;
}

std::optional<NodeIndex> StoplightController::Decide(double now,
                                                     const Vec3& at) {
  if (auto handler = Handler(now, at)) return handler;
  if (auto current = board_.CurrentOf(self_))
    return current;  // no second
                     // thoughts
  if (!Started(now)) return std::nullopt;
  // Scripts run on the link's cycle: a vehicle takes a new target in its
  // own transmit slot, so its claim goes out at once. An inspector with a
  // target open waits for its slot rather than start a step.
  std::optional<NodeIndex> next;
  if (role_ == ScriptRole::kInspect) {
    next = NearestTarget(at);
    if (next && !transmits_) return std::nullopt;
    if (!next) next = NextStep(now);
  } else {
    next = NextStep(now);
    if (!next && role_ == ScriptRole::kBoth && transmits_ && ScriptDone()) {
      next = NearestTarget(at);
    }
  }
  if (next) board_.Start(*next, now, at);
  return next;
}

bool StoplightController::Finished() const {
  if (board_.CurrentOf(self_) || !ScriptDone()) return false;
  if (!script_.Inspects(self_)) return true;
  for (uint32_t v = 0; v < script_.vehicles.size(); ++v) {
    if (v != self_ && !GoalsDone(v)) return false;
  }
  return !NearestTarget(Vec3{}).has_value();
}

void StoplightController::TakeLog(std::vector<LogLine>* out) {
  DrainEvents();
  std::vector<LogLine> lines;
  lines.swap(lines_);
  if (out == nullptr) return;
  for (LogLine& line : lines) out->push_back(std::move(line));
}

}  // namespace

std::unique_ptr<Controller> MakeStoplightController(
    const GoalState& initial, uint32_t self, uint32_t vehicles,
    const StoplightScript& script) {
  return std::make_unique<StoplightController>(initial, self, vehicles, script);
}

}  // namespace biimaps::executor::sim
