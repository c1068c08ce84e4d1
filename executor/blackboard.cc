// SPDX-License-Identifier: Apache-2.0
// Blackboard core: posts, currents, locks, rollback and the local
// vehicle's own progress. Merging and prediction are in
// blackboard_remote.cc, selection in selection.cc.
#include "executor/blackboard.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

namespace biimaps::executor {

Blackboard::Blackboard(const Plan& plan, BlackboardOptions options)
    : Blackboard(GoalState(plan, options.evaluation), options) {}

Blackboard::Blackboard(GoalState initial, BlackboardOptions options)
    : state_(std::move(initial)), options_(options) {
  options_.evaluation = state_.mode();
  const Plan& plan = state_.graph().plan();
  const auto fleet = static_cast<uint32_t>(plan.fleet.size());
  if (options_.vehicles == 0 || options_.vehicles > fleet) {
    options_.vehicles = fleet;
  }
  if (!(options_.prediction_factor > 0)) options_.prediction_factor = 1;
  views_.resize(std::max<uint32_t>(options_.vehicles, options_.self + 1));
  for (uint32_t v = 0; v < views_.size() && v < fleet; ++v) {
    views_[v].position = plan.fleet[v].start;
    views_[v].from = plan.fleet[v].start;
  }
  EnsureNodeTables();
  was_complete_ = MissionComplete();
}

void Blackboard::EnsureNodeTables() {
  const size_t n = graph().size();
  goal_dependents_.resize(n);
  completion_post_.resize(n, kNone);
  own_post_.resize(n, kNone);
  lock_holders_.resize(n);
}

std::optional<NodeIndex> Blackboard::CurrentOf(uint32_t v) const {
  if (v >= views_.size() || views_[v].current == kNone) return std::nullopt;
  return views_[v].current;
}

bool Blackboard::CurrentPredicted(uint32_t v) const {
  return v < views_.size() && views_[v].current != kNone &&
         posts_[views_[v].post].retractable;
}

uint32_t Blackboard::NewPost(bool complete, uint32_t v, NodeIndex n,
                             double time, bool retractable,
                             std::vector<NodeIndex> support, uint32_t after,
                             double start, const Vec3& from) {
  const auto id = static_cast<uint32_t>(posts_.size());
  for (NodeIndex g : support) goal_dependents_[g].push_back(id);
  posts_.push_back(Post{complete,
                        retractable,
                        true,
                        v,
                        n,
                        time,
                        start,
                        from,
                        std::move(support),
                        {}});
  if (after != kNone) posts_[after].dependents.push_back(id);
  return id;
}

// Execution locks are held by the current goal's strict ancestors; a
// completion lock commits the vehicle (floating goals are exempt).
void Blackboard::SetCurrent(uint32_t v, NodeIndex n, uint32_t post,
                            double start, const Vec3& from) {
  ClearCurrent(v, false);
  View& view = views_[v];
  view.current = n;
  view.post = post;
  view.start = start;
  view.from = from;
  const Plan& plan = graph().plan();
  const bool floating = graph().node(n).in_floating;
  std::vector<NodeIndex> locked;
  for (NodeIndex a = graph().node(n).parent; a != kNone;
       a = graph().node(a).parent) {
    const Goal& goal = plan.goals[graph().node(a).goal];
    if (goal.execution_lock) lock_holders_[a].push_back(v);
    if (goal.completion_lock && !floating && !state_.Complete(a)) {
      locked.push_back(a);
    }
  }
  for (size_t k = locked.size(); k > 0; --k) {
    const NodeIndex a = locked[k - 1];
    const bool known =
        std::any_of(view.commits.begin(), view.commits.end(),
                    [&](const Commit& c) { return c.node == a; });
    if (!known) view.commits.push_back(Commit{a, post});
  }
  ++revision_;
}

void Blackboard::ClearCurrent(uint32_t v, bool to_end) {
  View& view = views_[v];
  if (view.current == kNone) return;
  const Plan& plan = graph().plan();
  for (NodeIndex a = graph().node(view.current).parent; a != kNone;
       a = graph().node(a).parent) {
    if (!plan.goals[graph().node(a).goal].execution_lock) continue;
    auto& holders = lock_holders_[a];
    auto it = std::find(holders.begin(), holders.end(), v);
    if (it != holders.end()) holders.erase(it);
  }
  if (to_end) {
    view.position = graph().PathOfNode(view.current, view.from).track.back();
  }
  view.current = kNone;
  view.post = kNone;
  ++revision_;
}

// Self's completion of n stands on a prediction (it may be rolled back).
bool Blackboard::OwnTentative(NodeIndex n) const {
  const uint32_t p = own_post_[n];
  return p != kNone && posts_[p].live && posts_[p].retractable;
}

// The goals whose completion makes n's dependencies, or an ancestor's,
// hold and may still be retracted: predicted ones, and self's own
// completions that themselves relied on a prediction (so a rollback
// reaches everything that depended on the wrong prediction, however
// indirectly).
std::vector<NodeIndex> Blackboard::PredictedSupport(NodeIndex n) const {
  const Plan& plan = graph().plan();
  std::vector<NodeIndex> support;
  std::vector<ExprIndex> stack;
  for (NodeIndex a = n; a != kNone; a = graph().node(a).parent) {
    const Node& node = graph().node(a);
    const uint32_t context = node.instance == kNone ? 0 : node.instance + 1;
    const Goal& goal = plan.goals[node.goal];
    stack.assign(goal.dependencies.begin(), goal.dependencies.end());
    while (!stack.empty()) {
      const Expr& e = plan.exprs[stack.back()];
      stack.pop_back();
      stack.insert(stack.end(), e.children.begin(), e.children.end());
      if (e.kind != ExprKind::kCompleted || e.is_this) continue;
      const NodeIndex m = graph().NodeOf(e.goal, context);
      if (m != kNone && (state_.Predicted(m) || OwnTentative(m))) {
        support.push_back(m);
      }
    }
  }
  std::sort(support.begin(), support.end());
  support.erase(std::unique(support.begin(), support.end()), support.end());
  return support;
}

// Drains completion changes and the retraction queue until both are
// empty: a retraction can un-complete goals, whose dependents are then
// retracted in turn.
void Blackboard::Settle(double now) {
  for (;;) {
    for (const auto& [n, complete] : state_.TakeFlips()) OnFlip(n, complete);
    if (retract_queue_.empty()) break;
    const Retraction r = retract_queue_.back();
    retract_queue_.pop_back();
    RetractOne(r, now);
  }
  for (View& view : views_) view.rollback_mark = UINT32_MAX;
  const bool complete = MissionComplete();
  if (complete != was_complete_) {
    was_complete_ = complete;
    if (complete) Emit(now, Event::Kind::kMissionComplete, options_.self, 0);
  }
}

void Blackboard::OnFlip(NodeIndex n, bool complete) {
  ++revision_;
  if (!complete) {
    for (uint32_t q : goal_dependents_[n]) {
      if (posts_[q].live && posts_[q].retractable) {
        retract_queue_.push_back({q, false, n});
      }
    }
    return;
  }
  for (View& view : views_) {
    std::erase_if(view.commits, [n](const Commit& c) { return c.node == n; });
  }
  const uint32_t self = options_.self;
  if (views_[self].current == n && state_.Complete(n, kConfirmed) &&
      state_.assertion(n) == Assertion::kNone) {
    // Self's goal met its condition (a message, ...) before its operation
    // ended: self completed it.
    state_.SetAssertion(n, Assertion::kConfirmed);
    CompleteOwn(n, clock_);
  }
  for (uint32_t u = 0; u < views_.size(); ++u) {
    if (u == options_.self || views_[u].current != n) continue;
    // Someone else completed what u was believed to be doing.
    if (posts_[views_[u].post].retractable) {
      retract_queue_.push_back({views_[u].post, true});
    } else {
      ClearCurrent(u, true);
    }
  }
}

void Blackboard::RetractOne(const Retraction& r, double now) {
  const uint32_t p = r.post;
  const bool forced = r.forced;
  if (!posts_[p].live || !posts_[p].retractable) return;
  const Post& post = posts_[p];
  if (post.complete && post.vehicle == options_.self) {
    RollBackOwn(p, r.cause, now);
    return;
  }
  // A start queued because a goal it relied on was un-completed stands
  // while its goal is still ready (an `or` met another way).
  if (!forced && !post.complete && state_.Enabled(post.node)) return;
  posts_[p].live = false;
  ++rollbacks_;
  ++revision_;
  const uint32_t v = post.vehicle;
  const NodeIndex n = post.node;
  if (v != options_.self && p < views_[v].rollback_mark) {
    // Back to where it was before the earliest retracted belief.
    views_[v].rollback_mark = p;
    views_[v].position = post.from;
  }
  Emit(now,
       post.complete ? Event::Kind::kRolledBackComplete
                     : Event::Kind::kRolledBackStart,
       v, n);
  if (post.complete) {
    for (NodeIndex m : {n, CanonicalNode(n)}) {
      if (completion_post_[m] != p) continue;
      completion_post_[m] = kNone;
      if (state_.assertion(m) == Assertion::kPredicted) {
        state_.SetAssertion(m, Assertion::kNone);
      }
    }
    if (views_[v].last_completion == p) views_[v].last_completion = kNone;
  } else {
    if (views_[v].post == p) ClearCurrent(v, false);
    std::erase_if(views_[v].commits,
                  [p](const Commit& c) { return c.post == p; });
  }
  for (uint32_t d : posts_[p].dependents) retract_queue_.push_back({d, true});
}

// Self's completion of the goal of post p relied on `cause`, which is no
// longer complete. Only the goal's dependencies are asked (a constraint
// false now does not undo work done while it held); a goal whose own
// condition still holds without self's work (a message) stays complete.
// Returns whether the completion was rolled back.
bool Blackboard::RollBackOwn(uint32_t p, NodeIndex cause, double now) {
  const NodeIndex n = posts_[p].node;
  if (state_.DependenciesHold(n)) return false;
  const bool op_done = state_.OpDone(n);
  state_.SetAssertion(n, Assertion::kNone);
  state_.ClearOpDone(n);
  if (state_.Complete(n, kConfirmed)) {
    if (op_done) state_.SetOpDone(n);
    state_.SetAssertion(n, Assertion::kConfirmed);
    return false;
  }
  posts_[p].live = false;
  own_post_[n] = kNone;
  const uint32_t id = graph().node(n).id;
  auto it = std::find(own_standing_.begin(), own_standing_.end(), id);
  if (it != own_standing_.end()) own_standing_.erase(it);
  ++rollbacks_;
  ++own_rollbacks_;
  ++revision_;
  Emit(now, Event::Kind::kRolledBackOwn, options_.self, n, cause);
  return true;
}

// The goal of self's current post is complete: the post becomes self's
// completion, retractable while it stands on a prediction.
void Blackboard::CompleteOwn(NodeIndex n, double now) {
  const uint32_t self = options_.self;
  const uint32_t p = views_[self].post;
  posts_[p].complete = true;
  own_post_[n] = p;
  const uint32_t id = graph().node(n).id;
  own_completed_.push_back(id);
  own_standing_.push_back(id);
  ClearCurrent(self, true);
  Emit(now, Event::Kind::kFinished, self, n);
}

void Blackboard::Emit(double time, Event::Kind kind, uint32_t vehicle,
                      NodeIndex node, NodeIndex other) {
  events_.push_back(Event{time, kind, vehicle, node, other});
}

std::vector<Event> Blackboard::TakeEvents() {
  std::vector<Event> out;
  out.swap(events_);
  return out;
}

// ---------------------------------------------------------- local vehicle

void Blackboard::SetWorld(uint32_t variable, double value, double now) {
  Touch(now);
  state_.SetWorld(variable, value);
  Settle(now);
}

void Blackboard::PostMessage(std::string_view type, std::string_view source,
                             double now) {
  Touch(now);
  state_.PostMessage(type, source);
  Settle(now);
}

void Blackboard::Start(NodeIndex n, double now, const Vec3& position) {
  Touch(now);
  const uint32_t self = options_.self;
  if (views_[self].current != kNone) {
    posts_[views_[self].post].live = false;
    ClearCurrent(self, false);
  }
  std::vector<NodeIndex> support = PredictedSupport(n);
  const bool tentative = !support.empty();
  const uint32_t post = NewPost(false, self, n, now, tentative,
                                std::move(support), kNone, now, position);
  views_[self].position = position;
  SetCurrent(self, n, post, now, position);
  Emit(now, Event::Kind::kExecuting, self, n);
  Settle(now);
}

bool Blackboard::Finish(double now) {
  const uint32_t self = options_.self;
  View& view = views_[self];
  if (view.current == kNone) return false;
  const NodeIndex n = view.current;
  state_.SetOpDone(n);
  if (!state_.Complete(n, kConfirmed)) {
    Settle(now);
    return false;
  }
  AssertConfirmed(n);
  CompleteOwn(n, now);
  Settle(now);
  return true;
}

void Blackboard::Stop(double now, NodeIndex preferred) {
  const uint32_t self = options_.self;
  View& view = views_[self];
  if (view.current == kNone) return;
  const NodeIndex n = view.current;
  posts_[view.post].live = false;
  ClearCurrent(self, false);
  if (preferred != kNone) {
    Emit(now, Event::Kind::kGaveUpForPreferred, self, n, preferred);
  } else {
    Emit(now, Event::Kind::kAbandoned, self, n);
  }
  Settle(now);
}

std::optional<NodeIndex> Blackboard::AddOwnTarget(const Vec3& position,
                                                  double now) {
  const uint32_t self = options_.self;
  const auto k = static_cast<uint32_t>(own_targets_.size());
  if (!graph().ValidBlock(self, k) || graph().FindInstance(self, k)) {
    return std::nullopt;
  }
  Touch(now);
  const uint32_t index = state_.Instantiate(self, k, position);
  Learned(now);
  EnsureNodeTables();
  Dedupe(index);
  own_targets_.push_back(ReportedTarget{k, position});
  const NodeIndex first = graph().instances()[index].first;
  Emit(now, Event::Kind::kDiscovered, self, first);
  ++revision_;
  Settle(now);
  return first;
}

bool Blackboard::KnowsTargetNear(const Vec3& position, double radius) const {
  for (const Instance& inst : graph().instances()) {
    if (HorizontalDistance(inst.position, position) <= radius) return true;
  }
  return false;
}

StatusReport Blackboard::OwnStatus() const {
  StatusReport report;
  report.sender_index = options_.self;
  const View& view = views_[options_.self];
  if (view.current != kNone)
    report.current_goal_id = graph().node(view.current).id;
  report.completed_ids = own_standing_;
  report.targets = own_targets_;
  return report;
}

// ------------------------------------------------------------ observation

std::string Blackboard::Describe(const Event& event) const {
  const Plan& plan = graph().plan();
  const std::string who = event.vehicle < plan.fleet.size()
                              ? plan.fleet[event.vehicle].name
                              : fmt::format("vehicle {}", event.vehicle);
  auto name = [&](NodeIndex n) {
    return n < graph().size() ? graph().node(n).name : std::string();
  };
  const std::string what = name(event.node);
  switch (event.kind) {
    case Event::Kind::kExecuting:
      return fmt::format("executing {}", what);
    case Event::Kind::kFinished:
      return fmt::format("finished {}", what);
    case Event::Kind::kAbandoned:
      return fmt::format("abandoned {}", what);
    case Event::Kind::kDiscovered:
      return fmt::format("discovered {}", what);
    case Event::Kind::kStatusFrom:
      return fmt::format("Got a status update from: {}", who);
    case Event::Kind::kPredictedComplete:
      return fmt::format("Predicting that {} has completed {}", who, what);
    case Event::Kind::kPredictedNext:
      return fmt::format("Predicting that {} will next do goal {}", who, what);
    case Event::Kind::kRolledBackComplete:
      return fmt::format("Rolling back: {} has not completed {}", who, what);
    case Event::Kind::kRolledBackStart:
      if (event.vehicle == options_.self) {
        return fmt::format(
            "Rolling back: stopped {} (it relied on a wrong "
            "prediction)",
            what);
      }
      return fmt::format("Rolling back: {} is not doing {}", who, what);
    case Event::Kind::kRolledBackOwn:
      if (event.other == kNone) {
        return fmt::format(
            "Rolling back: own completion of {} (it relied on a wrong "
            "prediction)",
            what);
      }
      return fmt::format(
          "Rolling back: own completion of {} (it relied on {}, wrongly "
          "believed complete)",
          what, name(event.other));
    case Event::Kind::kGaveUpForPreferred:
      return fmt::format("giving up {} for {} (preferred alternative)", what,
                         name(event.other));
    case Event::Kind::kMissionComplete:
      return "mission complete";
  }
  return "";
}

std::string Blackboard::DebugString() const {
  std::string out;
  for (NodeIndex n = 0; n < graph().size(); ++n) {
    const Node& node = graph().node(n);
    const bool duplicate =
        node.instance != kNone && state_.IsDuplicate(node.instance);
    const char* status = duplicate             ? "duplicate"
                         : state_.Predicted(n) ? "predicted"
                         : state_.Complete(n)  ? "complete"
                         : !state_.Needed(n)   ? "unneeded"
                         : !state_.Enabled(n)  ? "locked"
                         : state_.Available(n) ? "ready"
                                               : "pending";
    out += fmt::format("goal {} '{}': {}{}\n", node.id, node.name, status,
                       state_.OpDone(n) ? " op-done" : "");
  }
  for (uint32_t v = 0; v < views_.size(); ++v) {
    const View& view = views_[v];
    out += fmt::format("vehicle {}: ", v);
    if (view.current == kNone) {
      out += "idle";
    } else {
      out += fmt::format(
          "current '{}' {} due {:.3f}", graph().node(view.current).name,
          posts_[view.post].retractable ? "predicted" : "confirmed", view.due);
    }
    for (const Commit& c : view.commits) {
      out += fmt::format(" committed '{}'", graph().node(c.node).name);
    }
    out += fmt::format(" at ({:.3f},{:.3f},{:.3f})\n", view.position.x,
                       view.position.y, view.position.z);
  }
  return out;
}

}  // namespace biimaps::executor
