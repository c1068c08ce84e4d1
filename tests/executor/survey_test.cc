// SPDX-License-Identifier: Apache-2.0
// HalfLanes (executor/sim/survey.h) against the pairwise search it
// replaced, kept here as the reference, on random surveys: the index must
// give the same half-lanes, bit for bit, so OperatingArea and the mines
// placed in it stay the same.
#include "executor/sim/survey.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "executor/sim/random.h"

namespace biimaps::executor::sim {
namespace {

// The search OperatingArea used before the index, every pair compared:
// half the across-track distance from segment i to the nearest other
// segment parallel to it (within about 3 degrees) and beside it.
std::optional<double> ReferenceHalfLane(const std::vector<Segment>& segments,
                                        size_t i) {
  const Segment& s = segments[i];
  const double len = std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
  if (!(len > 0)) return std::nullopt;
  const double ux = (s.b.x - s.a.x) / len;
  const double uy = (s.b.y - s.a.y) / len;
  std::optional<double> best;
  for (size_t j = 0; j < segments.size(); ++j) {
    const Segment& o = segments[j];
    const double odx = o.b.x - o.a.x;
    const double ody = o.b.y - o.a.y;
    const double olen = std::hypot(odx, ody);
    if (j == i || !(olen > 0) || std::abs(ux * ody - uy * odx) > 0.05 * olen) {
      continue;
    }
    const double ta = (o.a.x - s.a.x) * ux + (o.a.y - s.a.y) * uy;
    const double tb = (o.b.x - s.a.x) * ux + (o.b.y - s.a.y) * uy;
    const double d = std::abs((o.a.x - s.a.x) * uy - (o.a.y - s.a.y) * ux);
    const double overlap =
        std::min(std::max(ta, tb), len) - std::max(std::min(ta, tb), 0.0);
    const bool beside = overlap > 0.25 * std::min(len, olen);
    if (beside && d > 1e-6 && (!best || d < *best)) best = d;
  }
  if (best) *best /= 2;
  return best;
}

// The number of segments with a lane (so that a test can check it is
// not comparing only nullopts).
int ExpectSameAsReference(const std::vector<Segment>& segments,
                          const char* what) {
  const std::vector<std::optional<double>> half = HalfLanes(segments);
  EXPECT_EQ(half.size(), segments.size()) << what;
  if (half.size() != segments.size()) return 0;
  int lanes = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    const std::optional<double> want = ReferenceHalfLane(segments, i);
    EXPECT_EQ(half[i].has_value(), want.has_value())
        << what << " segment " << i;
    if (want && half[i]) {
      EXPECT_EQ(*half[i], *want) << what << " segment " << i;
      ++lanes;
    }
  }
  return lanes;
}

Vec3 Point(Rng& rng, double extent) {
  return Vec3{rng.Uniform(-extent, extent), rng.Uniform(-extent, extent), 5};
}

// A track through random points, as SurveySegments joins a plan's
// waypoints: consecutive segments share their ends.
std::vector<Segment> RandomTrack(Rng& rng, int n, double extent) {
  std::vector<Segment> out;
  Vec3 last = Point(rng, extent);
  for (int k = 0; k < n; ++k) {
    const Vec3 next = Point(rng, extent);
    out.push_back(Segment{last, next, 50});
    last = next;
  }
  return out;
}

// Lawnmowers: legs of one heading (and its reverse) at a spacing, joined by
// the hops between them; headings jittered up to `jitter` radians, some
// near the 0.05 sine of the parallel test.
std::vector<Segment> Lawnmowers(Rng& rng, int mowers, double jitter) {
  std::vector<Segment> out;
  for (int m = 0; m < mowers; ++m) {
    const Vec3 origin = Point(rng, 3000);
    const double heading = rng.Uniform(0, 6.283185307179586);
    const double spacing = rng.Uniform(10, 120);
    const double leg = rng.Uniform(50, 600);
    const int legs = 2 + static_cast<int>(rng.Uniform(0, 12));
    Vec3 at = origin;
    for (int k = 0; k < legs; ++k) {
      const double h = heading + (k % 2 ? 3.141592653589793 : 0) +
                       rng.Uniform(-jitter, jitter);
      const Vec3 end{at.x + leg * std::cos(h), at.y + leg * std::sin(h), 5};
      out.push_back(Segment{at, end, 50});
      const Vec3 turn{end.x - spacing * std::sin(heading),
                      end.y + spacing * std::cos(heading), 5};
      out.push_back(Segment{end, turn, 50});
      at = turn;
    }
  }
  return out;
}

TEST(HalfLanesTest, RandomTracksMatchThePairwiseSearch) {
  int lanes = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed, Stream::kMines);
    const int n = 1 + static_cast<int>(rng.Uniform(0, 400));
    lanes += ExpectSameAsReference(RandomTrack(rng, n, seed % 2 ? 1000 : 1e5),
                                   "random track");
  }
  EXPECT_GT(lanes, 10);
}

TEST(HalfLanesTest, LawnmowersMatchThePairwiseSearch) {
  int lanes = 0;
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    Rng rng(seed, Stream::kPlanFamily);
    const double jitter = seed % 4 == 0 ? 0 : seed % 4 == 1 ? 0.01 : 0.06;
    std::vector<Segment> segments =
        Lawnmowers(rng, 1 + static_cast<int>(rng.Uniform(0, 30)), jitter);
    if (seed % 3 == 0) {
      // Transits through the mowed areas, crossing them at any angle.
      for (const Segment& s : RandomTrack(rng, 50, 3000)) {
        segments.push_back(s);
      }
    }
    lanes += ExpectSameAsReference(segments, "lawnmowers");
  }
  EXPECT_GT(lanes, 1000);
}

// Angles about asin(0.05) apart, where the parallel test decides; repeated,
// reversed and zero-length segments; lanes closer than 1e-6.
TEST(HalfLanesTest, EdgeCasesMatchThePairwiseSearch) {
  int lanes = 0;
  for (uint64_t seed = 1; seed <= 30; ++seed) {
    Rng rng(seed, Stream::kMotion);
    std::vector<Segment> segments;
    const double base = rng.Uniform(0, 6.283185307179586);
    for (int k = 0; k < 60; ++k) {
      // The base heading, or about asin(0.05) to either side of it.
      const double side = k % 3 == 0 ? 0 : k % 3 == 1 ? 1 : -1;
      const double h = base +
                       side * std::asin(0.05) * rng.Uniform(0.999, 1.001) +
                       (k % 5 == 0 ? 3.141592653589793 : 0);
      const Vec3 a{rng.Uniform(-50, 50), rng.Uniform(-50, 50), 5};
      const double len = rng.Uniform(20, 200);
      segments.push_back(Segment{
          a, Vec3{a.x + len * std::cos(h), a.y + len * std::sin(h), 5}, 50});
      if (k % 7 == 0) segments.push_back(segments.back());  // repeated
      if (k % 11 == 0) {
        const Segment& s = segments.back();
        segments.push_back(Segment{s.b, s.a, 50});  // reversed
      }
      if (k % 13 == 0) segments.push_back(Segment{a, a, 50});  // no length
      if (k % 17 == 0) {
        const Segment& s = segments.back();
        segments.push_back(Segment{Vec3{s.a.x + 1e-7, s.a.y, 5},
                                   Vec3{s.b.x + 1e-7, s.b.y, 5}, 50});
      }
    }
    lanes += ExpectSameAsReference(segments, "edge cases");
  }
  EXPECT_GT(lanes, 100);
}

// Inputs the index does not take (not finite, huge, tiny) go to the
// pairwise search: still the same answers.
TEST(HalfLanesTest, UnindexableInputsMatchThePairwiseSearch) {
  Rng rng(7, Stream::kMines);
  std::vector<Segment> segments = Lawnmowers(rng, 3, 0);
  const double inf = std::numeric_limits<double>::infinity();
  segments.push_back(Segment{Vec3{0, 0, 0}, Vec3{inf, 0, 0}, 50});
  EXPECT_GT(ExpectSameAsReference(segments, "infinite"), 0);
  segments.back() = Segment{Vec3{0, 0, 0}, Vec3{std::nan(""), 1, 0}, 50};
  ExpectSameAsReference(segments, "nan");
  segments.back() = Segment{Vec3{1e200, 0, 0}, Vec3{1e200, 1e199, 0}, 50};
  ExpectSameAsReference(segments, "huge");
  segments.back() = Segment{Vec3{0, 0, 0}, Vec3{1e-300, 0, 0}, 50};
  ExpectSameAsReference(segments, "tiny");
  ExpectSameAsReference({}, "empty");
}

// A lawnmower's legs: each answers for half the spacing to the next.
TEST(HalfLanesTest, ALawnmowersLegsAnswerForHalfTheirSpacing) {
  std::vector<Segment> legs;
  for (int k = 0; k < 5; ++k) {
    const double x = 40.0 * k;
    legs.push_back(Segment{Vec3{x, 0, 5}, Vec3{x, 300, 5}, 50});
  }
  const std::vector<std::optional<double>> half = HalfLanes(legs);
  for (const std::optional<double>& h : half) {
    ASSERT_TRUE(h);
    EXPECT_EQ(*h, 20);
  }
}

}  // namespace
}  // namespace biimaps::executor::sim
