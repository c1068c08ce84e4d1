// SPDX-License-Identifier: Apache-2.0
// The study: the clustered mean and its interval on hand-computed data,
// the cells of per-plan rows, the CSVs and the table, and a run over three
// small generated plans that is the same bytes whatever the thread count.
#include "executor/sim/study.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/sim/mcm_family.h"
#include "schema/plan_schema.h"

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace biimaps::executor::sim {
namespace {

TEST(ClusteredMeanTest, MeanOfClusterMeansAndATIntervalOverThem) {
  // Cluster means 2, 6, 10: mean 6, sd 4, t(0.975, 2) = 4.303.
  const ClusteredMean m = ClusteredMeanCi({{1, 3}, {5, 7}, {9, 11}});
  EXPECT_EQ(m.clusters, 3u);
  EXPECT_EQ(m.n, 6u);
  EXPECT_DOUBLE_EQ(m.mean, 6);
  ASSERT_TRUE(m.sd);
  EXPECT_DOUBLE_EQ(*m.sd, 4);
  ASSERT_TRUE(m.half_width);
  EXPECT_NEAR(*m.half_width, 4.303 * 4 / std::sqrt(3.0), 1e-12);  // 9.937
}

TEST(ClusteredMeanTest, EveryClusterWeighsTheSameWhateverItsSize) {
  // Means 2 and 6: the mean is 4, not the run mean 5; sd = sqrt(8).
  const ClusteredMean m = ClusteredMeanCi({{2}, {4, 6, 8}, {}});
  EXPECT_EQ(m.clusters, 2u);
  EXPECT_EQ(m.n, 4u);
  EXPECT_DOUBLE_EQ(m.mean, 4);
  EXPECT_DOUBLE_EQ(*m.sd, std::sqrt(8.0));
  EXPECT_NEAR(*m.half_width, 12.706 * std::sqrt(8.0) / std::sqrt(2.0), 1e-12);
}

TEST(ClusteredMeanTest, TheSpreadWithinAClusterDoesNotNarrowTheInterval) {
  // The same cluster means with 1 or 100 runs each: the same interval.
  std::vector<std::vector<double>> few = {{90}, {100}, {110}, {100}};
  std::vector<std::vector<double>> many(4);
  for (size_t c = 0; c < 4; ++c) {
    for (int k = 0; k < 50; ++k) {
      many[c].push_back(few[c][0] - 5);
      many[c].push_back(few[c][0] + 5);
    }
  }
  const ClusteredMean a = ClusteredMeanCi(few);
  const ClusteredMean b = ClusteredMeanCi(many);
  EXPECT_EQ(b.n, 400u);
  EXPECT_DOUBLE_EQ(a.mean, b.mean);
  EXPECT_NEAR(*a.half_width, *b.half_width, 1e-9);
  EXPECT_NEAR(*a.half_width, 3.182 * std::sqrt(200.0 / 3) / 2, 1e-9);
}

TEST(ClusteredMeanTest, OneClusterHasNoInterval) {
  const ClusteredMean m = ClusteredMeanCi({{90, 100, 110}});
  EXPECT_EQ(m.clusters, 1u);
  EXPECT_EQ(m.n, 3u);
  EXPECT_DOUBLE_EQ(m.mean, 100);
  EXPECT_EQ(m.sd, std::nullopt);
  EXPECT_EQ(m.half_width, std::nullopt);
  EXPECT_EQ(ClusteredMeanCi({}).clusters, 0u);
}

SweepRow Row(System system, uint32_t trial, double efficiency, double time_s,
             bool timed_out) {
  SweepRow row;
  row.system = system;
  row.vehicles = 2;
  row.comm = 0.5;
  row.trial = trial;
  row.run.time_s = time_s;
  row.run.timed_out = timed_out;
  row.scores = {efficiency / 100, 1, 1, 1, efficiency};
  return row;
}

TEST(StudySummaryTest, CellsAcrossPlans) {
  const std::vector<std::vector<SweepRow>> rows = {
      {Row(System::kBiimaps, 1, 90, 100, false),
       Row(System::kBiimaps, 2, 110, 200, true),
       Row(System::kStoplight, 1, 80, 300, false),
       Row(System::kStoplight, 2, 80, 300, false)},
      {Row(System::kBiimaps, 1, 120, 400, true),
       Row(System::kBiimaps, 2, 120, 500, true),
       Row(System::kStoplight, 1, 70, 300, false),
       Row(System::kStoplight, 2, 90, 300, false)},
  };
  const std::vector<StudyCell> cells = SummariseStudy(rows);
  ASSERT_EQ(cells.size(), 2u);
  const StudyCell& b = cells[0];
  EXPECT_EQ(b.system, System::kBiimaps);
  EXPECT_EQ(b.efficiency.clusters, 2u);
  EXPECT_EQ(b.efficiency.n, 4u);
  EXPECT_DOUBLE_EQ(b.efficiency.mean, 110);  // (100 + 120) / 2
  EXPECT_NEAR(*b.efficiency.half_width,
              12.706 * std::sqrt(200.0) / std::sqrt(2.0), 1e-9);
  EXPECT_DOUBLE_EQ(b.time_s, 300);
  EXPECT_DOUBLE_EQ(b.t, 1.1);
  EXPECT_EQ(b.timed_out, 3u);
  const StudyCell& s = cells[1];
  EXPECT_EQ(s.system, System::kStoplight);
  EXPECT_DOUBLE_EQ(s.efficiency.mean, 80);
  EXPECT_DOUBLE_EQ(*s.efficiency.half_width, 0);  // both plans mean 80
  EXPECT_EQ(s.timed_out, 0u);

  EXPECT_EQ(StudySummaryCsv(cells),
            std::string(kStudyCsvHeader) +
                "\nbiimaps,2,0.50,2,4,110.00,-17.06,237.06,14.14,300.0,1.1000,"
                "1.0000,1.0000,1.0000,3,0\n"
                "stoplight,2,0.50,2,4,80.00,80.00,80.00,0.00,300.0,0.8000,"
                "1.0000,1.0000,1.0000,0,0\n");
}

TEST(StudySummaryTest, OnePlanSaysItsIntervalIsUndefined) {
  const std::vector<std::vector<SweepRow>> rows = {
      {Row(System::kBiimaps, 1, 90, 100, false),
       Row(System::kBiimaps, 2, 110, 100, false)}};
  const std::vector<StudyCell> cells = SummariseStudy(rows);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(StudySummaryCsv(cells),
            std::string(kStudyCsvHeader) +
                "\nbiimaps,2,0.50,1,2,100.00,,,,100.0,1.0000,1.0000,1.0000,"
                "1.0000,0,0\n");
  const std::string table = StudyTable(cells);
  EXPECT_THAT(table, HasSubstr("n/a (1 plan)")) << table;
  EXPECT_THAT(table, HasSubstr("a cell with one plan has no interval"));
  const std::vector<EfficiencyCell> chart = StudyChartCells(cells);
  ASSERT_EQ(chart.size(), 1u);
  EXPECT_EQ(chart[0].half_width, 0);
  EXPECT_EQ(chart[0].n, 1u);
}

// A plan whose reference runs all timed out has no expected time: its runs
// have no efficiency, are counted as undefined and left out of the mean.
TEST(StudySummaryTest, RunsWithoutAnEfficiencyAreLeftOutAndCounted) {
  SweepRow undefined = Row(System::kBiimaps, 1, 0, 21600, true);
  undefined.scores.t = std::nullopt;
  undefined.scores.efficiency = std::nullopt;
  const std::vector<std::vector<SweepRow>> rows = {
      {Row(System::kBiimaps, 1, 90, 100, false),
       Row(System::kBiimaps, 2, 110, 100, false)},
      {undefined, undefined}};
  const std::vector<StudyCell> cells = SummariseStudy(rows);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0].undefined, 2u);
  EXPECT_EQ(cells[0].efficiency.clusters, 1u);
  EXPECT_DOUBLE_EQ(cells[0].efficiency.mean, 100);
  EXPECT_DOUBLE_EQ(cells[0].t, 1.0);  // over the two runs that have one
  const std::string table = StudyTable(cells);
  EXPECT_THAT(table, HasSubstr("left out of mean and interval")) << table;

  const std::vector<std::vector<SweepRow>> none = {{undefined}};
  const std::vector<StudyCell> empty = SummariseStudy(none);
  ASSERT_EQ(empty.size(), 1u);
  EXPECT_EQ(StudySummaryCsv(empty),
            std::string(kStudyCsvHeader) +
                "\nbiimaps,2,0.50,0,0,,,,,21600.0,0.0000,1.0000,1.0000,"
                "1.0000,1,1\n");
  EXPECT_THAT(StudyTable(empty), HasSubstr("n/a (no reference)"));
}

TEST(StudySummaryTest, RunsCsvQuotesLabels) {
  StudyResult result;
  result.labels = {"plain", "a,b \"c\""};
  result.rows = {{Row(System::kBiimaps, 1, 90, 100, false)},
                 {Row(System::kBiimaps, 1, 90, 100, false)}};
  const std::string csv = StudyRunsCsv(result);
  EXPECT_EQ(csv.rfind("plan," + std::string(kSweepCsvHeader) + "\nplain,", 0),
            0u);
  EXPECT_THAT(csv, HasSubstr("\n\"a,b \"\"c\"\"\",biimaps,2,0.50,1,")) << csv;
}

// Three small generated plans (2 or 3 legs of 100-150 m).
std::vector<StudyPlan> TinyPlans() {
  McmFamilySpec spec;
  spec.legs = {2, 3};
  spec.leg_length_m = {100, 150};
  std::vector<StudyPlan> plans;
  for (uint32_t i = 0; i < 3; ++i) {
    const std::string name = FamilyMemberName(5, i);
    const std::string xml =
        McmPlanXml(DrawMcmPlan(spec, FamilyMemberSeed(5, i)), name);
    DiagnosticList sink;
    std::optional<Plan> plan =
        ParsePlan(xml, name, schema::ValidatingOptions(), sink);
    EXPECT_TRUE(plan) << xml;
    plans.push_back({name, plan.value_or(Plan{})});
  }
  return plans;
}

StudySpec TinySpec() {
  StudySpec spec;
  spec.systems = {System::kBiimaps, System::kStoplight};
  spec.vehicles = {2, 4};
  spec.comms = {1.0, 0.3};
  spec.trials = 2;
  spec.seed = 9;
  return spec;
}

TEST(StudyTest, ThreePlansTheSameBytesWhateverTheThreadCount) {
  const std::vector<StudyPlan> plans = TinyPlans();
  auto one = RunStudy(plans, TinySpec(), 1, nullptr);
  ASSERT_TRUE(one.ok()) << one.status().message();
  auto two = RunStudy(plans, TinySpec(), 2, nullptr);
  ASSERT_TRUE(two.ok()) << two.status().message();
  EXPECT_EQ(StudySummaryCsv(one->cells), StudySummaryCsv(two->cells));
  EXPECT_EQ(StudyRunsCsv(*one), StudyRunsCsv(*two));
  EXPECT_EQ(StudyTable(one->cells), StudyTable(two->cells));
  ASSERT_EQ(one->cells.size(), 8u);
  for (const StudyCell& c : one->cells) {
    EXPECT_EQ(c.efficiency.clusters, 3u);
    EXPECT_EQ(c.efficiency.n, 6u);
    EXPECT_TRUE(c.efficiency.half_width);
    EXPECT_GT(c.x, 0.0);  // the sonar finds mines, not always all
    EXPECT_LE(c.x, 1.0);
  }
  EXPECT_EQ(one->labels,
            (std::vector<std::string>{"mcm-5-000", "mcm-5-001", "mcm-5-002"}));
}

TEST(StudyTest, EachPlanIsItsOwnSweepWithItsOwnSeed) {
  const std::vector<StudyPlan> plans = TinyPlans();
  auto study = RunStudy(plans, TinySpec(), 2, nullptr);
  ASSERT_TRUE(study.ok()) << study.status().message();
  for (size_t i = 0; i < plans.size(); ++i) {
    SweepSpec sweep;
    sweep.systems = TinySpec().systems;
    sweep.vehicles = TinySpec().vehicles;
    sweep.comms = TinySpec().comms;
    sweep.trials = TinySpec().trials;
    sweep.seed = PlanSweepSeed(TinySpec().seed, i);
    auto rows = RunSweep(plans[i].plan, sweep, {}, 2, nullptr);
    ASSERT_TRUE(rows.ok()) << rows.status().message();
    std::string expected, actual;
    for (const SweepRow& r : *rows) expected += SweepCsvLine(r);
    for (const SweepRow& r : study->rows[i]) actual += SweepCsvLine(r);
    EXPECT_EQ(actual, expected) << "plan " << i;
  }
  EXPECT_NE(PlanSweepSeed(9, 0), PlanSweepSeed(9, 1));
  EXPECT_NE(PlanSweepSeed(9, 0), PlanSweepSeed(10, 0));
}

TEST(StudyTest, AFleetSizeAPlanDoesNotHaveIsAnErrorNamingThePlan) {
  std::vector<StudyPlan> plans = TinyPlans();
  StudySpec spec = TinySpec();
  spec.vehicles = {9};
  const StatusOr<StudyResult> study = RunStudy(plans, spec, 1, nullptr);
  ASSERT_FALSE(study.ok());
  EXPECT_THAT(study.status().message(), StartsWith("mcm-5-000: "));
}

}  // namespace
}  // namespace biimaps::executor::sim
