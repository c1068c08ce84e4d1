// SPDX-License-Identifier: Apache-2.0
// The stoplight baseline (docs/stoplight.md): the default rule's scripts,
// locked goals kept whole, stoplight points, merged target reports, and
// user scripts (the file format's findings are golden tests in
// tests/data/stoplight/).
#include "executor/sim/stoplight.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "compiler/stoplight_script_file.h"
#include "executor/sim/simulation.h"
#include "executor/sim/stoplight_script.h"
#include "schema/plan_schema.h"
#include "schema/stoplight_schema.h"
#include "tests/executor/test_plan.h"
#include "tests/test_plans.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::executor::sim {
namespace {

using ::biimaps::testing::LoadOk;

std::string Repo(const std::string& path) {
  return std::string(BIIMAPS_SOURCE_DIR) + "/" + path;
}

using ::biimaps::testing::Mcm;
const Plan& Identical() {
  static const Plan plan =
      LoadOk(Repo("tests/data/executor/mcm-4identical-8legs.xml"));
  return plan;
}
const Plan& Locked() {
  static const Plan plan = LoadOk(Repo("tests/data/stoplight/plan.xml"));
  return plan;
}

// "survey: 1 2 3 | inspect: | ..." with "*" for a stoplight point and
// goal names without a "Leg " prefix.
std::string Describe(const Plan& plan, const StoplightScript& s) {
  std::string out;
  for (const VehicleScript& v : s.vehicles) {
    if (!out.empty()) out += " | ";
    out += std::string(ScriptRoleName(v.role)) + ":";
    for (const StoplightStep& step : v.steps) {
      std::string name = step.stoplight ? "*" : plan.goals[step.goal].name;
      if (name.rfind("Leg ", 0) == 0) name = name.substr(4);
      out += " " + name;
    }
  }
  return out;
}

TEST(StoplightScriptTest, MixedFleetCamerasInspectAndTheFastMow) {
  // Nessies (1.5 m/s, camera) inspect; the REMUS (2.0 m/s) survey.
  EXPECT_EQ(Describe(Mcm(), DefaultStoplightScript(Mcm(), 2)),
            "survey: 1 2 3 4 5 6 7 8 9 10 11 12 | inspect:");
  EXPECT_EQ(Describe(Mcm(), DefaultStoplightScript(Mcm(), 3)),
            "survey: 1 2 3 4 5 6 | inspect: | survey: 7 8 9 10 11 12");
  EXPECT_EQ(Describe(Mcm(), DefaultStoplightScript(Mcm(), 4)),
            "survey: 1 2 3 4 5 6 | inspect: | survey: 7 8 9 10 11 12 | "
            "inspect:");
}

TEST(StoplightScriptTest, IdenticalFleetTakesRolesByTheRuleNotByCapability) {
  // floor(N/2) inspect, the higher indices; the survey splits evenly.
  EXPECT_EQ(Describe(Identical(), DefaultStoplightScript(Identical(), 2)),
            "survey: 1 2 3 4 5 6 7 8 | inspect:");
  EXPECT_EQ(Describe(Identical(), DefaultStoplightScript(Identical(), 3)),
            "survey: 1 2 3 4 | survey: 5 6 7 8 | inspect:");
  EXPECT_EQ(Describe(Identical(), DefaultStoplightScript(Identical(), 4)),
            "survey: 1 2 3 4 | survey: 5 6 7 8 | inspect: | inspect:");
  // One vehicle alone does both.
  EXPECT_EQ(Describe(Identical(), DefaultStoplightScript(Identical(), 1)),
            "both: 1 2 3 4 5 6 7 8");
}

TEST(StoplightScriptTest, PureInspectorsInspectAndHybridsSurvey) {
  Plan plan = testing::ParseClean(
      "<plan name=\"p\" format=\"1\"><fleet>"
      "<vehicle name=\"S\" id=\"1\" speed=\"2\" capabilities=\"sidescan\"/>"
      "<vehicle name=\"H\" id=\"2\" speed=\"1\" capabilities=\"sidescan camera "
      "hover\"/>"
      "<vehicle name=\"C\" id=\"3\" speed=\"1\" capabilities=\"camera hover\"/>"
      "</fleet><targets><goal name=\"T\"><operation><inspect/></operation>"
      "</goal></targets><goal name=\"M\"><goal name=\"Scan\"><operation>"
      "<sidescan/></operation>" +
      testing::Waypoint("A", 0, 10) + testing::Waypoint("B", 0, 20) +
      testing::Waypoint("D", 0, 30) + "</goal></goal></plan>");
  // C can only inspect, so it does (k = 1 is reached); S and H survey in
  // proportion to speed: two of the three legs to S.
  EXPECT_EQ(Describe(plan, DefaultStoplightScript(plan, 3)),
            "survey: A B | survey: D | inspect:");
  // Nobody can inspect: everybody surveys.
  Plan blind = testing::ParseClean(
      "<plan name=\"p\" format=\"1\"><fleet>"
      "<vehicle name=\"S\" id=\"1\" speed=\"1\" capabilities=\"sidescan\"/>"
      "<vehicle name=\"R\" id=\"2\" speed=\"1\" capabilities=\"sidescan\"/>"
      "</fleet><targets><goal name=\"T\"><operation><inspect/></operation>"
      "</goal></targets><goal name=\"M\"><goal name=\"Scan\"><operation>"
      "<sidescan/></operation>" +
      testing::Waypoint("A", 0, 10) + testing::Waypoint("B", 0, 20) +
      "</goal></goal></plan>");
  EXPECT_EQ(Describe(blind, DefaultStoplightScript(blind, 2)),
            "survey: A | survey: B");
}

TEST(StoplightScriptTest, LockedGoalsGoWholeToOneVehicleAfterAStoplight) {
  // Two vehicles: AUV 1 surveys all, a stoplight before the locked leg.
  EXPECT_EQ(Describe(Locked(), DefaultStoplightScript(Locked(), 2)),
            "survey: 1 2 3 4 5 * 6 start 6 end 7 8 Photo | inspect:");
  // Three: AUV 1 (1.5 m/s) and REMUS (2.0 m/s) share the nine leaves;
  // the locked pair stays with REMUS. Photo needs a camera, so AUV 1 does
  // it, after a stoplight: it depends on REMUS's Leg 8.
  EXPECT_EQ(Describe(Locked(), DefaultStoplightScript(Locked(), 3)),
            "survey: 1 2 3 4 * Photo | inspect: | survey: 5 * 6 start 6 end 7 "
            "8");
}

TEST(StoplightScriptTest, TheDefaultScriptReadsBackAsItself) {
  for (const Plan* plan : {&Mcm(), &Identical(), &Locked()}) {
    for (uint32_t n = 1; n <= plan->fleet.size(); ++n) {
      const StoplightScript script = DefaultStoplightScript(*plan, n);
      const std::string xml = WriteStoplightScript(*plan, script);
      DiagnosticList list;
      std::optional<StoplightScriptFile> file = ParseStoplightScript(
          xml, "printed.xml", schema::StoplightScriptSchema(), list);
      ASSERT_TRUE(file) << xml;
      std::optional<StoplightScript> back =
          ResolveStoplightScript(*plan, *file, n, list);
      ASSERT_TRUE(back) << xml;
      EXPECT_EQ(*back, script) << xml;
      for (const Diagnostic& d : list.items()) {
        EXPECT_EQ(d.code, Code::kUnscriptedGoal) << d.message;
      }
    }
  }
}

TEST(StoplightScriptTest, TheExampleScriptIsWhatRuns) {
  DiagnosticList list;
  StoplightScriptLoad file = schema::LoadStoplightScript(
      Repo("plans/scripts/mcm-4auv.stoplight.xml"), list);
  ASSERT_TRUE(file.script);
  std::optional<StoplightScript> script =
      ResolveStoplightScript(Mcm(), *file.script, 4, list);
  ASSERT_TRUE(script);
  EXPECT_TRUE(list.items().empty());
  EXPECT_EQ(Describe(Mcm(), *script),
            "survey: 1 2 3 * 4 5 6 | inspect: | survey: 7 8 9 * 10 11 12 | "
            "inspect:");
  std::vector<StoplightScript> given = {*script};
  SimConfig c;
  c.system = System::kStoplight;
  c.vehicles = 4;
  c.seed = 3;
  c.stoplight_scripts = &given;
  std::ostringstream log;
  StatusOr<RunResult> run = Simulate(Mcm(), c, &log);
  ASSERT_TRUE(run.ok()) << run.status().message();
  EXPECT_EQ(run->achieved, run->goals);
  EXPECT_THAT(log.str(),
              HasSubstr("REMUS 1: waiting at stoplight before Leg 4"));
  EXPECT_THAT(log.str(), HasSubstr("REMUS 2: passed stoplight before Leg 10"));
  // The default rule's script has no such point.
  c.stoplight_scripts = nullptr;
  std::ostringstream plain;
  ASSERT_TRUE(Simulate(Mcm(), c, &plain).ok());
  EXPECT_THAT(plain.str(), Not(HasSubstr("stoplight before")));
}

// "[00:06:19] REMUS: waiting ..." -> seconds, or -1 when absent.
double TimeOf(const std::string& log, const std::string& text) {
  const size_t at = log.find(text);
  if (at == std::string::npos) return -1;
  const size_t line = log.rfind('\n', at) + 1;
  const int h = std::stoi(log.substr(line + 1, 2));
  const int m = std::stoi(log.substr(line + 4, 2));
  const int s = std::stoi(log.substr(line + 7, 2));
  return h * 3600 + m * 60 + s;
}

TEST(StoplightRunTest, ALockStoplightWaitsToHearEveryVehicleAfterReachingIt) {
  for (double comm : {1.0, 0.3}) {
    SimConfig c;
    c.system = System::kStoplight;
    c.vehicles = 3;
    c.comm = comm;
    c.seed = 2;
    std::ostringstream out;
    StatusOr<RunResult> run = Simulate(Locked(), c, &out);
    ASSERT_TRUE(run.ok()) << run.status().message();
    const std::string log = out.str();
    SCOPED_TRACE(log);
    const double wait =
        TimeOf(log, "REMUS: waiting at stoplight before Leg 6 start");
    const double pass =
        TimeOf(log, "REMUS: passed stoplight before Leg 6 start");
    const double start = TimeOf(log, "REMUS: executing Leg 6 start");
    ASSERT_GE(wait, 0);
    // Every vehicle broadcasts every 10 s: at full comms the light turns
    // green within one period; at 30 % it takes longer than one frame.
    EXPECT_GT(pass, wait);
    if (comm == 1.0) {
      EXPECT_LE(pass, wait + 10);
    }
    EXPECT_EQ(start, pass);
    EXPECT_LT(pass, TimeOf(log, "REMUS: executing Leg 6 end"));
    EXPECT_THAT(log, Not(HasSubstr("AUV 1: executing Leg 6")));
    // Photo waits at its stoplight and then for REMUS's Leg 8.
    EXPECT_GE(TimeOf(log, "AUV 1: executing Photo"),
              TimeOf(log, "REMUS: finished Leg 8"));
  }
}

TEST(StoplightRunTest, ReportsOfOneMineBySeveralVehiclesAreOneTarget) {
  // Identical fleet of three: AUV 1 and AUV 2 survey, AUV 3 inspects.
  const Plan& plan = Identical();
  const StoplightScript script = DefaultStoplightScript(plan, 3);
  ASSERT_EQ(script.vehicles[2].role, ScriptRole::kInspect);
  std::vector<std::unique_ptr<Controller>> c;
  const GoalState initial(plan);
  for (uint32_t v = 0; v < 3; ++v) {
    c.push_back(MakeStoplightController(initial, v, 3, script));
  }
  // Both surveyors' sonars report the same mine, 4 m apart.
  c[0]->Discover(Vec3{75, 200, 5}, 10);
  c[1]->Discover(Vec3{78, 203, 5}, 11);
  for (uint32_t from = 0; from < 3; ++from) {
    for (uint32_t to = 0; to < 3; ++to) {
      if (from != to) c[to]->Receive(c[from]->Status(), true, 12);
    }
  }
  ASSERT_EQ(c[2]->board().graph().instances().size(), 2u);
  const Vec3 at{75, 200, 5};
  c[2]->BeginStep(13, /*transmits=*/true);
  std::optional<NodeIndex> first = c[2]->Decide(13, at);
  ASSERT_TRUE(first);
  EXPECT_NE(c[2]->board().graph().node(*first).instance, kNone);
  EXPECT_TRUE(c[2]->OperationDone(90));
  // The other report is the same mine: nothing is left to inspect.
  c[2]->BeginStep(91, /*transmits=*/true);
  EXPECT_FALSE(c[2]->Decide(91, at).has_value());
}

}  // namespace
}  // namespace biimaps::executor::sim
