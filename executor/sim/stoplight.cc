#include "executor/sim/stoplight.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "executor/cost_model.h"

namespace biimaps::executor::sim {
namespace {

// Vehicles that can do every leaf of the target template; of those, the
// ones that can do no static leaf (pure inspectors) when there are any.
std::vector<bool> Inspectors(const Plan& plan, uint32_t vehicles) {
  std::vector<bool> can(vehicles, false), pure(vehicles, false);
  GoalGraph graph(plan);
  if (!graph.ValidBlock(0, 0)) return can;
  const Instance& inst = graph.instances()[graph.Instantiate(0, 0, {})];
  bool any_pure = false;
  for (uint32_t v = 0; v < vehicles; ++v) {
    can[v] = true;
    for (NodeIndex n = inst.first; n < graph.SubtreeEnd(inst.first); ++n) {
      if (graph.node(n).leaf && !graph.CanDo(v, n)) can[v] = false;
    }
    pure[v] = can[v];
    for (NodeIndex n = 0; n < plan.static_goal_count && pure[v]; ++n) {
      const Node& node = graph.node(n);
      if (node.leaf && !node.in_floating && graph.CanDo(v, n)) pure[v] = false;
    }
    any_pure = any_pure || pure[v];
  }
  return any_pure ? pure : can;
}

// Splits `run` among `who` in contiguous chunks proportional to speed
// (largest remainder, ties to the lower index).
void Split(const Plan& plan, const std::vector<NodeIndex>& run,
           const std::vector<uint32_t>& who, StoplightScript& script) {
  double total = 0;
  for (uint32_t v : who) total += std::max(plan.fleet[v].speed, 0.0);
  std::vector<size_t> share(who.size(), 0);
  std::vector<std::pair<double, size_t>> rest;
  size_t given = 0;
  for (size_t i = 0; i < who.size(); ++i) {
    const auto size = static_cast<double>(run.size());
    const double exact =
        total > 0 ? size * std::max(plan.fleet[who[i]].speed, 0.0) / total
                  : size / static_cast<double>(who.size());
    share[i] = static_cast<size_t>(std::floor(exact));
    given += share[i];
    rest.emplace_back(-(exact - std::floor(exact)), i);
  }
  std::sort(rest.begin(), rest.end());
  for (size_t i = 0; given < run.size(); ++i, ++given) ++share[rest[i].second];
  size_t next = 0;
  for (size_t i = 0; i < who.size(); ++i) {
    for (size_t k = 0; k < share[i]; ++k) {
      script.steps[who[i]].push_back(run[next++]);
    }
  }
}

}  // namespace

StoplightScript BuildStoplightScript(const Plan& plan, uint32_t vehicles) {
  StoplightScript script;
  vehicles =
      std::min<uint32_t>(vehicles, static_cast<uint32_t>(plan.fleet.size()));
  script.inspector = Inspectors(plan, vehicles);
  script.steps.assign(vehicles, {});
  GoalGraph graph(plan);
  std::vector<NodeIndex> run;
  std::vector<uint32_t> run_who;
  for (NodeIndex n = 0; n < plan.static_goal_count; ++n) {
    const Node& node = graph.node(n);
    if (!node.leaf || node.in_floating) continue;
    std::vector<uint32_t> who, any;
    for (uint32_t v = 0; v < vehicles; ++v) {
      if (!graph.CanDo(v, n)) continue;
      any.push_back(v);
      if (!script.inspector[v]) who.push_back(v);
    }
    if (who.empty()) who = any;
    if (who.empty()) continue;  // nobody can: it will be missed
    if (who != run_who && !run.empty()) {
      Split(plan, run, run_who, script);
      run.clear();
    }
    run_who = who;
    run.push_back(n);
  }
  if (!run.empty()) Split(plan, run, run_who, script);
  return script;
}

namespace {

class StoplightController : public Controller {
 public:
  StoplightController(const Plan& plan, uint32_t self, uint32_t vehicles,
                      const StoplightScript& script)
      : board_(plan,
               BlackboardOptions{
                   .self = self, .vehicles = vehicles, .predict = false}),
        script_(script),
        self_(self),
        heard_(vehicles, false) {
    heard_[self] = true;
  }

  const Blackboard& board() const override { return board_; }
  Blackboard& mutable_board() override { return board_; }
  void SetWorld(uint32_t variable, double value, double now) override {
    board_.SetWorld(variable, value, now);
  }
  void Receive(const StatusReport& report, bool /*whole*/,
               double now) override {
    if (report.sender_index < heard_.size()) heard_[report.sender_index] = true;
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
  std::optional<NodeIndex> NextStep(double now);
  std::optional<NodeIndex> NearestTarget(const Vec3& at) const;
  bool Done(NodeIndex n) const {
    return board_.state().Complete(n) || !board_.state().Needed(n);
  }
  bool TakenByOther(NodeIndex n) const {
    for (uint32_t u = 0; u < heard_.size(); ++u) {
      if (u != self_ && board_.CurrentOf(u) == n) return true;
    }
    return false;
  }
  bool StepsDone(uint32_t v) const {
    return std::all_of(script_.steps[v].begin(), script_.steps[v].end(),
                       [&](NodeIndex n) { return Done(n); });
  }
  void Say(double now, std::string text) {
    lines_.push_back(LogLine{now, self_, std::move(text)});
  }

  Blackboard board_;
  const StoplightScript& script_;
  uint32_t self_;
  std::vector<bool> heard_;
  bool started_ = false;
  bool transmits_ = false;
  bool said_waiting_ = false;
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
  if (std::all_of(heard_.begin(), heard_.end(), [](bool b) { return b; })) {
    started_ = true;
    Say(now, "passed stoplight 'start'");
    return true;
  }
  if (!said_waiting_) Say(now, "waiting at stoplight 'start'");
  said_waiting_ = true;
  return false;
}

std::optional<NodeIndex> StoplightController::NextStep(double now) {
  for (NodeIndex n : script_.steps[self_]) {
    if (Done(n)) continue;
    if (!board_.state().Enabled(n)) {
      if (waiting_on_ != n) {
        Say(now, fmt::format("waiting at stoplight before {}",
                             board_.graph().node(n).name));
      }
      waiting_on_ = n;
      return std::nullopt;
    }
    return n;
  }
  return std::nullopt;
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
    return current;  // scripted: no
                     // second thoughts
  if (!Started(now)) return std::nullopt;
  std::optional<NodeIndex> next = NextStep(now);
  // Scripts run on the link's cycle: an inspector takes a new target in
  // its own transmit slot, so its claim goes out at once.
  if (!next && script_.inspector[self_] && transmits_) next = NearestTarget(at);
  if (next) board_.Start(*next, now, at);
  return next;
}

bool StoplightController::Finished() const {
  if (board_.CurrentOf(self_) || !StepsDone(self_)) return false;
  if (!script_.inspector[self_]) return true;
  for (uint32_t v = 0; v < script_.steps.size(); ++v) {
    if (v != self_ && !StepsDone(v)) return false;
  }
  return !NearestTarget(Vec3{}).has_value();
}

void StoplightController::TakeLog(std::vector<LogLine>* out) {
  std::vector<Event> events = board_.TakeEvents();
  std::vector<LogLine> lines;
  lines.swap(lines_);
  if (out == nullptr) return;
  for (const Event& e : events) {
    out->push_back(LogLine{e.time, self_, board_.Describe(e)});
  }
  for (LogLine& line : lines) out->push_back(std::move(line));
}

}  // namespace

std::unique_ptr<Controller> MakeStoplightController(
    const Plan& plan, uint32_t self, uint32_t vehicles,
    const StoplightScript& script) {
  return std::make_unique<StoplightController>(plan, self, vehicles, script);
}

}  // namespace biimaps::executor::sim
