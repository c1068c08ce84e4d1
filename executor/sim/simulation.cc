// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/simulation.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <ostream>
#include <vector>

#include "executor/cost_model.h"
#include "executor/goal_state.h"
#include "executor/sim/controller.h"
#include "executor/sim/invariants.h"
#include "executor/sim/random.h"
#include "executor/sim/stoplight.h"
#include "executor/sim/survey.h"
#include "executor/sim/trace.h"

namespace biimaps::executor::sim {

std::string_view SystemName(System system) {
  switch (system) {
    case System::kBiimaps:
      return "biimaps";
    case System::kBiimaps2x:
      return "biimaps-2x";
    case System::kStoplight:
      return "stoplight";
    case System::kBiimapsOpt:
      return "biimaps-opt";
  }
  return "biimaps";
}

std::optional<System> ParseSystem(std::string_view name) {
  for (System s : {System::kBiimaps, System::kBiimaps2x, System::kStoplight,
                   System::kBiimapsOpt}) {
    if (SystemName(s) == name) return s;
  }
  return std::nullopt;
}

double RunResult::r() const {
  return achieved == 0 ? 1.0
                       : static_cast<double>(achieved - redundant) / achieved;
}
double RunResult::m() const {
  return goals == 0 ? 1.0 : static_cast<double>(achieved) / goals;
}
double RunResult::x() const {
  return mines == 0 ? 1.0 : static_cast<double>(mines_found) / mines;
}

Scores Score(const RunResult& run, std::optional<double> expected_time_s) {
  Scores s;
  s.r = run.r();
  s.m = run.m();
  s.x = run.x();
  if (expected_time_s) {
    // A timed-out run's time_s is the limit, a lower bound of its time:
    // this t is then an upper bound, as docs/experiment.md says.
    s.t = run.time_s > 0 ? *expected_time_s / run.time_s : 1.0;
    s.efficiency = 100 * *s.t * s.r * s.m * s.x;
  }
  return s;
}

namespace {

// Goals whose completion takes no time complete at once; more than this
// many in one step for one vehicle means nothing is moving.
constexpr int kMaxGoalsPerStep = 16;

// A mine's goals match an instance at most this far from it.
constexpr double kSameMineMetres = 1.0;

std::string Clock(double t) {
  const auto s = static_cast<int64_t>(std::floor(t));
  return fmt::format("{:02}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60);
}

std::vector<std::string> FleetNames(const Plan& plan, uint32_t n) {
  std::vector<std::string> names;
  names.reserve(n);
  for (uint32_t v = 0; v < n; ++v) names.push_back(plan.fleet[v].name);
  return names;
}

struct Body {
  Vec3 pos;
  double speed = 0;  // fleet speed
  double battery = 100;
  bool leak = false;
  NodeIndex goal = kNone;
  OpPath path;
  size_t next = 0;    // next track point to reach
  double hold = 0;    // seconds left holding at the end
  double factor = 1;  // this goal's speed noise
  bool op_done = false;
  double scan_range = 0;
  std::vector<bool> tried;  // mines the sonar already saw on this goal
  VehicleWork work;
};

class Simulation {
 public:
  Simulation(const Plan& plan, const SimConfig& config, AcousticChannel channel,
             const TimelineOptions& timeline, std::ostream* log);
  RunResult Run();

 private:
  [[nodiscard]] bool Transmits(uint32_t v, uint64_t step) const;
  void Broadcasts(uint64_t step, double t);
  void UpdateWorld(uint32_t v, double t);
  void DeliverToTruth(double t);
  void Act(uint32_t v, double t);
  void SetGoal(uint32_t v, std::optional<NodeIndex> goal);
  double Move(uint32_t v, double dt);  // returns unused time
  void Scan(uint32_t v, const Vec3& from, double t);
  void Found(uint32_t v, size_t mine, double t);
  void CountAchievements(uint32_t v);
  void Achieved(uint32_t v, NodeIndex n);
  void TruthChanged(NodeIndex first = kNone);
  [[nodiscard]] bool IsStatusLine(const LogLine& line) const;
  [[nodiscard]] bool AllDone() const;
  void Flush();
  void TracePositions(double t);
  void Header();
  RunResult Tally(double end, bool timed_out);
  // SimConfig::track_period_s: a sample per vehicle when step is on the
  // period (and, from Tally, at the end).
  void RecordTracks(uint64_t step, double t);
  uint64_t track_steps_ = 0;  // the period in steps; 0: no tracks
  std::vector<std::vector<TrackSample>> tracks_;
  [[nodiscard]] std::vector<uint32_t> TruthTimes() const;
  void CountGoals(RunResult& result) const;
  bool CheckStep(uint64_t step, double t);

  const Plan& plan_;
  std::optional<InvariantChecker> checker_;
  std::string violation_;
  SimConfig config_;
  AcousticChannel channel_;
  std::optional<TimelineWriter> log_;
  std::vector<std::string> status_texts_;  // "Got a status update from: X"
  uint32_t n_;
  StoplightScript script_;
  std::vector<std::unique_ptr<Controller>> ctl_;
  std::vector<Body> bodies_;
  std::vector<Vec3> mines_;
  std::vector<bool> found_;
  std::vector<uint32_t> power_vars_, leak_vars_;
  uint64_t period_steps_ = 1;
  Rng motion_;
  Rng sonar_;
  std::vector<uint32_t> static_count_;               // by static goal
  std::vector<std::vector<uint32_t>> target_count_;  // by mine, template goal
  std::vector<size_t> counted_;  // own completions counted, by vehicle
  // The ground truth (docs/experiment.md, "The metrics"): the plan on what
  // happened; ever_ marks the nodes it ever had complete.
  GoalState truth_;
  std::vector<bool> ever_;
  std::vector<NodeIndex> truth_target_;  // by mine: its instance's root
  std::vector<uint32_t> truth_k_;        // by fleet vehicle: blocks used
  std::vector<LogLine> pending_;
  double last_done_ = 0;
};

Simulation::Simulation(const Plan& plan, const SimConfig& config,
                       AcousticChannel channel, const TimelineOptions& timeline,
                       std::ostream* log)
    : plan_(plan),
      config_(config),
      channel_(std::move(channel)),
      n_(config.vehicles),
      motion_(config.seed, Stream::kMotion),
      sonar_(config.seed, Stream::kSonar),
      truth_(plan, config.evaluation) {
  if (log != nullptr) {
    log_.emplace(timeline, FleetNames(plan, n_), config.max_time_s, *log);
  }
  if (config.check_invariants && config.system != System::kStoplight) {
    checker_.emplace(plan, channel_.layout(), config.broadcast_period_s,
                     config.step_s, config.comm_restore_s);
  }
  const double factor = config.system == System::kBiimaps2x ? 2.0 : 1.0;
  if (config.system == System::kStoplight) {
    script_ = DefaultStoplightScript(plan, n_);
    if (config.stoplight_scripts != nullptr) {
      for (const StoplightScript& given : *config.stoplight_scripts) {
        if (given.vehicles.size() == n_) script_ = given;
      }
    }
  }
  // Every board starts from the state the truth was built with: the graph
  // and the first evaluation of every slot are made once, not once per
  // vehicle. truth_ has had no input yet (the --world values come below).
  for (uint32_t v = 0; v < n_; ++v) {
    ctl_.push_back(config.system == System::kStoplight
                       ? MakeStoplightController(truth_, v, n_, script_)
                       : MakeBiimapsController(
                             truth_, v, n_, factor, config.broadcast_period_s,
                             config.system == System::kBiimapsOpt
                                 ? SelectionPolicy::kMissionCost
                                 : SelectionPolicy::kGreedy));
    Body body;
    body.pos = plan.fleet[v].start;
    body.speed = plan.fleet[v].speed;
    bodies_.push_back(std::move(body));
  }
  Rng mines_rng(config.seed, Stream::kMines);
  mines_ = PlaceMines(SurveySegments(ctl_[0]->board().graph()), config.mines,
                      config.mine_separation_m, mines_rng);
  found_.assign(mines_.size(), false);
  if (config.trace != nullptr) config.trace->MinesPlaced(mines_);
  counted_.assign(n_, 0);
  for (Body& body : bodies_) body.tried.assign(mines_.size(), false);
  for (uint32_t i = 0; i < plan.variables.size(); ++i) {
    if (plan.variables[i].source == "power") power_vars_.push_back(i);
    if (plan.variables[i].source == "leak-detector") leak_vars_.push_back(i);
  }
  period_steps_ = std::max<uint64_t>(
      1, static_cast<uint64_t>(
             std::llround(config.broadcast_period_s / config.step_s)));
  static_count_.assign(plan.static_goal_count, 0);
  const uint32_t t = plan.targets ? plan.targets->goal_count : 0;
  target_count_.assign(mines_.size(), std::vector<uint32_t>(t, 0));
  if (!timeline.status_lines) {
    const Blackboard& board = ctl_[0]->board();
    for (uint32_t u = 0; u < n_; ++u) {
      status_texts_.push_back(
          board.Describe(Event{0, Event::Kind::kStatusFrom, u, kNone}));
    }
  }
  truth_target_.assign(mines_.size(), kNone);
  truth_k_.assign(plan.fleet.size(), 0);
  for (const WorldSetting& w : config.world) {
    truth_.SetWorld(w.variable, w.value);
  }
  TruthChanged(0);
}

void Simulation::Header() {
  if (!log_) return;
  log_->Comment(fmt::format(
      "# biimaps sim: plan '{}', system {}, {} vehicles, comm {:.2f}, "
      "seed {}",
      plan_.name, SystemName(config_.system), n_, config_.comm, config_.seed));
  for (size_t i = 0; i < mines_.size(); ++i) {
    log_->Comment(fmt::format("# mine {} at [{:.1f},{:.1f},{:.1f}]", i + 1,
                              mines_[i].x, mines_[i].y, mines_[i].z));
  }
}

// A status update is told by its exact wording (Blackboard::Describe of a
// kStatusFrom event), which both controllers log unchanged.
bool Simulation::IsStatusLine(const LogLine& line) const {
  return std::find(status_texts_.begin(), status_texts_.end(), line.text) !=
         status_texts_.end();
}

void Simulation::Flush() {
  if (!log_ && config_.trace == nullptr) {
    for (auto& c : ctl_) c->TakeLog(nullptr);
    pending_.clear();
    return;
  }
  for (auto& c : ctl_) c->TakeLog(&pending_);
  std::stable_sort(
      pending_.begin(), pending_.end(),
      [](const LogLine& a, const LogLine& b) { return a.time < b.time; });
  for (const LogLine& line : pending_) {
    if (config_.trace != nullptr) {
      config_.trace->Happened(line, ctl_[line.vehicle]->board());
    }
    if (!log_ || (!status_texts_.empty() && IsStatusLine(line))) continue;
    log_->Event(line.time, line.vehicle, line.text);
  }
  pending_.clear();
}

// Vehicle v's slot comes every period_steps_, staggered across vehicles.
bool Simulation::Transmits(uint32_t v, uint64_t step) const {
  const uint64_t offset = v * period_steps_ / n_;
  return step >= offset && (step - offset) % period_steps_ == 0;
}

void Simulation::Broadcasts(uint64_t step, double t) {
  for (uint32_t v = 0; v < n_; ++v) {
    if (!Transmits(v, step)) continue;
    for (const AcousticChannel::Delivery& d :
         channel_.Broadcast(ctl_[v]->Status(), t)) {
      for (uint32_t r : d.receivers) ctl_[r]->Receive(d.report, d.whole, t);
    }
  }
}

void Simulation::UpdateWorld(uint32_t v, double t) {
  Body& body = bodies_[v];
  body.battery =
      std::max(0.0, body.battery - 100.0 * config_.step_s /
                                       (config_.battery_hours * 3600));
  if (config_.leak && config_.leak->vehicle == v && t >= config_.leak->time_s &&
      !body.leak) {
    body.leak = true;
    pending_.push_back(LogLine{t, v, "leak detected", std::nullopt});
    if (config_.trace != nullptr) config_.trace->Leak(t, v);
  }
  for (uint32_t var : power_vars_) ctl_[v]->SetWorld(var, body.battery, t);
  for (uint32_t var : leak_vars_) ctl_[v]->SetWorld(var, body.leak ? 1 : 0, t);
  for (const WorldSetting& w : config_.world) {
    ctl_[v]->SetWorld(w.variable, w.value, t);
  }
  for (const MessageEvent& m : config_.messages) {
    if (m.time_s <= t && m.time_s > t - config_.step_s) {
      ctl_[v]->PostMessage(m.type, m.source, t);
      pending_.push_back(
          LogLine{t, v, fmt::format("message '{}' from '{}'", m.type, m.source),
                  std::nullopt});
    }
  }
}

// The truth hears every message when it is delivered (the vehicles'
// sensor variables, battery and leak, are each vehicle's own and stay at
// their initial values in the truth).
void Simulation::DeliverToTruth(double t) {
  bool any = false;
  for (const MessageEvent& m : config_.messages) {
    if (m.time_s <= t && m.time_s > t - config_.step_s) {
      truth_.PostMessage(m.type, m.source);
      any = true;
    }
  }
  if (any) TruthChanged();
}

// Records what the truth has had complete, ever: the completions that
// changed since the last call, and every node from `first` on (new ones).
void Simulation::TruthChanged(NodeIndex first) {
  ever_.resize(truth_.graph().size(), false);
  for (const auto& [n, complete] : truth_.TakeFlips()) {
    if (complete) ever_[n] = true;
  }
  for (NodeIndex n = first; n < ever_.size(); ++n) {
    if (truth_.Complete(n, kConfirmed)) ever_[n] = true;
  }
}

void Simulation::SetGoal(uint32_t v, std::optional<NodeIndex> goal) {
  Body& body = bodies_[v];
  const NodeIndex n = goal.value_or(kNone);
  if (n == body.goal) return;
  body.goal = n;
  body.op_done = false;
  if (n == kNone) return;
  const GoalGraph& graph = ctl_[v]->board().graph();
  body.path = graph.PathOfNode(n, body.pos);
  body.next = 0;
  body.hold = body.path.hold_s;
  body.factor =
      motion_.Uniform(1 - config_.speed_noise, 1 + config_.speed_noise);
  const bool sonar =
      std::count(plan_.fleet[v].capabilities.begin(),
                 plan_.fleet[v].capabilities.end(), "sidescan") > 0;
  body.scan_range = sonar ? SidescanRange(graph, n) : 0;
  std::fill(body.tried.begin(), body.tried.end(), false);
}

double Simulation::Move(uint32_t v, double dt) {
  Body& body = bodies_[v];
  double left = dt;
  while (left > 0 && body.next < body.path.track.size()) {
    const Vec3 to = body.path.track[body.next];
    const double speed =
        (body.next == 0 ? body.speed : TrackSpeed(body.path, body.speed)) *
        body.factor;
    const double d = Distance(body.pos, to);
    if (d <= speed * left) {
      body.work.distance_m += d;
      body.pos = to;
      left -= d / speed;
      ++body.next;
    } else {
      const double k = speed * left / d;
      body.work.distance_m += speed * left;
      body.pos = Vec3{body.pos.x + (to.x - body.pos.x) * k,
                      body.pos.y + (to.y - body.pos.y) * k,
                      body.pos.z + (to.z - body.pos.z) * k};
      left = 0;
    }
  }
  if (left > 0 && body.hold > 0) {
    const double h = std::min(body.hold, left);
    body.hold -= h;
    left -= h;
  }
  if (body.next >= body.path.track.size() && body.hold <= 0) {
    body.op_done = true;
    return left;
  }
  return 0;
}

// A sidescan looks sideways: a mine is seen, or missed, when it comes
// abeam of the vehicle's motion from `from` to its position now, with the
// chance the lateral-range curve gives for its distance across the track;
// one draw per mine per goal (the pass). A vehicle that does not move
// sees nothing.
void Simulation::Scan(uint32_t v, const Vec3& from, double t) {
  Body& body = bodies_[v];
  if (body.scan_range <= 0) return;
  const double dx = body.pos.x - from.x;
  const double dy = body.pos.y - from.y;
  const double len2 = dx * dx + dy * dy;
  if (!(len2 > 0)) return;
  for (size_t i = 0; i < mines_.size(); ++i) {
    if (body.tried[i]) continue;
    const double mx = mines_[i].x - from.x;
    const double my = mines_[i].y - from.y;
    const double along = (mx * dx + my * dy) / len2;
    if (along < 0 || along >= 1) continue;  // not abeam during this move
    const double lateral = std::abs(mx * dy - my * dx) / std::sqrt(len2);
    if (lateral > body.scan_range) continue;
    body.tried[i] = true;
    const double p =
        DetectionProbability(config_.sidescan, lateral, body.scan_range);
    if (!sonar_.Chance(p)) continue;
    Found(v, i, t);
  }
}

// Vehicle v's sonar detected mine i. The truth gets one target instance
// per mine, in a block of its own numbering (any valid block will do: the
// truth is nobody's board); with none left, the mine's goals are counted
// from the vehicles' completions alone.
void Simulation::Found(uint32_t v, size_t mine, double t) {
  ctl_[v]->Discover(channel_.Quantise(mines_[mine]), t);
  if (found_[mine]) return;
  found_[mine] = true;
  if (config_.trace != nullptr) config_.trace->MineFound(t, v, mine);
  for (uint32_t u = 0; u < truth_k_.size(); ++u) {
    if (!truth_.graph().ValidBlock(u, truth_k_[u])) continue;
    const uint32_t instance =
        truth_.Instantiate(u, truth_k_[u]++, channel_.Quantise(mines_[mine]));
    // Instantiate gave the truth a graph of its own (GoalState shares one
    // between copies until then): read it afresh.
    truth_target_[mine] = truth_.graph().instances()[instance].first;
    TruthChanged(truth_target_[mine]);
    return;
  }
}

// Every goal a vehicle completed itself, once each time it did.
void Simulation::CountAchievements(uint32_t v) {
  const Blackboard& board = ctl_[v]->board();
  const std::vector<uint32_t>& done = board.own_completed();
  for (size_t i = counted_[v]; i < done.size(); ++i) {
    if (auto n = board.graph().FindId(done[i])) Achieved(v, *n);
  }
  counted_[v] = done.size();
}

void Simulation::Achieved(uint32_t v, NodeIndex n) {
  const GoalGraph& graph = ctl_[v]->board().graph();
  const Node& node = graph.node(n);
  if (node.in_floating) return;
  if (node.instance == kNone) {
    if (n < static_count_.size()) {
      ++static_count_[n];
      truth_.SetAssertion(n, Assertion::kConfirmed);
      TruthChanged();
    }
    return;
  }
  const Vec3& at = graph.instances()[node.instance].position;
  for (size_t i = 0; i < mines_.size(); ++i) {
    if (HorizontalDistance(at, mines_[i]) <= kSameMineMetres) {
      const uint32_t offset = node.goal - plan_.targets->root;
      ++target_count_[i][offset];
      if (truth_target_[i] != kNone) {
        truth_.SetAssertion(truth_target_[i] + offset, Assertion::kConfirmed);
        TruthChanged();
      }
      return;
    }
  }
}

// Decide, move, and on completion decide again with the time left.
void Simulation::Act(uint32_t v, double t) {
  Body& body = bodies_[v];
  double now = t;
  double left = config_.step_s;
  for (int i = 0; i < kMaxGoalsPerStep && left > 0; ++i) {
    SetGoal(v, ctl_[v]->Decide(now, body.pos));
    if (body.goal == kNone || body.op_done) return;
    const Vec3 from = body.pos;
    const double rest = Move(v, left);
    body.work.busy_s += left - rest;
    now = t + config_.step_s - rest;
    Scan(v, from, now);
    if (!body.op_done) return;
    if (!ctl_[v]->OperationDone(now)) return;  // holds (floating, waiting)
    last_done_ = std::max(last_done_, now);
    left = rest;
  }
}

bool Simulation::AllDone() const {
  for (uint32_t v = 0; v < n_; ++v) {
    const Body& body = bodies_[v];
    const bool out = body.goal != kNone && body.op_done &&
                     ctl_[v]->board().graph().node(body.goal).in_floating;
    if (!out && !ctl_[v]->Finished()) return false;
  }
  return true;
}

// Where the vehicles are at time t, for the trace.
void Simulation::TracePositions(double t) {
  if (config_.trace == nullptr) return;
  std::vector<Vec3> positions;
  positions.reserve(bodies_.size());
  for (const Body& body : bodies_) positions.push_back(body.pos);
  config_.trace->Positions(t, positions);
}

RunResult Simulation::Run() {
  Header();
  TracePositions(0);
  const auto last =
      static_cast<uint64_t>(std::ceil(config_.max_time_s / config_.step_s));
  for (uint64_t step = 0; step <= last; ++step) {
    const double t = static_cast<double>(step) * config_.step_s;
    if (config_.comm_restore_s >= 0 && t >= config_.comm_restore_s)
      channel_.set_success(1.0);
    DeliverToTruth(t);
    for (uint32_t v = 0; v < n_; ++v) {
      ctl_[v]->BeginStep(t, Transmits(v, step));
      UpdateWorld(v, t);
      Act(v, t);
      CountAchievements(v);
    }
    RecordTracks(step, t);
    TracePositions(t + config_.step_s);
    if (!CheckStep(step, t)) return Tally(t, false);
    // Frames say what the senders just decided; receivers act on them at
    // their next step.
    Broadcasts(step, t);
    Flush();
    if (AllDone()) return Tally(std::max(t, last_done_), false);
  }
  return Tally(config_.max_time_s, true);
}

// After every vehicle acted and before frames fly: each board as its own
// decisions left it. False (and violation_ set) on a violation.
bool Simulation::CheckStep(uint64_t step, double t) {
  if (!checker_) return true;
  std::vector<const Blackboard*> boards;
  for (const auto& c : ctl_) boards.push_back(&c->board());
  std::optional<std::string> problem = checker_->Check(boards, step, t);
  if (problem) violation_ = std::move(*problem);
  return !problem;
}

// How many times vehicles achieved each node of the truth.
std::vector<uint32_t> Simulation::TruthTimes() const {
  std::vector<uint32_t> times(truth_.graph().size(), 0);
  std::copy(static_count_.begin(), static_count_.end(), times.begin());
  for (size_t i = 0; i < mines_.size(); ++i) {
    if (truth_target_[i] == kNone) continue;
    for (uint32_t o = 0; o < target_count_[i].size(); ++o) {
      times[truth_target_[i] + o] = target_count_[i][o];
    }
  }
  return times;
}

// The goal accounting of docs/experiment.md ("The metrics") on the truth.
void Simulation::CountGoals(RunResult& result) const {
  const GoalGraph& graph = truth_.graph();
  const std::vector<uint32_t> times = TruthTimes();
  // work[n]: a leaf under n was achieved or met; children follow parents.
  std::vector<bool> work(graph.size(), false);
  for (NodeIndex n = graph.size(); n-- > 0;) {
    const Node& node = graph.node(n);
    work[n] = node.leaf && (times[n] > 0 || ever_[n]);
    for (NodeIndex c : node.children) work[n] = work[n] || work[c];
  }
  auto count = [&](uint32_t t) {
    ++result.goals;
    if (t > 0) ++result.achieved;
    if (t > 1) ++result.redundant;
  };
  // A group met by its own condition with nothing done under it.
  auto met_as_one = [&](NodeIndex n) {
    const Node& node = graph.node(n);
    return ever_[n] && !work[n] &&
           std::none_of(node.children.begin(), node.children.end(),
                        [&](NodeIndex c) { return ever_[c]; });
  };
  for (NodeIndex n = 0; n < graph.size(); ++n) {
    const Node& node = graph.node(n);
    if (node.in_floating) continue;
    if (!node.leaf) {
      if (!met_as_one(n)) continue;
      count(1);
      n = graph.SubtreeEnd(n) - 1;  // past the leaves it stands for
    } else if (times[n] > 0) {
      count(times[n]);
    } else if (ever_[n] || truth_.Needed(n)) {
      count(ever_[n] ? 1 : 0);  // met by its condition, or missed
    }
  }
  // Mines the truth had no block for: their template's leaves as done.
  for (size_t i = 0; i < mines_.size(); ++i) {
    if (!found_[i] || truth_target_[i] != kNone) continue;
    for (uint32_t o = 0; o < target_count_[i].size(); ++o) {
      if (plan_.goals[plan_.targets->root + o].children.empty()) {
        count(target_count_[i][o]);
      }
    }
  }
}

void Simulation::RecordTracks(uint64_t step, double t) {
  if (config_.track_period_s <= 0) return;
  if (track_steps_ == 0) {
    track_steps_ = std::max<uint64_t>(
        1, static_cast<uint64_t>(
               std::llround(config_.track_period_s / config_.step_s)));
    tracks_.resize(n_);
    for (uint32_t v = 0; v < n_; ++v)
      tracks_[v].push_back({0, plan_.fleet[v].start});
  }
  // The step at t moved the vehicles to where they are at t + step.
  if ((step + 1) % track_steps_ != 0) return;
  for (uint32_t v = 0; v < n_; ++v)
    tracks_[v].push_back({t + config_.step_s, bodies_[v].pos});
}

RunResult Simulation::Tally(double end, bool timed_out) {
  for (uint32_t v = 0; v < tracks_.size(); ++v) {
    if (tracks_[v].back().t_s < end)
      tracks_[v].push_back({end, bodies_[v].pos});
  }
  RunResult result;
  result.tracks = std::move(tracks_);
  result.time_s = end;
  result.timed_out = timed_out;
  result.invariant_violation = violation_;
  result.mines = static_cast<uint32_t>(mines_.size());
  result.mines_found =
      static_cast<uint32_t>(std::count(found_.begin(), found_.end(), true));
  CountGoals(result);
  for (uint32_t v = 0; v < n_; ++v) {
    const Blackboard& board = ctl_[v]->board();
    result.rollbacks += board.rollbacks();
    result.predictions += board.predictions();
    VehicleWork work = bodies_[v].work;
    work.goals = static_cast<uint32_t>(board.own_completed().size());
    result.work.push_back(work);
  }
  result.channel = channel_.stats();
  if (log_) {
    log_->Comment(fmt::format(
        "# end {}{}: {} of {} goals achieved, {} more than once; {} of {} "
        "mines found",
        Clock(end), timed_out ? " (time limit)" : "", result.achieved,
        result.goals, result.redundant, result.mines_found, result.mines));
  }
  return result;
}

std::string CheckConfig(const Plan& plan, const SimConfig& c) {
  if (plan.fleet.empty()) return "the plan has no fleet to simulate";
  if (c.vehicles == 0 || c.vehicles > plan.fleet.size()) {
    return fmt::format("--vehicles must be 1..{} (the plan's fleet)",
                       plan.fleet.size());
  }
  for (uint32_t v = 0; v < c.vehicles; ++v) {
    if (!(plan.fleet[v].speed > 0) || !std::isfinite(plan.fleet[v].speed)) {
      return fmt::format("vehicle '{}' has no positive speed",
                         plan.fleet[v].name);
    }
  }
  if (!(c.comm >= 0 && c.comm <= 1)) return "--comm must be in [0, 1]";
  if (!(c.spoof >= 0 && c.spoof <= 1) || !(c.replay >= 0 && c.replay <= 1)) {
    return "--spoof and --replay-attack must be in [0, 1]";
  }
  if (!(c.step_s > 0) || !(c.broadcast_period_s > 0) || !(c.max_time_s > 0) ||
      !(c.battery_hours > 0)) {
    return "step, broadcast period, time limit and battery must be positive";
  }
  if (c.max_time_s / c.step_s > 1e8) return "too many steps (time limit/step)";
  if (c.leak && c.leak->vehicle >= c.vehicles) {
    return "the leaking vehicle is not taking part";
  }
  for (const WorldSetting& w : c.world) {
    if (w.variable >= plan.variables.size()) return "no such world variable";
  }
  const SidescanModel& s = c.sidescan;
  if (!(s.nadir_fraction >= 0 && s.nadir_fraction <= s.plateau_end_fraction &&
        s.plateau_end_fraction <= 1 && s.plateau_probability >= 0 &&
        s.plateau_probability <= 1)) {
    return "the sidescan model needs 0 <= nadir <= plateau end <= 1 and a "
           "probability in [0, 1]";
  }
  return "";
}

}  // namespace

SimConfig ReferenceConfig(const SimConfig& config) {
  SimConfig same = config;
  same.system = System::kBiimaps;
  same.comm = 1.0;
  same.spoof = 0;
  same.replay = 0;
  return same;
}

StatusOr<RunResult> Simulate(const Plan& plan, const SimConfig& config,
                             std::ostream* log) {
  return Simulate(plan, config, TimelineOptions{}, log);
}

StatusOr<RunResult> Simulate(const Plan& plan, const SimConfig& config,
                             const TimelineOptions& timeline,
                             std::ostream* log) {
  SimConfig c = config;
  if (c.vehicles == 0) c.vehicles = static_cast<uint32_t>(plan.fleet.size());
  if (std::string problem = CheckConfig(plan, c); !problem.empty()) {
    return Status(StatusCode::kInvalidArgument, std::move(problem));
  }
  ChannelSecurity security{c.fleet_key, c.spoof, c.replay, c.broadcast_period_s,
                           c.step_s};
  StatusOr<AcousticChannel> channel =
      AcousticChannel::Create(plan, c.vehicles, c.comm, c.seed, security);
  if (!channel.ok()) return channel.status();
  Simulation sim(plan, c, std::move(*channel), timeline, log);
  return sim.Run();
}

}  // namespace biimaps::executor::sim
