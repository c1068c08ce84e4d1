// SPDX-License-Identifier: Apache-2.0
// One test per rule of docs/design.md, "Semantics", on small plans built by the
// front end.
#include "executor/blackboard.h"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

#include "executor/agent.h"
#include "executor/goal_state.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor {
namespace {

using testing::ParseClean;
using testing::Waypoint;

std::string Fleet2() {
  return "<fleet>"
         "<vehicle name=\"A\" id=\"1\" speed=\"1\"/>"
         "<vehicle name=\"B\" id=\"2\" speed=\"1\"/>"
         "</fleet>";
}

std::string PlanXml(std::string_view body, std::string_view before = "") {
  return "<plan name=\"t\" format=\"1\">" + std::string(before) + Fleet2() +
         "<goal name=\"Mission\">" + std::string(body) + "</goal></plan>";
}

std::string NameOf(const Blackboard& bb, std::optional<NodeIndex> n) {
  return n ? bb.graph().node(*n).name : "(none)";
}

NodeIndex Find(const Blackboard& bb, std::string_view name) {
  for (NodeIndex n = 0; n < bb.graph().size(); ++n) {
    if (bb.graph().node(n).name == name) return n;
  }
  ADD_FAILURE() << "no goal " << name;
  return 0;
}

StatusReport Report(uint32_t sender, std::optional<uint32_t> current,
                    std::vector<uint32_t> completed = {},
                    std::vector<ReportedTarget> targets = {}) {
  StatusReport r;
  r.sender_index = sender;
  r.current_goal_id = current;
  r.completed_ids = std::move(completed);
  r.targets = std::move(targets);
  return r;
}

std::vector<std::string> Described(Blackboard& bb) {
  std::vector<std::string> out;
  for (const Event& e : bb.TakeEvents()) out.push_back(bb.Describe(e));
  return out;
}

// Mission 0, S 1, L1 2, L2 3, G 4.
std::string LockPlan(std::string_view lock_attributes, int g_priority) {
  return PlanXml(
      "<goal name=\"S\" " + std::string(lock_attributes) + ">" +
      Waypoint("L1", 10, 0) + Waypoint("L2", 20, 0) + "</goal>" +
      Waypoint("G", 100, 0, "priority=\"" + std::to_string(g_priority) + "\""));
}

TEST(BlackboardTest, ExecutionLockExcludesOthersWhileHeld) {
  Plan plan = ParseClean(LockPlan("execution-lock=\"true\"", 4));
  Blackboard b(plan, {.self = 1, .predict = false});
  EXPECT_EQ(NameOf(b, b.SelectGoal(1, {})), "L1");
  b.Merge(Report(0, 2), 0);  // A executes L1: all of S is locked for B
  EXPECT_EQ(NameOf(b, b.SelectGoal(1, {})), "G");
  EXPECT_EQ(NameOf(b, b.SelectGoal(0, {20, 0, 0})), "L2");  // not for A
  b.Merge(Report(0, std::nullopt, {2}), 5);  // A done with L1, now idle
  EXPECT_EQ(NameOf(b, b.SelectGoal(1, {})), "L2");
}

TEST(BlackboardTest, CompletionLockCommitsTheVehicleUntilComplete) {
  Plan plan = ParseClean(LockPlan("completion-lock=\"true\"", 9));
  Blackboard a(plan, {.self = 0, .predict = false});
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "G");  // priority 9 wins
  a.Start(Find(a, "L1"), 0, {});
  ASSERT_TRUE(a.Finish(10));
  // Committed to S: L2 before G despite G's priority.
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {10, 0, 0})), "L2");
  a.Start(Find(a, "L2"), 10, {10, 0, 0});
  ASSERT_TRUE(a.Finish(20));
  EXPECT_TRUE(a.state().Complete(Find(a, "S")));
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {20, 0, 0})), "G");  // released
  // Another vehicle is not bound by A's commitment.
  Blackboard b(plan, {.self = 1, .predict = false});
  b.Merge(Report(0, 2), 0);
  EXPECT_EQ(NameOf(b, b.SelectGoal(1, {})), "G");
}

TEST(BlackboardTest, CommittedVehicleWaitsRatherThanLeaving) {
  Plan plan = ParseClean(LockPlan("completion-lock=\"true\"", 9));
  Blackboard a(plan, {.self = 0, .predict = false});
  a.Start(Find(a, "L1"), 0, {});
  ASSERT_TRUE(a.Finish(10));
  a.Merge(Report(1, 3), 11);  // B took L2
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {10, 0, 0})), "(none)");
}

std::string LeakPlan() {
  return PlanXml("<goal name=\"S\" completion-lock=\"true\">" +
                     Waypoint("L1", 10, 0) + Waypoint("L2", 20, 0) + "</goal>" +
                     "<goal name=\"Leak\" floating=\"true\" priority=\"10\">"
                     "<constraint><var name=\"leak\" op=\"eq\" value=\"true\"/>"
                     "</constraint><operation><surface/></operation></goal>",
                 "<world><variable name=\"leak\" type=\"bool\" "
                 "source=\"leak-detector\"/></world>");
}

TEST(BlackboardTest, FloatingGoalPreemptsAndReleases) {
  Plan plan = ParseClean(LeakPlan());
  Agent agent(plan, {.self = 0, .vehicles = 1});
  Blackboard& b = agent.board();
  EXPECT_EQ(NameOf(b, agent.Decide(0, {})), "L1");
  b.SetWorld(0, 1, 3);  // leak: preempts, although committed to S
  EXPECT_EQ(NameOf(b, agent.Decide(3, {3, 0, 0})), "Leak");
  EXPECT_FALSE(agent.OperationDone(5));  // surfaced; runs while it leaks
  EXPECT_EQ(NameOf(b, agent.Decide(6, {3, 0, 0})), "Leak");
  b.SetWorld(0, 0, 7);  // fixed: released, back inside S
  EXPECT_EQ(NameOf(b, agent.Decide(7, {3, 0, 0})), "L1");
  EXPECT_EQ(Described(b), (std::vector<std::string>{
                              "executing L1", "abandoned L1", "executing Leak",
                              "abandoned Leak", "executing L1"}));
  EXPECT_FALSE(b.state().Complete(Find(b, "Leak")));
}

// Mission 0, A 1, B 2 (depends on A), C 3 (depends on B), D 4.
std::string ChainPlan() {
  return PlanXml(Waypoint("A", 10, 0) +
                 Waypoint("B", 20, 0, "", "<dependency ref=\"A\"/>") +
                 Waypoint("C", 30, 0, "", "<dependency ref=\"B\"/>") +
                 Waypoint("D", -50, 0, "priority=\"1\""));
}

TEST(BlackboardTest, RollbackCascadesThroughTwoLevelsOfDependents) {
  Plan plan = ParseClean(ChainPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, 1), 0);  // B executes A, due at 10
  a.PredictDue(10);          // A done, then B (needs A)
  a.PredictDue(20);          // B done, then C (needs B)
  EXPECT_TRUE(a.state().Predicted(Find(a, "B")));
  EXPECT_EQ(NameOf(a, a.CurrentOf(1)), "C");
  // Own work that relied on the predictions: A starts D... no, C is taken;
  // nothing else depends on them, so A picks D.
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "D");
  Described(a);
  a.Merge(Report(1, 1), 21);  // B is still on A
  EXPECT_EQ(Described(a), (std::vector<std::string>{
                              "Got a status update from: B",
                              "Rolling back: B has not completed A",
                              "Rolling back: B is not doing B",
                              "Rolling back: B has not completed B",
                              "Rolling back: B is not doing C",
                          }));
  for (const char* g : {"A", "B", "C"}) {
    EXPECT_FALSE(a.state().Complete(Find(a, g))) << g;
  }
  EXPECT_EQ(NameOf(a, a.CurrentOf(1)), "A");
  EXPECT_FALSE(a.CurrentPredicted(1));
  EXPECT_EQ(a.rollbacks(), 4u);
}

TEST(BlackboardTest, OwnStartOnAWrongPredictionIsRolledBack) {
  Plan plan = ParseClean(ChainPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, 1), 0);
  a.PredictDue(10);                           // B done with A, predicted on B
  a.Merge(Report(1, std::nullopt, {1}), 11);  // actually: A done, idle
  EXPECT_TRUE(a.state().Complete(Find(a, "A"), kConfirmed));
  // A starts B itself, relying on nothing predicted: it stands.
  a.Start(Find(a, "B"), 11, {});
  a.Merge(Report(1, 1), 12);  // a stale contradiction changes nothing
  EXPECT_TRUE(a.state().Complete(Find(a, "A")));
  EXPECT_EQ(NameOf(a, a.CurrentOf(0)), "B");
}

TEST(BlackboardTest, OwnStartRelyingOnAPredictionRollsBack) {
  // Mission 0, A 1, B 2 (depends on A), C 3 (priority 6, next to A).
  Plan plan =
      ParseClean(PlanXml(Waypoint("A", 10, 0) +
                         Waypoint("B", 20, 0, "", "<dependency ref=\"A\"/>") +
                         Waypoint("C", 12, 0, "priority=\"6\"")));
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, 1), 0);  // B executes A, due at 10
  a.PredictDue(10);          // A done; B's next: C (priority 6)
  EXPECT_EQ(NameOf(a, a.CurrentOf(1)), "C");
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "B");  // ready only by prediction
  a.Start(Find(a, "B"), 10, {});
  Described(a);
  a.Merge(Report(1, 1), 11);  // B is still on A
  EXPECT_EQ(Described(a),
            (std::vector<std::string>{
                "Got a status update from: B",
                "Rolling back: B has not completed A",
                "Rolling back: stopped B (it relied on a wrong prediction)",
                "Rolling back: B is not doing C",
            }));
  EXPECT_EQ(NameOf(a, a.CurrentOf(0)), "(none)");
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "C");
}

TEST(BlackboardTest, ConfirmedCompletionsAreNeverRetracted) {
  Plan plan = ParseClean(ChainPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, 1), 0);
  a.PredictDue(10);  // predicted: A complete
  EXPECT_TRUE(a.state().Predicted(Find(a, "A")));
  a.Merge(Report(1, 2, {1}), 11);  // confirmed: A complete, B current
  EXPECT_TRUE(a.state().Complete(Find(a, "A"), kConfirmed));
  a.Merge(Report(1, 1), 12);  // a report that says A again (stale, lost
                              // order): the confirmed completion stands
  EXPECT_TRUE(a.state().Complete(Find(a, "A"), kConfirmed));
  EXPECT_FALSE(a.state().Predicted(Find(a, "A")));
  EXPECT_EQ(a.rollbacks(), 0u);
}

std::string TargetPlan() {
  return "<plan name=\"t\" format=\"1\"><fleet>"
         "<vehicle name=\"A\" id=\"1\" speed=\"1\" capabilities=\"sidescan\"/>"
         "<vehicle name=\"B\" id=\"2\" speed=\"1\" "
         "capabilities=\"camera hover\"/></fleet>"
         "<targets max-per-vehicle=\"4\" priority=\"10\">"
         "<goal name=\"Target\">"
         "<goal name=\"Approach\"><operation><waypoint><request><coordinate "
         "ref=\"target\"/></request></waypoint></operation></goal>"
         "<goal name=\"Look\"><dependency ref=\"Approach\"/><operation>"
         "<inspect duration=\"5\"/></operation></goal>"
         "</goal></targets>"
         "<goal name=\"Mission\">" +
         Waypoint("W", 5, 5) + "</goal></plan>";
}

TEST(BlackboardTest, IdBlocksOfTwoVehiclesNeverCollide) {
  Plan plan = ParseClean(TargetPlan());
  Blackboard a(plan, {.self = 0, .predict = false});
  Blackboard b(plan, {.self = 1, .predict = false});
  // Both find a target as their first (k = 0) at once.
  a.AddOwnTarget({1, 2, 3}, 0);
  b.AddOwnTarget({7, 8, 9}, 0);
  a.Merge(b.OwnStatus(), 1);
  b.Merge(a.OwnStatus(), 1);
  ASSERT_EQ(a.graph().size(), b.graph().size());
  std::set<uint32_t> ids;
  for (NodeIndex n = 0; n < a.graph().size(); ++n) {
    ids.insert(a.graph().node(n).id);
    auto in_b = b.graph().FindId(a.graph().node(n).id);
    ASSERT_TRUE(in_b);
    EXPECT_EQ(b.graph().node(*in_b).name, a.graph().node(n).name);
  }
  EXPECT_EQ(ids.size(), a.graph().size());
  // S = 2 (Mission, W), T = 3, M = 4: A's block 2..4, B's block 14..16.
  EXPECT_EQ(a.graph().FindId(2), Find(a, "Target [1,2,3]"));
  EXPECT_EQ(a.graph().FindId(16), Find(a, "Look [7,8,9]"));
  // Every block of every vehicle, exhaustively: distinct, in id-bits.
  std::set<uint64_t> all;
  for (uint32_t v = 0; v < 2; ++v) {
    for (uint32_t k = 0; k < 4; ++k) {
      for (uint32_t o = 0; o < 3; ++o) {
        const uint64_t id = TargetBlockStart(plan, v, k) + o;
        EXPECT_GE(id, plan.static_id_end);
        EXPECT_LT(id, uint64_t{1} << plan.id_bits);
        EXPECT_TRUE(all.insert(id).second) << id;
      }
    }
  }
}

TEST(BlackboardTest, TargetInstancesJoinTheMission) {
  Plan plan = ParseClean(TargetPlan());
  Blackboard a(plan, {.self = 0, .predict = false});
  a.Start(Find(a, "W"), 0, {});
  ASSERT_TRUE(a.Finish(5));
  EXPECT_TRUE(a.MissionComplete());
  ASSERT_TRUE(a.AddOwnTarget({40, 0, 0}, 6));
  EXPECT_FALSE(a.MissionComplete());  // the target is part of the mission
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "Approach [40,0,0]");
  EXPECT_EQ(NameOf(a, a.SelectGoal(1, {})), "Approach [40,0,0]");
  a.Start(Find(a, "Approach [40,0,0]"), 6, {});
  ASSERT_TRUE(a.Finish(46));
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {40, 0, 0})), "(none)");  // no camera
  EXPECT_EQ(NameOf(a, a.SelectGoal(1, {})), "Look [40,0,0]");
  EXPECT_EQ(a.graph().node(Find(a, "Look [40,0,0]")).priority, 10);
}

TEST(BlackboardTest, MergingTheSameFrameTwiceChangesNothing) {
  Plan plan = ParseClean(TargetPlan());
  Blackboard b(plan, {.self = 1});
  const StatusReport r = Report(0, 3, {1}, {{0, {1, 2, 3}}});
  b.Merge(r, 10);
  b.PredictDue(10);
  const std::string once = b.DebugString();
  b.Merge(r, 10);
  b.PredictDue(10);
  EXPECT_EQ(b.DebugString(), once);
  EXPECT_EQ(once,
            "goal 0 'Mission': pending\n"
            "goal 1 'W': complete\n"
            "goal 2 'Target [1,2,3]': pending\n"
            "goal 3 'Approach [1,2,3]': ready\n"
            "goal 4 'Look [1,2,3]': locked\n"
            "vehicle 0: current 'Approach [1,2,3]' confirmed due 13.742 at "
            "(0.000,0.000,0.000)\n"
            "vehicle 1: idle at (0.000,0.000,0.000)\n");
}

TEST(BlackboardTest, ATargetReportedTwiceIsOneTarget) {
  Plan plan = ParseClean(TargetPlan());
  Blackboard b(plan, {.self = 1, .predict = false, .same_target_radius_m = 10});
  // B saw a contact; so did A, 4 m away, before either heard the other.
  b.AddOwnTarget({104, 0, 0}, 0);
  b.Merge(Report(0, std::nullopt, {}, {{0, {100, 0, 0}}}), 1);
  // A's instance has the lower id (block 2..4 < 14..16): it stands for both.
  EXPECT_EQ(NameOf(b, b.SelectGoal(1, {})), "Approach [100,0,0]");
  EXPECT_FALSE(b.state().Available(Find(b, "Approach [104,0,0]")));
  // B had already approached its own copy: that counts for the group.
  Blackboard c(plan, {.self = 1, .predict = false, .same_target_radius_m = 10});
  c.AddOwnTarget({104, 0, 0}, 0);
  c.Start(Find(c, "Approach [104,0,0]"), 0, {});
  ASSERT_TRUE(c.Finish(104));
  c.Merge(Report(0, std::nullopt, {1}, {{0, {100, 0, 0}}}), 105);
  EXPECT_TRUE(c.state().Complete(Find(c, "Approach [100,0,0]")));
  EXPECT_EQ(NameOf(c, c.SelectGoal(1, {})), "Look [100,0,0]");
  c.Start(Find(c, "Look [100,0,0]"), 105, {});
  ASSERT_TRUE(c.Finish(110));
  EXPECT_TRUE(c.MissionComplete());  // the duplicate is not needed
}

TEST(BlackboardTest, AWholeReportRefutesAnUnlistedPredictedCompletion) {
  Plan plan = ParseClean(ChainPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, 1), 0);
  a.PredictDue(10);  // B predicted done with A, now on B
  ASSERT_TRUE(a.state().Predicted(Find(a, "A")));
  // B says it is on D and lists no completion, in a frame with room left:
  // it never finished A (it gave it up).
  a.Merge(Report(1, 4), 12, /*whole=*/true);
  EXPECT_FALSE(a.state().Complete(Find(a, "A")));
  EXPECT_EQ(NameOf(a, a.CurrentOf(1)), "D");
  // The same report as a partial frame (rotation) refutes nothing.
  Blackboard p(plan, {.self = 0});
  p.Merge(Report(1, 1), 0);
  p.PredictDue(10);
  p.Merge(Report(1, 4), 12, /*whole=*/false);
  EXPECT_TRUE(p.state().Predicted(Find(p, "A")));
}

TEST(BlackboardTest, SimultaneousChoicesAreSerialisedByFleetIndex) {
  Plan plan =
      ParseClean(PlanXml(Waypoint("Near", 1, 0) + Waypoint("Far", 50, 0)));
  // Both vehicles at the origin, idle, no news: each board lets vehicle 0
  // choose first, so both agree that 0 takes Near and 1 takes Far.
  Agent a(plan, {.self = 0});
  Agent b(plan, {.self = 1});
  EXPECT_EQ(NameOf(a.board(), a.Decide(0, {})), "Near");
  EXPECT_EQ(NameOf(a.board(), a.board().CurrentOf(1)), "Far");
  EXPECT_EQ(NameOf(b.board(), b.Decide(0, {})), "Far");
  EXPECT_EQ(NameOf(b.board(), b.board().CurrentOf(0)), "Near");
}

TEST(BlackboardTest, OthersAreNotAssumedToKnowFreshTargets) {
  Plan plan = ParseClean(TargetPlan());
  Blackboard a(plan, {.self = 0, .broadcast_period_s = 10});
  a.AddOwnTarget({10, 0, 0}, 0);
  EXPECT_EQ(NameOf(a, a.SelectGoal(1, {})), "W");  // B cannot know it yet
  // Nothing heard from B in 30 s: frames are taken to get through 5 % of
  // the time at worst, so B learns of it after 10 / 0.05 = 200 s.
  a.PredictDue(30);
  EXPECT_EQ(NameOf(a, a.SelectGoal(1, {})), "W");
  a.PredictDue(200);
  EXPECT_EQ(NameOf(a, a.SelectGoal(1, {})), "Approach [10,0,0]");
  // Hearing B every period: one period is enough.
  Blackboard c(plan, {.self = 0, .broadcast_period_s = 10});
  c.Merge(Report(1, 1), 0);
  c.AddOwnTarget({10, 0, 0}, 1);
  c.Merge(Report(1, 1), 10);
  EXPECT_EQ(NameOf(c, c.SelectGoal(1, {})), "W");
  c.Merge(Report(1, 1), 20);
  EXPECT_EQ(NameOf(c, c.SelectGoal(1, {})), "Approach [10,0,0]");
}

// 100,000 nested goals: completing the innermost leaf completes every
// ancestor through the queue, with no recursion on depth.
TEST(GoalStateTest, DeepPlansPropagateWithoutRecursion) {
  Plan plan;
  plan.name = "deep";
  const uint32_t depth = 100000;
  for (uint32_t g = 0; g < depth; ++g) {
    Goal goal;
    goal.name = "g" + std::to_string(g);
    goal.id = g;
    goal.depth = g;
    goal.parent = g == 0 ? kNone : g - 1;
    if (g + 1 < depth) goal.children.push_back(g + 1);
    Expr cond;
    cond.owner = g;
    cond.kind = ExprKind::kCompleted;
    cond.is_this = g + 1 == depth;
    cond.goal = g + 1 == depth ? g : g + 1;
    goal.condition = static_cast<ExprIndex>(plan.exprs.size());
    plan.exprs.push_back(cond);
    goal.operation = Operation{};
    plan.goals.push_back(std::move(goal));
  }
  plan.static_goal_count = depth;
  plan.static_id_end = depth;
  IndexPlan(plan);
  GoalState state(plan);
  EXPECT_TRUE(state.Available(depth - 1));
  EXPECT_EQ(state.candidates().size(), 1u);
  state.SetOpDone(depth - 1);
  EXPECT_TRUE(state.Complete(0));
  EXPECT_TRUE(state.candidates().empty());
}

// Default conditions (no expression in the plan: compiler/plan.h,
// HasDefaultCondition): a non-leaf completes when its non-floating
// sub-goals have, a leaf when its operation has; a floating goal never.
// Mission 0, S 1, L1 2, L2 3, F 4, G 5.
TEST(GoalStateTest, DefaultConditionsWaitForTheNonFloatingSubGoals) {
  const Plan plan = ParseClean(PlanXml(
      "<goal name=\"S\">" + Waypoint("L1", 10, 0) + Waypoint("L2", 20, 0) +
      Waypoint("F", 30, 0, "floating=\"true\"") + "</goal>" +
      Waypoint("G", 100, 0)));
  ASSERT_TRUE(plan.exprs.empty());
  GoalState state(plan);
  ASSERT_EQ(state.graph().node(4).name, "F");
  EXPECT_EQ(state.graph().ConditionOf(4), kNone);
  const Expr& s = state.graph().expr(state.graph().ConditionOf(1));
  EXPECT_EQ(s.kind, ExprKind::kAnd);
  EXPECT_EQ(s.children.size(), 2u);  // L1 and L2, not F
  state.SetOpDone(2);
  EXPECT_TRUE(state.Complete(2));
  EXPECT_FALSE(state.Complete(1));
  state.SetOpDone(3);
  EXPECT_TRUE(state.Complete(1));
  EXPECT_FALSE(state.Complete(4));
  EXPECT_FALSE(state.Complete(0));
  state.SetOpDone(5);
  EXPECT_TRUE(state.Complete(0));
  state.ClearOpDone(3);
  EXPECT_FALSE(state.Complete(1));
  EXPECT_FALSE(state.Complete(0));
}

}  // namespace
}  // namespace biimaps::executor
