// SPDX-License-Identifier: Apache-2.0
// Effective priority in selection, giving up a lower alternative of an `or`
// for a higher one, and the rollback of the vehicle's own completions
// (docs/executor.md, "Selection" and "Posts, prediction and rollback").
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "executor/agent.h"
#include "executor/blackboard.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor {
namespace {

using testing::ParseClean;
using testing::Waypoint;

std::string PlanXml(std::string_view body, std::string_view before = "",
                    int vehicles = 2) {
  std::string fleet = "<fleet><vehicle name=\"A\" id=\"1\" speed=\"1\"/>";
  if (vehicles > 1) fleet += "<vehicle name=\"B\" id=\"2\" speed=\"1\"/>";
  fleet += "</fleet>";
  return "<plan name=\"t\" format=\"1\">" + std::string(before) + fleet +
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

uint32_t IdOf(const Blackboard& bb, std::string_view name) {
  return bb.graph().node(Find(bb, name)).id;
}

StatusReport Report(uint32_t sender, std::optional<uint32_t> current,
                    std::vector<uint32_t> completed = {}) {
  StatusReport r;
  r.sender_index = sender;
  r.current_goal_id = current;
  r.completed_ids = std::move(completed);
  return r;
}

std::vector<std::string> Described(Blackboard& bb) {
  std::vector<std::string> out;
  for (const Event& e : bb.TakeEvents()) out.push_back(bb.Describe(e));
  return out;
}

// Two subtrees whose leaves all have the default priority 5: only the
// parents differ. The lower parent's leaf is much closer.
std::string ParentsPlan(int far_parent, int near_parent) {
  return PlanXml("<goal name=\"Far\" priority=\"" + std::to_string(far_parent) +
                 "\">" + Waypoint("Far Leg", 100, 0) + "</goal>" +
                 "<goal name=\"Near\" priority=\"" +
                 std::to_string(near_parent) + "\">" +
                 Waypoint("Near Leg", 1, 0) + "</goal>");
}

TEST(EffectivePrioritySelectionTest, TheHigherParentsLeafIsChosen) {
  Plan plan = ParseClean(ParentsPlan(7, 4));
  Blackboard b(plan, {.self = 0, .predict = false});
  EXPECT_EQ(b.graph().node(Find(b, "Far Leg")).priority,
            b.graph().node(Find(b, "Near Leg")).priority);
  EXPECT_LT(b.graph().node(Find(b, "Far Leg")).rank,
            b.graph().node(Find(b, "Near Leg")).rank);
  EXPECT_EQ(NameOf(b, b.SelectGoal(0, {})), "Far Leg");
  // Once it is taken, the next level is the lower parent's.
  b.Merge(Report(1, IdOf(b, "Far Leg")), 0);
  EXPECT_EQ(NameOf(b, b.SelectGoal(0, {})), "Near Leg");
}

TEST(EffectivePrioritySelectionTest, EqualParentsFallBackToTravelTime) {
  Plan plan = ParseClean(ParentsPlan(5, 5));
  Blackboard b(plan, {.self = 0, .predict = false});
  EXPECT_EQ(b.graph().node(Find(b, "Far Leg")).rank,
            b.graph().node(Find(b, "Near Leg")).rank);
  EXPECT_EQ(NameOf(b, b.SelectGoal(0, {})), "Near Leg");
}

// Clear is met by Good (priority 7) or Fallback (priority 4). Good's leaf
// needs visibility, which is poor at first: the only work is the fallback.
std::string AlternativesPlan() {
  return PlanXml(
      "<goal name=\"Clear\"><condition><or><completed ref=\"Good\"/>"
      "<completed ref=\"Fallback\"/></or></condition>"
      "<goal name=\"Good\" priority=\"7\">" +
          Waypoint("Inspect", 10, 0, "",
                   "<constraint><var name=\"vis\" op=\"ge\" "
                   "value=\"50\"/></constraint>") +
          "</goal><goal name=\"Fallback\" priority=\"4\">" +
          Waypoint("Sweep", 500, 0) + "</goal></goal>" +
          Waypoint("Leg", 300, 0, "priority=\"3\""),
      "<world><variable name=\"vis\" type=\"number\" min=\"0\" max=\"100\" "
      "source=\"sonar\"/></world>",
      1);
}

TEST(OrPreferenceTest, AFallbackIsGivenUpForTheHigherAlternative) {
  Plan plan = ParseClean(AlternativesPlan());
  Agent a(plan, {.self = 0});
  EXPECT_EQ(NameOf(a.board(), a.Decide(0, {})), "Sweep");  // nothing better
  EXPECT_EQ(NameOf(a.board(), a.Decide(10, {10, 0, 0})), "Sweep");
  Described(a.board());
  a.board().SetWorld(0, 80, 20);  // the preferred way becomes possible
  EXPECT_EQ(NameOf(a.board(),
                   a.board().PreferredAlternative(Find(a.board(), "Sweep"))),
            "Inspect");
  EXPECT_FALSE(a.board().ShouldKeep(Find(a.board(), "Sweep")));
  EXPECT_EQ(NameOf(a.board(), a.Decide(20, {20, 0, 0})), "Inspect");
  EXPECT_EQ(Described(a.board()),
            (std::vector<std::string>{
                "giving up Sweep for Inspect (preferred alternative)",
                "executing Inspect"}));
  ASSERT_TRUE(a.OperationDone(30));
  EXPECT_TRUE(a.board().state().Complete(Find(a.board(), "Clear")));
  EXPECT_FALSE(a.board().state().Needed(Find(a.board(), "Sweep")));
  EXPECT_EQ(NameOf(a.board(), a.Decide(30, {10, 0, 0})), "Leg");
}

TEST(OrPreferenceTest, TheFallbackIsKeptWhenTheHigherWayIsNotSelectable) {
  Plan plan = ParseClean(AlternativesPlan());
  Blackboard b(plan, {.self = 0, .predict = false});
  b.Start(Find(b, "Sweep"), 0, {});
  EXPECT_TRUE(b.ShouldKeep(Find(b, "Sweep")));  // Inspect not available
  EXPECT_FALSE(b.PreferredAlternative(Find(b, "Sweep")));
}

TEST(OrPreferenceTest, OrdinaryWorkIsNeverPreempted) {
  // A leg outside any alternative keeps going when a priority-10 goal
  // becomes available: its work is needed anyway.
  Plan plan = ParseClean(PlanXml(
      Waypoint("Leg", 100, 0) +
          Waypoint("Urgent", 5, 0, "priority=\"10\"",
                   "<constraint><var name=\"vis\" op=\"ge\" "
                   "value=\"50\"/></constraint>"),
      "<world><variable name=\"vis\" type=\"number\" min=\"0\" max=\"100\" "
      "source=\"sonar\"/></world>",
      1));
  Agent a(plan, {.self = 0});
  EXPECT_EQ(NameOf(a.board(), a.Decide(0, {})), "Leg");
  a.board().SetWorld(0, 80, 5);
  EXPECT_EQ(NameOf(a.board(), a.Decide(5, {5, 0, 0})), "Leg");
  EXPECT_TRUE(a.board().ShouldKeep(Find(a.board(), "Leg")));
}

// Mission 0, X 1, Y 2 (depends on X), W 3 (depends on Y), Z 4 (priority
// 6, B's predicted next).
std::string RollbackPlan() {
  return PlanXml(Waypoint("X", 10, 0) +
                 Waypoint("Y", 2, 0, "", "<dependency ref=\"X\"/>") +
                 Waypoint("W", 3, 0, "", "<dependency ref=\"Y\"/>") +
                 Waypoint("Z", 12, 0, "priority=\"6\""));
}

TEST(OwnRollbackTest, AnOwnCompletionOnAWrongPredictionIsRolledBack) {
  Plan plan = ParseClean(RollbackPlan());
  Blackboard a(plan, {.self = 0});
  const NodeIndex y = Find(a, "Y");
  a.Merge(Report(1, IdOf(a, "X")), 0);  // B executes X, due at 10
  a.PredictDue(10);                     // X predicted done; B next: Z
  EXPECT_TRUE(a.state().Predicted(Find(a, "X")));
  EXPECT_EQ(NameOf(a, a.CurrentOf(1)), "Z");
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {})), "Y");  // ready by prediction
  a.Start(y, 10, {});
  ASSERT_TRUE(a.Finish(12));
  EXPECT_TRUE(a.state().Complete(y, kConfirmed));
  EXPECT_EQ(a.OwnStatus().completed_ids, std::vector<uint32_t>{IdOf(a, "Y")});
  Described(a);

  a.Merge(Report(1, IdOf(a, "X")), 30);  // B is still on X
  EXPECT_EQ(Described(a),
            (std::vector<std::string>{
                "Got a status update from: B",
                "Rolling back: B has not completed X",
                "Rolling back: own completion of Y (it relied on X, wrongly "
                "believed complete)",
                "Rolling back: B is not doing Z",
            }));
  EXPECT_FALSE(a.state().Complete(y));
  EXPECT_FALSE(a.state().OpDone(y));
  EXPECT_EQ(a.rollbacks(), 3u);
  EXPECT_EQ(a.own_rollbacks(), 1u);
  // The frame no longer lists it; the log of completions keeps it.
  EXPECT_TRUE(a.OwnStatus().completed_ids.empty());
  EXPECT_EQ(a.own_completed(), std::vector<uint32_t>{IdOf(a, "Y")});
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {2, 0, 0})), "Z");  // Y waits on X

  // X really completes (B goes on to Z): A does Y again, and it counts
  // twice.
  a.Merge(Report(1, IdOf(a, "Z"), {IdOf(a, "X")}), 40);
  EXPECT_TRUE(a.state().Available(y));
  EXPECT_EQ(NameOf(a, a.SelectGoal(0, {2, 0, 0})), "Y");
  a.Start(y, 40, {2, 0, 0});
  ASSERT_TRUE(a.Finish(41));
  EXPECT_EQ(a.own_completed(),
            (std::vector<uint32_t>{IdOf(a, "Y"), IdOf(a, "Y")}));
  EXPECT_EQ(a.OwnStatus().completed_ids, std::vector<uint32_t>{IdOf(a, "Y")});
  EXPECT_EQ(a.own_rollbacks(), 1u);
}

TEST(OwnRollbackTest, TheRollbackReachesOwnWorkThatReliedOnARolledBackGoal) {
  Plan plan = ParseClean(RollbackPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, IdOf(a, "X")), 0);
  a.PredictDue(10);
  a.Start(Find(a, "Y"), 10, {});
  ASSERT_TRUE(a.Finish(12));
  a.Start(Find(a, "W"), 12, {2, 0, 0});  // relies on Y, which relied on X
  ASSERT_TRUE(a.Finish(13));
  Described(a);
  a.Merge(Report(1, IdOf(a, "X")), 30);
  const std::vector<std::string> events = Described(a);
  EXPECT_EQ(std::count(events.begin(), events.end(),
                       "Rolling back: own completion of W (it relied on Y, "
                       "wrongly believed complete)"),
            1)
      << ::testing::PrintToString(events);
  EXPECT_FALSE(a.state().Complete(Find(a, "W")));
  EXPECT_FALSE(a.state().Complete(Find(a, "Y")));
  EXPECT_EQ(a.own_rollbacks(), 2u);
}

TEST(OwnRollbackTest, OwnCompletionsOnConfirmedFactsStand) {
  Plan plan = ParseClean(RollbackPlan());
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, IdOf(a, "X")), 0);
  a.PredictDue(10);
  a.Merge(Report(1, IdOf(a, "Z"), {IdOf(a, "X")}), 11);  // X confirmed
  a.Start(Find(a, "Y"), 11, {});
  ASSERT_TRUE(a.Finish(13));
  a.Merge(Report(1, IdOf(a, "X")), 30);  // stale: changes nothing
  EXPECT_TRUE(a.state().Complete(Find(a, "Y")));
  EXPECT_EQ(a.own_rollbacks(), 0u);
}

TEST(OwnRollbackTest, AConstraintFalseNowDoesNotUndoWorkDone) {
  // Y relied on a prediction that turns out wrong, but Y's dependency is
  // an `or` that still holds another way: Y stands, though its constraint
  // is false by now.
  Plan plan = ParseClean(PlanXml(
      Waypoint("X", 10, 0) + Waypoint("V", 20, 0) +
          Waypoint("Y", 2, 0, "",
                   "<dependency><or><completed ref=\"X\"/><completed "
                   "ref=\"V\"/></or></dependency><constraint><var "
                   "name=\"vis\" op=\"ge\" value=\"50\"/></constraint>"),
      "<world><variable name=\"vis\" type=\"number\" min=\"0\" max=\"100\" "
      "initial=\"100\" source=\"sonar\"/></world>"));
  Blackboard a(plan, {.self = 0});
  a.Merge(Report(1, IdOf(a, "X")), 0);
  a.PredictDue(10);
  a.Start(Find(a, "Y"), 10, {});
  ASSERT_TRUE(a.Finish(12));
  a.SetWorld(0, 0, 13);
  a.Merge(Report(1, std::nullopt, {IdOf(a, "V")}), 20);  // V done instead
  a.Merge(Report(1, IdOf(a, "X")), 30);                  // X never was
  EXPECT_TRUE(a.state().Complete(Find(a, "Y")));
  EXPECT_EQ(a.own_rollbacks(), 0u);
}

}  // namespace
}  // namespace biimaps::executor
