// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/survey.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "executor/cost_model.h"

namespace biimaps::executor::sim {

double SidescanRange(const GoalGraph& graph, NodeIndex n) {
  for (NodeIndex a = n; a != kNone; a = graph.node(a).parent) {
    const Operation* op = graph.OperationOf(a);
    if (op != nullptr && op->kind == OpKind::kSidescan) {
      return op->range && *op->range > 0 ? *op->range : kDefaultSidescanRange;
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

// A segment's direction, worked out once: HalfLane compares every pair.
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

// Half the across-track distance from segment i to the nearest other
// segment that runs parallel to it (within about 3 degrees) beside it
// (their along-track extents overlap by a quarter of the shorter), or
// nullopt when none does: the half-width of i's lane.
std::optional<double> HalfLane(const std::vector<Segment>& segments,
                               const std::vector<Direction>& dirs, size_t i) {
  const Segment& s = segments[i];
  const double len = dirs[i].len;
  if (!(len > 0)) return std::nullopt;
  const double ux = dirs[i].dx / len;
  const double uy = dirs[i].dy / len;
  std::optional<double> best;
  for (size_t j = 0; j < segments.size(); ++j) {
    const Direction& od = dirs[j];
    if (j == i || !(od.len > 0) ||
        std::abs(ux * od.dy - uy * od.dx) > 0.05 * od.len) {
      continue;
    }
    const Segment& o = segments[j];
    // o's ends in s's frame: along-track t, across-track d.
    const double ta = (o.a.x - s.a.x) * ux + (o.a.y - s.a.y) * uy;
    const double tb = (o.b.x - s.a.x) * ux + (o.b.y - s.a.y) * uy;
    const double d = std::abs((o.a.x - s.a.x) * uy - (o.a.y - s.a.y) * ux);
    // Beside: their along-track extents overlap by a quarter of the shorter
    // one (the hops of a lawnmower only touch end to end).
    const double overlap =
        std::min(std::max(ta, tb), len) - std::max(std::min(ta, tb), 0.0);
    const bool beside = overlap > 0.25 * std::min(len, od.len);
    if (beside && d > 1e-6 && (!best || d < *best)) best = d;
  }
  if (best) *best /= 2;
  return best;
}

}  // namespace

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
  std::vector<std::optional<double>> half(segments.size());
  bool any_lane = false;
  const std::vector<Direction> dirs = Directions(segments);
  for (size_t i = 0; i < segments.size(); ++i) {
    half[i] = HalfLane(segments, dirs, i);
    any_lane = any_lane || half[i].has_value();
  }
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
