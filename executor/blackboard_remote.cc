// SPDX-License-Identifier: Apache-2.0
// Other vehicles: merging their status reports and predicting them while
// they are silent (the paper's use of RMM), with rollback when a report
// contradicts a prediction.
#include <algorithm>
#include <limits>

#include "executor/blackboard.h"

namespace biimaps::executor {

double Blackboard::EstimateFor(uint32_t v, NodeIndex n,
                               const Vec3& from) const {
  const double speed = graph().plan().fleet[v].speed;
  if (!(speed > 0)) return std::numeric_limits<double>::infinity();
  return EstimateDuration(graph().PathOfNode(n, from), from, speed);
}

void Blackboard::AssertConfirmed(NodeIndex n) {
  const NodeIndex canonical = CanonicalNode(n);
  if (canonical != n) AssertConfirmed(canonical);  // one level: canonical
  if (state_.assertion(n) == Assertion::kConfirmed) return;
  if (completion_post_[n] != kNone) {
    posts_[completion_post_[n]].retractable = false;  // the prediction held
    completion_post_[n] = kNone;
  }
  state_.SetAssertion(n, Assertion::kConfirmed);
  ++revision_;
}

NodeIndex Blackboard::CanonicalNode(NodeIndex n) const {
  const uint32_t inst = graph().node(n).instance;
  if (inst == kNone || inst >= canonical_.size() || canonical_[inst] == inst) {
    return n;
  }
  const auto& instances = graph().instances();
  return instances[canonical_[inst]].first + (n - instances[inst].first);
}

// A new instance joins the canonical instances within the radius; the
// lowest id among them stands for all (every board agrees once it knows
// the same targets, whatever order they arrived in).
void Blackboard::Dedupe(uint32_t instance) {
  canonical_.resize(graph().instances().size());
  canonical_[instance] = instance;
  if (options_.same_target_radius_m <= 0) return;
  const auto& instances = graph().instances();
  std::vector<uint32_t> group = {instance};
  for (uint32_t z = 0; z < instances.size(); ++z) {
    if (z == instance || canonical_[z] != z) continue;
    if (HorizontalDistance(instances[z].position,
                           instances[instance].position) <=
        options_.same_target_radius_m) {
      group.push_back(z);
    }
  }
  uint32_t keep = group.front();
  for (uint32_t z : group) {
    if (graph().node(instances[z].first).id <
        graph().node(instances[keep].first).id) {
      keep = z;
    }
  }
  for (uint32_t z : group) {
    if (z != keep) MergeInto(z, keep);
  }
}

void Blackboard::MergeInto(uint32_t from, uint32_t into) {
  for (uint32_t& c : canonical_) {
    if (c == from) c = into;
  }
  state_.SetDuplicate(from);
  const auto& instances = graph().instances();
  const NodeIndex a = instances[from].first;
  const NodeIndex b = instances[into].first;
  for (NodeIndex o = 0; a + o < graph().SubtreeEnd(a); ++o) {
    if (state_.OpDone(a + o)) state_.SetOpDone(b + o);
    if (state_.assertion(a + o) == Assertion::kConfirmed) {
      AssertConfirmed(b + o);
    } else if (state_.assertion(a + o) == Assertion::kPredicted &&
               state_.assertion(b + o) == Assertion::kNone) {
      completion_post_[b + o] = completion_post_[a + o];
      state_.SetAssertion(b + o, Assertion::kPredicted);
    }
  }
  ++revision_;
}

void Blackboard::Touch(double now) {
  if (!clock_started_) {
    clock_started_ = true;
    clock_start_ = now;
  }
  clock_ = std::max(clock_, now);
}

double Blackboard::ReceptionRate() const {
  const double others = static_cast<double>(options_.vehicles) - 1;
  if (others <= 0 || options_.broadcast_period_s <= 0) return 1;
  const double expected =
      (clock_ - clock_start_) / options_.broadcast_period_s * others;
  if (expected < 1) return 1;  // no evidence yet
  return std::clamp(static_cast<double>(merged_) / expected, 0.05, 1.0);
}

bool Blackboard::Knows(uint32_t v, NodeIndex n) const {
  const uint32_t inst = graph().node(n).instance;
  if (inst == kNone || options_.broadcast_period_s <= 0) return true;
  if (graph().instances()[inst].vehicle == v) return true;
  const double delay = options_.broadcast_period_s / ReceptionRate();
  return clock_ - learned_at_[inst] >= delay;
}

size_t Blackboard::KnownTargets(uint32_t v) const {
  size_t known = 0;
  for (const Instance& inst : graph().instances()) {
    if (Knows(v, inst.first)) ++known;
  }
  return known;
}

void Blackboard::Merge(const StatusReport& report, double now, bool whole) {
  const uint32_t j = report.sender_index;
  if (j == options_.self || j >= options_.vehicles) return;
  Touch(now);
  ++merged_;
  Emit(now, Event::Kind::kStatusFrom, j, kNone);
  for (const ReportedTarget& t : report.targets) {
    if (!graph().ValidBlock(j, t.k) || graph().FindInstance(j, t.k)) continue;
    const uint32_t index = state_.Instantiate(j, t.k, t.position);
    Learned(now);
    EnsureNodeTables();
    Dedupe(index);
    ++revision_;
  }
  for (uint32_t id : report.completed_ids) {
    if (auto n = graph().FindId(id)) AssertConfirmed(*n);
  }
  Settle(now);
  if (whole) RefuteUnlisted(j, report, now);
  std::optional<NodeIndex> current;
  if (report.current_goal_id) {
    current = graph().FindId(*report.current_goal_id);
    if (!current) return;  // a goal we cannot know yet: keep what we have
  }
  MergeCurrent(j, current, now);
  Settle(now);
}

// j says it executes c (or nothing). A predicted completion of c by j is
// contradicted; a predicted start of anything else is too.
void Blackboard::MergeCurrent(uint32_t j, std::optional<NodeIndex> c,
                              double now) {
  View& view = views_[j];
  uint32_t contradicted = kNone;  // the predicted completion j refutes
  if (c && completion_post_[*c] != kNone) {
    const uint32_t cp = completion_post_[*c];
    if (posts_[cp].live && posts_[cp].retractable && posts_[cp].vehicle == j) {
      retract_queue_.push_back({cp, true});
      Settle(now);
      contradicted = cp;
    }
  }
  if (c && view.current == *c) {
    posts_[view.post].retractable = false;  // the start is a fact now
    return;
  }
  if (view.current != kNone) {
    if (posts_[view.post].retractable) {
      retract_queue_.push_back({view.post, true});
      Settle(now);
    } else {
      ClearCurrent(j, true);
    }
  }
  if (!c) {
    view.idle_revision = revision();  // do not re-predict until news
    view.idle_known = KnownTargets(j);
    return;
  }
  const double f = options_.prediction_factor;
  if (contradicted != kNone) {
    // Still at it since it began: predict again after a share of the
    // goal's estimated duration.
    const double start = posts_[contradicted].start;
    const Vec3 from = posts_[contradicted].from;
    const uint32_t post =
        NewPost(false, j, *c, now, false, {}, kNone, start, from);
    SetCurrent(j, *c, post, start, from);
    view.due = now + options_.repredict_fraction * EstimateFor(j, *c, from) / f;
    return;
  }
  const uint32_t post =
      NewPost(false, j, *c, now, false, {}, kNone, now, view.position);
  SetCurrent(j, *c, post, now, view.position);
  view.due = now + EstimateFor(j, *c, view.position) / f;
}

// j's whole report does not list a completion predicted for it: it never
// completed that goal (it gave it up, or is late and says so below).
void Blackboard::RefuteUnlisted(uint32_t j, const StatusReport& report,
                                double now) {
  auto& predicted = views_[j].predicted_completions;
  std::erase_if(predicted, [&](uint32_t p) {
    return !posts_[p].live || !posts_[p].retractable;
  });
  for (uint32_t p : predicted) {
    const uint32_t id = graph().node(posts_[p].node).id;
    if (std::find(report.completed_ids.begin(), report.completed_ids.end(),
                  id) == report.completed_ids.end()) {
      retract_queue_.push_back({p, true});
    }
  }
  Settle(now);
}

void Blackboard::PredictDue(double now) {
  if (!options_.predict) return;
  Touch(now);
  const size_t limit = (graph().size() + 1) * views_.size() + 16;
  for (size_t guard = 0; guard < limit; ++guard) {
    uint32_t next = kNone;
    for (uint32_t j = 0; j < options_.vehicles; ++j) {
      const View& view = views_[j];
      if (j == options_.self || view.current == kNone) continue;
      if (graph().node(view.current).in_floating || view.due > now) continue;
      if (next == kNone || view.due < views_[next].due) next = j;
    }
    if (next == kNone) return;
    const double due = views_[next].due;
    PredictCompletion(next, now);
    Settle(now);
    PredictNext(next, due, now);
    Settle(now);
  }
}

void Blackboard::PredictIdle(double now, uint32_t below) {
  if (!options_.predict) return;
  Touch(now);
  below = std::min(below, options_.vehicles);
  for (uint32_t j = 0; j < below; ++j) {
    if (j == options_.self || views_[j].current != kNone) continue;
    // Nothing j could choose from has changed since the last try.
    const uint64_t rev = revision();
    const size_t known = KnownTargets(j);
    if (views_[j].idle_revision == rev && views_[j].idle_known == known) {
      continue;
    }
    views_[j].idle_revision = rev;
    views_[j].idle_known = known;
    PredictNext(j, now, now);
    Settle(now);
  }
}

void Blackboard::PredictCompletion(uint32_t j, double now) {
  View& view = views_[j];
  const NodeIndex n = view.current;
  const uint32_t start = view.post;
  const uint32_t after = posts_[start].retractable ? start : kNone;
  const double began = view.start;
  const Vec3 from = view.from;
  ClearCurrent(j, true);
  uint32_t cp = kNone;
  if (!state_.Complete(n)) {
    cp = NewPost(true, j, n, view.due, true, {}, after, began, from);
    for (NodeIndex m : {n, CanonicalNode(n)}) {
      if (state_.assertion(m) != Assertion::kNone) continue;
      completion_post_[m] = cp;
      state_.SetAssertion(m, Assertion::kPredicted);
    }
  }
  view.last_completion = cp;
  if (cp != kNone) view.predicted_completions.push_back(cp);
  ++predictions_;
  Emit(now, Event::Kind::kPredictedComplete, j, n);
}

void Blackboard::PredictNext(uint32_t j, double start, double now) {
  View& view = views_[j];
  const std::optional<NodeIndex> n = SelectGoal(j, view.position);
  if (!n) return;
  const uint32_t post = NewPost(false, j, *n, start, true, PredictedSupport(*n),
                                view.last_completion, start, view.position);
  SetCurrent(j, *n, post, start, view.position);
  view.due =
      start + EstimateFor(j, *n, view.position) / options_.prediction_factor;
  ++predictions_;
  Emit(now, Event::Kind::kPredictedNext, j, *n);
}

}  // namespace biimaps::executor
