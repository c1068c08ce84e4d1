// SPDX-License-Identifier: Apache-2.0
// The sweep: deterministic whatever the thread count, shards that add up
// to the whole, the CSV, the chart.
#include "executor/sim/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "executor/sim/chart.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"
#include "tests/test_plan_parse.h"
#include "tests/test_plans.h"

using ::testing::HasSubstr;

namespace biimaps::executor::sim {
namespace {

using ::biimaps::testing::Mcm;

SweepSpec Small() {
  SweepSpec spec;
  spec.systems = {System::kBiimaps, System::kStoplight};
  spec.vehicles = {2, 4};
  spec.comms = {1.0, 0.5, 0.2};
  spec.trials = 3;
  spec.seed = 11;
  return spec;
}

std::string Csv(const std::vector<SweepRow>& rows) {
  std::string out;
  for (const SweepRow& row : rows) out += SweepCsvLine(row);
  return out;
}

std::string RunCsv(const SweepSpec& spec, Shard shard, unsigned jobs) {
  auto rows = RunSweep(Mcm(), spec, shard, jobs, nullptr);
  EXPECT_TRUE(rows.ok()) << rows.status().message();
  return rows.ok() ? Csv(*rows) : "";
}

TEST(SweepTest, TheSameBytesWhateverTheThreadCount) {
  const std::string one = RunCsv(Small(), {}, 1);
  EXPECT_EQ(RunCsv(Small(), {}, 2), one);
  EXPECT_EQ(RunCsv(Small(), {}, 7), one);
  EXPECT_EQ(std::count(one.begin(), one.end(), '\n'), 36);
}

TEST(SweepTest, ShardsConcatenateToTheWholeSweep) {
  const std::string whole = RunCsv(Small(), {}, 2);
  for (uint32_t n : {2u, 5u, 36u, 40u}) {
    std::string joined;
    for (uint32_t i = 0; i < n; ++i) joined += RunCsv(Small(), {i, n}, 2);
    EXPECT_EQ(joined, whole) << n << " shards";
  }
}

TEST(SweepTest, RowsComeInAFixedOrderWithSharedTrialSeeds) {
  auto rows = RunSweep(Mcm(), Small(), {}, 2, nullptr);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  const SweepRow& first = rows->front();
  EXPECT_EQ(first.system, System::kBiimaps);
  EXPECT_EQ(first.vehicles, 2u);
  EXPECT_EQ(first.comm, 1.0);
  EXPECT_EQ(first.trial, 1u);
  EXPECT_EQ(first.seed, TrialSeed(11, 1));
  EXPECT_EQ((*rows)[1].trial, 2u);
  EXPECT_EQ((*rows)[3].comm, 0.5);
  EXPECT_EQ((*rows)[9].vehicles, 4u);
  EXPECT_EQ((*rows)[18].system, System::kStoplight);
  EXPECT_EQ((*rows)[18].seed, first.seed);  // same mines for every system
  // Expected time is the mean biimaps time at 100 %: those rows' t
  // average to the ratio of the mean to each time.
  double sum = 0;
  for (int i = 0; i < 3; ++i) sum += (*rows)[i].run.time_s;
  EXPECT_DOUBLE_EQ(*(*rows)[0].scores.t, sum / 3 / (*rows)[0].run.time_s);
}

TEST(SweepTest, CsvLinesAreFixedPrecisionAndParseBack) {
  SweepRow row;
  row.system = System::kBiimaps2x;
  row.vehicles = 3;
  row.comm = 0.3;
  row.trial = 7;
  row.seed = 123;
  row.run.time_s = 1234.56;
  row.scores = Scores{0.98765, 1, 0.9375, 1, 92.5921};
  const std::string line = SweepCsvLine(row);
  EXPECT_EQ(
      line,
      "biimaps-2x,3,0.30,7,123,1234.6,0,0.9877,1.0000,0.9375,1.0000,92.59\n");
  // A run that hit the limit, scored against no expected time.
  SweepRow late = row;
  late.run.time_s = 21600;
  late.run.timed_out = true;
  late.scores = Scores{std::nullopt, 1, 0.4, 1, std::nullopt};
  const std::string undefined = SweepCsvLine(late);
  EXPECT_EQ(undefined,
            "biimaps-2x,3,0.30,7,123,21600.0,1,,1.0000,0.4000,1.0000,\n");
  auto points =
      ParseSweepCsv(std::string(kSweepCsvHeader) + "\n" + line +
                    std::string(kSweepCsvHeader) + "\n" + line + undefined);
  ASSERT_TRUE(points.ok()) << points.status().message();
  ASSERT_EQ(points->size(), 2u);  // the undefined row is no point
  EXPECT_EQ((*points)[0].system, "biimaps-2x");
  EXPECT_EQ((*points)[0].efficiency, 92.59);
  // The layout before timed_out still reads.
  points = ParseSweepCsv(
      "system,vehicles,comm,trial,seed,time_s,t,r,m,x,efficiency\n"
      "stoplight,2,0.50,1,9,3000.0,0.9000,1.0000,1.0000,1.0000,90.00\n");
  ASSERT_TRUE(points.ok()) << points.status().message();
  ASSERT_EQ(points->size(), 1u);
  EXPECT_EQ((*points)[0].efficiency, 90);
  for (const char* bad :
       {"biimaps,3,x\n", "biimaps,3,0.30,7,123,1.0,2,0.9,1,1,1,90\n",
        "biimaps,3,0.30,7,123,1.0,0,0.9,1,1,1,nan\n",
        "biimaps,3,0.30,7,123,1.0,0.9,1,1,1,\n"}) {
    EXPECT_EQ(ParseSweepCsv(bad).status().message(),
              "line 1: not a row of "
              "'system,vehicles,comm,trial,seed,time_s,timed_out,t,r,m,x,"
              "efficiency'");
  }
}

// A time limit that some reference runs beat and others do not.
TEST(SweepTest, TimedOutRunsAreFlaggedAndNeverOnTime) {
  SweepSpec spec;
  spec.systems = {System::kBiimaps, System::kStoplight};
  spec.vehicles = {2};
  spec.comms = {1.0, 0.3};
  spec.trials = 8;
  spec.seed = 3;
  spec.base.max_time_s = 2850;
  auto rows = RunSweep(Mcm(), spec, {}, 2, nullptr);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  double sum = 0;
  uint32_t finished = 0;
  for (int i = 0; i < 8; ++i) {  // biimaps at 100 %: the reference runs
    if ((*rows)[i].run.timed_out) continue;
    sum += (*rows)[i].run.time_s;
    ++finished;
  }
  ASSERT_GT(finished, 0u);
  ASSERT_LT(finished, 8u);
  const double expected = sum / finished;  // over the runs that finished
  size_t late = 0;
  for (const SweepRow& row : *rows) {
    ASSERT_TRUE(row.expected_time_s);
    EXPECT_DOUBLE_EQ(*row.expected_time_s, expected);
    ASSERT_TRUE(row.scores.t);
    if (!row.run.timed_out) continue;
    ++late;
    EXPECT_EQ(row.run.time_s, 2850);
    EXPECT_DOUBLE_EQ(*row.scores.t, expected / 2850);
    EXPECT_LT(*row.scores.t, 1);
    EXPECT_THAT(SweepCsvLine(row), HasSubstr(",2850.0,1,"));
  }
  const SweepSummary summary = Summarize(*rows);
  EXPECT_EQ(summary.runs, 32u);
  EXPECT_EQ(summary.timed_out, late);
  EXPECT_GT(late, 8 - finished);  // stoplight ran late too
  EXPECT_TRUE(summary.no_reference.empty());
}

// No reference run finishes: t and efficiency are undefined, not 1.
TEST(SweepTest, ACellWhoseReferenceRunsAllTimedOutHasNoTime) {
  DiagnosticList sink;
  const Plan harbour = schema::LoadPlan(std::string(BIIMAPS_SOURCE_DIR) +
                                            "/plans/harbour-inspection.xml",
                                        sink)
                           .plan.value_or(Plan{});
  SweepSpec spec;
  spec.systems = {System::kBiimaps, System::kStoplight};
  spec.vehicles = {2};
  spec.comms = {1.0, 0.5};
  spec.trials = 2;
  spec.base.max_time_s = 900;  // the wall survey waits for visibility
  auto rows = RunSweep(harbour, spec, {}, 2, nullptr);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  for (const SweepRow& row : *rows) {
    EXPECT_TRUE(row.run.timed_out);
    EXPECT_FALSE(row.expected_time_s);
    EXPECT_FALSE(row.scores.t);
    EXPECT_FALSE(row.scores.efficiency);
    EXPECT_EQ(SweepCsvLine(row).substr(SweepCsvLine(row).size() - 2), ",\n");
  }
  EXPECT_TRUE(PointsOf(*rows).empty());  // nothing to plot
  const SweepSummary summary = Summarize(*rows);
  EXPECT_EQ(summary.timed_out, 8u);
  EXPECT_EQ(summary.no_reference, std::vector<uint32_t>{2});
  // Given the world, the same sweep finishes and is scored.
  spec.base.world.push_back({FindVariable(harbour, "visibility"), 12});
  spec.base.messages.push_back({"hull-clear", "cad-cac", 0});
  rows = RunSweep(harbour, spec, {}, 2, nullptr);
  ASSERT_TRUE(rows.ok()) << rows.status().message();
  for (const SweepRow& row : *rows) {
    EXPECT_FALSE(row.run.timed_out);
    EXPECT_TRUE(row.scores.efficiency);
    EXPECT_DOUBLE_EQ(row.scores.m, 1.0);
  }
}

TEST(SweepTest, ShardRangesPartitionTheRows) {
  SweepSpec spec = Small();
  size_t next = 0;
  for (uint32_t i = 0; i < 7; ++i) {
    auto [first, last] = ShardRange(spec, {i, 7});
    EXPECT_EQ(first, next);
    next = last;
  }
  EXPECT_EQ(next, RowCount(spec));
}

TEST(ChartTest, MeansAndConfidenceIntervals) {
  std::vector<EfficiencyPoint> points = {
      {"biimaps", 2, 1.0, 100}, {"biimaps", 2, 1.0, 90},
      {"biimaps", 2, 0.5, 80},  {"stoplight", 2, 1.0, 70},
      {"biimaps", 3, 1.0, 95},
  };
  const std::vector<EfficiencyCell> cells = Aggregate(points);
  ASSERT_EQ(cells.size(), 4u);
  EXPECT_EQ(cells[0].system, "biimaps");
  EXPECT_EQ(cells[0].vehicles, 2u);
  EXPECT_EQ(cells[0].comm, 1.0);  // comm descending within a line
  EXPECT_EQ(cells[0].n, 2u);
  EXPECT_DOUBLE_EQ(cells[0].mean, 95);
  // sd = 7.071, t(0.975, 1) = 12.706: half width 12.706 * 7.071 / 1.414.
  EXPECT_NEAR(cells[0].half_width, 63.53, 0.01);
  EXPECT_EQ(cells[1].comm, 0.5);
  EXPECT_EQ(cells[1].half_width, 0);  // one trial: no interval
  EXPECT_EQ(cells[2].vehicles, 3u);
  EXPECT_EQ(cells[3].system, "stoplight");
  EXPECT_DOUBLE_EQ(StudentT975(9), 2.262);
  EXPECT_NEAR(StudentT975(99), 1.984, 0.001);
}

TEST(ChartTest, OnePanelPerFleetSizeOneLinePerSystem) {
  std::vector<EfficiencyPoint> points;
  for (const char* system : {"biimaps", "biimaps-2x", "stoplight"}) {
    for (uint32_t n : {2u, 3u, 4u}) {
      for (double comm : {1.0, 0.5, 0.1}) {
        points.push_back({system, n, comm, 90 + 5 * comm});
        points.push_back({system, n, comm, 80 + 5 * comm});
      }
    }
  }
  const std::string svg = EfficiencyChartSvg(points, "MCM <test>");
  EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0),
            0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = svg.find(what); at != std::string::npos;
         at = svg.find(what, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("<polyline "), 9u);  // 3 systems x 3 panels
  EXPECT_EQ(count("<polygon "), 9u);   // their bands
  EXPECT_EQ(count("class=\"panel\""), 3u);
  EXPECT_EQ(count("MCM &lt;test&gt;"), 1u);
  EXPECT_EQ(count("stroke=\"#1f5fbf\""), 4u);  // biimaps in blue: 3 + legend
  EXPECT_EQ(EfficiencyChartSvg(points, "MCM <test>"), svg);
}

}  // namespace
}  // namespace biimaps::executor::sim
