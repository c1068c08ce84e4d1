// SPDX-License-Identifier: Apache-2.0
// The survey a plan describes, as the simulated world needs it: the tracks
// flown with a sidescan running (and its range), the operating area they
// are meant to cover, the sidescan's chance of detecting a mine at a given
// distance across its track, and mines placed from the seed over the
// operating area (docs/experiment.md, "The simulated world").
#ifndef BIIMAPS_EXECUTOR_SIM_SURVEY_H_
#define BIIMAPS_EXECUTOR_SIM_SURVEY_H_

#include <cstdint>
#include <optional>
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

// A generic sidescan lateral-range curve: the chance that one pass
// detects a mine, as a function of the mine's horizontal distance x
// across the track, in fractions of the sonar's range R (the plan's
// `<sidescan range>`). Zero in the nadir gap under the vehicle
// (x < nadir_fraction R), plateau_probability across the useful swath
// (up to plateau_end_fraction R), then falling linearly to zero at R;
// zero beyond R. The defaults are assumptions of a generic curve (a
// vehicle flying at about a tenth of the range above the seabed, whose
// nadir gap is about as wide as its altitude), not measurements and not
// tuned to any result. REQUIRES (checked by Simulate):
// 0 <= nadir_fraction <= plateau_end_fraction <= 1, probability in [0, 1].
struct SidescanModel {
  double nadir_fraction = 0.1;
  double plateau_end_fraction = 0.7;
  double plateau_probability = 0.95;
};

// The curve above at lateral distance `lateral_m` for range `range_m`
// (0 when range_m <= 0).
double DetectionProbability(const SidescanModel& model, double lateral_m,
                            double range_m);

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

// An axis-aligned box in the horizontal plane.
struct Area {
  double x0 = 0;
  double y0 = 0;
  double x1 = 0;
  double y1 = 0;
};

// The operating area of a survey, the box of its legs' lanes: each segment
// that has a parallel segment beside it (a leg) answers for its lane, half
// the distance to the nearest such neighbour on either side across the
// track, at most its sidescan range; the other segments (hops between legs,
// transits) add only their ends. When no segment has a neighbour (a lone
// track), each answers for its whole swath. nullopt when there are no
// segments.
std::optional<Area> OperatingArea(const std::vector<Segment>& segments);

// For each segment, the half-width of its lane as OperatingArea uses it:
// half the across-track distance to the nearest other segment that runs
// parallel to it (the sine of the angle between them at most 0.05) beside
// it (their along-track extents overlap by more than a quarter of the
// shorter), or nullopt when none does. Segments are bucketed by direction
// and length and, within a bucket, sorted across the track, so a search
// looks only at nearly parallel segments and stops at the first that
// cannot be nearer than the nearest found (on a lawnmower, just past the
// neighbouring legs). The result is the same as comparing every pair,
// bit for bit; inputs with a non-finite or enormous coordinate, or a
// length too small to divide by, are done that way.
std::vector<std::optional<double>> HalfLanes(
    const std::vector<Segment>& segments);

// `count` mines uniformly over the operating area (whole decimetres), at
// least `separation` metres apart, each at the depth of the track nearest
// to it. Fewer when the area cannot hold them (rejection sampling with a
// fixed budget of draws); none without segments.
std::vector<Vec3> PlaceMines(const std::vector<Segment>& segments,
                             uint32_t count, double separation, Rng& rng);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_SURVEY_H_
