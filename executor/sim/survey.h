// The survey a plan describes, as the simulated world needs it: the tracks
// flown with a sidescan running (and its swath), and mines placed from the
// seed inside the area those swaths cover.
#ifndef BIIMAPS_EXECUTOR_SIM_SURVEY_H_
#define BIIMAPS_EXECUTOR_SIM_SURVEY_H_

#include <cstdint>
#include <vector>

#include "compiler/plan.h"
#include "executor/goal_graph.h"
#include "executor/sim/random.h"

namespace biimaps::executor::sim {

// Swath half-width when a sidescan operation gives no range.
inline constexpr double kDefaultSidescanRange = 50.0;

// The sidescan range in force while node n executes (its own operation or
// an ancestor's payload); 0 when no sidescan runs.
double SidescanRange(const GoalGraph& graph, NodeIndex n);

struct Segment {
  Vec3 a;
  Vec3 b;
  double range = 0;  // swath half-width
};

// The scanned lines: the static leaves that run a sidescan, their tracks
// joined in document order (so waypoint-by-waypoint surveys count too).
std::vector<Segment> SurveySegments(const GoalGraph& graph);

// Horizontal distance from p to the segment.
double DistanceToSegment(const Vec3& p, const Segment& s);

// `count` mines uniformly in the surveyed area (the box the tracks span,
// and within a swath of some segment), at least `separation` metres
// apart, at the depth of the nearest track. Fewer when the area cannot hold
// them (rejection sampling with a fixed budget of draws).
std::vector<Vec3> PlaceMines(const std::vector<Segment>& segments,
                             uint32_t count, double separation, Rng& rng);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_SURVEY_H_
