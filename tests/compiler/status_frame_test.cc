// SPDX-License-Identifier: Apache-2.0
// The 32-byte status frame: layout, codec, hostile decoding, and the
// rotation that delivers every completion and target under loss.
#include "compiler/status_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "compiler/fingerprint.h"
#include "tests/compiler/binary_test_util.h"
#include "tests/compiler/test_plans.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

FrameLayout LayoutOf(const Plan& plan) {
  StatusOr<FrameLayout> layout = FrameLayout::ForPlan(plan);
  EXPECT_TRUE(layout.ok()) << layout.status().message();
  return layout.value();
}

Plan SmallPlan() {
  return *testing::LoadCleanPlan("tests/data/binary/small.xml");
}

// Expected bits written out field by field, independently of BitWriter.
struct Bits {
  std::string s;
  void Add(uint64_t v, uint32_t n) {
    for (uint32_t i = n; i-- > 0;) s += ((v >> i) & 1) ? '1' : '0';
  }
  std::vector<uint8_t> Bytes() const {
    std::vector<uint8_t> out((s.size() + 7) / 8, 0);
    for (size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '1') out[i / 8] |= static_cast<uint8_t>(0x80 >> (i % 8));
    }
    return out;
  }
};

TEST(FrameLayout, WidthsForTheSmallPlan) {
  FrameLayout l = LayoutOf(SmallPlan());
  // 2 vehicles; ids 0..3 static + 2 x 4 x 1 target ids = 12 ids.
  EXPECT_EQ(l.sender_bits(), 1u);
  EXPECT_EQ(l.id_space(), 12u);
  EXPECT_EQ(l.id_bits(), 4u);
  EXPECT_EQ(l.k_bits(), 2u);
  // Box: x -20..120 (lawnmower on either side), y -10..100, z 0..2; 50 m
  // margin; 0.1 m steps.
  EXPECT_EQ(l.axis_low(0), -700);
  EXPECT_EQ(l.axis_high(0), 700);
  EXPECT_EQ(l.axis_bits(0), 11u);
  EXPECT_EQ(l.axis_low(1), -600);
  EXPECT_EQ(l.axis_high(1), 1500);
  EXPECT_EQ(l.axis_bits(1), 12u);
  EXPECT_EQ(l.axis_bits(2), 10u);
  EXPECT_EQ(l.max_completed(), 12u);
  EXPECT_EQ(l.max_targets(), 4u);
  EXPECT_LE(l.WorstCaseBytes(), kMaxFrameBytes);
  EXPECT_EQ(l.short_fingerprint(),
            ShortFingerprint(PlanFingerprint(SmallPlan())));
}

TEST(FrameCodec, GoldenBits) {
  FrameLayout l = LayoutOf(SmallPlan());
  StatusReport r{1, 2, {3, 1}, {{2, {12.34, -5, 2.06}}}};
  Bits want;
  want.Add(l.short_fingerprint(), 16);
  want.Add(1, 1);  // sender
  want.Add(1, 1);  // has current
  want.Add(2, 4);  // current
  want.Add(2, 4);  // two completions, ascending
  want.Add(1, 4);
  want.Add(3, 4);
  want.Add(1, 3);           // one target
  want.Add(2, 2);           // k
  want.Add(123 + 700, 11);  // x = 12.3
  want.Add(-50 + 600, 12);  // y = -5
  want.Add(21 + 500, 10);   // z = 2.1
  StatusOr<std::vector<uint8_t>> frame = EncodeFrame(r, l);
  ASSERT_TRUE(frame.ok());
  EXPECT_EQ(*frame, want.Bytes());
  StatusOr<StatusReport> got = DecodeFrame(*frame, l);
  ASSERT_TRUE(got.ok());
  StatusReport expected{1, 2, {1, 3}, {{2, {12.3, -5, 2.1}}}};
  EXPECT_EQ(*got, expected);
  EXPECT_EQ(TargetGoalName("Target", got->targets[0].position),
            "Target [12.3,-5,2.1]");
}

TEST(FrameCodec, QuantiseClampsIntoTheBox) {
  FrameLayout l = LayoutOf(SmallPlan());
  EXPECT_EQ(l.Quantise({1e9, -1e9, NAN}), (Vec3{70, -60, 0}));
  EXPECT_EQ(l.Quantise({0.05, 0.04, -0.05}), (Vec3{0.1, 0, -0.1}));
}

// A plan for the loss test: four vehicles, many goals, two-goal targets.
std::string FourVehiclePlan() {
  std::string goals;
  for (int i = 0; i < 40; ++i) {
    goals += fmt::format(
        R"(<goal name="G{}"><operation><loiter duration="10"/></operation></goal>)",
        i);
  }
  return testing::InPlan(R"(
  <fleet>
    <vehicle name="V0" id="1" speed="1" capabilities="camera hover"/>
    <vehicle name="V1" id="2" speed="1" capabilities="camera hover"/>
    <vehicle name="V2" id="3" speed="1" capabilities="camera hover"/>
    <vehicle name="V3" id="4" speed="1" capabilities="camera hover"/>
  </fleet>
  <targets max-per-vehicle="8">
    <goal name="T"><goal name="T look"><operation><inspect/></operation></goal>
      <goal name="T film"><operation><inspect duration="60"/></operation></goal></goal>
  </targets>
  <goal name="Mission">)" +
                         goals + "</goal>");
}

// A random report that fits one frame, with ids and ks valid for `l`.
StatusReport RandomReport(const FrameLayout& l,
                          const std::vector<uint32_t>& ids,
                          std::mt19937_64& rng) {
  StatusReport r;
  r.sender_index =
      static_cast<uint32_t>(rng() % std::max<uint32_t>(l.vehicle_count(), 1));
  if (rng() % 2) r.current_goal_id = ids[rng() % ids.size()];
  std::set<uint32_t> completed;
  for (size_t n = rng() % (l.max_completed() + 1); n > 0; --n) {
    completed.insert(ids[rng() % ids.size()]);
  }
  r.completed_ids.assign(completed.begin(), completed.end());
  std::shuffle(r.completed_ids.begin(), r.completed_ids.end(), rng);
  std::set<uint32_t> ks;
  for (size_t n = l.has_targets() ? rng() % (l.max_targets() + 1) : 0; n > 0;
       --n) {
    uint32_t k = static_cast<uint32_t>(rng() % l.max_per_vehicle());
    if (!ks.insert(k).second) continue;
    std::uniform_real_distribution<double> d(-500, 500);
    r.targets.push_back({k, {d(rng), d(rng), d(rng) / 10}});
  }
  while (!l.Validate(r).empty() &&
         !(r.completed_ids.empty() && r.targets.empty())) {
    if (!r.completed_ids.empty()) {
      r.completed_ids.pop_back();
    } else {
      r.targets.pop_back();
    }
  }
  EXPECT_EQ(l.Validate(r), "");
  return r;
}

std::vector<uint32_t> GoalIds(const Plan& plan, const FrameLayout& l) {
  std::vector<uint32_t> ids;
  for (GoalIndex i = 0; i < plan.static_goal_count; ++i)
    ids.push_back(plan.goals[i].id);
  for (uint64_t id = plan.static_id_end; id < l.id_space(); ++id) {
    ids.push_back(static_cast<uint32_t>(id));
  }
  return ids;
}

TEST(FrameCodec, RandomStatesOfEveryPlanFitAndDecodeEqual) {
  int plans = 0;
  for (const std::string& path : testing::RepositoryXmlFiles()) {
    std::optional<Plan> plan = testing::LoadCleanPlan(path);
    if (!plan) continue;
    SCOPED_TRACE(path);
    ++plans;
    FrameLayout l = LayoutOf(*plan);
    std::vector<uint32_t> ids = GoalIds(*plan, l);
    std::mt19937_64 rng(plans);
    for (int i = 0; i < 500; ++i) {
      StatusReport r = RandomReport(l, ids, rng);
      StatusOr<std::vector<uint8_t>> frame = EncodeFrame(r, l);
      ASSERT_TRUE(frame.ok());
      EXPECT_LE(frame->size(), kMaxFrameBytes);
      EXPECT_LE(frame->size(), l.WorstCaseBytes());
      std::sort(r.completed_ids.begin(), r.completed_ids.end());
      std::sort(r.targets.begin(), r.targets.end(),
                [](const ReportedTarget& a, const ReportedTarget& b) {
                  return a.k < b.k;
                });
      for (ReportedTarget& t : r.targets) t.position = l.Quantise(t.position);
      StatusOr<StatusReport> got = DecodeFrame(*frame, l);
      ASSERT_TRUE(got.ok()) << got.status().message();
      EXPECT_EQ(*got, r);
    }
  }
  EXPECT_GE(plans, 4);
}

TEST(FrameCodec, RefusesWhatDoesNotFitOrIsNotOfThePlan) {
  FrameLayout l = LayoutOf(SmallPlan());
  auto error = [&](const StatusReport& r) {
    StatusOr<std::vector<uint8_t>> frame = EncodeFrame(r, l);
    EXPECT_FALSE(frame.ok());
    return frame.status().message();
  };
  EXPECT_EQ(error({2, {}, {}, {}}),
            "sender index 2 is not a vehicle of this plan (2 vehicles)");
  EXPECT_EQ(error({0, 12, {}, {}}),
            "current goal id 12 is not a goal of this plan");
  EXPECT_EQ(error({0, {}, {1, 1}, {}}), "completed id 1 appears twice");
  EXPECT_EQ(error({0, {}, {}, {{4, {}}}}),
            "target k=4 is outside max-per-vehicle=4");
  // The small plan has only 12 ids: everything always fits. A bigger one:
  testing::Parsed four = testing::ParseText(FourVehiclePlan());
  ASSERT_TRUE(four.plan);
  FrameLayout big_layout = LayoutOf(*four.plan);
  StatusReport big{0, 1, {}, {}};
  for (uint32_t id = 0; id <= big_layout.max_completed(); ++id)
    big.completed_ids.push_back(id);
  StatusOr<std::vector<uint8_t>> too_big = EncodeFrame(big, big_layout);
  EXPECT_FALSE(too_big.ok());
  EXPECT_EQ(
      too_big.status().message(),
      fmt::format("{} completions and 0 targets need {} bits; a frame has 256",
                  big.completed_ids.size(), big_layout.BitsFor(big)));
  big.completed_ids.pop_back();
  EXPECT_TRUE(EncodeFrame(big, big_layout).ok());
}

// Every truncation fails; random bytes never crash, and whatever decodes
// is a valid report that encodes back to the same content.
TEST(FrameDecoder, HostileInput) {
  FrameLayout l = LayoutOf(SmallPlan());
  std::vector<uint8_t> frame =
      EncodeFrame({1, 2, {1, 3}, {{2, {1, 2, 3}}}}, l).value();
  for (size_t n = 0; n < frame.size(); ++n) {
    EXPECT_FALSE(DecodeFrame(std::span(frame).first(n), l).ok()) << n;
  }
  std::vector<uint8_t> padded = frame;
  padded.resize(kMaxFrameBytes, 0);
  EXPECT_TRUE(DecodeFrame(padded, l).ok())
      << "zero bytes after the content are padding";
  padded.push_back(0);
  StatusOr<StatusReport> over = DecodeFrame(padded, l);
  EXPECT_FALSE(over.ok());
  EXPECT_EQ(over.status().message(),
            "frame of 33 bytes is over the limit of 32");
  std::mt19937_64 rng(7);
  int decoded = 0;
  for (int i = 0; i < 200000; ++i) {
    std::vector<uint8_t> bytes(rng() % 34);
    for (uint8_t& b : bytes) b = static_cast<uint8_t>(rng());
    // Mostly with the right fingerprint, so the rest of the frame is read.
    if (bytes.size() >= 2 && i % 8 != 0) {
      bytes[0] = static_cast<uint8_t>(l.short_fingerprint() >> 8);
      bytes[1] = static_cast<uint8_t>(l.short_fingerprint());
    }
    StatusOr<StatusReport> r = DecodeFrame(bytes, l);
    if (!r.ok()) continue;
    ++decoded;
    EXPECT_EQ(l.Validate(*r), "");
    std::vector<uint8_t> again = EncodeFrame(*r, l).value();
    again.resize(bytes.size(), 0);
    EXPECT_EQ(again, bytes);
  }
  std::printf("random frames: %d of 200000 decoded as valid reports\n",
              decoded);
}

TEST(FrameDecoder, WrongPlan) {
  FrameLayout l = LayoutOf(SmallPlan());
  std::vector<uint8_t> frame = EncodeFrame({0, {}, {}, {}}, l).value();
  frame[0] ^= 0x80;
  StatusOr<StatusReport> wrong = DecodeFrame(frame, l);
  EXPECT_FALSE(wrong.ok());
  EXPECT_EQ(wrong.status().message(),
            fmt::format("frame is for plan 0x{:04x}, this plan is 0x{:04x}",
                        l.short_fingerprint() ^ 0x8000, l.short_fingerprint()));
}

// With more than a frame to say, each ceil(L / w) consecutive frames carry
// every item at least once, and every frame decodes to what it carried.
TEST(FrameEncoder, RotationCoversEverythingEachRound) {
  Plan plan = SmallPlan();
  FrameLayout l = LayoutOf(plan);
  StatusReport full{1, 0, {}, {}};
  for (uint32_t id = 0; id < l.id_space(); ++id)
    full.completed_ids.push_back(id);
  for (uint32_t k = 0; k < 4; ++k)
    full.targets.push_back({k, {double(k), 1, 2}});
  const size_t items = full.completed_ids.size() + full.targets.size();
  const size_t round =
      (items + l.min_items_per_frame() - 1) / l.min_items_per_frame();
  FrameEncoder encoder(l);
  std::vector<std::set<std::pair<int, uint32_t>>> carried;
  for (int f = 0; f < 40; ++f) {
    std::vector<uint8_t> frame = encoder.Next(full);
    ASSERT_LE(frame.size(), kMaxFrameBytes);
    StatusOr<StatusReport> got = DecodeFrame(frame, l);
    ASSERT_TRUE(got.ok());
    EXPECT_EQ(*got, encoder.last());
    std::set<std::pair<int, uint32_t>> s;
    for (uint32_t id : got->completed_ids) s.insert({0, id});
    for (const ReportedTarget& t : got->targets) s.insert({1, t.k});
    carried.push_back(std::move(s));
  }
  for (size_t start = 0; start + round <= carried.size(); ++start) {
    std::set<std::pair<int, uint32_t>> seen;
    for (size_t f = start; f < start + round; ++f)
      seen.insert(carried[f].begin(), carried[f].end());
    EXPECT_EQ(seen.size(), items)
        << "frames " << start << ".." << start + round - 1;
  }
}

// 50 % independent loss per receiver and frame, four vehicles, each
// completing goals and finding targets as the broadcasts go by. Bound
// (docs/binary-format.md): an item is carried once per round of
// ceil(L / w) frames, L = the most items a sender ever has to report and
// w = l.min_items_per_frame(); a receiver misses r rounds with
// probability 2^-r, so with r = ceil(log2(3 * N / 1e-6)) for N items in
// all, P(any receiver misses any item for r rounds) < 1e-6.
TEST(FrameEncoder, EverythingReachesEveryReceiverUnderHalfLoss) {
  testing::Parsed parsed = testing::ParseText(FourVehiclePlan());
  ASSERT_TRUE(parsed.plan);
  const Plan& plan = *parsed.plan;
  FrameLayout l = LayoutOf(plan);
  const uint32_t kVehicles = 4;
  const uint32_t per_vehicle = 10 + 8 + 8 * 3;  // goals, targets, target goals
  const uint32_t all = kVehicles * per_vehicle;
  const uint32_t w = l.min_items_per_frame();
  const uint32_t round = (per_vehicle + w - 1) / w;
  const auto rounds =
      static_cast<uint32_t>(std::ceil(std::log2(3.0 * all / 1e-6)));
  const uint32_t bound = rounds * round;
  uint32_t worst = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    std::vector<FrameEncoder> encoders(kVehicles, FrameEncoder(l));
    std::vector<StatusReport> full(kVehicles);
    // (kind, id or k, sender) -> broadcast at which it entered the report.
    std::map<std::tuple<int, uint32_t, uint32_t>, uint32_t> born;
    std::map<std::tuple<int, uint32_t, uint32_t>, std::set<uint32_t>> known;
    uint32_t t = 0;
    for (; t < 2000; ++t) {
      for (uint32_t v = 0; v < kVehicles; ++v) {
        StatusReport& r = full[v];
        r.sender_index = v;
        // Something new every few broadcasts until the vehicle is done.
        if (rng() % 3 == 0 &&
            r.completed_ids.size() + r.targets.size() < per_vehicle) {
          size_t targets = r.targets.size();
          if (targets < 8 && rng() % 2) {
            r.targets.push_back({static_cast<uint32_t>(targets),
                                 {double(v), double(targets), 0}});
            born[{1, static_cast<uint32_t>(targets), v}] = t;
          } else {
            uint32_t n = static_cast<uint32_t>(r.completed_ids.size());
            uint32_t id = n < 10 ? 1 + v * 10 + n
                                 : static_cast<uint32_t>(TargetBlockStart(
                                       plan, v, (n - 10) / 3)) +
                                       (n - 10) % 3;
            if (n >= 10 && (n - 10) / 3 >= targets)
              continue;  // target not found yet
            r.completed_ids.push_back(id);
            born[{0, id, v}] = t;
          }
        }
        std::vector<uint8_t> frame = encoders[v].Next(r);
        ASSERT_LE(frame.size(), kMaxFrameBytes);
        for (uint32_t to = 0; to < kVehicles; ++to) {
          if (to == v || rng() % 2 == 0) continue;  // lost
          StatusOr<StatusReport> got = DecodeFrame(frame, l);
          ASSERT_TRUE(got.ok());
          for (uint32_t id : got->completed_ids) {
            auto key = std::make_tuple(0, id, v);
            if (known[key].insert(to).second)
              worst = std::max(worst, t - born[key]);
          }
          for (const ReportedTarget& target : got->targets) {
            auto key = std::make_tuple(1, target.k, v);
            if (known[key].insert(to).second)
              worst = std::max(worst, t - born[key]);
          }
        }
      }
      bool done = born.size() == all;
      for (const auto& [key, when] : born)
        done = done && known[key].size() == kVehicles - 1;
      if (done) break;
    }
    EXPECT_EQ(born.size(), all) << "seed " << seed;
    for (const auto& [key, when] : born) {
      EXPECT_EQ(known[key].size(), kVehicles - 1) << "seed " << seed;
    }
  }
  std::printf("w=%u, round=%u frames, bound=%u broadcasts, worst seen=%u\n", w,
              round, bound, worst);
  EXPECT_LE(worst, bound);
}

}  // namespace
}  // namespace biimaps
