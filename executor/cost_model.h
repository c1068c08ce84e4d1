// SPDX-License-Identifier: Apache-2.0
// The geometry and timing of operations: where a goal's operation starts,
// the track it follows, how long it holds still, and how long it takes a
// vehicle at a given speed. Goal selection (travel cost), prediction
// (remaining time of a silent vehicle) and the simulator (actual motion)
// all read this one model, so they agree on what an operation means.
//
// Conventions: positions in metres, z is depth; headings in degrees,
// 0 = +y, 90 = +x. A lawnmower's legs alternate direction and step to the
// right of the heading (heading 0: legs run along +y, stepping +x).
#ifndef BIIMAPS_EXECUTOR_COST_MODEL_H_
#define BIIMAPS_EXECUTOR_COST_MODEL_H_

#include <vector>

#include "compiler/plan.h"

namespace biimaps::executor {

// What a vehicle does for one operation: go to track[0], follow the rest
// of the track, then hold for hold_s seconds. An operation without a
// position (loiter without coordinate, action, payload on a leaf) happens
// where the vehicle is: its track is that one point.
struct OpPath {
  std::vector<Vec3> track;  // never empty
  double hold_s = 0;
  double speed_limit = 0;  // m/s from the operation; 0 = vehicle's speed
};

// The path of `op` for a vehicle at `here`. `target` binds the discovered
// target's position inside the target template (nullptr elsewhere).
OpPath PathOf(const Operation& op, const Vec3* target, const Vec3& here);

double Distance(const Vec3& a, const Vec3& b);
// Distance in the horizontal plane (sidescan swaths, mine placement).
double HorizontalDistance(const Vec3& a, const Vec3& b);

// Length of the track from its first point to its last.
double TrackLength(const OpPath& path);

// The speed the vehicle follows the track at.
double TrackSpeed(const OpPath& path, double vehicle_speed);

// Seconds for a vehicle at `from`, cruising at vehicle_speed, to reach
// the start, follow the track and hold. REQUIRES: vehicle_speed > 0.
double EstimateDuration(const OpPath& path, const Vec3& from,
                        double vehicle_speed);

// Seconds to reach the start of the path (the selection cost).
double TravelTime(const OpPath& path, const Vec3& from, double vehicle_speed);

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_COST_MODEL_H_
