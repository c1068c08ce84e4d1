// SPDX-License-Identifier: Apache-2.0
// Copies of a GoalState share its graph and watcher tables until one of
// them instantiates a target (copy on write, executor/goal_state.h): each
// copy must still go on exactly as a state built on its own would. Random
// input sequences (world values, assertions, own completions, targets
// instantiated) go to copies of one state and to independently built
// states, and every state shows the same after every input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "executor/goal_state.h"
#include "executor/sim/mcm_family.h"
#include "executor/sim/random.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor {
namespace {

using testing::ParseClean;

// Everything a GoalState shows, in a fixed order (flips taken).
std::string Snapshot(GoalState& state) {
  std::string out = "version " + std::to_string(state.version()) + "\n";
  for (const auto& [n, complete] : state.TakeFlips()) {
    out += "flip " + std::to_string(n) + (complete ? " +\n" : " -\n");
  }
  const GoalGraph& graph = state.graph();
  out += "nodes " + std::to_string(graph.size()) + " instances " +
         std::to_string(graph.instances().size()) + "\n";
  for (NodeIndex n = 0; n < graph.size(); ++n) {
    out += std::to_string(n) + ":" + (state.Complete(n) ? "c" : "-") +
           (state.Complete(n, kConfirmed) ? "C" : "-") +
           (state.Available(n) ? "a" : "-") + (state.Enabled(n) ? "e" : "-") +
           (state.OpDone(n) ? "o" : "-") + " ";
  }
  for (const auto& [key, n] : state.candidates()) {
    out += " " + std::to_string(n);
  }
  return out;
}

// One random input, applied alike to `a` and `b` (which show the same).
void Input(sim::Rng& rng, const Plan& plan, GoalState& a, GoalState& b) {
  const double u = rng.Uniform();
  const uint32_t size = a.graph().size();
  const auto pick = [&](uint32_t n) {
    return static_cast<uint32_t>(rng.Uniform() * n) % n;
  };
  if (u < 0.3 && !plan.variables.empty()) {
    const uint32_t v = pick(static_cast<uint32_t>(plan.variables.size()));
    const double value = rng.Uniform(-10, 110);
    a.SetWorld(v, value);
    b.SetWorld(v, value);
  } else if (u < 0.55) {
    const NodeIndex n = pick(size);
    const Assertion as = u < 0.4 ? Assertion::kConfirmed : Assertion::kNone;
    a.SetAssertion(n, as);
    b.SetAssertion(n, as);
  } else if (u < 0.8) {
    const NodeIndex n = pick(size);
    a.SetOpDone(n);
    b.SetOpDone(n);
  } else {
    const uint32_t v = pick(static_cast<uint32_t>(plan.fleet.size()));
    const uint32_t k = pick(4);
    if (!a.graph().ValidBlock(v, k) || a.graph().FindInstance(v, k)) return;
    const Vec3 at{rng.Uniform(0, 500), rng.Uniform(0, 500), 0};
    EXPECT_EQ(a.Instantiate(v, k, at), b.Instantiate(v, k, at));
  }
}

TEST(SharedShapeTest, CopiesGoOnAsStatesBuiltAlone) {
  sim::McmFamilySpec spec;
  spec.legs = {6, 6};
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    const Plan plan =
        ParseClean(sim::McmPlanXml(sim::DrawMcmPlan(spec, seed), "generated"));
    ASSERT_TRUE(plan.targets.has_value());
    // Three copies of one state (sharing its shape), each paired with a
    // state built alone; the original goes on too.
    GoalState original(plan);
    std::vector<GoalState> copies(3, original);
    std::vector<GoalState> alone;
    for (int i = 0; i < 4; ++i) alone.emplace_back(plan);
    copies.push_back(original);
    sim::Rng rng(seed, sim::Stream::kPlanFamily);
    for (int step = 0; step < 400; ++step) {
      const auto i = static_cast<size_t>(step % 4);
      const uint32_t before = copies[(i + 1) % 4].graph().size();
      Input(rng, plan, copies[i], alone[i]);
      // An input to one copy changes no other, its graph included.
      ASSERT_EQ(copies[(i + 1) % 4].graph().size(), before);
      for (size_t j = 0; j < 4; ++j) {
        ASSERT_EQ(Snapshot(copies[j]), Snapshot(alone[j]))
            << "step " << step << ", state " << j;
      }
    }
    // The original, given no input, is still the fresh state.
    GoalState fresh(plan);
    EXPECT_EQ(Snapshot(original), Snapshot(fresh));
  }
}

// A copy of a state that has instantiated targets shares the larger shape
// and goes on as the state it copied.
TEST(SharedShapeTest, CopyAfterInstantiatingGoesOnAsTheOriginal) {
  sim::McmFamilySpec spec;
  spec.legs = {4, 4};
  const Plan plan =
      ParseClean(sim::McmPlanXml(sim::DrawMcmPlan(spec, 2), "generated"));
  GoalState a(plan);
  ASSERT_TRUE(a.graph().ValidBlock(0, 0));
  a.Instantiate(0, 0, Vec3{100, 100, 0});
  GoalState b = a;
  EXPECT_EQ(&a.graph(), &b.graph());  // shared until one writes
  sim::Rng rng(9, sim::Stream::kPlanFamily);
  for (int step = 0; step < 300; ++step) {
    Input(rng, plan, a, b);
    ASSERT_EQ(Snapshot(a), Snapshot(b)) << "step " << step;
  }
}

}  // namespace
}  // namespace biimaps::executor
