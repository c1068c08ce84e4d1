// SPDX-License-Identifier: Apache-2.0
// The linter's compact structures (docs/performance.md, "Memory") against
// the plain ones they replaced: the reversed wait graph built by counting
// sort against lists of lists, the flat constraint chains against the
// domains they store, the bit vector, and the release of analyses after
// their last reader.
#include <gtest/gtest.h>

#include <vector>

#include "executor/sim/random.h"
#include "lint/achievability.h"
#include "lint/bit_vector.h"
#include "lint/check.h"
#include "lint/constraint_domain.h"
#include "lint/cycle_check.h"
#include "lint/dependency_graph.h"
#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using executor::sim::Mix64;
using testing::ParseOk;
using testing::PlanMaker;

// A tree of `goals` goals with dependencies on goals before and after
// each goal in index order, so the wait graph's edges go both ways.
Plan TangledPlan(uint32_t goals) {
  PlanMaker maker(goals);
  maker.Goal("Root");
  for (uint32_t g = 1; g < goals; ++g) {
    maker.Goal("G" + std::to_string(g), static_cast<GoalIndex>(Mix64(g) % g));
  }
  for (uint32_t g = 1; g < goals; ++g) {
    for (uint32_t k = 0; k < Mix64(g * 7 + 1) % 4; ++k) {
      maker.Depend(g, static_cast<GoalIndex>(Mix64(g * 131 + k) % goals));
    }
  }
  return maker.Finish();
}

TEST(CompactStructuresTest, WatchersAreTheInputsReversed) {
  const Plan plan = TangledPlan(400);
  const PlanFacts facts(plan);
  const WaitGraph graph(plan, facts);
  const WaitWatchers watchers(graph);
  std::vector<std::vector<NodeId>> reversed(graph.node_count());
  size_t edges = 0;
  for (NodeId n = 0; n < graph.node_count(); ++n) {
    for (NodeId input : graph.Inputs(n)) reversed[input].push_back(n);
    edges += graph.Inputs(n).size();
  }
  ASSERT_GT(edges, 1000U);
  size_t seen = 0;
  for (NodeId n = 0; n < graph.node_count(); ++n) {
    std::span<const NodeId> of = watchers.Of(n);
    EXPECT_EQ(std::vector<NodeId>(of.begin(), of.end()), reversed[n])
        << "node " << n;
    seen += of.size();
  }
  EXPECT_EQ(seen, edges);
}

TEST(CompactStructuresTest, NeededMatchesTheInputsOfEachKind) {
  const Plan plan = ParseOk(R"(<plan name="P" format="1">
  <world><variable name="x" type="number" source="s"/></world>
  <goal name="M">
    <goal name="A"><operation><surface/></operation></goal>
    <goal name="B"><operation><surface/></operation></goal>
    <goal name="F" floating="true">
      <constraint><var name="x" op="lt" value="1"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="C">
      <dependency><or><completed ref="A"/><completed ref="B"/></or></dependency>
      <dependency><atleast n="2"><completed ref="A"/><completed ref="B"/>
        <completed ref="F"/></atleast></dependency>
      <dependency><atleast n="4"><completed ref="A"/><completed ref="B"/>
        </atleast></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)");
  const PlanFacts facts(plan);
  const WaitGraph graph(plan, facts);
  const GoalIndex c = 4;
  ASSERT_EQ(plan.goals[c].name, "C");
  EXPECT_EQ(graph.Needed(graph.ReadyNode(c)), 4U);         // parent and 3 deps
  EXPECT_EQ(graph.Needed(graph.CompleteNode(3)), kNever);  // floating F
  std::vector<uint32_t> needed;
  for (ExprIndex root : plan.goals[c].dependencies) {
    needed.push_back(graph.Needed(graph.ExprNode(root)));
  }
  EXPECT_EQ(needed, (std::vector<uint32_t>{1, 2, kNever}));
}

TEST(CompactStructuresTest, FlatChainsStoreTheDomainsTheyWereGiven) {
  const Plan plan = ParseOk(R"(<plan name="P" format="1">
  <world>
    <variable name="x" type="number" min="0" max="100" source="s"/>
    <variable name="y" type="number" source="s"/>
  </world>
  <goal name="M">
    <constraint><or><var name="x" op="lt" value="10"/><var name="x" op="gt" value="90"/></or></constraint>
    <goal name="A">
      <constraint><var name="y" op="ne" value="3"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="B">
      <constraint><var name="x" op="gt" value="50"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="C">
      <constraint><var name="x" op="gt" value="20"/></constraint>
      <constraint><var name="x" op="lt" value="30"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)");
  const PlanFacts facts(plan);
  const ConstraintChains chains(plan, facts);
  auto same = [](const Domain& a, const Domain& b) {
    if (a.boxes.size() != b.boxes.size()) return false;
    for (size_t i = 0; i < a.boxes.size(); ++i) {
      if (a.boxes[i].size() != b.boxes[i].size()) return false;
      for (size_t j = 0; j < a.boxes[i].size(); ++j) {
        const Bound& p = a.boxes[i][j];
        const Bound& q = b.boxes[i][j];
        if (p.variable != q.variable || p.range.lo != q.range.lo ||
            p.range.hi != q.range.hi || p.range.lo_open != q.range.lo_open ||
            p.range.hi_open != q.range.hi_open) {
          return false;
        }
      }
    }
    return true;
  };
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    EXPECT_TRUE(same(chains.Own(g), OwnDomain(plan, g, true))) << g;
    const Domain chain =
        g == 0 ? OwnDomain(plan, 0, true)
               : Meet(OwnDomain(plan, 0, true), OwnDomain(plan, g, true));
    EXPECT_TRUE(same(chains.Chain(g), chain)) << g;
    EXPECT_EQ(chains.Satisfiable(g), !chain.Never()) << g;
    for (GoalIndex h = 0; h < plan.goals.size(); ++h) {
      EXPECT_EQ(chains.Compatible(g, h),
                !Meet(chains.Chain(g), chains.Chain(h)).Never())
          << g << " " << h;
    }
  }
  EXPECT_FALSE(chains.Satisfiable(3));   // C: (20, 30) outside x<10|x>90
  EXPECT_TRUE(chains.Compatible(1, 2));  // A: y != 3, B: x > 90
}

TEST(CompactStructuresTest, BitVectorSetsAndClearsSingleBits) {
  BitVector bits(130);
  EXPECT_EQ(bits.size(), 130U);
  for (size_t i : {0, 63, 64, 129}) bits.Set(i);
  bits.Assign(64, false);
  bits.Assign(65, true);
  std::vector<size_t> set;
  for (size_t i = 0; i < bits.size(); ++i) {
    if (bits[i]) set.push_back(i);
  }
  EXPECT_EQ(set, (std::vector<size_t>{0, 63, 65, 129}));
}

TEST(CompactStructuresTest, ReleasedAnalysesAreComputedAgainTheSame) {
  const Plan plan = TangledPlan(200);
  LintContext context(plan);
  const BitVector before = context.achievability().holds;
  const size_t cycles = context.cycles().cycles.size();
  context.Release(kWaitGraphAnalysis | kConstraintAnalysis |
                  kAchievabilityAnalysis | kCycleAnalysis);
  const BitVector& after = context.achievability().holds;
  ASSERT_EQ(after.size(), before.size());
  for (size_t n = 0; n < before.size(); ++n) EXPECT_EQ(after[n], before[n]);
  EXPECT_EQ(context.cycles().cycles.size(), cycles);
  EXPECT_GT(cycles, 0U);
}

}  // namespace
}  // namespace biimaps::lint
