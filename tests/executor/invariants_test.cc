// SPDX-License-Identifier: Apache-2.0
// The executor's invariants (executor/sim/invariants.h): the checker finds
// violations it is shown, and the executor keeps every invariant on
// generated plans x random comm loss x seeds, with and without comms
// coming back to 100 % part-way.
#include "executor/sim/invariants.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "executor/blackboard.h"
#include "executor/sim/mcm_family.h"
#include "executor/sim/random.h"
#include "executor/sim/simulation.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor::sim {
namespace {

using testing::ParseClean;
using testing::Waypoint;

Plan TwoStepPlan() {
  return ParseClean(
      "<plan name=\"Two\" format=\"1\"><fleet>"
      "<vehicle name=\"A\" id=\"1\" speed=\"1\"/>"
      "<vehicle name=\"B\" id=\"2\" speed=\"1\"/></fleet>"
      "<goal name=\"Root\">" +
      Waypoint("First", 10, 0) +
      Waypoint("Second", 20, 0, "", "<dependency ref=\"First\"/>") +
      "</goal></plan>");
}

NodeIndex NodeNamed(const Blackboard& board, std::string_view name) {
  for (NodeIndex n = 0; n < board.graph().size(); ++n) {
    if (board.graph().node(n).name == name) return n;
  }
  ADD_FAILURE() << name;
  return 0;
}

TEST(InvariantTest, RunningAGoalWhoseDependencyDoesNotHoldIsCaught) {
  const Plan plan = TwoStepPlan();
  Blackboard a(plan, {.self = 0});
  Blackboard b(plan, {.self = 1});
  InvariantChecker checker(plan, *FrameLayout::ForPlan(plan), 10, 1, -1);
  std::vector<const Blackboard*> boards = {&a, &b};
  EXPECT_EQ(checker.Check(boards, 0, 0), std::nullopt);
  // The board does not stop a caller that skips selection: the checker must.
  b.Start(NodeNamed(b, "Second"), 1, {});
  std::optional<std::string> problem = checker.Check(boards, 1, 1);
  ASSERT_TRUE(problem);
  EXPECT_EQ(*problem,
            "invariant violated at step 1 (t=1 s): vehicle 1 'B' runs goal "
            "'Second' (id 2), whose dependencies do not hold in its own "
            "beliefs");
}

TEST(InvariantTest, ABoardThatNeverHearsIsCaughtOnceTheBoundHasPassed) {
  const Plan plan = TwoStepPlan();
  Blackboard a(plan, {.self = 0});
  Blackboard b(plan, {.self = 1});
  InvariantChecker checker(plan, *FrameLayout::ForPlan(plan), 10, 1, 0);
  std::vector<const Blackboard*> boards = {&a, &b};
  a.Start(NodeNamed(a, "First"), 0, {});
  ASSERT_TRUE(a.Finish(5));
  const double bound = checker.ConvergenceBound(1);
  EXPECT_EQ(bound, 22);  // one frame, a period of offset, two steps
  for (double t = 5; t <= 5 + bound; t += 1) {
    ASSERT_EQ(checker.Check(boards, static_cast<uint64_t>(t), t), std::nullopt)
        << t;
  }
  std::optional<std::string> problem = checker.Check(boards, 28, 28);
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("vehicle 1 has not learned, 28 s after comms "
                          "returned to 100 %, that vehicle 0 completed goal "
                          "id 1"),
            std::string::npos)
      << *problem;
  // Once b hears it, the invariant holds again.
  b.Merge(a.OwnStatus(), 28);
  EXPECT_EQ(checker.Check(boards, 29, 29), std::nullopt);
}

// Small members of the MCM family: a few short legs, so each run is quick.
McmFamilySpec SmallFamily() {
  McmFamilySpec spec;
  spec.legs = {2, 4};
  spec.leg_length_m = {100, 200};
  spec.inspect_s = {10, 30};
  return spec;
}

TEST(InvariantTest, GeneratedPlansKeepEveryInvariantUnderRandomLoss) {
  const McmFamilySpec spec = SmallFamily();
  Rng draw(2026, Stream::kMotion);
  int runs = 0;
  for (uint32_t member = 0; member < 8; ++member) {
    const uint64_t seed = FamilyMemberSeed(21, member);
    const Plan plan = ParseClean(
        McmPlanXml(DrawMcmPlan(spec, seed), FamilyMemberName(21, member)));
    for (int trial = 0; trial < 6; ++trial) {
      SimConfig c;
      c.system = trial % 3 == 2 ? System::kBiimaps2x : System::kBiimaps;
      c.vehicles = 2 + static_cast<uint32_t>(trial % 3);
      c.comm = draw.Uniform(0.0, 1.0);
      c.seed = seed + static_cast<uint64_t>(trial);
      c.mines = 3;
      c.max_time_s = 3 * 3600;
      c.check_invariants = true;
      // Half the runs get every frame through after a lossy start.
      if (trial % 2 == 1) c.comm_restore_s = draw.Uniform(0.0, 900.0);
      StatusOr<RunResult> run = Simulate(plan, c, nullptr);
      ASSERT_TRUE(run.ok()) << run.status().message();
      EXPECT_EQ(run->invariant_violation, "")
          << FamilyMemberName(21, member) << " comm " << c.comm << " seed "
          << c.seed;
      ++runs;
    }
  }
  EXPECT_EQ(runs, 48);
}

TEST(InvariantTest, ExamplePlansKeepEveryInvariant) {
  for (const char* path :
       {"plans/loch-earn.xml", "plans/mcm-4auv.xml",
        "plans/minefield-crossing.xml", "plans/harbour-inspection.xml"}) {
    DiagnosticList list;
    LoadResult loaded = schema::LoadPlan(path, list);
    ASSERT_TRUE(loaded.plan) << path;
    for (double comm : {0.1, 0.5, 1.0}) {
      SimConfig c;
      c.comm = comm;
      c.seed = 7;
      c.check_invariants = true;
      c.comm_restore_s = comm < 1 ? 1200 : -1;
      StatusOr<RunResult> run = Simulate(*loaded.plan, c, nullptr);
      ASSERT_TRUE(run.ok()) << run.status().message();
      EXPECT_EQ(run->invariant_violation, "") << path << " comm " << comm;
    }
  }
}

}  // namespace
}  // namespace biimaps::executor::sim
