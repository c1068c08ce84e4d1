// SPDX-License-Identifier: Apache-2.0
#include "map/replay.h"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "compiler/atomic_file.h"

namespace biimaps::map {
namespace {

using executor::Event;

// Velocities closer than this (m/s) are the same straight-line motion.
constexpr double kSameVelocity = 1e-6;

bool SameVelocity(const TimedPoint& a, const TimedPoint& b,
                  const TimedPoint& c) {
  const double dt1 = b.t - a.t, dt2 = c.t - b.t;
  if (!(dt1 > 0 && dt2 > 0)) return false;
  return std::abs((b.x - a.x) / dt1 - (c.x - b.x) / dt2) < kSameVelocity &&
         std::abs((b.y - a.y) / dt1 - (c.y - b.y) / dt2) < kSameVelocity;
}

// The kind of replay mark a blackboard event is, if any.
std::optional<ReplayEvent::Kind> KindOf(const Plan& plan, const Event& e,
                                        const executor::GoalGraph& graph) {
  switch (e.kind) {
    case Event::Kind::kDiscovered:
      return ReplayEvent::Kind::kTargetDiscovered;
    case Event::Kind::kFinished:
      if (graph.node(e.node).instance == kNone) return std::nullopt;
      return ReplayEvent::Kind::kTargetInspected;
    case Event::Kind::kExecuting: {
      const auto& op = plan.goals[graph.node(e.node).goal].operation;
      if (op && op->kind == OpKind::kAbort) return ReplayEvent::Kind::kAbort;
      return std::nullopt;
    }
    case Event::Kind::kPredictedComplete:
    case Event::Kind::kPredictedNext:
      return ReplayEvent::Kind::kPrediction;
    case Event::Kind::kRolledBackComplete:
    case Event::Kind::kRolledBackStart:
    case Event::Kind::kRolledBackOwn:
      return ReplayEvent::Kind::kRollback;
    case Event::Kind::kAbandoned:
    case Event::Kind::kStatusFrom:
    case Event::Kind::kGaveUpForPreferred:
    case Event::Kind::kMissionComplete:
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

void ReplayRecorder::MinesPlaced(std::span<const Vec3> mines) {
  replay_.mines.assign(mines.begin(), mines.end());
}

void ReplayRecorder::Positions(double t, std::span<const Vec3> positions) {
  replay_.tracks.resize(positions.size());
  replay_.end_s = std::max(replay_.end_s, t);
  for (size_t v = 0; v < positions.size(); ++v) {
    std::vector<TimedPoint>& track = replay_.tracks[v];
    const TimedPoint now{t, positions[v].x, positions[v].y};
    // Keep only the points where the motion changes: the one before the
    // last stands for nothing when the last continues its motion.
    if (track.size() >= 2 &&
        SameVelocity(track[track.size() - 2], track.back(), now)) {
      track.back() = now;
    } else {
      track.push_back(now);
    }
  }
}

void ReplayRecorder::MineFound(double t, uint32_t vehicle, size_t mine) {
  replay_.events.push_back({t, vehicle, ReplayEvent::Kind::kMineFound,
                            replay_.mines.at(mine), false,
                            "found mine " + std::to_string(mine + 1)});
}

void ReplayRecorder::Leak(double t, uint32_t vehicle) {
  replay_.events.push_back(
      {t, vehicle, ReplayEvent::Kind::kLeak, Vec3{}, true, "leak detected"});
}

void ReplayRecorder::Happened(const executor::sim::LogLine& line,
                              const executor::Blackboard& board) {
  if (!line.event) return;
  const Event& e = *line.event;
  const executor::GoalGraph& graph = board.graph();
  const std::optional<ReplayEvent::Kind> kind = KindOf(plan_, e, graph);
  if (!kind) return;
  ReplayEvent event{line.time, line.vehicle, *kind, Vec3{}, true, line.text};
  const bool on_target = *kind == ReplayEvent::Kind::kTargetDiscovered ||
                         *kind == ReplayEvent::Kind::kTargetInspected;
  if (on_target && graph.node(e.node).instance != kNone) {
    event.at = graph.instances()[graph.node(e.node).instance].position;
    event.at_vehicle = false;
  }
  replay_.events.push_back(std::move(event));
}

std::optional<ReplayFormat> ReplayFormatOf(std::string_view path) {
  const size_t dot = path.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  std::string ext(path.substr(dot + 1));
  for (char& c : ext) c = static_cast<char>(std::tolower(c));
  if (ext == "svg") return ReplayFormat::kSvg;
  if (ext == "html" || ext == "htm") return ReplayFormat::kHtml;
  return std::nullopt;
}

std::optional<std::string> WriteReplayFile(const Plan& plan,
                                           executor::sim::SimConfig config,
                                           const std::string& path) {
  const std::optional<ReplayFormat> format = ReplayFormatOf(path);
  if (!format) return "--replay: '" + path + "' is neither .svg nor .html";
  ReplayRecorder recorder(plan);
  config.trace = &recorder;
  if (StatusOr<executor::sim::RunResult> run =
          executor::sim::Simulate(plan, config, nullptr);
      !run.ok()) {
    return run.status().message();
  }
  Replay replay = recorder.replay();
  std::stable_sort(
      replay.events.begin(), replay.events.end(),
      [](const ReplayEvent& a, const ReplayEvent& b) { return a.t < b.t; });
  if (Status written =
          WriteFileAtomically(path, WriteReplay(plan, replay, *format));
      !written.ok()) {
    return written.message();
  }
  return std::nullopt;
}

}  // namespace biimaps::map
