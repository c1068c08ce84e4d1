// SPDX-License-Identifier: Apache-2.0
// Keyed status frames (compiler/frame_auth.h): the fleet key file, the
// bit budget, and a receiver's gate against every kind of frame it must
// drop: forged, tampered, cut short, replayed, out of order, stale.
#include "compiler/frame_auth.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/compiler/binary_test_util.h"

namespace biimaps {
namespace {

using ::testing::HasSubstr;

FleetKey KeyOf(uint8_t fill) {
  std::array<uint8_t, kFleetKeyBytes> bytes{};
  for (size_t i = 0; i < bytes.size(); ++i) {
    bytes[i] = static_cast<uint8_t>(fill + i);
  }
  return FleetKey(bytes);
}

Plan SmallPlan() {
  return *testing::LoadCleanPlan("tests/data/binary/small.xml");
}

Plan LochEarn() { return *testing::LoadCleanPlan("plans/loch-earn.xml"); }

FrameLayout Keyed(const Plan& plan) {
  return FrameLayout::ForPlan(plan, kKeyedFrameOverheadBytes).value();
}

// Vehicle 0 reports two completions.
StatusReport Report() {
  StatusReport r;
  r.sender_index = 0;
  r.completed_ids = {1, 2};
  return r;
}

TEST(FleetKeyFile, RoundTripsAndRefusesWhatIsNotOne) {
  const FleetKey key = KeyOf(7);
  const std::string text = FormatFleetKeyFile(key);
  EXPECT_EQ(text.substr(0, 20), "biimaps-fleet-key 1\n");
  StatusOr<FleetKey> back = ParseFleetKeyFile(text);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->bytes(), key.bytes());
  EXPECT_EQ(FleetKeyId(*back), FleetKeyId(key));
  EXPECT_EQ(FleetKeyId(key).size(), 16u);
  EXPECT_NE(FleetKeyId(key), FleetKeyId(KeyOf(8)));

  auto error = [](std::string_view file) {
    StatusOr<FleetKey> key = ParseFleetKeyFile(file);
    EXPECT_FALSE(key.ok());
    EXPECT_EQ(key.status().code(), StatusCode::kBadFormat);
    return key.status().message();
  };
  EXPECT_EQ(error("biimaps-ed25519-secret-key 1\n"),
            "line 1: expected 'biimaps-fleet-key 1'");
  EXPECT_EQ(error(""), "line 1: expected 'biimaps-fleet-key 1'");
  EXPECT_EQ(error(text.substr(0, text.size() - 3)),
            "line 2: expected 64 hex digits");
  EXPECT_EQ(error(text.substr(0, 20)), "line 2: expected 64 hex digits");
  std::string bad = text;
  bad[25] = 'g';
  EXPECT_EQ(error(bad), "line 2: expected 64 hex digits");
  EXPECT_EQ(error(text + "more\n"), "line 3: nothing may follow the key");
  EXPECT_EQ(error(text + "\n"), "line 3: nothing may follow the key");
  EXPECT_TRUE(ParseFleetKeyFile(text.substr(0, text.size() - 1)).ok())
      << "the last line break may be missing";
  EXPECT_NE(GenerateFleetKey().bytes(), GenerateFleetKey().bytes());
}

// The numbers docs/binary-format.md ("Keyed frames") quotes.
TEST(KeyedLayout, TheTagAndStampTakeSevenBytesFromTheContent) {
  const Plan plan = LochEarn();
  const FrameLayout plain = *FrameLayout::ForPlan(plan);
  const FrameLayout keyed = Keyed(plan);
  EXPECT_EQ(plain.content_bits(), 256u);
  EXPECT_EQ(keyed.content_bits(), 200u);
  EXPECT_EQ(keyed.item_budget_bits() + 56,
            plain.item_budget_bits() +
                (plain.header_bits_max() - keyed.header_bits_max()));
  EXPECT_EQ(plain.max_completed(), 37u);
  EXPECT_EQ(keyed.max_completed(), 28u);
  EXPECT_EQ(plain.max_targets(), 5u);
  EXPECT_EQ(keyed.max_targets(), 4u);
  EXPECT_EQ(plain.min_items_per_frame(), 5u);
  EXPECT_EQ(keyed.min_items_per_frame(), 4u);
  EXPECT_LE(keyed.WorstCaseBytes(), 25u);
  EXPECT_EQ(keyed.fingerprint(), plain.fingerprint());
}

TEST(FrameGate, AcceptsWhatTheFleetSentOnceAndInOrder) {
  const Plan plan = SmallPlan();
  const FrameLayout layout = Keyed(plan);
  FrameSender sender(layout, KeyOf(1));
  FrameGate gate(layout, KeyOf(1), {.max_age_s = 10, .max_ahead_s = 1});
  const std::vector<uint8_t> first = sender.Next(Report(), 100.4);
  ASSERT_EQ(first.size(), kKeyedFrameOverheadBytes +
                              EncodeFrame(Report(), layout).value().size());
  EXPECT_EQ(first[4], 0);  // the stamp: 100 s, big-endian
  EXPECT_EQ(first[6], 100);
  StatusReport got;
  EXPECT_EQ(gate.Open(first, 100.5, &got), FrameVerdict::kAccepted);
  EXPECT_EQ(got.completed_ids, Report().completed_ids);
  // The same second again: stamped one second later, still accepted.
  const std::vector<uint8_t> second = sender.Next(Report(), 100.9);
  EXPECT_EQ(second[6], 101);
  EXPECT_EQ(gate.Open(second, 101, &got), FrameVerdict::kAccepted);
  std::string why;
  EXPECT_EQ(gate.Open(second, 101, &got, &why), FrameVerdict::kReplayed);
  EXPECT_THAT(why, HasSubstr("not newer than 101, which was accepted"));
  EXPECT_EQ(gate.Open(first, 102, &got), FrameVerdict::kReplayed);
  // A frame the gate never saw, older than the newest: out of order.
  const std::vector<uint8_t> third = sender.Next(Report(), 105);
  const std::vector<uint8_t> fourth = sender.Next(Report(), 106);
  EXPECT_EQ(gate.Open(fourth, 106, &got), FrameVerdict::kAccepted);
  EXPECT_EQ(gate.Open(third, 106, &got, &why), FrameVerdict::kReordered);
  const FrameCounters& c = gate.counters();
  EXPECT_EQ(FrameVerdictName(FrameVerdict::kReordered), "reordered");
  EXPECT_EQ(FrameVerdictName(FrameVerdict::kMalformed), "malformed");
  FrameCounters twice = c;
  twice += c;
  EXPECT_EQ(twice.replayed, 4u);
  EXPECT_EQ(c.accepted, 3u);
  EXPECT_EQ(c.replayed, 2u);
  EXPECT_EQ(c.reordered, 1u);
  EXPECT_EQ(c.dropped(), 3u);
}

TEST(FrameGate, DropsForgedTamperedCutAndStaleFrames) {
  const Plan plan = SmallPlan();
  const FrameLayout layout = Keyed(plan);
  FrameSender sender(layout, KeyOf(1));
  FrameSender stranger(layout, KeyOf(2));
  FrameGate gate(layout, KeyOf(1), {.max_age_s = 10, .max_ahead_s = 1});
  StatusReport got;
  std::string why;
  EXPECT_EQ(gate.Open(stranger.Next(Report(), 50), 50, &got, &why),
            FrameVerdict::kForged);
  EXPECT_THAT(why, HasSubstr("the tag does not verify"));
  std::vector<uint8_t> frame = sender.Next(Report(), 60);
  for (size_t i = 0; i < frame.size(); ++i) {  // any bit changed
    std::vector<uint8_t> tampered = frame;
    tampered[i] ^= 0x10;
    EXPECT_NE(gate.Open(tampered, 60, &got), FrameVerdict::kAccepted) << i;
  }
  EXPECT_EQ(gate.Open(std::span(frame).first(5), 60, &got),
            FrameVerdict::kTruncated);
  EXPECT_EQ(gate.Open(std::span(frame).first(8), 60, &got),
            FrameVerdict::kTruncated);
  EXPECT_EQ(gate.Open(frame, 71, &got, &why), FrameVerdict::kStale);
  EXPECT_THAT(why, HasSubstr("stamp 60 s is outside the window"));
  EXPECT_EQ(gate.Open(frame, 58.5, &got), FrameVerdict::kStale);  // ahead
  EXPECT_EQ(gate.counters().accepted, 0u);
  EXPECT_EQ(gate.Open(frame, 60, &got), FrameVerdict::kAccepted);
  // Content the key authenticates that does not decode: counted apart.
  const std::vector<uint8_t> junk = {0xff, 0xff, 0xff};
  EXPECT_EQ(
      gate.Open(SealFrame(junk, 61, layout.fingerprint(), KeyOf(1)), 61, &got),
      FrameVerdict::kMalformed);
  // Another plan's frames under the same key do not verify either.
  const FrameLayout other_layout = Keyed(LochEarn());
  ASSERT_NE(other_layout.fingerprint(), layout.fingerprint());
  FrameSender old_plan(other_layout, KeyOf(1));
  EXPECT_EQ(gate.Open(old_plan.Next(Report(), 62), 62, &got),
            FrameVerdict::kForged);
}

TEST(FrameGate, UnkeyedItCanOnlyDecode) {
  const Plan plan = SmallPlan();
  const FrameLayout layout = *FrameLayout::ForPlan(plan);
  FrameSender sender(layout, std::nullopt);
  FrameGate gate(layout, std::nullopt);
  const std::vector<uint8_t> frame = sender.Next(Report(), 10);
  StatusReport got;
  EXPECT_EQ(gate.Open(frame, 10, &got), FrameVerdict::kAccepted);
  EXPECT_EQ(gate.Open(frame, 500, &got), FrameVerdict::kAccepted);  // replay
  EXPECT_EQ(gate.Open(std::span(frame).first(2), 10, &got),
            FrameVerdict::kTruncated);
  EXPECT_EQ(gate.counters().accepted, 2u);
  EXPECT_EQ(gate.counters().truncated, 1u);
}

TEST(FrameSender, StopsRatherThanReuseAStamp) {
  const Plan plan = SmallPlan();
  FrameSender sender(Keyed(plan), KeyOf(1));
  EXPECT_FALSE(sender.Next(Report(), kMaxFrameStamp).empty());
  EXPECT_TRUE(sender.Next(Report(), kMaxFrameStamp).empty());
  EXPECT_TRUE(sender.Next(Report(), 1e12).empty());
}

}  // namespace
}  // namespace biimaps
