// SPDX-License-Identifier: Apache-2.0
// The deep check (executor/explorer.h): deadlocks found with shortest
// traces, plans that get through, the budget, symmetry reduction, and
// agreement with the executor and the simulator.
#include "executor/explorer.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "executor/agent.h"
#include "executor/sim/simulation.h"
#include "schema/plan_schema.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor {
namespace {

using ::biimaps::testing::LoadOk;
using testing::ParseClean;
using testing::Waypoint;

std::string Repo(const std::string& path) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/" + path;
}

std::vector<std::string> Texts(const std::vector<TraceNote>& notes) {
  std::vector<std::string> out;
  for (const TraceNote& n : notes) out.push_back(n.text);
  return out;
}

GoalIndex GoalNamed(const Plan& plan, const std::string& name) {
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    if (plan.goals[g].name == name) return g;
  }
  ADD_FAILURE() << "no goal " << name;
  return 0;
}

// A fleet of `vehicles` with capabilities and speeds as given.
std::string Fleet(const std::vector<std::pair<std::string, double>>& vehicles) {
  std::string xml = "<fleet>";
  for (size_t i = 0; i < vehicles.size(); ++i) {
    xml += "<vehicle name=\"v" + std::to_string(i + 1) + "\" id=\"" +
           std::to_string(i + 1) + "\" speed=\"" +
           std::to_string(vehicles[i].second) + "\" capabilities=\"" +
           vehicles[i].first + "\"/>";
  }
  return xml + "</fleet>";
}

// One completion-locked box whose second leg waits on a sampling goal
// outside it that only the first vehicle can do: if that vehicle enters the
// box first, it is stuck inside and the other cannot sample.
std::string SamplerPlan() {
  return "<plan name=\"Sampler\" format=\"1\">" +
         Fleet({{"sampler", 1.5}, {"", 1.5}}) +
         "<goal name=\"Mission\">"
         "<goal name=\"Box\" completion-lock=\"true\">" +
         Waypoint("L1", 0, 10) +
         Waypoint("L2", 0, 20, "", "<dependency ref=\"Sample\"/>") +
         "</goal>"
         "<goal name=\"Sample\"><operation><action type=\"take-sample\" "
         "capability=\"sampler\"/></operation></goal>"
         "</goal></plan>";
}

TEST(ExplorerTest, OneVehicleCrossLockedBoxesDeadlockWithAShortestTrace) {
  const Plan plan = LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml"));
  const ExploreResult r = Explore(plan);
  EXPECT_TRUE(r.complete);
  EXPECT_GT(r.states, 0u);
  ASSERT_EQ(r.deadlocks.size(), 2u);  // stuck in Box A, or in Box B
  const Deadlock& d = r.deadlocks[0];
  EXPECT_EQ(d.blame, GoalNamed(plan, "Box A"));
  EXPECT_EQ(d.committed_vehicle, "auv1");
  EXPECT_EQ(d.moves.size(), 2u);
  EXPECT_EQ(Texts(d.trace),
            (std::vector<std::string>{"1. auv1 starts 'A1' (id 2)",
                                      "2. auv1 completes 'A1' (id 2)"}));
  EXPECT_EQ(d.trace[0].goal, GoalNamed(plan, "A1"));
  ASSERT_EQ(d.stuck.size(), 2u);
  EXPECT_EQ(d.stuck[1].text,
            "auv1 cannot select 'A2' (id 3): it waits on 'B1' (id 5), not "
            "complete");
  EXPECT_EQ(r.deadlocks[1].blame, GoalNamed(plan, "Box B"));

  const Diagnostic diag = DeadlockDiagnostic(plan, d);
  EXPECT_EQ(diag.code, Code::kLockDeadlock);
  EXPECT_EQ(diag.loc.line, plan.goals[GoalNamed(plan, "Box A")].loc.line);
  EXPECT_EQ(diag.notes.size(), d.trace.size() + d.stuck.size());
  EXPECT_EQ(diag.notes[0].loc.line, plan.goals[GoalNamed(plan, "A1")].loc.line);
}

TEST(ExplorerTest, TheSamePlanWithTwoVehiclesGetsThrough) {
  const ExploreResult r =
      Explore(LoadOk(Repo("tests/data/cli/deep-two-vehicles.xml")));
  EXPECT_TRUE(r.complete);
  EXPECT_GT(r.states, 5u);
  EXPECT_TRUE(r.deadlocks.empty());
}

TEST(ExplorerTest, LochEarnIsExploredCompletely) {
  const Plan plan = LoadOk(Repo("plans/loch-earn.xml"));
  const auto start = std::chrono::steady_clock::now();
  const ExploreResult r = Explore(plan);
  const double ms = std::chrono::duration<double, std::milli>(
                        std::chrono::steady_clock::now() - start)
                        .count();
  EXPECT_TRUE(r.complete);
  EXPECT_GT(r.states, 1u);
  EXPECT_GT(r.depth, 8u);  // four legs, a target, its inspection
  EXPECT_TRUE(r.deadlocks.empty());
  RecordProperty("loch_earn_states", std::to_string(r.states));
  RecordProperty("loch_earn_ms", std::to_string(ms));
  std::cout << "Loch Earn: " << r.states << " states, " << r.transitions
            << " moves, depth " << r.depth << ", " << ms << " ms\n";
  // Without the target template nothing is discovered: fewer states.
  const ExploreResult none = Explore(plan, {.targets_per_vehicle = 0});
  EXPECT_TRUE(none.complete);
  EXPECT_LT(none.states, r.states);
}

TEST(ExplorerTest, EveryExamplePlanPasses) {
  for (const char* name :
       {"loch-earn", "minefield-crossing", "harbour-inspection", "mcm-4auv"}) {
    const ExploreResult r =
        Explore(LoadOk(Repo(std::string("plans/") + name + ".xml")));
    EXPECT_TRUE(r.complete) << name;
    EXPECT_TRUE(r.deadlocks.empty()) << name;
  }
}

TEST(ExplorerTest, TheBudgetStopsTheSearchAndSaysSo) {
  const Plan plan = LoadOk(Repo("tests/data/cli/deep-two-vehicles.xml"));
  const ExploreResult r = Explore(plan, {.state_budget = 3});
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.states, 3u);
  const ExploreResult whole = Explore(plan, {.state_budget = 1000});
  EXPECT_TRUE(whole.complete);
  // Exactly the number of states: a budget of that many is enough.
  EXPECT_TRUE(Explore(plan, {.state_budget = whole.states}).complete);
  EXPECT_FALSE(Explore(plan, {.state_budget = whole.states - 1}).complete);
}

TEST(ExplorerTest, TheBudgetCountsDistinctStates) {
  // The initial state and the two starts fill a budget of 3; the
  // deadlocks, two moves in, are beyond it. 5 states are all there is.
  const ExploreResult r =
      Explore(LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml")),
              {.state_budget = 3});
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.deadlocks.size(), 0u);  // depth 2 is beyond 3 states
  const ExploreResult r5 =
      Explore(LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml")),
              {.state_budget = 5});
  EXPECT_TRUE(r5.complete);
  EXPECT_EQ(r5.deadlocks.size(), 2u);
}

// Three survey legs under a completion-locked box plus a free leg.
std::string SymmetryPlan(const std::string& fleet) {
  return "<plan name=\"Symmetry\" format=\"1\">" + fleet +
         "<goal name=\"Mission\">"
         "<goal name=\"Box\" completion-lock=\"true\">" +
         Waypoint("L1", 0, 10) + Waypoint("L2", 0, 20) + Waypoint("L3", 0, 30) +
         "</goal>" + Waypoint("Free", 50, 0, "", "<dependency ref=\"L1\"/>") +
         "<goal name=\"Other\">" + Waypoint("O1", 60, 0) +
         Waypoint("O2", 70, 0, "", "<dependency ref=\"O1\"/>") + "</goal>" +
         "</goal></plan>";
}

TEST(ExplorerTest, IdenticalVehiclesAreExploredOnce) {
  const Plan same =
      ParseClean(SymmetryPlan(Fleet({{"", 1}, {"", 1}, {"", 1}})));
  const Plan distinct =
      ParseClean(SymmetryPlan(Fleet({{"", 1}, {"", 2}, {"", 3}})));
  const ExploreResult a = Explore(same);
  const ExploreResult b = Explore(distinct);
  const ExploreResult c = Explore(same, {.symmetry = false});
  ASSERT_TRUE(a.complete && b.complete && c.complete);
  EXPECT_LT(a.states, b.states);
  EXPECT_EQ(b.states, c.states);  // off: as if all were different
  EXPECT_TRUE(a.deadlocks.empty() && b.deadlocks.empty());
  std::cout << "3 identical vehicles: " << a.states
            << " states; distinct: " << b.states << "\n";
  // Sibling legs nothing tells apart are one class, too.
  const ExploreResult d = Explore(same, {.goal_symmetry = false});
  EXPECT_LT(a.states, d.states);
  std::cout << "without goal symmetry: " << d.states << " states\n";
}

TEST(ExplorerTest, SymmetryNeverHidesADeadlock) {
  const Plan plan = ParseClean(SamplerPlan());
  for (bool symmetry : {true, false}) {
    for (bool goals : {true, false}) {
      const ExploreResult r =
          Explore(plan, {.symmetry = symmetry, .goal_symmetry = goals});
      EXPECT_TRUE(r.complete);
      ASSERT_EQ(r.deadlocks.size(), 1u) << symmetry << goals;
      EXPECT_EQ(r.deadlocks[0].blame, GoalNamed(plan, "Box"));
      EXPECT_EQ(r.deadlocks[0].committed_vehicle, "v1");
    }
  }
}

TEST(ExplorerTest, NamedSiblingsAreNotInterchangeable) {
  const Plan plan = ParseClean(SymmetryPlan(Fleet({{"", 1}})));
  const std::vector<uint32_t> classes = LeafClasses(plan);
  const GoalIndex l1 = GoalNamed(plan, "L1");
  const GoalIndex l2 = GoalNamed(plan, "L2");
  const GoalIndex l3 = GoalNamed(plan, "L3");
  EXPECT_EQ(classes[l1], kNone);  // Free depends on it
  EXPECT_EQ(classes[l2], l2);
  EXPECT_EQ(classes[l3], l2);
  EXPECT_EQ(classes[GoalNamed(plan, "O1")], kNone);
  EXPECT_EQ(classes[GoalNamed(plan, "O2")], kNone);  // has a dependency
}

TEST(ExplorerTest, TheSameSearchGivesTheSameResult) {
  const Plan plan = LoadOk(Repo("plans/minefield-crossing.xml"));
  const ExploreResult a = Explore(plan);
  const ExploreResult b = Explore(plan);
  EXPECT_EQ(a.states, b.states);
  EXPECT_EQ(a.transitions, b.transitions);
  EXPECT_EQ(a.depth, b.depth);
}

TEST(ExplorerTest, LargePlansAreBoundedByWorkAndSize) {
  const Plan plan = LoadOk(Repo("plans/minefield-crossing.xml"));
  const ExploreResult whole = Explore(plan);
  ASSERT_TRUE(whole.complete);
  EXPECT_FALSE(whole.work_limited);
  const ExploreResult cut = Explore(plan, {.work_budget = 2000});
  EXPECT_FALSE(cut.complete);
  EXPECT_TRUE(cut.work_limited);
  EXPECT_LT(cut.states, whole.states);
  const uint64_t size = FleetSize(plan);
  EXPECT_TRUE(Explore(plan, {.size_limit = size - 1}).too_large);
  EXPECT_FALSE(Explore(plan, {.size_limit = size}).too_large);
}

TEST(ExplorerTest, NoFleetNothingToExplore) {
  const ExploreResult r =
      Explore(ParseClean("<plan name=\"p\" format=\"1\"><goal name=\"M\">"
                         "<operation><surface/></operation></goal></plan>"));
  EXPECT_TRUE(r.complete);
  EXPECT_EQ(r.states, 0u);
}

// One vehicle; Box is completion-locked and its second leg waits on Help,
// outside it. Every leaf has priority 5: only the parents' priorities say
// whether Help comes first (no deadlock) or the box may be entered first
// (stuck inside, waiting on Help).
std::string ParentPriorityPlan(int help_parent, int box_parent) {
  return "<plan name=\"Parents\" format=\"1\">" + Fleet({{"", 1}}) +
         "<goal name=\"Mission\"><goal name=\"Side\" priority=\"" +
         std::to_string(help_parent) + "\">" + Waypoint("Help", 50, 0) +
         "</goal><goal name=\"Work\" priority=\"" + std::to_string(box_parent) +
         "\"><goal name=\"Box\" completion-lock=\"true\">" +
         Waypoint("B1", 1, 0) +
         Waypoint("B2", 2, 0, "", "<dependency ref=\"Help\"/>") +
         "</goal></goal></goal></plan>";
}

TEST(ExplorerTest, OnlyTheBestEffectivePriorityIsTried) {
  const Plan first = ParseClean(ParentPriorityPlan(7, 4));
  const AbstractFleet fleet(first, 1);
  const std::vector<Move> moves = fleet.Moves();
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(fleet.board(0).graph().node(moves[0].node).name, "Help");
  const ExploreResult r = Explore(first);
  EXPECT_TRUE(r.complete);
  EXPECT_TRUE(r.deadlocks.empty());
  // The box's parent first: B1 is tried first and the vehicle is stuck.
  const Plan boxed = ParseClean(ParentPriorityPlan(4, 7));
  const ExploreResult s = Explore(boxed);
  ASSERT_EQ(s.deadlocks.size(), 1u);
  EXPECT_EQ(s.deadlocks[0].blame, GoalNamed(boxed, "Box"));
}

// ---------------------------------------------------------- agreement

// Replays a deadlock's moves through real executor agents, one per vehicle,
// with perfect communication (every status reaches every other agent at
// once), then lets every agent decide for a while: none may find anything
// to do, and the mission stays incomplete.
void ExpectTheExecutorDeadlocksToo(const Plan& plan, const Deadlock& d) {
  const auto n = static_cast<uint32_t>(plan.fleet.size());
  std::vector<Agent> agents;
  for (uint32_t v = 0; v < n; ++v) {
    agents.emplace_back(plan, BlackboardOptions{.self = v, .vehicles = n});
  }
  double now = 0;
  auto broadcast = [&](uint32_t from) {
    for (uint32_t u = 0; u < n; ++u) {
      if (u != from) agents[u].Receive(agents[from].board().OwnStatus(), now);
    }
  };
  for (const Move& m : d.moves) {
    now += 1;
    Agent& agent = agents[m.vehicle];
    switch (m.kind) {
      case Move::Kind::kStart:
        ASSERT_TRUE(agent.board().Selectable(m.vehicle, m.node))
            << agent.board().graph().node(m.node).name;
        agent.board().Start(m.node, now, plan.fleet[m.vehicle].start);
        break;
      case Move::Kind::kFinish:
        agent.OperationDone(now);
        break;
      case Move::Kind::kDiscover:
        FAIL() << "no discoveries in these plans";
    }
    broadcast(m.vehicle);
  }
  for (int tick = 0; tick < 20; ++tick) {
    now += 10;
    for (uint32_t v = 0; v < n; ++v) {
      const auto before = agents[v].board().CurrentOf(v);
      EXPECT_EQ(agents[v].Decide(now, plan.fleet[v].start), before)
          << plan.fleet[v].name << " found something to do";
      broadcast(v);
    }
  }
  for (const Agent& agent : agents) {
    EXPECT_FALSE(agent.board().MissionComplete());
  }
  if (!d.committed_vehicle.empty()) {
    for (uint32_t v = 0; v < n; ++v) {
      if (plan.fleet[v].name != d.committed_vehicle) continue;
      const std::vector<NodeIndex> commits = agents[v].board().Commitments(v);
      ASSERT_FALSE(commits.empty());
      EXPECT_EQ(agents[v].board().graph().node(commits.back()).goal, d.blame);
    }
  }
}

TEST(ExplorerAgreementTest, EveryDeadlockReplaysInTheExecutor) {
  for (const std::string& xml : {std::string(), SamplerPlan()}) {
    const Plan plan =
        xml.empty() ? LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml"))
                    : ParseClean(xml);
    const ExploreResult r = Explore(plan);
    ASSERT_FALSE(r.deadlocks.empty()) << plan.name;
    for (const Deadlock& d : r.deadlocks) {
      SCOPED_TRACE(plan.name + ": " + plan.goals[d.blame].name);
      ExpectTheExecutorDeadlocksToo(plan, d);
    }
  }
}

TEST(ExplorerAgreementTest, TheGreedyAgentWalksIntoTheFirstTrace) {
  // A1 is nearest to the start, so the executor's own selection takes the
  // path of the shortest trace and gets stuck in Box A.
  const Plan plan = LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml"));
  Agent agent(plan, {.self = 0, .vehicles = 1});
  const Vec3 start = plan.fleet[0].start;
  std::optional<NodeIndex> pick = agent.Decide(0, start);
  ASSERT_TRUE(pick);
  EXPECT_EQ(agent.board().graph().node(*pick).name, "A1");
  EXPECT_TRUE(agent.OperationDone(10));
  EXPECT_FALSE(agent.Decide(11, {0, 50, 0}));
  EXPECT_FALSE(agent.board().MissionComplete());
  const std::vector<NodeIndex> commits = agent.board().Commitments(0);
  ASSERT_EQ(commits.size(), 1u);
  EXPECT_EQ(agent.board().graph().node(commits[0]).name, "Box A");
}

sim::RunResult DryRun(const Plan& plan, double comm, uint64_t seed) {
  sim::SimConfig c;
  c.comm = comm;
  c.seed = seed;
  c.mines = 2;
  c.max_time_s = 4 * 3600;
  StatusOr<sim::RunResult> r = sim::Simulate(plan, c, nullptr);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.value_or(sim::RunResult{});
}

TEST(ExplorerAgreementTest, PlansThatPassNeverDeadlockInDryRuns) {
  for (const char* path :
       {"tests/data/cli/deep-two-vehicles.xml", "plans/loch-earn.xml",
        "plans/minefield-crossing.xml"}) {
    const Plan plan = LoadOk(Repo(path));
    ASSERT_TRUE(Explore(plan).deadlocks.empty()) << path;
    for (double comm : {1.0, 0.5}) {
      for (uint64_t seed = 1; seed <= 5; ++seed) {
        const sim::RunResult r = DryRun(plan, comm, seed);
        EXPECT_FALSE(r.timed_out)
            << path << " comm " << comm << " seed " << seed;
        EXPECT_EQ(r.achieved, r.goals) << path;
      }
    }
  }
}

TEST(ExplorerAgreementTest, APlanThatFailsStallsInTheDryRunToo) {
  const Plan plan = LoadOk(Repo("tests/data/lint/bim305-cross-locked.xml"));
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    const sim::RunResult r = DryRun(plan, 1.0, seed);
    EXPECT_TRUE(r.timed_out);
    EXPECT_LT(r.achieved, r.goals);
  }
}

}  // namespace
}  // namespace biimaps::executor
