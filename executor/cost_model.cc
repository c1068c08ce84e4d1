// SPDX-License-Identifier: Apache-2.0
#include "executor/cost_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace biimaps::executor {
namespace {

constexpr double kDefaultInspectSeconds = 30;  // the XSD's default

Vec3 CoordinateValue(const Coordinate& c, const Vec3* target) {
  if (c.target && target != nullptr) return *target;
  return c.value;
}

// The position the operation names, if any (a target inspect without a
// coordinate binds to the target).
const Vec3* NamedPosition(const Operation& op, const Vec3* target,
                          Vec3& storage) {
  if (op.position) {
    storage = CoordinateValue(*op.position, target);
    return &storage;
  }
  if (op.kind == OpKind::kInspect && target != nullptr) return target;
  return nullptr;
}

std::vector<Vec3> LawnmowerTrack(const Operation& op, const Vec3& origin) {
  const double heading =
      (op.heading ? op.heading->value : 0.0) * std::numbers::pi / 180.0;
  const Vec3 along{std::sin(heading), std::cos(heading), 0};
  const Vec3 right{std::cos(heading), -std::sin(heading), 0};
  std::vector<Vec3> track;
  const uint32_t legs = std::max<uint32_t>(op.legs, 1);
  track.reserve(size_t{2} * legs);
  for (uint32_t i = 0; i < legs; ++i) {
    const double side = op.spacing * i;
    Vec3 near{origin.x + right.x * side, origin.y + right.y * side, origin.z};
    Vec3 far{near.x + along.x * op.leg_length, near.y + along.y * op.leg_length,
             origin.z};
    if (i % 2 == 0) {
      track.push_back(near);
      track.push_back(far);
    } else {
      track.push_back(far);
      track.push_back(near);
    }
  }
  return track;
}

}  // namespace

double Distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

double HorizontalDistance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
}

OpPath PathOf(const Operation& op, const Vec3* target, const Vec3& here) {
  OpPath path;
  Vec3 storage;
  const Vec3* at = NamedPosition(op, target, storage);
  switch (op.kind) {
    case OpKind::kLawnmower:
      path.track = LawnmowerTrack(op, at ? *at : here);
      break;
    case OpKind::kSurface:
    case OpKind::kAbort:
      path.track = {Vec3{here.x, here.y, 0}};
      break;
    case OpKind::kWaypoint:
    case OpKind::kLoiter:
    case OpKind::kInspect:
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo:
    case OpKind::kAction:
      path.track = {at ? *at : here};
      break;
  }
  if (op.speed && op.speed->value > 0) path.speed_limit = op.speed->value;
  if (op.kind == OpKind::kInspect) {
    path.hold_s = op.duration.value_or(kDefaultInspectSeconds);
  } else if (op.kind == OpKind::kLoiter || op.kind == OpKind::kAction) {
    path.hold_s = op.duration.value_or(0);
  }
  if (!(path.hold_s >= 0)) path.hold_s = 0;  // NaN or negative: none
  return path;
}

double TrackLength(const OpPath& path) {
  double length = 0;
  for (size_t i = 1; i < path.track.size(); ++i) {
    length += Distance(path.track[i - 1], path.track[i]);
  }
  return length;
}

double TrackSpeed(const OpPath& path, double vehicle_speed) {
  if (path.speed_limit > 0) return std::min(path.speed_limit, vehicle_speed);
  return vehicle_speed;
}

double TravelTime(const OpPath& path, const Vec3& from, double vehicle_speed) {
  return Distance(from, path.track.front()) / vehicle_speed;
}

double EstimateDuration(const OpPath& path, const Vec3& from,
                        double vehicle_speed) {
  return TravelTime(path, from, vehicle_speed) +
         TrackLength(path) / TrackSpeed(path, vehicle_speed) + path.hold_s;
}

}  // namespace biimaps::executor
