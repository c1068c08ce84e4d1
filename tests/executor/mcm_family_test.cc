// SPDX-License-Identifier: Apache-2.0
// The generated MCM family: deterministic, within its ranges, every member
// accepted by the real front end (with the schema) and clean under the
// real linter, fleets that can always inspect, and a spec validation that
// names the option at fault.
#include "executor/sim/mcm_family.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>
#include <string>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/goal_graph.h"
#include "executor/sim/random.h"
#include "executor/sim/simulation.h"
#include "executor/sim/survey.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

using ::testing::HasSubstr;

namespace biimaps::executor::sim {
namespace {

std::string Xml(const McmFamilySpec& spec, uint64_t seed) {
  return McmPlanXml(DrawMcmPlan(spec, seed), SeededPlanName(seed));
}

// Every diagnostic of the front end and the linter, as "line:col: message".
std::vector<std::string> Findings(const std::string& xml, Plan* out) {
  DiagnosticList list;
  std::optional<Plan> plan =
      ParsePlan(xml, "generated.xml", schema::ValidatingOptions(), list);
  if (plan) (void)lint::Lint(*plan, lint::LintOptions{}, list);
  std::vector<std::string> findings;
  for (const Diagnostic& d : list.items()) {
    findings.push_back(std::to_string(d.loc.line) + ":" +
                       std::to_string(d.loc.column) + ": " + d.message);
  }
  if (!plan) findings.emplace_back("no plan");
  if (plan && out != nullptr) *out = std::move(*plan);
  return findings;
}

TEST(McmFamilyTest, SameSpecAndSeedGiveTheSameBytes) {
  const McmFamilySpec spec;
  EXPECT_EQ(Xml(spec, 42), Xml(spec, 42));
  EXPECT_NE(Xml(spec, 42), Xml(spec, 43));
  EXPECT_EQ(FamilyMemberSeed(7, 3), FamilyMemberSeed(7, 3));
  std::set<uint64_t> seeds;
  for (uint32_t i = 0; i < 1000; ++i) seeds.insert(FamilyMemberSeed(7, i));
  EXPECT_EQ(seeds.size(), 1000u);
  EXPECT_NE(FamilyMemberSeed(7, 0), FamilyMemberSeed(8, 0));
  EXPECT_EQ(FamilyMemberName(7, 3), "mcm-7-003");
  EXPECT_EQ(FamilyMemberName(7, 1234), "mcm-7-1234");
  EXPECT_EQ(SeededPlanName(9), "mcm-seed-9");
}

TEST(McmFamilyTest, TwoHundredMembersLintClean) {
  std::set<FleetKind> kinds;
  for (uint32_t i = 0; i < 200; ++i) {
    McmFamilySpec spec;
    spec.fleet_size = 4 + i % 5;  // 4..8
    const uint64_t seed = FamilyMemberSeed(1, i);
    const McmPlanParams p = DrawMcmPlan(spec, seed);
    kinds.insert(p.fleet);
    Plan plan;
    const std::vector<std::string> findings =
        Findings(McmPlanXml(p, FamilyMemberName(1, i)), &plan);
    EXPECT_TRUE(findings.empty())
        << "member " << i << ": " << ::testing::PrintToString(findings);
    EXPECT_EQ(plan.fleet.size(), spec.fleet_size);
    EXPECT_EQ(plan.name, FamilyMemberName(1, i));
  }
  // Over 200 draws every fleet kind came up.
  EXPECT_EQ(kinds.size(), 3u);
}

TEST(McmFamilyTest, ExtremeSpecsLintClean) {
  McmFamilySpec small;
  small.legs = {2, 2};
  small.leg_length_m = {100, 100};
  small.spacing_m = {10, 10};
  small.sidescan_range_m = {10, 10};
  small.inspect_s = {5, 5};
  McmFamilySpec large;
  large.legs = {60, 60};
  large.leg_length_m = {2000, 2000};
  large.spacing_m = {300, 300};
  large.sidescan_range_m = {150, 200};
  large.origin_x_m = {-10000, -10000};
  large.origin_y_m = {10000, 10000};
  large.fleet_size = 8;
  for (const McmFamilySpec& spec : {small, large}) {
    ASSERT_EQ(ValidateMcmFamily(spec), std::nullopt);
    for (FleetKind kind :
         {FleetKind::kIdentical, FleetKind::kRemusNessie, FleetKind::kRandom}) {
      McmFamilySpec s = spec;
      s.fleet = kind;
      EXPECT_TRUE(Findings(Xml(s, 5), nullptr).empty()) << Xml(s, 5);
    }
  }
}

TEST(McmFamilyTest, DrawsStayInTheirRangesOnTheirGrids) {
  const McmFamilySpec spec;
  std::set<uint32_t> legs;
  std::set<double> headings;
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const McmPlanParams p = DrawMcmPlan(spec, seed);
    legs.insert(p.legs);
    EXPECT_GE(p.leg_length_m, 300);
    EXPECT_LE(p.leg_length_m, 700);
    EXPECT_GE(p.spacing_m, 40);
    EXPECT_LE(p.spacing_m, 70);
    EXPECT_LE(p.spacing_m, 2 * p.sidescan_range_m);
    headings.insert(p.heading_deg);
    EXPECT_NEAR(p.leg_length_m * 10, std::round(p.leg_length_m * 10), 1e-6);
    EXPECT_GE(p.inspect_s, 30);
    EXPECT_LE(p.inspect_s, 120);
    for (const McmVehicle& v : p.vehicles) {
      const ParamRange r = v.hover ? spec.hover_speed : spec.transit_speed;
      EXPECT_GE(v.speed, r.lo - 1e-9);
      EXPECT_LE(v.speed, r.hi + 1e-9);
    }
  }
  // Both ends of an integer range are drawn.
  EXPECT_EQ(*legs.begin(), 8u);
  EXPECT_EQ(*legs.rbegin(), 16u);
  EXPECT_EQ(headings, (std::set<double>{0, 90, 180, 270}));
}

TEST(McmFamilyTest, FixingOneParameterLeavesTheOthersOfASeed) {
  McmFamilySpec spec;
  McmFamilySpec fixed = spec;
  fixed.legs = {12, 12};
  const McmPlanParams a = DrawMcmPlan(spec, 77);
  const McmPlanParams b = DrawMcmPlan(fixed, 77);
  EXPECT_EQ(b.legs, 12u);
  EXPECT_EQ(a.leg_length_m, b.leg_length_m);
  EXPECT_EQ(a.heading_deg, b.heading_deg);
  EXPECT_EQ(a.inspect_s, b.inspect_s);
  EXPECT_EQ(a.fleet, b.fleet);
}

TEST(McmFamilyTest, EveryFleetCanInspectWithTwoVehicles) {
  for (FleetKind kind : {FleetKind::kIdentical, FleetKind::kRemusNessie,
                         FleetKind::kRandom, FleetKind::kAny}) {
    McmFamilySpec spec;
    spec.fleet = kind;
    for (uint64_t seed = 0; seed < 200; ++seed) {
      const McmPlanParams p = DrawMcmPlan(spec, seed);
      EXPECT_TRUE(p.vehicles[0].hover || p.vehicles[1].hover)
          << FleetKindName(kind) << " seed " << seed;
      if (kind != FleetKind::kAny) {
        EXPECT_EQ(p.fleet, kind);
      }
    }
  }
  McmFamilySpec identical;
  identical.fleet = FleetKind::kIdentical;
  for (const McmVehicle& v : DrawMcmPlan(identical, 3).vehicles) {
    EXPECT_TRUE(v.hover);
    EXPECT_EQ(v.speed, DrawMcmPlan(identical, 3).vehicles[0].speed);
  }
  McmFamilySpec alternating;
  alternating.fleet = FleetKind::kRemusNessie;
  alternating.fleet_size = 6;
  const McmPlanParams p = DrawMcmPlan(alternating, 3);
  for (size_t i = 0; i < p.vehicles.size(); ++i) {
    EXPECT_EQ(p.vehicles[i].hover, i % 2 == 1) << i;
  }
}

// Every mine lies in a leg's lane, whoever flies the legs in whatever
// order: placed over the operating area, each of 40 mines is within half
// the leg spacing of some leg (so inside its swath, the family's spacing
// being at most two ranges); and with the default 6 mines every system
// finishes and achieves every goal of the mines it found (40 would exceed
// the 16 targets a vehicle may report).
TEST(McmFamilyTest, MinesLieInTheLegsLanesAndRunsAchieveEveryGoal) {
  const McmFamilySpec spec;
  for (uint32_t i = 0; i < 30; ++i) {
    const auto drawn = DrawMcmPlan(spec, FamilyMemberSeed(2, i));
    Plan plan;
    ASSERT_TRUE(Findings(McmPlanXml(drawn, "m"), &plan).empty());
    SCOPED_TRACE(::testing::Message() << "member " << i);
    const GoalGraph graph(plan);
    const std::vector<Segment> segments = SurveySegments(graph);
    Rng rng(i, Stream::kMines);
    const std::vector<Vec3> mines = PlaceMines(segments, 40, 10, rng);
    ASSERT_EQ(mines.size(), 40u);
    for (const Vec3& mine : mines) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Segment& s : segments) {
        nearest = std::min(nearest, DistanceToSegment(mine, s));
      }
      EXPECT_LE(nearest, drawn.spacing_m / 2 + 0.1) << mine.x << "," << mine.y;
    }
    for (System system : {System::kBiimaps, System::kStoplight}) {
      SimConfig config;
      config.system = system;
      config.vehicles = 2 + i % 3;
      config.seed = i;
      const StatusOr<RunResult> run = Simulate(plan, config, nullptr);
      ASSERT_TRUE(run.ok()) << run.status().message();
      EXPECT_FALSE(run->timed_out) << SystemName(system);
      EXPECT_EQ(run->achieved, run->goals) << SystemName(system);
    }
  }
}

TEST(McmFamilyTest, ValidationNamesTheOption) {
  auto problem = [](auto change) {
    McmFamilySpec spec;
    change(spec);
    return ValidateMcmFamily(spec).value_or("");
  };
  EXPECT_EQ(ValidateMcmFamily(McmFamilySpec{}), std::nullopt);
  EXPECT_EQ(problem([](McmFamilySpec& s) {
              s.legs = {1, 4};
            }),
            "--legs: 1:4 is outside the allowed 2..60");
  EXPECT_EQ(problem([](McmFamilySpec& s) {
              s.legs = {9, 3};
            }),
            "--legs: 9:3 is not a range (want V or LO:HI with LO <= HI)");
  EXPECT_EQ(problem([](McmFamilySpec& s) {
              s.legs = {4.2, 4.7};
            }),
            "--legs: 4.2:4.7 holds no multiple of 1");
  EXPECT_EQ(problem([](McmFamilySpec& s) {
              s.heading_deg = {0, 360};
            }),
            "--heading: 0:360 is outside the allowed 0..270");
  EXPECT_EQ(problem([](McmFamilySpec& s) {
              s.heading_deg = {45, 45};
            }),
            "--heading: 45:45 holds no multiple of 90");
  EXPECT_EQ(problem([](McmFamilySpec& s) { s.fleet_size = 3; }),
            "--fleet-size: 3 is outside the allowed 4..8");
  EXPECT_EQ(problem([](McmFamilySpec& s) { s.fleet_size = 9; }),
            "--fleet-size: 9 is outside the allowed 4..8");
  EXPECT_EQ(
      problem([](McmFamilySpec& s) {
        s.spacing_m = {40, 100};
      }),
      "--spacing: up to 100 m leaves gaps between swaths when --range is 35 "
      "m; spacing must be at most twice the smallest range");
  EXPECT_THAT(problem([](McmFamilySpec& s) {
                s.hover_speed = {0.1, 1};
              }),
              HasSubstr("--hover-speed: "));
  EXPECT_THAT(problem([](McmFamilySpec& s) {
                s.inspect_s = {std::nan(""), 3};
              }),
              HasSubstr("--inspect: "));
}

TEST(McmFamilyTest, ParsesAndFormatsRanges) {
  auto parsed = ParseParamRange("8:16");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->lo, 8);
  EXPECT_EQ(parsed->hi, 16);
  parsed = ParseParamRange("-100.5:2e2");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->lo, -100.5);
  EXPECT_EQ(parsed->hi, 200);
  parsed = ParseParamRange("12");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->lo, 12);
  EXPECT_EQ(parsed->hi, 12);
  for (const char* bad :
       {"", "x", "1:", ":2", "1:2:3", "nan", "inf:5", "1 :2", "0x10"}) {
    EXPECT_EQ(ParseParamRange(bad), std::nullopt) << bad;
  }
  EXPECT_EQ(FormatParamRange({8, 16}), "8:16");
  EXPECT_EQ(FormatParamRange({1.8, 2.2}), "1.8:2.2");
  EXPECT_EQ(FormatParamRange({5, 5}), "5");
  EXPECT_EQ(ParseFleetKind("remus-nessie"), FleetKind::kRemusNessie);
  EXPECT_EQ(ParseFleetKind("REMUS"), std::nullopt);
}

}  // namespace
}  // namespace biimaps::executor::sim
