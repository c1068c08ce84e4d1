// SPDX-License-Identifier: Apache-2.0
// Mission-cost selection (biimaps-opt, docs/executor.md "Mission-cost
// selection"): the planner on its own, and the policy inside real agents
// and the simulator, where every choice it makes must be one the rules
// allow at the best effective priority the vehicle can select.
#include "executor/opt_selection.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/agent.h"
#include "executor/sim/mcm_family.h"
#include "executor/sim/random.h"
#include "executor/sim/simulation.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"

namespace biimaps::executor {
namespace {

Plan Load(const std::string& xml, const std::string& name) {
  DiagnosticList list;
  std::optional<Plan> plan =
      ParsePlan(xml, name, schema::ValidatingOptions(), list);
  EXPECT_TRUE(plan.has_value()) << name;
  return plan ? std::move(*plan) : Plan{};
}

Plan LoadFile(const std::string& rel) {
  const std::string path = std::string(BIIMAPS_SOURCE_DIR) + "/" + rel;
  return Load(testing::ReadFile(path), path);
}

PlannerJob Leg(double x0, double y0, double x1, double y1, uint32_t id) {
  PlannerJob job;
  job.path.track = {Vec3{x0, y0, 5}, Vec3{x1, y1, 5}};
  job.id = id;
  return job;
}

TEST(PlannerTest, WaitsWhenAFasterVehicleFinishesSooner) {
  // One leg left, 1000 m long. Vehicle 0 (1 m/s) is at its start; vehicle
  // 1 (4 m/s) is free in 10 s, also at its start.
  PlannerProblem p;
  p.vehicles = {{0, {0, 0, 5}, 1.0}, {10, {0, 0, 5}, 4.0}};
  p.jobs = {Leg(0, 0, 0, 1000, 1)};
  p.can = {{1}, {1}};
  p.candidates = {0};
  const PlannerChoice c = PlanMission(p);
  EXPECT_TRUE(c.wait);
  EXPECT_DOUBLE_EQ(c.makespan, 10 + 250);
  // Nobody else may do it: vehicle 0 takes it.
  p.can[1][0] = 0;
  const PlannerChoice alone = PlanMission(p);
  EXPECT_FALSE(alone.wait);
  EXPECT_EQ(alone.job, 0u);
  EXPECT_DOUBLE_EQ(alone.makespan, 1000);
}

TEST(PlannerTest, KeepsTheNearestUnlessAnotherPlanIsMuchBetter) {
  // Two vehicles at the two ends of a row of legs; vehicle 0 may start
  // either of its two nearest. Starting the near one is the plan of
  // two sweeps towards each other, never worse by the margin.
  PlannerProblem p;
  p.vehicles = {{0, {0, 0, 5}, 2.0}, {0, {500, 0, 5}, 2.0}};
  for (uint32_t i = 0; i < 6; ++i) {
    const double x = 100.0 * i;
    p.jobs.push_back(Leg(x, 0, x, 400, i + 1));
  }
  p.can.assign(2, std::vector<uint8_t>(6, 1));
  p.candidates = {0, 1};
  const PlannerChoice c = PlanMission(p);
  EXPECT_FALSE(c.wait);
  EXPECT_EQ(c.job, 0u);
  EXPECT_GT(c.makespan, 0);
}

TEST(PlannerTest, IsDeterministicAndPicksACandidate) {
  sim::Rng rng(7, sim::Stream::kMotion);
  for (int round = 0; round < 200; ++round) {
    PlannerProblem p;
    const int vehicles = 1 + static_cast<int>(rng.Uniform() * 4);
    const int jobs = 1 + static_cast<int>(rng.Uniform() * 12);
    for (int u = 0; u < vehicles; ++u) {
      p.vehicles.push_back({rng.Uniform(0, 100),
                            {rng.Uniform(0, 500), rng.Uniform(0, 500), 5},
                            rng.Uniform(0.5, 2.5)});
    }
    p.can.assign(static_cast<size_t>(vehicles), {});
    for (int j = 0; j < jobs; ++j) {
      PlannerJob job =
          Leg(rng.Uniform(0, 500), rng.Uniform(0, 500), rng.Uniform(0, 500),
              rng.Uniform(0, 500), static_cast<uint32_t>(j));
      job.rank = rng.Chance(0.3) ? 1 : 2;
      p.jobs.push_back(job);
      for (int u = 0; u < vehicles; ++u) {
        p.can[static_cast<size_t>(u)].push_back(u == 0 || rng.Chance(0.7) ? 1
                                                                          : 0);
      }
    }
    for (size_t j = 0; j < p.jobs.size() && p.candidates.size() < 3; ++j) {
      p.candidates.push_back(j);
    }
    const PlannerChoice a = PlanMission(p);
    const PlannerChoice b = PlanMission(p);
    EXPECT_EQ(a.job, b.job);
    EXPECT_EQ(a.wait, b.wait);
    EXPECT_EQ(a.makespan, b.makespan);
    if (!a.wait) {
      EXPECT_NE(std::find(p.candidates.begin(), p.candidates.end(), a.job),
                p.candidates.end());
    }
    if (vehicles == 1) EXPECT_FALSE(a.wait);  // nobody else to wait for
  }
}

TEST(SelectionPolicyTest, NamesRoundTrip) {
  for (SelectionPolicy p :
       {SelectionPolicy::kGreedy, SelectionPolicy::kMissionCost}) {
    EXPECT_EQ(ParseSelectionPolicy(SelectionPolicyName(p)), p);
  }
  EXPECT_FALSE(ParseSelectionPolicy("opt").has_value());
}

// Whether `pick`, chosen by self's board, breaks a rule: it must be
// selectable (available: dependencies and constraints hold; eligible:
// capabilities, execution locks, commitments, nobody else on it) and no
// selectable ordinary goal may rank above it.
std::string Violation(const Blackboard& board, NodeIndex pick) {
  const uint32_t self = board.options().self;
  if (!board.Selectable(self, pick)) return "not selectable";
  if (board.graph().node(pick).in_floating) return "";
  for (const auto& [key, n] : board.state().candidates()) {
    if (board.graph().node(n).rank >= board.graph().node(pick).rank) break;
    if (board.Selectable(self, n)) {
      return "'" + board.graph().node(n).name + "' ranks above '" +
             board.graph().node(pick).name + "'";
    }
  }
  return "";
}

// Drives real agents with mission-cost selection in a coarse world:
// operations finish at random, sidescan goals report targets at random,
// frames get through with `comm`. Every selection is checked before the
// agent acts on it. Returns the number of choices checked.
int DriveAndCheck(const Plan& plan, uint64_t seed, double comm) {
  const auto n = static_cast<uint32_t>(std::min<size_t>(plan.fleet.size(), 4));
  std::vector<Agent> agents;
  std::vector<Vec3> pos;
  for (uint32_t v = 0; v < n; ++v) {
    BlackboardOptions o;
    o.self = v;
    o.vehicles = n;
    o.selection = SelectionPolicy::kMissionCost;
    o.broadcast_period_s = 10;
    o.same_target_radius_m = 10;
    agents.emplace_back(plan, o);
    pos.push_back(plan.fleet[v].start);
  }
  sim::Rng rng(seed, sim::Stream::kMotion);
  int checked = 0;
  for (int step = 0; step < 400; ++step) {
    const double t = 10.0 * step;
    for (uint32_t v = 0; v < n; ++v) {
      Blackboard& board = agents[v].board();
      if (!board.CurrentOf(v)) {
        board.PredictDue(t);
        board.PredictIdle(t, v);
        if (auto pick = board.SelectGoal(v, pos[v])) {
          const std::string why = Violation(board, *pick);
          EXPECT_EQ(why, "") << plan.name << " seed " << seed << " t " << t;
          ++checked;
        }
      }
      const auto goal = agents[v].Decide(t, pos[v]);
      if (goal && rng.Chance(0.3)) {
        pos[v] = board.graph().PathOfNode(*goal, pos[v]).track.back();
        if (plan.targets && rng.Chance(0.15)) {
          board.AddOwnTarget(Vec3{pos[v].x + rng.Uniform(-50, 50),
                                  pos[v].y + rng.Uniform(-50, 50), pos[v].z},
                             t);
        }
        agents[v].OperationDone(t);
      }
    }
    for (uint32_t u = 0; u < n; ++u) {
      for (uint32_t v = 0; v < n; ++v) {
        if (u != v && rng.Chance(comm)) {
          agents[v].Receive(agents[u].board().OwnStatus(), t);
        }
      }
    }
  }
  return checked;
}

TEST(MissionCostSelectionTest, TheCheckCatchesALegTakenBeforeATarget) {
  const Plan plan = LoadFile("plans/mcm-4auv.xml");
  BlackboardOptions o;
  o.self = 1;  // Nessie 1: it can film targets
  o.selection = SelectionPolicy::kMissionCost;
  Blackboard board(plan, o);
  ASSERT_TRUE(board.AddOwnTarget(Vec3{100, 100, 5}, 0));
  NodeIndex leg = kNone;
  for (NodeIndex n = 0; n < board.graph().size(); ++n) {
    if (board.graph().node(n).name == "Leg 4") leg = n;
  }
  ASSERT_NE(leg, kNone);
  EXPECT_NE(Violation(board, leg).find("ranks above 'Leg 4'"),
            std::string::npos);
  const auto pick = board.SelectGoal(1, plan.fleet[1].start);
  ASSERT_TRUE(pick);
  EXPECT_EQ(Violation(board, *pick), "");
  EXPECT_EQ(board.graph().node(*pick).name.rfind("Target", 0), 0u);
}

TEST(MissionCostSelectionTest, NeverBreaksARuleOnThePlansInTheRepository) {
  for (const char* file :
       {"plans/loch-earn.xml", "plans/minefield-crossing.xml",
        "plans/mcm-4auv.xml", "plans/harbour-inspection.xml"}) {
    const Plan plan = LoadFile(file);
    for (uint64_t seed = 1; seed <= 4; ++seed) {
      for (double comm : {1.0, 0.3}) {
        EXPECT_GT(DriveAndCheck(plan, seed, comm), 0) << file;
      }
    }
  }
}

TEST(MissionCostSelectionTest, NeverBreaksARuleOnGeneratedPlans) {
  const sim::McmFamilySpec spec;
  for (uint32_t i = 0; i < 6; ++i) {
    const uint64_t seed = sim::FamilyMemberSeed(3, i);
    const Plan plan =
        Load(sim::McmPlanXml(sim::DrawMcmPlan(spec, seed), "p"), "gen.xml");
    EXPECT_GT(DriveAndCheck(plan, seed, i % 2 == 0 ? 1.0 : 0.2), 0);
  }
}

sim::SimConfig OptConfig(uint32_t vehicles, double comm, uint64_t seed) {
  sim::SimConfig c;
  c.system = sim::System::kBiimapsOpt;
  c.vehicles = vehicles;
  c.comm = comm;
  c.seed = seed;
  return c;
}

TEST(MissionCostSelectionTest, SimulatedRunsAreDeterministicAndComplete) {
  const Plan plan = LoadFile("plans/mcm-4auv.xml");
  for (uint32_t n : {2u, 3u, 4u}) {
    for (double comm : {1.0, 0.1}) {
      std::ostringstream a, b;
      const auto x = sim::Simulate(plan, OptConfig(n, comm, 5), &a);
      const auto y = sim::Simulate(plan, OptConfig(n, comm, 5), &b);
      ASSERT_TRUE(x.ok()) << x.status().message();
      ASSERT_TRUE(y.ok()) << y.status().message();
      EXPECT_EQ(a.str(), b.str());
      EXPECT_EQ(x->time_s, y->time_s);
      EXPECT_FALSE(x->timed_out);
      EXPECT_EQ(x->m(), 1.0) << n << " " << comm;
      // Nothing but the status frame goes out.
      EXPECT_LE(x->channel.max_frame_bytes, 32u);
    }
  }
}

TEST(MissionCostSelectionTest, TheSystemIsNamed) {
  EXPECT_EQ(sim::SystemName(sim::System::kBiimapsOpt), "biimaps-opt");
  EXPECT_EQ(sim::ParseSystem("biimaps-opt"), sim::System::kBiimapsOpt);
}

}  // namespace
}  // namespace biimaps::executor
