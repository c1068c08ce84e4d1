// SPDX-License-Identifier: Apache-2.0
// `biimaps estimate` end to end, in-process: the text and JSON shapes,
// the interval against one computed here from the same seeded runs
// (Simulate with the sweep's trial seeds), determinism, and bad input as
// usage errors or located diagnostics.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/sim/chart.h"
#include "executor/sim/simulation.h"
#include "executor/sim/sweep.h"
#include "schema/plan_schema.h"
#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

using testing::RunBiimaps;

const std::string kPlan =
    std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml";

TEST(EstimateCommandTest, TextHasTheTimeAndEveryVehicle) {
  const auto r = RunBiimaps({"estimate", kPlan, "--vehicles", "3", "--trials",
                             "4", "--system", "biimaps-opt"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("plan 'MCM four AUVs': biimaps-opt, 3 vehicles, comm "
                        "1.00, 4 trials from seed 1\nmission time  ",
                        0),
            0u)
      << r.out;
  for (const char* name : {"  REMUS 1\n", "  Nessie 1\n", "  REMUS 2\n"}) {
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
  }
  EXPECT_EQ(r.out.find("Nessie 2"), std::string::npos);
  EXPECT_NE(r.out.find("    busy      "), std::string::npos);
  EXPECT_NE(r.out.find("    distance  "), std::string::npos);
  EXPECT_NE(r.out.find("    goals     "), std::string::npos);
}

TEST(EstimateCommandTest, JsonIntervalIsTheTIntervalOfTheSeededRuns) {
  const auto r =
      RunBiimaps({"estimate", kPlan, "--vehicles", "2", "--comm", "0.5",
                  "--trials", "5", "--seed", "3", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["system"], "biimaps");
  EXPECT_EQ(j["vehicles"], 2);
  EXPECT_EQ(j["trials"], 5);
  ASSERT_EQ(j["fleet"].size(), 2u);
  // The same five runs, here.
  DiagnosticList list;
  const auto plan = ParsePlan(biimaps::testing::ReadFile(kPlan), kPlan,
                              schema::ValidatingOptions(), list);
  ASSERT_TRUE(plan);
  std::vector<double> times;
  double nessie_goals = 0;
  for (uint32_t k = 1; k <= 5; ++k) {
    executor::sim::SimConfig c;
    c.vehicles = 2;
    c.comm = 0.5;
    c.seed = executor::sim::TrialSeed(3, k);
    const auto run = executor::sim::Simulate(*plan, c, nullptr);
    ASSERT_TRUE(run.ok()) << run.status().message();
    times.push_back(run->time_s);
    nessie_goals += run->work[1].goals;
  }
  double mean = 0;
  for (double t : times) mean += t / 5;
  double ss = 0;
  for (double t : times) ss += (t - mean) * (t - mean);
  const double half =
      executor::sim::StudentT975(4) * std::sqrt(ss / 4) / std::sqrt(5.0);
  EXPECT_NEAR(j["time_s"]["mean"].get<double>(), mean, 1e-9);
  EXPECT_NEAR(j["time_s"]["ci_low"].get<double>(), mean - half, 1e-6);
  EXPECT_NEAR(j["time_s"]["ci_high"].get<double>(), mean + half, 1e-6);
  EXPECT_LE(j["time_s"]["min"].get<double>(), mean);
  EXPECT_GE(j["time_s"]["max"].get<double>(), mean);
  EXPECT_NEAR(j["fleet"][1]["goals"]["mean"].get<double>(), nessie_goals / 5,
              1e-9);
  EXPECT_EQ(j["fleet"][0]["name"], "REMUS 1");
  EXPECT_GT(j["fleet"][0]["distance_m"]["mean"].get<double>(), 0);
  EXPECT_GT(j["fleet"][0]["busy_s"]["mean"].get<double>(), 0);
  EXPECT_LE(j["fleet"][0]["busy_s"]["mean"].get<double>(), mean);
}

TEST(EstimateCommandTest, SameOptionsSameBytesAndOneTrialHasNoInterval) {
  const std::vector<std::string> args = {"estimate", kPlan,      "--trials",
                                         "2",        "--format", "json"};
  EXPECT_EQ(RunBiimaps(args).out, RunBiimaps(args).out);
  const auto one =
      RunBiimaps({"estimate", kPlan, "--trials", "1", "--format", "json"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_TRUE(nlohmann::json::parse(one.out)["time_s"]["ci_low"].is_null());
  const auto text = RunBiimaps({"estimate", kPlan, "--trials", "1"});
  EXPECT_NE(text.out.find("[n/a: 1 trial]"), std::string::npos);
}

TEST(EstimateCommandTest, BadInputIsRefused) {
  auto r = RunBiimaps({"estimate", kPlan, "--vehicles", "9"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--vehicles must be 1..4"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  r = RunBiimaps({"estimate", kPlan, "--trials", "0"});
  EXPECT_EQ(r.exit_code, 2);
  r = RunBiimaps({"estimate", kPlan, "--system", "greedy"});
  EXPECT_EQ(r.exit_code, 2);
  r = RunBiimaps({"estimate", kPlan, "--comm", "1.5"});
  EXPECT_EQ(r.exit_code, 2);
  r = RunBiimaps({"estimate", kPlan, "--world", "nosuch=1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--world"), std::string::npos);
  r = RunBiimaps(
      {"estimate", std::string(BIIMAPS_SOURCE_DIR) +
                       "/tests/data/lint/bim201-deadlock-cycle.xml"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bim201-deadlock-cycle.xml:5:3: error"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  r = RunBiimaps({"estimate", "/nonexistent/plan.xml"});
  EXPECT_EQ(r.exit_code, 2);
}

}  // namespace
}  // namespace biimaps::cli
