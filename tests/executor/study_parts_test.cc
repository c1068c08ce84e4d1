// SPDX-License-Identifier: Apache-2.0
// The parts of a sharded study (executor/sim/study_parts.h): rows read back
// to the same doubles, labels with '%', CR and LF survive, and every way
// a set of parts can fail to be one study's shards exactly once and
// complete is refused naming the shard and the file.
#include "executor/sim/study_parts.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace biimaps::executor::sim {
namespace {

// Plan p's two rows, with doubles that print long or odd.
std::vector<SweepRow> Rows(size_t p) {
  std::vector<SweepRow> rows(2);
  rows[0].system = System::kStoplight;
  rows[0].vehicles = 3;
  rows[0].comm = 0.1 + 0.2;
  rows[0].trial = 1;
  rows[0].seed = std::numeric_limits<uint64_t>::max() - p;
  rows[0].run.time_s = 1e-300 + static_cast<double>(p);
  rows[0].run.timed_out = true;
  rows[0].scores = {std::nullopt, 1.0 / 3, 2.0 / 3, 0.1, std::nullopt};
  rows[1] = rows[0];
  rows[1].system = System::kBiimaps2x;
  rows[1].trial = 2;
  rows[1].run.timed_out = false;
  rows[1].scores.t = std::nextafter(1.0, 2.0);
  rows[1].scores.efficiency = 123456.789e10;
  return rows;
}

StudyResult Study(size_t first, size_t last,
                  const std::vector<std::string>& labels) {
  StudyResult result;
  for (size_t p = first; p < last; ++p) {
    result.labels.push_back(labels[p]);
    result.rows.push_back(Rows(p));
  }
  return result;
}

const std::vector<std::string> kLabels = {"a%0Ab", "c\nd", "e\r%f", "g,h",
                                          "plain"};

SweepPart Part(uint32_t index, uint32_t count, uint64_t grid = 7) {
  const auto [first, last] = ShardRows(kLabels.size(), {index, count});
  const StudyPartHeader h{
      {index, count}, first, last, kLabels.size(), 2, 4, grid};
  return {"part-" + std::to_string(index),
          StudyPartText(h, Study(first, last, kLabels))};
}

std::string MergeError(const std::vector<SweepPart>& parts) {
  uint32_t trials = 0;
  const StatusOr<StudyResult> merged = MergeStudyParts(parts, &trials);
  EXPECT_FALSE(merged.ok());
  return merged.status().message();
}

TEST(StudyPartsTest, ThePartLineRoundTrips) {
  const StudyPartHeader h{{1, 3}, 2, 4, 7, 90, 10, 0xfeedull};
  const std::string line = StudyPartLine(h);
  EXPECT_EQ(line,
            "# biimaps study part 1/3 plans 2-4 of 7 rows 90 trials 10 grid "
            "000000000000feed\n");
  const auto back = ParseStudyPartLine(line.substr(0, line.size() - 1));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(StudyPartLine(*back), line);
  EXPECT_EQ(ParseStudyPartLine("# biimaps sweep part 0/1 rows 0-1 of 1 grid "
                               "000000000000feed"),
            std::nullopt);
}

TEST(StudyPartsTest, RowsAndLabelsReadBackExactly) {
  for (uint32_t count : {1u, 2u, 5u, 8u}) {
    std::vector<SweepPart> parts;
    for (uint32_t i = count; i-- > 0;) parts.push_back(Part(i, count));
    uint32_t trials = 0;
    const auto merged = MergeStudyParts(parts, &trials);
    ASSERT_TRUE(merged.ok()) << merged.status().message();
    EXPECT_EQ(trials, 4u);
    EXPECT_EQ(merged->labels, kLabels);
    const StudyResult whole = Study(0, kLabels.size(), kLabels);
    // The same rows, bit for bit: the runs CSV and the part text agree.
    EXPECT_EQ(StudyRunsCsv(*merged), StudyRunsCsv(whole));
    const StudyPartHeader h{{0, 1}, 0, kLabels.size(), kLabels.size(), 2, 4, 7};
    EXPECT_EQ(StudyPartText(h, *merged), StudyPartText(h, whole));
    ASSERT_EQ(merged->rows.size(), kLabels.size());
    EXPECT_EQ(merged->rows[4][1].scores.t, std::nextafter(1.0, 2.0));
    EXPECT_EQ(merged->rows[4][0].comm, 0.1 + 0.2);
    EXPECT_EQ(merged->rows[4][0].run.time_s, 1e-300 + 4);
    EXPECT_EQ(merged->rows[4][0].seed,
              std::numeric_limits<uint64_t>::max() - 4);
    EXPECT_EQ(merged->rows[4][0].scores.efficiency, std::nullopt);
  }
}

TEST(StudyPartsTest, BadSetsOfPartsAreRefused) {
  EXPECT_EQ(MergeError({Part(0, 3), Part(2, 3)}),
            "shard 1/3 (plans 1-3 of 5) is missing");
  EXPECT_EQ(MergeError({Part(1, 2), Part(0, 2), Part(1, 2)}),
            "shard 1/2 is given twice: part-1 and part-1");
  EXPECT_NE(MergeError({Part(0, 2), Part(1, 2, 8)})
                .find("part-1: shard 1/2 is of another study than part-0"),
            std::string::npos);
  SweepPart cut = Part(1, 2);
  cut.bytes.resize(cut.bytes.size() - 3);
  EXPECT_EQ(MergeError({Part(0, 2), cut}),
            "part-1: shard 1/2 is truncated: plan 4 ('plain') has 1 of 2 "
            "rows, then a cut row");
  SweepPart fewer = Part(1, 2);
  fewer.bytes.resize(fewer.bytes.rfind("plan "));
  EXPECT_EQ(MergeError({Part(0, 2), fewer}),
            "part-1: shard 1/2 is truncated: 2 of 3 plans");
  SweepPart more = Part(1, 2);
  more.bytes += "plan extra\n";
  EXPECT_EQ(MergeError({Part(0, 2), more}),
            "part-1: shard 1/2 has more than its 3 plans");
  SweepPart bad = Part(0, 2);
  bad.bytes.replace(bad.bytes.find("stoplight"), 9, "redlight");
  EXPECT_EQ(MergeError({bad, Part(1, 2)}),
            "part-0: shard 0/2: plan 0 ('a%0Ab'), row 1 is not a study row: "
            "'redlight,3,0.30000000000000004,1,18446744073709551615,1e-300,1,,"
            "0.33333333333333'");
  EXPECT_NE(MergeError({{"x.csv", "plan a\n"}})
                .find("x.csv:1: not a study "
                      "part"),
            std::string::npos);
  EXPECT_EQ(MergeError({}), "no parts to merge");
}

}  // namespace
}  // namespace biimaps::executor::sim
