// SPDX-License-Identifier: Apache-2.0
// The adversary in modem range (executor/sim/acoustic_channel.h) against
// keyed and unkeyed frames: keyed, a sweep with forged and replayed frames
// is the sweep without them, byte for byte, and every adversary frame is
// dropped and counted; unkeyed, forged completions are merged and the
// efficiency falls.
#include <gtest/gtest.h>

#include <string>

#include "executor/sim/sweep.h"
#include "tests/test_files.h"
#include "tests/test_plan_parse.h"
#include "tests/test_plans.h"

namespace biimaps::executor::sim {
namespace {

using ::biimaps::testing::Mcm;

FleetKey TestKey() {
  std::array<uint8_t, kFleetKeyBytes> bytes{};
  for (size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<uint8_t>(3 * i + 1);
  }
  return FleetKey(bytes);
}

SweepSpec Spec(bool keyed, double spoof, double replay) {
  SweepSpec spec;
  spec.systems = {System::kBiimaps};
  spec.vehicles = {2, 3};
  spec.comms = {1.0, 0.5};
  spec.trials = 3;
  spec.seed = 21;
  if (keyed) spec.base.fleet_key = TestKey();
  spec.base.spoof = spoof;
  spec.base.replay = replay;
  return spec;
}

std::vector<SweepRow> Sweep(const SweepSpec& spec) {
  auto rows = RunSweep(Mcm(), spec, {}, 2, nullptr);
  EXPECT_TRUE(rows.ok()) << rows.status().message();
  return rows.value_or(std::vector<SweepRow>{});
}

std::string Csv(const std::vector<SweepRow>& rows) {
  std::string out;
  for (const SweepRow& row : rows) out += SweepCsvLine(row);
  return out;
}

double MeanEfficiency(const std::vector<SweepRow>& rows) {
  double sum = 0;
  for (const SweepRow& row : rows) sum += row.scores.efficiency.value_or(0);
  return rows.empty() ? 0 : sum / static_cast<double>(rows.size());
}

ChannelStats Total(const std::vector<SweepRow>& rows) {
  ChannelStats total;
  for (const SweepRow& row : rows) {
    total.spoofed_sent += row.run.channel.spoofed_sent;
    total.replayed_sent += row.run.channel.replayed_sent;
    total.adversary_merged += row.run.channel.adversary_merged;
    total.gates += row.run.channel.gates;
  }
  return total;
}

TEST(AdversaryTest, KeyedTheAdversaryChangesNothing) {
  const std::vector<SweepRow> honest = Sweep(Spec(true, 0, 0));
  const std::vector<SweepRow> attacked = Sweep(Spec(true, 0.5, 0.5));
  ASSERT_EQ(honest.size(), 12u);
  EXPECT_EQ(Csv(attacked), Csv(honest));
  for (size_t i = 0; i < honest.size(); ++i) {
    EXPECT_EQ(attacked[i].scores.efficiency, honest[i].scores.efficiency) << i;
  }
  const ChannelStats t = Total(attacked);
  EXPECT_GT(t.spoofed_sent, 100u);
  EXPECT_GT(t.replayed_sent, 100u);
  EXPECT_EQ(t.adversary_merged, 0u);
  EXPECT_GT(t.gates.forged, 0u);
  EXPECT_GT(t.gates.stale, 0u);  // replays come later than the window
  EXPECT_EQ(Total(honest).gates.dropped(), 0u);
}

TEST(AdversaryTest, UnkeyedForgedCompletionsAreMergedAndHurt) {
  const std::vector<SweepRow> honest = Sweep(Spec(false, 0, 0));
  const std::vector<SweepRow> attacked = Sweep(Spec(false, 0.5, 0.5));
  const ChannelStats t = Total(attacked);
  EXPECT_GT(t.adversary_merged, 20u);
  EXPECT_EQ(t.gates.forged + t.gates.stale + t.gates.replayed, 0u);
  // Vehicles skip goals the forged frames claim: fewer goals achieved.
  EXPECT_LT(MeanEfficiency(attacked), MeanEfficiency(honest) - 10)
      << MeanEfficiency(attacked) << " vs " << MeanEfficiency(honest);
  uint32_t achieved_honest = 0, achieved_attacked = 0;
  for (const SweepRow& row : honest) achieved_honest += row.run.achieved;
  for (const SweepRow& row : attacked) achieved_attacked += row.run.achieved;
  EXPECT_LT(achieved_attacked, achieved_honest);
}

TEST(AdversaryTest, TheExpectedTimeIsTheHonestOne) {
  const std::vector<SweepRow> honest = Sweep(Spec(false, 0, 0));
  const std::vector<SweepRow> attacked = Sweep(Spec(false, 0.5, 0));
  ASSERT_EQ(honest.size(), attacked.size());
  for (size_t i = 0; i < honest.size(); ++i) {
    EXPECT_EQ(attacked[i].expected_time_s, honest[i].expected_time_s) << i;
  }
}

}  // namespace
}  // namespace biimaps::executor::sim
