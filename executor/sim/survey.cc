// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/survey.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <utility>

#include "executor/cost_model.h"

namespace biimaps::executor::sim {

double SidescanRange(const GoalGraph& graph, NodeIndex n) {
  for (NodeIndex a = n; a != kNone; a = graph.node(a).parent) {
    const Operation* op = graph.OperationOf(a);
    if (op != nullptr && op->kind == OpKind::kSidescan) {
      const std::optional<double>& range = op->extra().range;
      return range && *range > 0 ? *range : kDefaultSidescanRange;
    }
  }
  return 0;
}

std::vector<Segment> SurveySegments(const GoalGraph& graph) {
  std::vector<Segment> segments;
  const Plan& plan = graph.plan();
  bool have_last = false;
  Vec3 last;
  for (NodeIndex n = 0; n < plan.static_goal_count; ++n) {
    const Node& node = graph.node(n);
    if (!node.leaf || node.in_floating) continue;
    const double range = SidescanRange(graph, n);
    if (range <= 0) continue;
    const OpPath path = graph.PathOfNode(n, have_last ? last : Vec3{});
    for (const Vec3& p : path.track) {
      if (have_last && !(p == last))
        segments.push_back(Segment{last, p, range});
      last = p;
      have_last = true;
    }
  }
  return segments;
}

double DistanceToSegment(const Vec3& p, const Segment& s) {
  const double dx = s.b.x - s.a.x;
  const double dy = s.b.y - s.a.y;
  const double len2 = dx * dx + dy * dy;
  double t = 0;
  if (len2 > 0) {
    t = std::clamp(((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / len2, 0.0, 1.0);
  }
  return std::hypot(p.x - (s.a.x + t * dx), p.y - (s.a.y + t * dy));
}

double DetectionProbability(const SidescanModel& model, double lateral_m,
                            double range_m) {
  if (!(range_m > 0)) return 0;
  const double x = std::abs(lateral_m) / range_m;
  if (x < model.nadir_fraction || x > 1) return 0;
  if (x <= model.plateau_end_fraction) return model.plateau_probability;
  // Linear fall-off from the plateau's end to the maximum range.
  return model.plateau_probability * (1 - x) / (1 - model.plateau_end_fraction);
}

namespace {

// A segment's direction, worked out once.
struct Direction {
  double dx = 0;
  double dy = 0;
  double len = 0;
};

std::vector<Direction> Directions(const std::vector<Segment>& segments) {
  std::vector<Direction> out;
  out.reserve(segments.size());
  for (const Segment& s : segments) {
    const double dx = s.b.x - s.a.x;
    const double dy = s.b.y - s.a.y;
    out.push_back(Direction{dx, dy, std::hypot(dx, dy)});
  }
  return out;
}

// Segment i with its unit direction: what every candidate is measured
// against. REQUIRES: dirs[i].len > 0.
struct Lane {
  const Segment* s = nullptr;
  double len = 0;
  double ux = 0;
  double uy = 0;
};

Lane LaneOf(const std::vector<Segment>& segments,
            const std::vector<Direction>& dirs, size_t i) {
  const double len = dirs[i].len;
  return Lane{&segments[i], len, dirs[i].dx / len, dirs[i].dy / len};
}

// The across-track distance from lane i to segment j when j runs parallel
// to it (within about 3 degrees) beside it (their along-track extents
// overlap by a quarter of the shorter); nullopt when it does not.
std::optional<double> Beside(const Lane& lane, const Segment& o,
                             const Direction& od) {
  const double ux = lane.ux;
  const double uy = lane.uy;
  if (!(od.len > 0) || std::abs(ux * od.dy - uy * od.dx) > 0.05 * od.len) {
    return std::nullopt;
  }
  const Segment& s = *lane.s;
  // o's ends in s's frame: along-track t, across-track d.
  const double ta = (o.a.x - s.a.x) * ux + (o.a.y - s.a.y) * uy;
  const double tb = (o.b.x - s.a.x) * ux + (o.b.y - s.a.y) * uy;
  const double d = std::abs((o.a.x - s.a.x) * uy - (o.a.y - s.a.y) * ux);
  // Beside: their along-track extents overlap by a quarter of the shorter
  // one (the hops of a lawnmower only touch end to end).
  const double overlap =
      std::min(std::max(ta, tb), lane.len) - std::max(std::min(ta, tb), 0.0);
  if (overlap > 0.25 * std::min(lane.len, od.len) && d > 1e-6) return d;
  return std::nullopt;
}

// Every pair: for inputs the index below does not take.
std::vector<std::optional<double>> HalfLanesByPairs(
    const std::vector<Segment>& segments, const std::vector<Direction>& dirs) {
  std::vector<std::optional<double>> half(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    if (!(dirs[i].len > 0)) continue;
    const Lane lane = LaneOf(segments, dirs, i);
    std::optional<double> best;
    for (size_t j = 0; j < segments.size(); ++j) {
      if (j == i) continue;
      const std::optional<double> d = Beside(lane, segments[j], dirs[j]);
      if (d && (!best || *d < *best)) best = d;
    }
    if (best) half[i] = *best / 2;
  }
  return half;
}

// Directions modulo pi, in kBins buckets. Two segments that pass Beside's
// parallel test (|sin| of their angle <= 0.05) are within asin(0.05) =
// 0.050021 of each other modulo pi; kWindow adds a margin for rounding.
constexpr int kBins = 64;
constexpr double kPi = 3.14159265358979323846;
constexpr double kBinWidth = kPi / kBins;
constexpr double kWindow = 0.0502;

double AngleModPi(const Direction& d) {
  double phi = std::atan2(d.dy, d.dx);
  if (phi < 0) phi += kPi;
  if (phi >= kPi) phi -= kPi;
  return phi;
}

// A bucket: the segments of one direction bin and one length class (the
// lengths in [2^e, 2^(e+1)), so max_len bounds a member's length closely),
// sorted by p, the position of their first end along the bucket's normal
// (-sin c, cos c), c the bin's middle angle. Each member keeps a copy of
// what Beside reads, so that the scan reads memory in order.
struct Member {
  double p = 0;
  Segment segment;
  Direction dir;
  uint32_t index = 0;
};

struct Bucket {
  int length_class = 0;
  double sin_c = 0;
  double cos_c = 0;
  double max_len = 0;
  std::vector<Member> by_p;
  [[nodiscard]] double P(const Vec3& v) const {
    return -v.x * sin_c + v.y * cos_c;
  }
};

int BinOf(const Direction& d) {
  return std::clamp(static_cast<int>(AngleModPi(d) / kBinWidth), 0, kBins - 1);
}

// The buckets of every bin, by length class. REQUIRES: Indexable.
std::vector<std::vector<Bucket>> Buckets(const std::vector<Segment>& segments,
                                         const std::vector<Direction>& dirs) {
  std::vector<std::vector<Bucket>> bins(kBins);
  for (uint32_t j = 0; j < segments.size(); ++j) {
    if (!(dirs[j].len > 0)) continue;
    const int bin = BinOf(dirs[j]);
    const int length_class = std::ilogb(dirs[j].len);
    std::vector<Bucket>& classes = bins[bin];
    auto it = std::find_if(
        classes.begin(), classes.end(),
        [&](const Bucket& b) { return b.length_class == length_class; });
    if (it == classes.end()) {
      const double c = (bin + 0.5) * kBinWidth;
      classes.push_back(Bucket{length_class, std::sin(c), std::cos(c), 0, {}});
      it = classes.end() - 1;
    }
    it->max_len = std::max(it->max_len, dirs[j].len);
    it->by_p.push_back(Member{it->P(segments[j].a), segments[j], dirs[j], j});
  }
  for (std::vector<Bucket>& classes : bins) {
    for (Bucket& b : classes) {
      std::sort(b.by_p.begin(), b.by_p.end(),
                [](const Member& x, const Member& y) {
                  return x.p < y.p || (x.p == y.p && x.index < y.index);
                });
    }
  }
  return bins;
}

// Looks in one bucket for lane i's nearest neighbour, outward from i's
// own p. A member j that Beside accepts at a distance d <= D has
// |p_j - p_i| <= D + |w| G: w, from i's first end to j's, is at most
// len_i + len_j + D long (beside means j's along-track extent meets i's),
// and G bounds the angle between i's normal and the bucket's. So the
// search stops where |p_j - p_i| passes that bound for the best D so far;
// the members it skips are farther or not beside.
void ScanBucket(const Bucket& bucket, const Lane& lane, size_t i, double slack,
                std::optional<double>& best) {
  constexpr double kAngle = kWindow + kBinWidth;
  const double q = bucket.P(lane.s->a);
  const std::vector<Member>& by_p = bucket.by_p;
  auto bound = [&] {
    const double d = best ? *best : std::numeric_limits<double>::infinity();
    return (d + (lane.len + bucket.max_len + d) * kAngle) * (1 + 1e-9) + slack;
  };
  size_t right = static_cast<size_t>(
      std::lower_bound(by_p.begin(), by_p.end(), q,
                       [](const Member& m, double v) { return m.p < v; }) -
      by_p.begin());
  size_t left = right;  // the next to the left is left - 1
  while (left > 0 || right < by_p.size()) {
    const double gap_left = left > 0 ? q - by_p[left - 1].p
                                     : std::numeric_limits<double>::infinity();
    const double gap_right = right < by_p.size()
                                 ? by_p[right].p - q
                                 : std::numeric_limits<double>::infinity();
    const bool go_left = gap_left < gap_right;
    if ((go_left ? gap_left : gap_right) > bound()) return;
    const Member& m = go_left ? by_p[--left] : by_p[right++];
    if (m.index == i) continue;
    const std::optional<double> d = Beside(lane, m.segment, m.dir);
    if (d && (!best || *d < *best)) best = d;
  }
}

// The index applies when every number is finite and far from overflow and
// no direction is so short that dividing by its length loses precision.
bool Indexable(const std::vector<Segment>& segments,
               const std::vector<Direction>& dirs, double& max_abs) {
  max_abs = 0;
  for (size_t i = 0; i < segments.size(); ++i) {
    for (double v :
         {segments[i].a.x, segments[i].a.y, segments[i].b.x, segments[i].b.y}) {
      if (!(std::abs(v) <= 1e150)) return false;
      max_abs = std::max(max_abs, std::abs(v));
    }
    if (dirs[i].len != 0 && !(dirs[i].len >= 1e-100)) return false;
  }
  return true;
}

}  // namespace

std::vector<std::optional<double>> HalfLanes(
    const std::vector<Segment>& segments) {
  const std::vector<Direction> dirs = Directions(segments);
  double max_abs = 0;
  if (!Indexable(segments, dirs, max_abs)) {
    return HalfLanesByPairs(segments, dirs);
  }
  const std::vector<std::vector<Bucket>> bins = Buckets(segments, dirs);
  // Rounding in p and in Beside's arithmetic, with room to spare.
  const double slack = 1e-9 * (1 + max_abs);
  std::vector<std::optional<double>> half(segments.size());
  for (size_t i = 0; i < segments.size(); ++i) {
    if (!(dirs[i].len > 0)) continue;
    const Lane lane = LaneOf(segments, dirs, i);
    const double phi = AngleModPi(dirs[i]);
    std::optional<double> best;
    const auto lo = static_cast<int>(std::floor((phi - kWindow) / kBinWidth));
    const auto hi = static_cast<int>(std::floor((phi + kWindow) / kBinWidth));
    for (int k = lo; k <= hi; ++k) {
      for (const Bucket& bucket : bins[((k % kBins) + kBins) % kBins]) {
        ScanBucket(bucket, lane, i, slack, best);
      }
    }
    if (best) half[i] = *best / 2;
  }
  return half;
}

std::optional<Area> OperatingArea(const std::vector<Segment>& segments) {
  if (segments.empty()) return std::nullopt;
  Area area{std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()};
  auto include = [&area](double x, double y) {
    area.x0 = std::min(area.x0, x);
    area.x1 = std::max(area.x1, x);
    area.y0 = std::min(area.y0, y);
    area.y1 = std::max(area.y1, y);
  };
  // Each leg answers for its lane: half the distance to the leg beside it
  // on either side, across the track (never more than the swath). Segments
  // with no leg beside them (the hops between legs, transits) add only
  // their ends; a survey of lone tracks answers for their whole swaths.
  const std::vector<std::optional<double>> half = HalfLanes(segments);
  const bool any_lane =
      std::any_of(half.begin(), half.end(),
                  [](const std::optional<double>& h) { return h.has_value(); });
  for (size_t i = 0; i < segments.size(); ++i) {
    const Segment& s = segments[i];
    double w = 0;
    if (half[i]) {
      w = std::min(*half[i], s.range);
    } else if (!any_lane) {
      w = s.range;
    }
    const double len = std::hypot(s.b.x - s.a.x, s.b.y - s.a.y);
    const double nx = len > 0 ? -(s.b.y - s.a.y) / len : 0;
    const double ny = len > 0 ? (s.b.x - s.a.x) / len : 0;
    for (const Vec3& p : {s.a, s.b}) {
      if (len > 0) {
        include(p.x + w * nx, p.y + w * ny);
        include(p.x - w * nx, p.y - w * ny);
      } else {
        include(p.x - w, p.y - w);
        include(p.x + w, p.y + w);
      }
    }
  }
  return area;
}

namespace {

// The segment nearest to p (horizontally). REQUIRES: segments not empty.
const Segment& Nearest(const std::vector<Segment>& segments, const Vec3& p) {
  const Segment* best = &segments.front();
  double best_d = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const double d = DistanceToSegment(p, s);
    if (d < best_d) {
      best = &s;
      best_d = d;
    }
  }
  return *best;
}

}  // namespace

std::vector<Vec3> PlaceMines(const std::vector<Segment>& segments,
                             uint32_t count, double separation, Rng& rng) {
  std::vector<Vec3> mines;
  const std::optional<Area> area = OperatingArea(segments);
  if (!area) return mines;
  const uint64_t budget = uint64_t{count} * 1000;
  for (uint64_t draw = 0; draw < budget && mines.size() < count; ++draw) {
    Vec3 p{rng.Uniform(area->x0, area->x1), rng.Uniform(area->y0, area->y1), 0};
    // Whole decimetres, as a sonar contact would be reported.
    p.x = std::round(p.x * 10) / 10;
    p.y = std::round(p.y * 10) / 10;
    const bool crowded = std::any_of(
        mines.begin(), mines.end(),
        [&](const Vec3& m) { return HorizontalDistance(m, p) < separation; });
    if (crowded) continue;
    p.z = Nearest(segments, p).a.z;
    mines.push_back(p);
  }
  return mines;
}

}  // namespace biimaps::executor::sim
