// SPDX-License-Identifier: Apache-2.0
// The blackboard of one vehicle (docs/design.md, "Semantics"): what
// it believes about every goal and every vehicle, updated from its own
// progress, from status reports it receives, and from its predictions of
// silent vehicles, with rollback of predictions that a report contradicts.
//
// Every belief about another vehicle is a *post*: "j started X" or "j
// completed X", confirmed (reported) or predicted. Each post records what
// it relied on: the predicted completions that made its goal ready and the
// post it continues (a predicted completion continues the predicted start
// of the same goal; a predicted start continues the predicted completion
// before it). Retracting a post retracts everything that relied on it,
// transitively. Confirmed posts are never retracted. An own completion is
// retracted (rolled back: the vehicle will do the goal again) when it
// relied on a predicted completion that is retracted and the goal's
// dependencies no longer hold without it (docs/executor.md, "Posts,
// prediction and rollback").
//
// Typical loop of a vehicle (executor/agent.h does this):
//   bb.Merge(report, now)                  for each frame received
//   bb.PredictDue(now); bb.PredictIdle(now, self)
//   goal = bb.SelectGoal(self, position)   when idle; bb.Start(goal, ...)
//   bb.PredictIdle(now, vehicles)
//   bb.Finish(now)                         when the operation is done
//   frame = encoder.Next(bb.OwnStatus())   every broadcast
#ifndef BIIMAPS_EXECUTOR_BLACKBOARD_H_
#define BIIMAPS_EXECUTOR_BLACKBOARD_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "compiler/status_frame.h"
#include "executor/goal_state.h"
#include "executor/opt_selection.h"

namespace biimaps::executor {

struct BlackboardOptions {
  uint32_t self = 0;      // fleet index of the vehicle holding this board
  uint32_t vehicles = 0;  // vehicles [0, vehicles) take part; 0 = whole fleet
  bool predict = true;    // predict silent vehicles (RMM)
  // Others are predicted this many times faster than their plan speed: 1
  // is honest, 2 is the paper's "2X" test of rollback.
  double prediction_factor = 1.0;
  // After a report contradicts a predicted completion, the next one is
  // due after this share of the goal's estimated duration.
  double repredict_fraction = 0.25;
  // Each vehicle's broadcast period. Prediction assumes another vehicle
  // knows a target it did not discover once the mean time for one frame
  // to get through (this period over the share of frames this board
  // receives) has passed since this board learned of it. 0: assume every
  // vehicle knows every target at once.
  double broadcast_period_s = 0;
  // Targets reported within this many metres (horizontally) of each other
  // are one target: the instance with the lowest id stands for the group,
  // the others are duplicates (never selected, not needed by the root),
  // and a completion of any of them completes it. 0: no merging.
  double same_target_radius_m = 0;
  // How a vehicle chooses among the goals of its best effective priority
  // (for itself and when predicting others): kGreedy, the least travel
  // time; kMissionCost, the least predicted time to finish the remaining
  // work (executor/opt_selection.h). The rules are the same for both.
  SelectionPolicy selection = SelectionPolicy::kGreedy;
  // How the goal state re-evaluates on a world change or a message
  // (executor/goal_state.h): only what the change can flip, or, as the
  // reference the tests compare with, every reader.
  EvaluationMode evaluation = EvaluationMode::kDirty;
};

// Something the blackboard did; Blackboard::Describe words it as the
// paper's Figure 11 log does.
struct Event {
  enum class Kind : uint8_t {
    kExecuting,           // self started `node`
    kFinished,            // self completed `node`
    kAbandoned,           // self stopped `node` unfinished
    kDiscovered,          // self discovered target `node`
    kStatusFrom,          // merged a report from `vehicle`
    kPredictedComplete,   // predicted `vehicle` completed `node`
    kPredictedNext,       // predicted `vehicle` started `node`
    kRolledBackComplete,  // retracted a predicted completion
    kRolledBackStart,     // retracted a start (predicted, or own on a
                          // retracted prediction)
    kRolledBackOwn,       // retracted self's completion of `node`; `other`
                          // is the wrongly predicted goal it relied on
    kGaveUpForPreferred,  // self stopped `node` (a lower alternative of an
                          // or/atleast) for `other`, a leaf of a higher one
    kMissionComplete,     // the root became complete
  };
  double time = 0;
  Kind kind = Kind::kExecuting;
  uint32_t vehicle = 0;
  NodeIndex node = kNone;
  NodeIndex other = kNone;
  friend bool operator==(const Event&, const Event&) = default;
};

class Blackboard {
 public:
  // REQUIRES: plan as GoalGraph requires, options.self < vehicles <=
  // plan.fleet.size() (vehicles 0 means all). The plan must outlive it.
  Blackboard(const Plan& plan, BlackboardOptions options);
  // The same board, starting from `initial` instead of building its goal
  // state: REQUIRES initial is a GoalState of the plan (built or copied)
  // that has had no input yet. Its mode is the board's evaluation mode
  // (options.evaluation is ignored). Boards that would each build the same
  // state (the simulator's) build it once and copy it.
  Blackboard(GoalState initial, BlackboardOptions options);

  [[nodiscard]] const GoalState& state() const { return state_; }
  [[nodiscard]] const GoalGraph& graph() const { return state_.graph(); }
  [[nodiscard]] const BlackboardOptions& options() const { return options_; }
  [[nodiscard]] uint32_t vehicles() const { return options_.vehicles; }
  [[nodiscard]] bool MissionComplete() const { return state_.Complete(0); }
  // The goal vehicle v is believed to execute, if any.
  [[nodiscard]] std::optional<NodeIndex> CurrentOf(uint32_t v) const;
  // Whether that belief is a prediction.
  [[nodiscard]] bool CurrentPredicted(uint32_t v) const;
  // Changes whenever anything selection or prediction reads changes.
  [[nodiscard]] uint64_t revision() const {
    return revision_ + state_.version();
  }

  // ---- the local vehicle
  void SetWorld(uint32_t variable, double value, double now);
  void PostMessage(std::string_view type, std::string_view source, double now);
  // Starts n (from `position`); stops the current goal first.
  void Start(NodeIndex n, double now, const Vec3& position);
  // The current goal's operation finished. True when the goal is now
  // complete (reported in OwnStatus from then on); false when its
  // condition still waits (e.g. a message) or it is floating.
  bool Finish(double now);
  // Stops the current goal unfinished. With `preferred` (a leaf of a
  // higher-priority alternative, see PreferredAlternative), logs that it
  // was given up for it rather than abandoned.
  void Stop(double now, NodeIndex preferred = kNone);
  // Records an own discovery as this vehicle's next target (k = count so
  // far) and returns its first node; nullopt when max-per-vehicle targets
  // are already reported.
  std::optional<NodeIndex> AddOwnTarget(const Vec3& position, double now);
  // A known target within `radius` metres (horizontal) of `position`.
  [[nodiscard]] bool KnowsTargetNear(const Vec3& position, double radius) const;
  // What this vehicle must tell the others: its current goal, its
  // completions that stand (a rolled-back completion is no longer listed
  // until it is done again) and its targets.
  [[nodiscard]] StatusReport OwnStatus() const;
  // The ids of the goals this vehicle completed, in order, once each time
  // it completed one: append-only, so a completion that was rolled back
  // stays listed and the redone goal is listed again (the simulator counts
  // achievements, and redundancy, from this).
  [[nodiscard]] const std::vector<uint32_t>& own_completed() const {
    return own_completed_;
  }

  // ---- other vehicles
  // Merges a decoded status report received at `now`. Reports from self,
  // from vehicles not taking part, and ids this plan does not know are
  // ignored. Merging the same report twice changes nothing.
  // whole: the report lists every completion its sender has (its frame had
  // room to spare; see sim::AcousticChannel::CarriesWholeReport), so a
  // predicted completion by the sender that it does not list is refuted.
  void Merge(const StatusReport& report, double now, bool whole = false);
  // Predicts the completion of every other vehicle's current goal whose
  // estimated end is due, and what each does next (selection as it would
  // run it), in order of due time.
  void PredictDue(double now);
  // Predicts the next goal of idle vehicles with index < below (not self).
  // Simultaneous choices are serialised by fleet index: call it with
  // below = self before selecting for self, and with below = vehicles()
  // after, so every vehicle resolves ties the same way.
  void PredictIdle(double now, uint32_t below);

  // ---- selection (docs/design.md, "Selection"): the best available leaf for
  // vehicle v at `from`: a floating goal first (only for self), then highest
  // priority, lowest travel time, lowest id; respecting capabilities, execution
  // locks held by others, v's completion-lock commitments, and goals other
  // vehicles are believed to execute.
  [[nodiscard]] std::optional<NodeIndex> SelectGoal(uint32_t v,
                                                    const Vec3& from) const;
  // Whether the rules let vehicle v select n at all, whatever its priority
  // and cost: n is an available leaf and eligible for v by the same test
  // SelectGoal applies (capabilities, execution locks held by others, v's
  // completion-lock commitments unless n is floating, goals others are
  // believed to execute). The deep check (executor/explorer.h) explores
  // every such choice.
  [[nodiscard]] bool Selectable(uint32_t v, NodeIndex n) const;
  // The completion-locked goals vehicle v is committed to, outermost first.
  [[nodiscard]] std::vector<NodeIndex> Commitments(uint32_t v) const;
  // Whether self should keep executing n: still available, not lost to a
  // lower-indexed vehicle whose report claims it (or its execution lock),
  // and no PreferredAlternative.
  [[nodiscard]] bool ShouldKeep(NodeIndex n) const;
  // When self executes n inside an alternative X of an `or`/`atleast`
  // condition (GoalGraph::AlternativeGroups) and keeps it by every other
  // rule: a leaf m that self may select now (Selectable) inside another
  // alternative Y of the same condition, with Y of strictly higher
  // effective priority than X and m of higher effective priority than n.
  // The fallback's work is useless once the preferred alternative
  // completes, so self gives n up for it; ordinary work is never
  // preempted. nullopt otherwise.
  [[nodiscard]] std::optional<NodeIndex> PreferredAlternative(
      NodeIndex n) const;

  // ---- observation
  // Events since the last call, in order.
  std::vector<Event> TakeEvents();
  // "Predicting that REMUS has completed Leg 3", "executing Leg 4", ...
  [[nodiscard]] std::string Describe(const Event& event) const;
  // Every belief, one per line, in a fixed order (tests compare states).
  [[nodiscard]] std::string DebugString() const;
  // Retracted posts, own completions included.
  [[nodiscard]] uint32_t rollbacks() const { return rollbacks_; }
  // Own completions rolled back (also counted in rollbacks()).
  [[nodiscard]] uint32_t own_rollbacks() const { return own_rollbacks_; }
  [[nodiscard]] uint32_t predictions() const { return predictions_; }

 private:
  struct Post {
    bool complete;  // false: a start (own starts become completions)
    bool retractable;
    bool live;
    uint32_t vehicle;
    NodeIndex node;
    double time;
    // A start: where and when the goal began. A completion: the same for
    // the goal it completes (restored if the completion is retracted).
    double start;
    Vec3 from;
    std::vector<NodeIndex> support;    // completions it relied on
    std::vector<uint32_t> dependents;  // posts that continue it
  };
  struct Commit {
    NodeIndex node;
    uint32_t post;
  };
  struct View {
    NodeIndex current = kNone;
    uint32_t post = kNone;
    double start = 0;
    double due = 0;  // others: predicted end of current
    Vec3 from;       // where current started (estimated for others)
    Vec3 position;   // where it is when idle (estimated for others)
    uint32_t last_completion = kNone;  // latest predicted completion post
    std::vector<uint32_t> predicted_completions;  // posts, maybe dead
    uint64_t idle_revision = UINT64_MAX;  // last idle prediction tried at
    size_t idle_known = 0;                // ... with this many known targets
    uint32_t rollback_mark = UINT32_MAX;  // earliest post retracted now
    std::vector<Commit> commits;          // completion locks, outermost first
  };

  uint32_t NewPost(bool complete, uint32_t v, NodeIndex n, double time,
                   bool retractable, std::vector<NodeIndex> support,
                   uint32_t after, double start, const Vec3& from);
  void SetCurrent(uint32_t v, NodeIndex n, uint32_t post, double start,
                  const Vec3& from);
  void ClearCurrent(uint32_t v, bool to_end);
  void EnsureNodeTables();
  std::vector<NodeIndex> PredictedSupport(NodeIndex n) const;
  bool OwnTentative(NodeIndex n) const;
  void CompleteOwn(NodeIndex n, double now);
  bool RollBackOwn(uint32_t p, NodeIndex cause, double now);
  bool KeepIgnoringAlternatives(NodeIndex n) const;
  NodeIndex FindPreferred(NodeIndex n) const;
  void Settle(double now);
  void OnFlip(NodeIndex n, bool complete);
  // forced: retract whatever holds; else only if its goal is no longer
  // ready (it was queued because `cause`, a goal it relied on, was
  // un-completed).
  struct Retraction {
    uint32_t post;
    bool forced;
    NodeIndex cause = kNone;
  };
  void RetractOne(const Retraction& r, double now);
  void AssertConfirmed(NodeIndex n);
  // The node that stands for n: itself, or the same goal of the instance
  // its duplicate group merged into.
  NodeIndex CanonicalNode(NodeIndex n) const;
  void Dedupe(uint32_t instance);
  void MergeInto(uint32_t from, uint32_t into);
  void MergeCurrent(uint32_t j, std::optional<NodeIndex> c, double now);
  void RefuteUnlisted(uint32_t j, const StatusReport& report, double now);
  void PredictCompletion(uint32_t j, double now);
  void PredictNext(uint32_t j, double start, double now);
  double EstimateFor(uint32_t v, NodeIndex n, const Vec3& from) const;
  bool Eligible(uint32_t v, NodeIndex n, bool floating) const;
  // Whether vehicle v can be assumed to know target node n (see
  // BlackboardOptions::broadcast_period_s); static goals always.
  bool Knows(uint32_t v, NodeIndex n) const;
  size_t KnownTargets(uint32_t v) const;
  double ReceptionRate() const;
  void Touch(double now);
  void Learned(double now) {
    learned_at_.resize(graph().instances().size(), now);
  }
  bool CurrentForOther(uint32_t v, NodeIndex n) const;
  bool LockedForBy(uint32_t v, NodeIndex n, bool only_confirmed_lower) const;
  std::optional<NodeIndex> Best(uint32_t v, const Vec3& from,
                                const CandidateSet& set, bool floating) const;
  // SelectGoal's ordinary choice under SelectionPolicy::kMissionCost
  // (selection_opt.cc).
  std::optional<NodeIndex> BestForMission(uint32_t v, const Vec3& from) const;
  std::vector<NodeIndex> MissionCandidates(uint32_t v, const Vec3& from,
                                           uint64_t* level) const;
  [[nodiscard]] PlannerVehicle ForecastOf(uint32_t u) const;
  [[nodiscard]] bool CurrentForAnyone(NodeIndex n) const;
  void Emit(double time, Event::Kind kind, uint32_t vehicle, NodeIndex node,
            NodeIndex other = kNone);

  GoalState state_;
  BlackboardOptions options_;
  std::vector<View> views_;
  std::vector<Post> posts_;
  std::vector<std::vector<uint32_t>> goal_dependents_;  // by node
  std::vector<uint32_t> completion_post_;               // by node
  std::vector<std::vector<uint32_t>> lock_holders_;     // by node
  std::vector<uint32_t> own_post_;                      // by node
  std::vector<Retraction> retract_queue_;
  std::vector<uint32_t> own_completed_;  // every own completion, in order
  std::vector<uint32_t> own_standing_;   // ids of those not rolled back
  std::vector<ReportedTarget> own_targets_;
  std::vector<Event> events_;
  std::vector<double> learned_at_;   // by instance: when this board learned it
  std::vector<uint32_t> canonical_;  // by instance: the one standing for it
  uint64_t merged_ = 0;              // reports merged
  double clock_ = 0;                 // the latest `now` seen
  double clock_start_ = 0;
  bool clock_started_ = false;
  uint64_t revision_ = 0;
  uint32_t rollbacks_ = 0;
  uint32_t own_rollbacks_ = 0;
  uint32_t predictions_ = 0;
  // FindPreferred's last answer, valid while revision() and n are the same
  // (everything it reads bumps the revision).
  mutable uint64_t preferred_revision_ = UINT64_MAX;
  mutable NodeIndex preferred_for_ = kNone;
  mutable NodeIndex preferred_ = kNone;
  bool was_complete_ = false;
};

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_BLACKBOARD_H_
