// SPDX-License-Identifier: Apache-2.0
// The dirty-set evaluation (EvaluationMode::kDirty, docs/executor.md,
// "Incremental evaluation") against the reference that re-evaluates every
// reader of a changed input (kFull): the same goal states, flips and
// versions after every input of a random sequence, and byte-identical
// timelines and results of whole simulated runs on the repository's plans
// and on generated MCM plans of several sizes and seeds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "executor/goal_state.h"
#include "executor/sim/mcm_family.h"
#include "executor/sim/random.h"
#include "executor/sim/simulation.h"
#include "tests/executor/test_plan.h"

namespace biimaps::executor {
namespace {

using testing::ParseClean;
using testing::Waypoint;

constexpr const char* kOps[] = {"eq", "ne", "lt", "le", "gt", "ge"};

// Thresholds the random inputs hit exactly, cross and miss.
constexpr double kConstants[] = {-2, -1, 0, 0.5, 1, 2, 3};

// A comparison of variable x or y with one of kConstants.
std::string Var(std::string_view name, uint32_t i) {
  return "<var name=\"" + std::string(name) + "\" op=\"" + kOps[i % 6] +
         "\" value=\"" + std::to_string(kConstants[(i / 6) % 7]) + "\"/>";
}

// 84 leaves under seven groups. Comparisons live in constraints (the
// only place the language allows them): every leaf has one on x, some an
// and/or/not of comparisons on x and y; some leaves depend on an earlier
// one or wait for a message; each group has a constraint on y or x, and
// some complete on a message.
std::string ComparisonPlan() {
  std::string body;
  uint32_t k = 0;
  for (uint32_t g = 0; g < 7; ++g) {
    std::string group = "<goal name=\"G" + std::to_string(g) + "\">";
    group +=
        "<constraint>" +
        (g % 2 == 0 ? Var("y", g * 7) : "<not>" + Var("x", g * 11) + "</not>") +
        "</constraint>";
    if (g % 3 == 0) {
      group += "<condition><or><completed ref=\"L" + std::to_string(k) +
               "\"/><message type=\"m" + std::to_string(g % 2) +
               "\"/></or></condition>";
    }
    for (uint32_t l = 0; l < 12; ++l, ++k) {
      std::string inner;
      if (l > 0 && k % 5 == 2) {
        inner += "<dependency ref=\"L" + std::to_string(k - 1) + "\"/>";
      }
      inner += "<constraint>" + Var("x", k) + "</constraint>";
      if (k % 4 == 1) {
        inner += "<constraint><or>" + Var("y", k * 3) + "<and>" +
                 Var("x", k + 2) + Var("y", k + 5) + "</and></or></constraint>";
      }
      if (k % 7 == 3) {
        inner += "<condition><message type=\"m" + std::to_string(k % 3) +
                 "\" source=\"s" + std::to_string(k % 2) + "\"/></condition>";
      }
      group += Waypoint("L" + std::to_string(k), k, g, "", inner);
    }
    body += group + "</goal>";
  }
  return "<plan name=\"comparisons\" format=\"1\"><world>"
         "<variable name=\"x\" type=\"number\"/>"
         "<variable name=\"y\" type=\"number\"/></world>"
         "<fleet><vehicle name=\"A\" id=\"1\" speed=\"1\"/></fleet>"
         "<goal name=\"Mission\">" +
         body + "</goal></plan>";
}

// Everything a GoalState shows, in a fixed order.
std::string Snapshot(GoalState& state) {
  std::string out = "version " + std::to_string(state.version()) + "\n";
  for (const auto& [n, complete] : state.TakeFlips()) {
    out += "flip " + std::to_string(n) + (complete ? " +\n" : " -\n");
  }
  for (NodeIndex n = 0; n < state.graph().size(); ++n) {
    out += std::to_string(n) + ":" + (state.Complete(n) ? "c" : "-") +
           (state.Complete(n, kConfirmed) ? "C" : "-") +
           (state.Available(n) ? "a" : "-") + (state.Enabled(n) ? "e" : "-") +
           (state.DependenciesHold(n) ? "d" : "-") + " ";
  }
  for (const auto& [key, n] : state.candidates()) {
    out += " " + std::to_string(n);
  }
  return out;
}

// A value for x or y: a constant exactly, one between two, beyond them,
// -0, an infinity or NaN.
double Draw(sim::Rng& rng) {
  const double u = rng.Uniform();
  if (u < 0.4) return kConstants[static_cast<int>(rng.Uniform() * 7) % 7];
  if (u < 0.8) return rng.Uniform(-3, 4);
  if (u < 0.85) return -0.0;
  if (u < 0.9) return std::numeric_limits<double>::infinity();
  if (u < 0.95) return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

TEST(DirtySetTest, GoalStateMatchesFullEvaluationAfterEveryInput) {
  const Plan plan = ParseClean(ComparisonPlan());
  ASSERT_EQ(plan.variables.size(), 2u);
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    GoalState full(plan, EvaluationMode::kFull);
    GoalState dirty(plan, EvaluationMode::kDirty);
    ASSERT_EQ(dirty.mode(), EvaluationMode::kDirty);
    ASSERT_EQ(Snapshot(full), Snapshot(dirty));
    sim::Rng rng(seed, sim::Stream::kPlanFamily);
    for (int step = 0; step < 300; ++step) {
      const double u = rng.Uniform();
      if (u < 0.8) {
        const auto variable = static_cast<uint32_t>(u < 0.5 ? 0 : 1);
        const double value = Draw(rng);
        full.SetWorld(variable, value);
        dirty.SetWorld(variable, value);
      } else if (u < 0.9) {
        const std::string type = "m" + std::to_string(step % 3);
        const std::string source = "s" + std::to_string(step % 4);
        full.PostMessage(type, source);
        dirty.PostMessage(type, source);
      } else {
        const auto n = static_cast<NodeIndex>(
            rng.Uniform() * static_cast<double>(plan.goals.size()));
        const Assertion a = u < 0.95 ? Assertion::kPredicted : Assertion::kNone;
        full.SetAssertion(n, a);
        dirty.SetAssertion(n, a);
      }
      ASSERT_EQ(Snapshot(full), Snapshot(dirty)) << "step " << step;
    }
  }
}

namespace simcheck {

using sim::SimConfig;
using sim::Simulate;
using sim::System;

// A run's timeline and its figures, as text.
std::string Timeline(const Plan& plan, SimConfig config, EvaluationMode mode) {
  config.evaluation = mode;
  std::ostringstream log;
  const StatusOr<sim::RunResult> run = Simulate(plan, config, &log);
  EXPECT_TRUE(run.ok()) << run.status().message();
  if (!run.ok()) return std::string(run.status().message());
  return log.str() + "\ngoals " + std::to_string(run->goals) + " achieved " +
         std::to_string(run->achieved) + " redundant " +
         std::to_string(run->redundant) + " rollbacks " +
         std::to_string(run->rollbacks) + " predictions " +
         std::to_string(run->predictions) + " found " +
         std::to_string(run->mines_found) + " time " +
         std::to_string(run->time_s) + " violation '" +
         run->invariant_violation + "'";
}

// Configurations that drive the inputs the dirty sets skip: a battery
// that runs low within the run, a leak, lossy comms and predictions.
std::vector<SimConfig> Configs(uint64_t seed, uint32_t fleet) {
  std::vector<SimConfig> out;
  for (System system : {System::kBiimaps, System::kBiimaps2x,
                        System::kStoplight, System::kBiimapsOpt}) {
    SimConfig c;
    c.system = system;
    c.vehicles = std::min<uint32_t>(fleet, 2 + seed % 3);
    c.seed = seed;
    c.comm = system == System::kStoplight ? 1.0 : 0.6;
    c.max_time_s = 3 * 3600;
    c.battery_hours = 1.5;
    c.check_invariants = system != System::kStoplight;
    if (seed % 2 == 0) c.leak = sim::LeakEvent{0, 1200};
    out.push_back(c);
  }
  return out;
}

void ExpectSameRuns(const Plan& plan, uint64_t seed) {
  for (const SimConfig& config : Configs(seed, plan.fleet.size())) {
    SCOPED_TRACE(::testing::Message() << sim::SystemName(config.system));
    const std::string full = Timeline(plan, config, EvaluationMode::kFull);
    const std::string dirty = Timeline(plan, config, EvaluationMode::kDirty);
    EXPECT_FALSE(full.empty());
    EXPECT_EQ(full, dirty);
  }
}

// Every plan in plans/ with a fleet to simulate (figure2-waypoint has none).
TEST(DirtySetTest, RepositoryPlansRunTheSameBothWays) {
  for (const char* name : {"harbour-inspection", "loch-earn", "loch-earn-geo",
                           "mcm-4auv", "minefield-crossing"}) {
    SCOPED_TRACE(name);
    const Plan plan = ::biimaps::testing::LoadOk(
        std::string(BIIMAPS_SOURCE_DIR) + "/plans/" + name + ".xml");
    ASSERT_FALSE(plan.fleet.empty());
    ExpectSameRuns(plan, 3);
  }
}

// Messages and held world values reach the dirty path's message and
// threshold indexes through the simulator too.
TEST(DirtySetTest, MessagesAndWorldSettingsRunTheSameBothWays) {
  const Plan plan = ::biimaps::testing::LoadOk(std::string(BIIMAPS_SOURCE_DIR) +
                                               "/plans/harbour-inspection.xml");
  ASSERT_FALSE(plan.variables.empty());
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    SimConfig c;
    c.seed = seed;
    c.max_time_s = 3 * 3600;
    c.battery_hours = 2;
    c.messages = {{"hull-contact", "cad-cac", 600.0 * seed},
                  {"other", "", 900}};
    for (uint32_t v = 0; v < plan.variables.size(); ++v) {
      if (plan.variables[v].name == "visibility") {
        c.world.push_back({v, seed == 2 ? 1.0 : 5.0});
      }
    }
    EXPECT_EQ(Timeline(plan, c, EvaluationMode::kFull),
              Timeline(plan, c, EvaluationMode::kDirty))
        << "seed " << seed;
  }
}

TEST(DirtySetTest, GeneratedMcmPlansRunTheSameBothWays) {
  for (const double legs : {4.0, 10.0, 24.0}) {
    sim::McmFamilySpec spec;
    spec.legs = {legs, legs};
    for (uint64_t seed = 1; seed <= 3; ++seed) {
      SCOPED_TRACE(::testing::Message() << legs << " legs, seed " << seed);
      const Plan plan = ParseClean(
          sim::McmPlanXml(sim::DrawMcmPlan(spec, seed), "generated"));
      ASSERT_FALSE(plan.fleet.empty());
      ExpectSameRuns(plan, seed);
    }
  }
}

}  // namespace simcheck

}  // namespace
}  // namespace biimaps::executor
