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

namespace {

// The segment whose swath covers p best (nearest), or nullptr.
const Segment* Covering(const std::vector<Segment>& segments, const Vec3& p) {
  const Segment* best = nullptr;
  double best_d = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) {
    const double d = DistanceToSegment(p, s);
    if (d <= s.range && d < best_d) {
      best = &s;
      best_d = d;
    }
  }
  return best;
}

}  // namespace

std::vector<Vec3> PlaceMines(const std::vector<Segment>& segments,
                             uint32_t count, double separation, Rng& rng) {
  std::vector<Vec3> mines;
  if (segments.empty()) return mines;
  // The box the tracks span (a survey's area, not the swath's overhang
  // beyond its outer tracks), widened only along an axis it is thinner
  // than a swath on, as for a single track.
  double lo_x = std::numeric_limits<double>::infinity(), lo_y = lo_x;
  double hi_x = -lo_x, hi_y = -lo_x, range = 0;
  for (const Segment& s : segments) {
    lo_x = std::min({lo_x, s.a.x, s.b.x});
    hi_x = std::max({hi_x, s.a.x, s.b.x});
    lo_y = std::min({lo_y, s.a.y, s.b.y});
    hi_y = std::max({hi_y, s.a.y, s.b.y});
    range = std::max(range, s.range);
  }
  if (hi_x - lo_x < 2 * range) {
    lo_x -= range;
    hi_x += range;
  }
  if (hi_y - lo_y < 2 * range) {
    lo_y -= range;
    hi_y += range;
  }
  const uint64_t budget = uint64_t{count} * 1000;
  for (uint64_t draw = 0; draw < budget && mines.size() < count; ++draw) {
    Vec3 p{rng.Uniform(lo_x, hi_x), rng.Uniform(lo_y, hi_y), 0};
    // Whole decimetres, as a sonar contact would be reported.
    p.x = std::round(p.x * 10) / 10;
    p.y = std::round(p.y * 10) / 10;
    const Segment* s = Covering(segments, p);
    if (s == nullptr) continue;
    const bool crowded = std::any_of(
        mines.begin(), mines.end(),
        [&](const Vec3& m) { return HorizontalDistance(m, p) < separation; });
    if (crowded) continue;
    p.z = s->a.z;
    mines.push_back(p);
  }
  return mines;
}

}  // namespace biimaps::executor::sim
