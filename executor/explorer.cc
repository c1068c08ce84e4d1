// SPDX-License-Identifier: Apache-2.0
#include "executor/explorer.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>

namespace biimaps::executor {
namespace {

// FNV-1a, 64 bit, over the canonical encoding: deterministic everywhere.
struct KeyHash {
  size_t operator()(const std::string& key) const {
    uint64_t hash = 0xcbf29ce484222325ull;
    for (char c : key) {
      hash ^= static_cast<unsigned char>(c);
      hash *= 0x100000001b3ull;
    }
    return static_cast<size_t>(hash);
  }
};

void AppendWord(std::string& key, uint32_t w) {
  for (int b = 0; b < 4; ++b) key.push_back(static_cast<char>(w >> (8 * b)));
}

// Length-prefixed, so the encoding of a sequence of parts is unambiguous.
void AppendWords(std::string& key, const std::vector<uint32_t>& words) {
  AppendWord(key, static_cast<uint32_t>(words.size()));
  for (uint32_t w : words) AppendWord(key, w);
}

bool HasCapability(const Vehicle& vehicle, std::string_view cap) {
  return std::find(vehicle.capabilities.begin(), vehicle.capabilities.end(),
                   cap) != vehicle.capabilities.end();
}

// Incomplete goals that a's dependencies name (at most `limit`).
std::vector<NodeIndex> WaitedOn(const Blackboard& b, NodeIndex a,
                                size_t limit) {
  const GoalGraph& graph = b.graph();
  const Plan& plan = graph.plan();
  const Node& node = graph.node(a);
  const uint32_t context = node.instance == kNone ? 0 : node.instance + 1;
  std::vector<NodeIndex> out;
  std::vector<ExprIndex> stack(plan.goals[node.goal].dependencies.rbegin(),
                               plan.goals[node.goal].dependencies.rend());
  while (!stack.empty() && out.size() < limit) {
    const Expr& e = plan.exprs[stack.back()];
    stack.pop_back();
    stack.insert(stack.end(), e.children.rbegin(), e.children.rend());
    if (e.kind != ExprKind::kCompleted || e.is_this) continue;
    const NodeIndex m = graph.NodeOf(e.goal, context);
    if (m != kNone && !b.state().Complete(m) &&
        std::find(out.begin(), out.end(), m) == out.end()) {
      out.push_back(m);
    }
  }
  return out;
}

}  // namespace

// ------------------------------------------------------------- the fleet

AbstractFleet::AbstractFleet(const Plan& plan, uint32_t targets_per_vehicle)
    : plan_(&plan), targets_per_vehicle_(targets_per_vehicle) {
  const auto n = static_cast<uint32_t>(plan.fleet.size());
  boards_.reserve(n);
  for (uint32_t v = 0; v < n; ++v) {
    boards_.emplace_back(
        plan, BlackboardOptions{.self = v, .vehicles = n, .predict = false});
  }
  // Every message a condition waits for has arrived.
  std::set<std::pair<std::string, std::string>> messages;
  for (const Expr& e : plan.exprs) {
    if (e.kind == ExprKind::kMessage) messages.emplace(e.text, e.source);
  }
  for (Blackboard& b : boards_) {
    for (const auto& [type, source] : messages) b.PostMessage(type, source, 0);
  }
}

bool AbstractFleet::MissionComplete() const {
  return boards_.front().MissionComplete();
}

bool AbstractFleet::CanDiscover(uint32_t v) const {
  const Blackboard& b = boards_[v];
  const std::optional<NodeIndex> cur = b.CurrentOf(v);
  if (!cur || !plan_->targets) return false;
  if (!HasCapability(plan_->fleet[v], "sidescan")) return false;
  const GoalGraph& graph = b.graph();
  uint32_t reported = 0;
  for (const Instance& inst : graph.instances()) {
    if (inst.vehicle == v) ++reported;
  }
  if (reported >= targets_per_vehicle_ || !graph.ValidBlock(v, reported)) {
    return false;
  }
  for (NodeIndex a = *cur; a != kNone; a = graph.node(a).parent) {
    const Operation* op = graph.OperationOf(a);
    if (op != nullptr && op->kind == OpKind::kSidescan) return true;
  }
  return false;
}

std::vector<Move> AbstractFleet::Moves() const {
  std::vector<Move> moves;
  for (uint32_t v = 0; v < vehicles(); ++v) {
    const Blackboard& b = boards_[v];
    if (const std::optional<NodeIndex> cur = b.CurrentOf(v)) {
      if (b.state().OpDone(*cur)) continue;  // waits on its condition
      moves.push_back(Move{Move::Kind::kFinish, v, kNone});
      if (CanDiscover(v))
        moves.push_back(Move{Move::Kind::kDiscover, v, kNone});
      continue;
    }
    // Selection honours effective priority: only the best rank (the key's
    // high half, Node::rank) v can select from.
    bool found = false;
    uint64_t level = 0;
    for (const auto& [key, n] : b.state().candidates()) {
      if (found && (key >> 32) != level) break;
      if (!b.Selectable(v, n)) continue;
      moves.push_back(Move{Move::Kind::kStart, v, n});
      found = true;
      level = key >> 32;
    }
  }
  return moves;
}

std::string AbstractFleet::Name(uint32_t v) const {
  return plan_->fleet[v].name;
}

std::string AbstractFleet::GoalText(const Blackboard& b, NodeIndex n) const {
  return fmt::format("'{}' (id {})", b.graph().node(n).name,
                     b.graph().node(n).id);
}

void AbstractFleet::Note(std::vector<TraceNote>* log, NodeIndex n,
                         std::string text) const {
  if (log == nullptr) return;
  log->push_back(TraceNote{boards_.front().graph().node(n).goal,
                           fmt::format("{}. {}", step_, text)});
}

void AbstractFleet::Broadcast(uint32_t from) {
  const StatusReport report = boards_[from].OwnStatus();
  for (uint32_t u = 0; u < vehicles(); ++u) {
    if (u != from) boards_[u].Merge(report, now_, true);
  }
}

void AbstractFleet::Apply(const Move& move, std::vector<TraceNote>* log) {
  now_ += 1;
  ++step_;
  Perform(move, log);
  Broadcast(move.vehicle);
  GiveUpStaleGoals(log);
  // The boards' event logs are not part of the state; dropping them keeps
  // copies of the fleet small.
  for (Blackboard& board : boards_) (void)board.TakeEvents();
}

void AbstractFleet::Perform(const Move& move, std::vector<TraceNote>* log) {
  const uint32_t v = move.vehicle;
  Blackboard& b = boards_[v];
  const bool logging = log != nullptr;  // words only when they are kept
  switch (move.kind) {
    case Move::Kind::kStart:
      b.Start(move.node, now_, plan_->fleet[v].start);
      if (logging) {
        Note(log, move.node,
             fmt::format("{} starts {}", Name(v), GoalText(b, move.node)));
      }
      break;
    case Move::Kind::kFinish: {
      const NodeIndex cur = *b.CurrentOf(v);
      const bool complete = b.Finish(now_);
      if (logging && complete) {
        Note(log, cur,
             fmt::format("{} completes {}", Name(v), GoalText(b, cur)));
      } else if (logging) {
        Note(log, cur,
             fmt::format("{} finishes the operation of {}, which still waits "
                         "on its condition",
                         Name(v), GoalText(b, cur)));
      }
      break;
    }
    case Move::Kind::kDiscover: {
      const NodeIndex cur = *b.CurrentOf(v);
      const Vec3 at =
          b.graph().PathOfNode(cur, plan_->fleet[v].start).track.back();
      const std::optional<NodeIndex> first = b.AddOwnTarget(at, now_);
      if (logging && first) {
        Note(log, *first,
             fmt::format("{} discovers a target while executing {}: {}",
                         Name(v), GoalText(b, cur), GoalText(b, *first)));
      }
      break;
    }
  }
}

void AbstractFleet::GiveUpStaleGoals(std::vector<TraceNote>* log) {
  const bool logging = log != nullptr;
  // A vehicle gives up a goal that is no longer its to do (Agent::Decide).
  for (bool changed = true; changed;) {
    changed = false;
    for (uint32_t w = 0; w < vehicles(); ++w) {
      const std::optional<NodeIndex> cur = boards_[w].CurrentOf(w);
      if (!cur || boards_[w].ShouldKeep(*cur)) continue;
      const std::optional<NodeIndex> preferred =
          boards_[w].PreferredAlternative(*cur);
      boards_[w].Stop(now_, preferred.value_or(kNone));
      if (logging && preferred) {
        Note(log, *cur,
             fmt::format("{} gives up {} for {} (preferred alternative)",
                         Name(w), GoalText(boards_[w], *cur),
                         GoalText(boards_[w], *preferred)));
      } else if (logging) {
        Note(log, *cur,
             fmt::format("{} abandons {}: it is no longer needed", Name(w),
                         GoalText(boards_[w], *cur)));
      }
      Broadcast(w);
      changed = true;
    }
  }
}

void AbstractFleet::Ref(const Blackboard& b, NodeIndex n,
                        const std::vector<uint32_t>& perm,
                        const std::vector<uint32_t>& leaf_class, uint32_t self,
                        std::vector<uint32_t>& out) const {
  const Node& node = b.graph().node(n);
  if (node.instance == kNone && n < leaf_class.size() &&
      leaf_class[n] != kNone) {
    out.push_back(2);
    out.push_back(leaf_class[n]);
    return;
  }
  if (node.instance == kNone) {
    out.push_back(0);
    out.push_back(n);
    return;
  }
  const Instance& inst = b.graph().instances()[node.instance];
  out.push_back(1);
  // Without a permutation (sorting): only whether it is self's target.
  out.push_back(perm.empty() ? (inst.vehicle == self ? 0 : 1)
                             : perm[inst.vehicle]);
  out.push_back(inst.k);
  out.push_back(n - inst.first);
}

std::string AbstractFleet::Key(const std::vector<uint32_t>& class_of,
                               const std::vector<uint32_t>& leaf_class) const {
  const uint32_t count = vehicles();
  auto part = [&](uint32_t v, const std::vector<uint32_t>& perm) {
    const Blackboard& b = boards_[v];
    std::vector<uint32_t> out{class_of[v]};
    if (const std::optional<NodeIndex> cur = b.CurrentOf(v)) {
      out.push_back(1);
      Ref(b, *cur, perm, leaf_class, v, out);
      out.push_back(b.state().OpDone(*cur) ? 1 : 0);
    } else {
      out.push_back(0);
    }
    const std::vector<NodeIndex> commits = b.Commitments(v);
    out.push_back(static_cast<uint32_t>(commits.size()));
    for (NodeIndex c : commits) Ref(b, c, perm, leaf_class, v, out);
    uint32_t reported = 0;
    for (const Instance& inst : b.graph().instances()) {
      if (inst.vehicle == v) ++reported;
    }
    out.push_back(reported);
    return out;
  };
  // Interchangeable vehicles in a fixed order: by class, then by what
  // each does (ties keep fleet order, which is still sound).
  std::vector<std::pair<std::vector<uint32_t>, uint32_t>> order;
  order.reserve(count);
  for (uint32_t v = 0; v < count; ++v) order.emplace_back(part(v, {}), v);
  std::sort(order.begin(), order.end());
  std::vector<uint32_t> perm(count);
  for (uint32_t i = 0; i < count; ++i) perm[order[i].second] = i;
  std::string key;
  for (uint32_t i = 0; i < count; ++i) {
    AppendWords(key, part(order[i].second, perm));
  }
  const Blackboard& b = boards_.front();
  std::vector<std::vector<uint32_t>> done;
  for (NodeIndex n = 0; n < b.graph().size(); ++n) {
    if (!b.state().Complete(n)) continue;
    std::vector<uint32_t> ref;
    Ref(b, n, perm, leaf_class, 0, ref);
    done.push_back(std::move(ref));
  }
  std::sort(done.begin(), done.end());
  for (const auto& ref : done) AppendWords(key, ref);
  return key;
}

std::string AbstractFleet::WhyNot(uint32_t v, NodeIndex n) const {
  const Blackboard& b = boards_[v];
  const GoalGraph& graph = b.graph();
  if (!graph.CanDo(v, n)) {
    return fmt::format("{} lacks a capability it needs", Name(v));
  }
  if (!b.state().Enabled(n)) {
    std::vector<NodeIndex> path;
    for (NodeIndex a = n; a != kNone; a = graph.node(a).parent) {
      path.push_back(a);
    }
    for (size_t k = path.size(); k > 0; --k) {
      const NodeIndex a = path[k - 1];
      if (b.state().Enabled(a)) continue;
      std::string names;
      for (NodeIndex m : WaitedOn(b, a, 3)) {
        names += (names.empty() ? "" : ", ") + GoalText(b, m);
      }
      const std::string who =
          a == n ? std::string("it")
                 : fmt::format("its ancestor '{}'", graph.node(a).name);
      if (names.empty()) return who + "'s dependencies do not hold";
      return fmt::format("{} waits on {}, not complete", who, names);
    }
  }
  for (uint32_t u = 0; u < vehicles(); ++u) {
    if (u != v && boards_[u].CurrentOf(u) == n) {
      return fmt::format("{} holds it", Name(u));
    }
  }
  const Plan& plan = graph.plan();
  for (NodeIndex a = graph.node(n).parent; a != kNone;
       a = graph.node(a).parent) {
    if (!plan.goals[graph.node(a).goal].execution_lock) continue;
    for (uint32_t u = 0; u < vehicles(); ++u) {
      const std::optional<NodeIndex> cur = boards_[u].CurrentOf(u);
      if (u != v && cur && graph.Contains(a, *cur)) {
        return fmt::format("'{}' is execution-locked by {}, which executes {}",
                           graph.node(a).name, Name(u), GoalText(b, *cur));
      }
    }
  }
  for (NodeIndex c : b.Commitments(v)) {
    if (!graph.Contains(c, n)) {
      return fmt::format("{} is committed to '{}', which does not contain it",
                         Name(v), graph.node(c).name);
    }
  }
  return "it cannot be selected";
}

void AbstractFleet::Explain(Deadlock& out) const {
  out.blame = boards_.front().graph().node(0).goal;
  out.committed_vehicle.clear();
  for (uint32_t v = 0; v < vehicles(); ++v) ExplainVehicle(v, out);
}

size_t AbstractFleet::ListStuckLeaves(uint32_t v, NodeIndex first,
                                      NodeIndex end, Deadlock& out) const {
  const Blackboard& front = boards_.front();
  const GoalGraph& graph = front.graph();
  size_t listed = 0;
  size_t more = 0;
  for (NodeIndex m = first; m < end; ++m) {
    const Node& node = graph.node(m);
    if (!node.leaf || node.in_floating || front.state().Complete(m) ||
        !front.state().Needed(m)) {
      continue;
    }
    if (node.instance != kNone && front.state().IsDuplicate(node.instance)) {
      continue;
    }
    if (listed == 4) {
      ++more;
      continue;
    }
    ++listed;
    out.stuck.push_back(
        TraceNote{node.goal, fmt::format("{} cannot select {}: {}", Name(v),
                                         GoalText(front, m), WhyNot(v, m))});
  }
  if (more > 0) {
    out.stuck.push_back(
        TraceNote{graph.node(first == 0 ? 0 : first - 1).goal,
                  fmt::format("... and {} more goals left to do", more)});
  }
  return listed + more;
}

void AbstractFleet::ExplainVehicle(uint32_t v, Deadlock& out) const {
  const GoalGraph& graph = boards_.front().graph();
  const Blackboard& b = boards_[v];
  if (const std::optional<NodeIndex> cur = b.CurrentOf(v)) {
    out.stuck.push_back(TraceNote{
        graph.node(*cur).goal,
        fmt::format("deadlock: {} has done the operation of {} and waits "
                    "for its condition",
                    Name(v), GoalText(b, *cur))});
    return;
  }
  const std::vector<NodeIndex> commits = b.Commitments(v);
  if (!commits.empty()) {
    const NodeIndex s = commits.back();  // the innermost
    if (out.committed_vehicle.empty()) {
      out.blame = graph.node(s).goal;
      out.committed_vehicle = Name(v);
    }
    out.stuck.push_back(TraceNote{
        graph.node(s).goal,
        fmt::format("deadlock: {} is committed to completion-locked {} and "
                    "may select only inside it; inside it nothing can be "
                    "selected",
                    Name(v), GoalText(b, s))});
    if (ListStuckLeaves(v, s + 1, graph.SubtreeEnd(s), out) == 0) {
      out.stuck.push_back(TraceNote{
          graph.node(s).goal,
          fmt::format("nothing inside '{}' is left to do, yet it is not "
                      "complete",
                      graph.node(s).name)});
    }
    return;
  }
  out.stuck.push_back(TraceNote{
      graph.node(0).goal,
      fmt::format("deadlock: {} is idle and can select nothing", Name(v))});
  ListStuckLeaves(v, 0, graph.size(), out);
}

// ---------------------------------------------------------------- search

Plan DeepCheckPlan(const Plan& plan) {
  Plan out = plan;
  for (Goal& goal : out.goals) goal.constraints.clear();
  return out;
}

std::vector<uint32_t> VehicleClasses(const Plan& plan, bool symmetry) {
  const auto count = static_cast<uint32_t>(plan.fleet.size());
  std::vector<uint32_t> class_of(count);
  std::vector<std::vector<std::string>> caps(count);
  for (uint32_t v = 0; v < count; ++v) {
    caps[v] = plan.fleet[v].capabilities;
    std::sort(caps[v].begin(), caps[v].end());
    caps[v].erase(std::unique(caps[v].begin(), caps[v].end()), caps[v].end());
    class_of[v] = v;
    if (!symmetry) continue;
    for (uint32_t u = 0; u < v; ++u) {
      if (caps[u] == caps[v] && plan.fleet[u].speed == plan.fleet[v].speed) {
        class_of[v] = class_of[u];
        break;
      }
    }
  }
  return class_of;
}

namespace {

// Goals some expression tells apart: any reference (the default
// condition of their parent, which names them all alike, is none).
std::vector<bool> NamedGoals(const Plan& plan) {
  const auto count = static_cast<uint32_t>(plan.goals.size());
  std::vector<bool> named(count, false);
  for (const Expr& expr : plan.exprs) {
    if (expr.kind == ExprKind::kCompleted && !expr.is_this &&
        expr.goal < count) {
      named[expr.goal] = true;
    }
  }
  return named;
}

// A leaf that may share a class: unnamed, static, not floating, no
// dependencies, completed when done, under a parent with the default
// condition.
bool MayShareClass(const Plan& plan, const std::vector<bool>& named,
                   GoalIndex g) {
  const Goal& goal = plan.goals[g];
  if (!goal.children.empty() || goal.in_template || goal.floating || named[g] ||
      goal.parent == kNone || !goal.dependencies.empty()) {
    return false;
  }
  if (!HasDefaultCondition(plan.goals[goal.parent])) return false;
  if (HasDefaultCondition(goal)) return true;
  const Expr& cond = plan.exprs[goal.condition];
  return cond.kind == ExprKind::kCompleted && cond.is_this;
}

// A class of one is no class.
void DropSingletonClasses(std::vector<uint32_t>& classes) {
  std::vector<uint32_t> size(classes.size(), 0);
  for (uint32_t c : classes) {
    if (c != kNone) ++size[c];
  }
  for (uint32_t& c : classes) {
    if (c != kNone && size[c] < 2) c = kNone;
  }
}

}  // namespace

std::vector<uint32_t> LeafClasses(const Plan& plan) {
  const auto count = static_cast<uint32_t>(plan.goals.size());
  std::vector<uint32_t> out(count, kNone);
  const std::vector<bool> named = NamedGoals(plan);
  const GoalGraph graph(plan);
  auto sidescan = [&](GoalIndex g) {
    const Operation* op = graph.OperationOf(g);
    return op != nullptr && op->kind == OpKind::kSidescan;
  };
  for (GoalIndex g = 0; g < count; ++g) {
    // Static goal g is node g (goal_graph.h); anything else is left alone.
    if (g >= graph.size() || graph.node(g).goal != g ||
        !MayShareClass(plan, named, g)) {
      continue;
    }
    const Goal& goal = plan.goals[g];
    for (GoalIndex h : plan.goals[goal.parent].children) {
      if (h >= g) break;
      if (out[h] == kNone || out[h] != h) continue;
      if (graph.node(h).rank == graph.node(g).rank &&
          graph.node(h).capabilities == graph.node(g).capabilities &&
          sidescan(h) == sidescan(g)) {
        out[g] = h;
        break;
      }
    }
    if (out[g] == kNone) out[g] = g;
  }
  DropSingletonClasses(out);
  return out;
}

namespace {

// Whether vehicle v has done nothing yet that tells it apart: idle, no
// commitments, no targets of its own.
bool Blank(const AbstractFleet& fleet, uint32_t v) {
  const Blackboard& b = fleet.board(v);
  if (b.CurrentOf(v) || !b.Commitments(v).empty()) return false;
  for (const Instance& inst : b.graph().instances()) {
    if (inst.vehicle == v) return false;
  }
  return true;
}

// Two blank vehicles of one class are interchangeable, so one starting
// goal n leads to a permutation of the state the other starting it leads
// to: the state's key is the same (AbstractFleet::Key), and only the first
// such move needs trying. Skipping the rest keeps the search's states and
// order and saves (vehicles - 1) x goals moves per state, each a copy of
// the fleet (300 identical vehicles: 136 s before). Returns true for such
// a repeat; marks the first in `tried` (class x node).
bool SymmetricMoveTried(const AbstractFleet& fleet, const Move& m,
                        const std::vector<uint32_t>& class_of,
                        std::vector<char>& tried) {
  if (m.kind != Move::Kind::kStart || !Blank(fleet, m.vehicle)) return false;
  const size_t nodes = fleet.board(0).graph().size();
  const size_t slot = static_cast<size_t>(class_of[m.vehicle]) * nodes + m.node;
  if (tried.empty()) tried.assign(fleet.vehicles() * nodes, 0);
  if (slot >= tried.size()) return false;
  if (tried[slot] != 0) return true;
  tried[slot] = 1;
  return false;
}

}  // namespace

uint64_t FleetSize(const Plan& plan) {
  return static_cast<uint64_t>(plan.fleet.size()) *
         (static_cast<uint64_t>(plan.goals.size()) + plan.fleet.size());
}

namespace {

// The breadth-first search behind Explore: the states found so far, each
// stored as the move from its parent, and the work spent rebuilding them.
class Search {
 public:
  Search(const AbstractFleet& initial, const ExploreOptions& options,
         std::vector<uint32_t> class_of, std::vector<uint32_t> leaf_class)
      : options_(options),
        class_of_(std::move(class_of)),
        leaf_class_(std::move(leaf_class)),
        initial_(initial),
        parent_fleet_(initial),
        fleet_(initial),
        next_(initial),
        // Copying or replaying a state costs about this much work. Every
        // board keeps a view of every vehicle besides its goals, and a move
        // broadcasts to every board: vehicles x (goals + vehicles).
        unit_(static_cast<uint64_t>(initial.vehicles()) *
              (static_cast<uint64_t>(initial.board(0).graph().size()) +
               initial.vehicles())),
        budget_(std::max<uint64_t>(options.state_budget, 1)) {
    seen_.emplace(initial_.Key(class_of_, leaf_class_), 0);
    entries_.push_back(Entry{kNone, Move{}, 0});
    queue_.push_back(0);
  }

  void Run(ExploreResult& result) {
    while (!queue_.empty()) {
      const uint32_t id = queue_.front();
      queue_.pop_front();
      // Checking the states left after the budget ran out costs a rebuild
      // each: at most as much work again, then the rest stay unchecked.
      if (exhausted_ && work_ >= 2 * options_.work_budget) break;
      if (options_.stop != nullptr &&
          options_.stop->load(std::memory_order_relaxed)) {
        result.stopped = true;
        break;
      }
      Build(id);
      const std::vector<Move> moves = fleet_.Moves();
      if (moves.empty()) {
        if (!fleet_.MissionComplete() &&
            result.deadlocks.size() < options_.max_deadlocks) {
          RecordDeadlock(id, result);
        }
        continue;
      }
      if (!exhausted_) Expand(id, moves, result);  // else only checked above
    }
    result.complete = !exhausted_ && !result.stopped;
    result.states = entries_.size();
  }

 private:
  struct Entry {
    uint32_t parent;
    Move move;
    uint32_t depth;
  };

  std::vector<Move> PathTo(uint32_t id) const {
    std::vector<Move> moves;
    for (uint32_t at = id; entries_[at].parent != kNone;
         at = entries_[at].parent) {
      moves.push_back(entries_[at].move);
    }
    std::reverse(moves.begin(), moves.end());
    return moves;
  }

  // Makes fleet_ state `id`. The states of one parent's children are
  // expanded one after another: the parent is rebuilt once for all of
  // them. The fleets are assigned, not constructed, so their storage is
  // reused (copying dominates).
  void Build(uint32_t id) {
    work_ += unit_;
    if (id == 0) {
      fleet_ = initial_;
      return;
    }
    const uint32_t parent = entries_[id].parent;
    if (parent != cached_id_) {
      parent_fleet_ = initial_;
      const std::vector<Move> path = PathTo(parent);
      work_ += unit_ * (path.size() + 1);
      for (const Move& m : path) parent_fleet_.Apply(m);
      cached_id_ = parent;
    }
    fleet_ = parent_fleet_;
    fleet_.Apply(entries_[id].move);
  }

  // State `id` has no move and the mission is not complete: replays it
  // with a trace and keeps it when its blame is new.
  void RecordDeadlock(uint32_t id, ExploreResult& result) {
    Deadlock d;
    d.moves = PathTo(id);
    AbstractFleet replay = initial_;
    for (const Move& m : d.moves) replay.Apply(m, &d.trace);
    replay.Explain(d);
    if (blamed_.insert(d.blame).second) {
      result.deadlocks.push_back(std::move(d));
    }
  }

  // Queues the new states one move from fleet_ (state `id`), until a
  // budget runs out.
  void Expand(uint32_t id, const std::vector<Move>& moves,
              ExploreResult& result) {
    std::vector<char> tried_blank;  // by class x node: a blank vehicle's start
    for (const Move& m : moves) {
      if (options_.symmetry &&
          SymmetricMoveTried(fleet_, m, class_of_, tried_blank)) {
        continue;
      }
      if (work_ >= options_.work_budget) {
        exhausted_ = true;
        result.work_limited = true;
        return;
      }
      work_ += unit_;
      next_ = fleet_;
      next_.Apply(m);
      ++result.transitions;
      std::string key = next_.Key(class_of_, leaf_class_);
      if (seen_.count(key) > 0) continue;
      if (entries_.size() >= budget_) {
        exhausted_ = true;
        return;
      }
      const auto child = static_cast<uint32_t>(entries_.size());
      seen_.emplace(std::move(key), child);
      entries_.push_back(Entry{id, m, entries_[id].depth + 1});
      result.depth = std::max(result.depth, entries_[id].depth + 1);
      queue_.push_back(child);
    }
  }

  const ExploreOptions& options_;
  const std::vector<uint32_t> class_of_;
  const std::vector<uint32_t> leaf_class_;
  const AbstractFleet& initial_;
  AbstractFleet parent_fleet_;
  AbstractFleet fleet_;
  AbstractFleet next_;
  const uint64_t unit_;
  const uint64_t budget_;
  std::vector<Entry> entries_;
  std::unordered_map<std::string, uint32_t, KeyHash> seen_;
  std::deque<uint32_t> queue_;
  uint32_t cached_id_ = kNone;
  uint64_t work_ = 0;
  bool exhausted_ = false;
  std::set<GoalIndex> blamed_;
};

}  // namespace

ExploreResult Explore(const Plan& plan, const ExploreOptions& options) {
  ExploreResult result;
  if (plan.fleet.empty()) {
    result.complete = true;
    return result;
  }
  if (FleetSize(plan) > options.size_limit) {
    result.too_large = true;
    return result;
  }
  const Plan abstract = DeepCheckPlan(plan);
  std::vector<uint32_t> class_of = VehicleClasses(plan, options.symmetry);
  uint32_t per_vehicle = 0;
  if (plan.targets) {
    per_vehicle =
        std::min(options.targets_per_vehicle, plan.targets->max_per_vehicle);
  }
  std::vector<uint32_t> leaf_class =
      options.goal_symmetry ? LeafClasses(abstract) : std::vector<uint32_t>{};
  const AbstractFleet initial(abstract, per_vehicle);
  Search search(initial, options, std::move(class_of), std::move(leaf_class));
  search.Run(result);
  return result;
}

Diagnostic DeadlockDiagnostic(const Plan& plan, const Deadlock& deadlock) {
  const Goal& goal = plan.goals[deadlock.blame];
  const size_t moves = deadlock.moves.size();
  std::string message;
  if (deadlock.committed_vehicle.empty()) {
    message = fmt::format(
        "lock deadlock for the declared fleet: after {} move{} no vehicle can "
        "make progress and the mission is not complete",
        moves, moves == 1 ? "" : "s");
  } else {
    message = fmt::format(
        "lock deadlock for the declared fleet: after {} move{} {} is "
        "committed to completion-locked '{}', no vehicle can make progress "
        "and the mission is not complete",
        moves, moves == 1 ? "" : "s", deadlock.committed_vehicle, goal.name);
  }
  Diagnostic d =
      MakeDiagnostic<Code::kLockDeadlock>(plan.file, goal.loc, message);
  auto note = [&](const TraceNote& n) {
    d.notes.push_back(Note{std::string(), plan.goals[n.goal].loc, n.text});
  };
  constexpr size_t kKeep = 20;  // first and last steps of a long trace
  const auto& trace = deadlock.trace;
  for (size_t i = 0; i < trace.size(); ++i) {
    if (trace.size() > 2 * kKeep + 1 && i == kKeep) {
      d.notes.push_back(
          Note{std::string(), plan.goals[0].loc,
               fmt::format("... {} more steps ...", trace.size() - 2 * kKeep)});
      i = trace.size() - kKeep - 1;
      continue;
    }
    note(trace[i]);
  }
  for (const TraceNote& n : deadlock.stuck) note(n);
  if (deadlock.committed_vehicle.empty()) {
    d.help =
        "look at the dependencies and locks of the goals named in the notes; "
        "a vehicle that can do them, or fewer locks, lets the mission finish";
  } else {
    d.help = fmt::format(
        "give the fleet another vehicle that can work inside '{}', make '{}' "
        "depend on the goals outside it that its sub-goals wait on, or drop "
        "its completion lock",
        goal.name, goal.name);
  }
  return d;
}

}  // namespace biimaps::executor
