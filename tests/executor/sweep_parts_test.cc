// SPDX-License-Identifier: Apache-2.0
// The parts of a sharded sweep and their merge (executor/sim/sweep_parts.h):
// the part line round-trips, parts merge in any order to the bytes of the
// whole, and every way a set of parts can fail to be one sweep's shards
// exactly once and complete is refused with a message naming the shard
// and the file.
#include "executor/sim/sweep_parts.h"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

namespace biimaps::executor::sim {
namespace {

constexpr uint64_t kGrid = 0x0123456789abcdefull;

// A fake row with the sweep's field count; the merge never reads values.
std::string Row(size_t i) {
  return "biimaps,2,1.00," + std::to_string(i) + ",7,10.0,0,1,1,1,1,100\n";
}

// Rows of a fake sweep: the whole CSV, and part `index` of `count`.
std::string Whole(size_t rows) {
  std::string csv = std::string(kSweepCsvHeader) + '\n';
  for (size_t i = 0; i < rows; ++i) csv += Row(i);
  return csv;
}

SweepPart Part(uint32_t index, uint32_t count, size_t rows,
               uint64_t grid = kGrid) {
  const auto [first, last] = ShardRows(rows, {index, count});
  std::string bytes = PartLine({{index, count}, first, last, rows, grid});
  if (index == 0) bytes += std::string(kSweepCsvHeader) + '\n';
  for (size_t i = first; i < last; ++i) bytes += Row(i);
  return {"part-" + std::to_string(index) + ".csv", bytes};
}

std::string MergeError(const std::vector<SweepPart>& parts) {
  const StatusOr<std::string> merged = MergeSweepParts(parts);
  EXPECT_FALSE(merged.ok());
  return merged.status().message();
}

TEST(SweepPartsTest, ThePartLineRoundTrips) {
  const PartHeader h{{2, 5}, 40, 60, 100, kGrid};
  const std::string line = PartLine(h);
  EXPECT_EQ(line,
            "# biimaps sweep part 2/5 rows 40-60 of 100 grid "
            "0123456789abcdef\n");
  const auto back = ParsePartLine(line.substr(0, line.size() - 1));
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->shard.index, 2u);
  EXPECT_EQ(back->shard.count, 5u);
  EXPECT_EQ(back->first, 40u);
  EXPECT_EQ(back->last, 60u);
  EXPECT_EQ(back->rows, 100u);
  EXPECT_EQ(back->grid, kGrid);
  for (const char* bad :
       {"# biimaps sweep part 5/5 rows 0-1 of 1 grid 0123456789abcdef",
        "# biimaps sweep part 0/0 rows 0-1 of 1 grid 0123456789abcdef",
        "# biimaps sweep part 0/1 rows 0-1 of 1 grid 0123456789abcde",
        "# biimaps sweep part 0/1 rows 0-1 of 1 grid 0123456789abcdefa",
        "# biimaps sweep part 0/1 rows 0-1 of 1", "system,vehicles", ""}) {
    EXPECT_EQ(ParsePartLine(bad), std::nullopt) << bad;
  }
}

TEST(SweepPartsTest, FingerprintsDifferAndAreStable) {
  EXPECT_EQ(Fingerprint(""), 0xcbf29ce484222325ull);  // FNV-1a's offset
  EXPECT_EQ(Fingerprint("a"), 0xaf63dc4c8601ec8cull);
  using namespace std::string_view_literals;
  EXPECT_NE(Fingerprint("--seed\0005"sv), Fingerprint("--seed\0006"sv));
  EXPECT_NE(Fingerprint("ab"), Fingerprint("ba"));
}

TEST(SweepPartsTest, PartsInAnyOrderMergeToTheWhole) {
  for (uint32_t count : {1u, 2u, 3u, 7u, 20u}) {  // 20 > rows: empty shards
    std::vector<SweepPart> parts;
    for (uint32_t i = count; i-- > 0;) parts.push_back(Part(i, count, 13));
    const StatusOr<std::string> merged = MergeSweepParts(parts);
    ASSERT_TRUE(merged.ok()) << count << merged.status().message();
    EXPECT_EQ(*merged, Whole(13)) << count;
  }
}

TEST(SweepPartsTest, AMissingShardIsNamed) {
  EXPECT_EQ(MergeError({Part(0, 4, 12), Part(3, 4, 12), Part(2, 4, 12)}),
            "shard 1/4 (rows 3-6 of 12) is missing");
  EXPECT_EQ(MergeError({Part(2, 4, 12)}),
            "shards 0/4 (rows 0-3 of 12), 1/4 (rows 3-6 of 12), 3/4 (rows "
            "9-12 of 12) are missing");
  EXPECT_EQ(MergeError({}), "no parts to merge");
}

TEST(SweepPartsTest, AShardGivenTwiceIsNamed) {
  SweepPart again = Part(1, 2, 6);
  again.name = "copy/part-1.csv";
  EXPECT_EQ(MergeError({Part(0, 2, 6), Part(1, 2, 6), again}),
            "shard 1/2 is given twice: part-1.csv and copy/part-1.csv");
}

TEST(SweepPartsTest, ATruncatedPartIsNamed) {
  SweepPart cut = Part(1, 2, 6);
  cut.bytes.resize(cut.bytes.size() - 5);  // inside the last row
  EXPECT_EQ(MergeError({Part(0, 2, 6), cut}),
            "part-1.csv: shard 1/2 is truncated: 2 of 3 rows, then a cut row");
  SweepPart short_part = Part(1, 2, 6);
  short_part.bytes.resize(short_part.bytes.size() - Row(5).size());
  EXPECT_EQ(MergeError({Part(0, 2, 6), short_part}),
            "part-1.csv: shard 1/2 is truncated: 2 of 3 rows");
  SweepPart only_line = Part(0, 2, 6);
  only_line.bytes.resize(only_line.bytes.find('\n') + 1);
  EXPECT_EQ(MergeError({only_line, Part(1, 2, 6)}),
            "part-0.csv: shard 0/2 does not start with the CSV header");
  SweepPart no_newline = Part(1, 2, 6);
  no_newline.bytes.resize(no_newline.bytes.find('\n'));
  EXPECT_NE(MergeError({Part(0, 2, 6), no_newline})
                .find("part-1.csv:1: not a "
                      "sweep part"),
            std::string::npos);
}

TEST(SweepPartsTest, ExtraOrForeignRowsAreRefused) {
  SweepPart longer = Part(1, 2, 6);
  longer.bytes += Row(6);
  EXPECT_EQ(MergeError({Part(0, 2, 6), longer}),
            "part-1.csv: shard 1/2 has too many rows: 4, not 3");
  SweepPart headed = Part(1, 2, 6);
  headed.bytes.insert(headed.bytes.find('\n') + 1,
                      std::string(kSweepCsvHeader) + '\n');
  EXPECT_EQ(MergeError({Part(0, 2, 6), headed}),
            "part-1.csv: shard 1/2: the CSV header where row 1 belongs");
  SweepPart odd = Part(1, 2, 6);
  odd.bytes += "a,b\n";
  EXPECT_EQ(MergeError({Part(0, 2, 6), odd}),
            "part-1.csv: shard 1/2: row 4 is not a sweep row: 'a,b'");
}

TEST(SweepPartsTest, PartsOfAnotherSweepAreRefused) {
  const std::string other = MergeError({Part(0, 2, 6), Part(1, 2, 6, 42)});
  EXPECT_EQ(other,
            "part-1.csv: shard 1/2 is of another sweep than part-0.csv (2 "
            "shards of 6 rows, grid 0123456789abcdef; here 2 shards of 6 "
            "rows, grid 000000000000002a): a different plan, grid, seed or "
            "world");
  EXPECT_NE(MergeError({Part(0, 2, 6), Part(1, 3, 6)}).find("another sweep"),
            std::string::npos);
  EXPECT_NE(MergeError({Part(0, 2, 6), Part(1, 2, 8)}).find("another sweep"),
            std::string::npos);
  SweepPart plain{"whole.csv", Whole(6)};
  EXPECT_EQ(MergeError({plain}),
            "whole.csv:1: not a sweep part (it should start with '# biimaps "
            "sweep part I/N ...', as `biimaps sweep --shard I/N` writes it)");
  SweepPart lying = Part(1, 2, 6);
  lying.bytes.replace(0, lying.bytes.find('\n'),
                      "# biimaps sweep part 1/2 rows 2-6 of 6 grid "
                      "0123456789abcdef");
  EXPECT_EQ(MergeError({Part(0, 2, 6), lying}),
            "part-1.csv:1: shard 1/2 cannot hold rows 2-6 of 6");
}

}  // namespace
}  // namespace biimaps::executor::sim
