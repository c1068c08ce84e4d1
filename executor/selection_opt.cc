// SPDX-License-Identifier: Apache-2.0
// Mission-cost selection (docs/executor.md, "Mission-cost selection"): the
// Blackboard side. It decides which goals the planner may choose from,
// using only the tests greedy selection uses (Eligible), so the rules
// (locks, dependencies, constraints, commitments, goals others execute,
// effective priority) hold whatever the planner then prefers; and it
// builds the planner's picture of the fleet from this board's beliefs.
#include <algorithm>

#include "executor/blackboard.h"

namespace biimaps::executor {

bool Blackboard::CurrentForAnyone(NodeIndex n) const {
  return std::any_of(views_.begin(), views_.end(),
                     [&](const View& view) { return view.current == n; });
}

// Where and when u is predicted free: now where it is when idle; else at
// the end of its current goal's track, at the goal's predicted end (for
// self: its start plus the estimate, since self is not predicted).
PlannerVehicle Blackboard::ForecastOf(uint32_t u) const {
  const View& view = views_[u];
  PlannerVehicle out{clock_, view.position, graph().plan().fleet[u].speed};
  if (view.current == kNone) return out;
  const double end = u == options_.self
                         ? view.start + EstimateFor(u, view.current, view.from)
                         : view.due;
  out.free_at = std::max(clock_, end);
  out.at = graph().PathOfNode(view.current, view.from).track.back();
  return out;
}

namespace {

// A job as the planner sees it: its path from `from`, and whether the path
// moves with the vehicle (an operation without a position runs where the
// vehicle is).
PlannerJob JobOf(const GoalGraph& g, NodeIndex n, const Vec3& from) {
  PlannerJob job;
  job.path = g.PathOfNode(n, from);
  const Vec3 elsewhere{from.x + 1, from.y + 1, from.z};
  job.here =
      !(g.PathOfNode(n, elsewhere).track.front() == job.path.track.front());
  job.rank = g.node(n).rank;
  job.id = g.node(n).id;
  return job;
}

}  // namespace

// The candidates: every goal v may select at its best rank, as Best finds
// them, nearest first (then id); nothing of another rank is ever offered
// to the planner. *level is that rank.
std::vector<NodeIndex> Blackboard::MissionCandidates(uint32_t v,
                                                     const Vec3& from,
                                                     uint64_t* level) const {
  const double speed = graph().plan().fleet[v].speed;
  std::vector<std::pair<double, NodeIndex>> near;
  for (const auto& [key, n] : state_.candidates()) {
    if (!near.empty() && (key >> 32) != *level) break;
    if (!Eligible(v, n, false)) continue;
    *level = key >> 32;
    const double cost =
        speed > 0 ? TravelTime(graph().PathOfNode(n, from), from, speed) : 0;
    near.emplace_back(cost, n);
  }
  std::sort(near.begin(), near.end(), [&](const auto& a, const auto& b) {
    return a.first != b.first
               ? a.first < b.first
               : graph().node(a.second).id < graph().node(b.second).id;
  });
  std::vector<NodeIndex> out;
  out.reserve(near.size());
  for (const auto& c : near) out.push_back(c.second);
  return out;
}

std::optional<NodeIndex> Blackboard::BestForMission(uint32_t v,
                                                    const Vec3& from) const {
  uint64_t level = 0;
  std::vector<NodeIndex> near = MissionCandidates(v, from, &level);
  if (near.empty()) return std::nullopt;
  const double speed = graph().plan().fleet[v].speed;
  if (!(speed > 0)) return near.front();
  near.resize(std::min(near.size(), kMaxPlannerCandidates));
  // The fleet: v first (free now, here), then every other vehicle that
  // moves, where and when it is predicted free.
  std::vector<uint32_t> fleet{v};
  for (uint32_t u = 0; u < options_.vehicles; ++u) {
    if (u != v && graph().plan().fleet[u].speed > 0) fleet.push_back(u);
  }
  PlannerProblem problem;
  for (uint32_t u : fleet) problem.vehicles.push_back(ForecastOf(u));
  problem.vehicles[0] = PlannerVehicle{clock_, from, speed};
  problem.can.assign(fleet.size(), {});
  std::vector<NodeIndex> nodes;
  const auto add = [&](NodeIndex n) {
    problem.jobs.push_back(JobOf(graph(), n, from));
    for (size_t i = 0; i < fleet.size(); ++i) {
      problem.can[i].push_back(Eligible(fleet[i], n, false) ? 1 : 0);
    }
    nodes.push_back(n);
  };
  for (NodeIndex c : near) {
    problem.candidates.push_back(problem.jobs.size());
    add(c);
  }
  // The rest of the work at v's level and above (higher priority: what
  // others will do first), best first, that someone may do.
  for (const auto& [key, node] : state_.candidates()) {
    if ((key >> 32) > level || problem.jobs.size() >= kMaxPlannerJobs) break;
    // A copy: clang 14 cannot capture a structured binding in a lambda.
    const NodeIndex n = node;
    if (std::find(nodes.begin(), nodes.end(), n) != nodes.end() ||
        CurrentForAnyone(n)) {
      continue;
    }
    if (std::any_of(fleet.begin(), fleet.end(),
                    [&](uint32_t u) { return Eligible(u, n, false); })) {
      add(n);
    }
  }
  const PlannerChoice choice = PlanMission(problem);
  if (choice.wait) return std::nullopt;
  return nodes[choice.job];
}

}  // namespace biimaps::executor
