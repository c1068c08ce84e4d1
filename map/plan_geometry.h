// SPDX-License-Identifier: Apache-2.0
// What of a plan has a place on the chart, in plan metres (x east, y
// north): each goal's operation where it has a position (waypoints with
// their tolerance boxes, lawnmower tracks as the executor's cost model
// flies them, loiter circles, inspection points), the fleet's launch
// points, the survey's operating area and the area where the target
// template's instances can appear (docs/render.md, "The map view").
#ifndef BIIMAPS_MAP_PLAN_GEOMETRY_H_
#define BIIMAPS_MAP_PLAN_GEOMETRY_H_

#include <optional>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "executor/sim/survey.h"
#include "map/svg.h"

namespace biimaps::map {

// One goal's operation on the chart.
struct GoalFeature {
  GoalIndex goal = kNone;
  OpKind kind = OpKind::kWaypoint;
  // executor::PathOf's track (never empty): the lawnmower's legs, or the
  // one point of a waypoint, loiter or inspection.
  std::vector<Vec3> track;
  std::optional<Vec3> tolerance;  // waypoint: half-widths of the box
  double radius = 0;              // loiter
};

struct PlanGeometry {
  // Goals in index order whose operation names a fixed position (not a
  // target's: those are placed only when a target is found; not a
  // lawnmower without an origin, which starts wherever the vehicle is).
  std::vector<GoalFeature> goals;
  std::vector<Vec3> launches;  // by fleet index
  // The survey's operating area and its sidescan lines, as the simulator
  // reads them (executor/sim/survey.h); both empty for a plan that has
  // errors (`executable` false), which the executor does not read.
  std::optional<executor::sim::Area> survey;
  std::vector<executor::sim::Segment> swaths;
  Box bounds;  // of everything above (swaths with their range)
};

// `executable`: the plan has no errors (front end or lint), so the goal
// graph the survey is read from can be built.
PlanGeometry GeometryOf(const Plan& plan, bool executable);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_PLAN_GEOMETRY_H_
