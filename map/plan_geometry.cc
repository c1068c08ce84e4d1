// SPDX-License-Identifier: Apache-2.0
#include "map/plan_geometry.h"

#include "executor/cost_model.h"
#include "executor/goal_graph.h"

namespace biimaps::map {
namespace {

// The goal's feature, or nullopt when the operation has no fixed place.
std::optional<GoalFeature> FeatureOf(GoalIndex g, const Operation& op) {
  if (!op.position || op.position->target) return std::nullopt;
  switch (op.kind) {
    case OpKind::kWaypoint:
    case OpKind::kLawnmower:
    case OpKind::kLoiter:
    case OpKind::kInspect:
      break;
    case OpKind::kSidescan:
    case OpKind::kCamera:
    case OpKind::kVideo:
    case OpKind::kSurface:
    case OpKind::kAbort:
    case OpKind::kAction:
      return std::nullopt;  // no position of their own
  }
  GoalFeature feature;
  feature.goal = g;
  feature.kind = op.kind;
  // The same path the executor's cost model gives a vehicle: a fixed
  // position makes it independent of where the vehicle is.
  feature.track = executor::PathOf(op, nullptr, Vec3{}).track;
  if (op.kind == OpKind::kWaypoint && op.position_tolerance) {
    feature.tolerance = op.position_tolerance->value;
  }
  if (op.kind == OpKind::kLoiter) feature.radius = op.radius.value_or(0);
  return feature;
}

void AddBounds(PlanGeometry& geometry) {
  Box& box = geometry.bounds;
  for (const GoalFeature& f : geometry.goals) {
    for (const Vec3& p : f.track) {
      const double rx = f.tolerance ? f.tolerance->x : f.radius;
      const double ry = f.tolerance ? f.tolerance->y : f.radius;
      box.Add(p.x - rx, p.y - ry);
      box.Add(p.x + rx, p.y + ry);
    }
  }
  for (const Vec3& p : geometry.launches) box.Add(p.x, p.y);
  for (const executor::sim::Segment& s : geometry.swaths) {
    for (const Vec3& p : {s.a, s.b}) {
      box.Add(p.x - s.range, p.y - s.range);
      box.Add(p.x + s.range, p.y + s.range);
    }
  }
}

}  // namespace

PlanGeometry GeometryOf(const Plan& plan, bool executable) {
  PlanGeometry geometry;
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    const Goal& goal = plan.goals[g];
    if (!goal.operation) continue;
    if (auto feature = FeatureOf(g, *goal.operation)) {
      geometry.goals.push_back(std::move(*feature));
    }
  }
  for (const Vehicle& v : plan.fleet) geometry.launches.push_back(v.start);
  if (executable) {
    const executor::GoalGraph graph(plan);
    geometry.swaths = executor::sim::SurveySegments(graph);
    geometry.survey = executor::sim::OperatingArea(geometry.swaths);
  }
  AddBounds(geometry);
  return geometry;
}

}  // namespace biimaps::map
