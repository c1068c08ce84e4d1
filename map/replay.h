// SPDX-License-Identifier: Apache-2.0
// `biimaps sim ... --replay FILE.svg|FILE.html`: a picture of one
// simulated run on the plan's map (docs/executor.md, "Replays"): each
// vehicle's track in its own colour, the mines placed and found, targets
// discovered and inspected, leaks and aborts, and where vehicles made
// predictions and rolled them back. The HTML form is one self-contained
// file, the SVG inline with a small script and a time slider.
#ifndef BIIMAPS_MAP_REPLAY_H_
#define BIIMAPS_MAP_REPLAY_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/plan.h"
#include "executor/sim/simulation.h"
#include "executor/sim/trace.h"

namespace biimaps::map {

struct TimedPoint {
  double t = 0;
  double x = 0;
  double y = 0;
};

struct ReplayEvent {
  enum class Kind : uint8_t {
    kMineFound,
    kTargetDiscovered,
    kTargetInspected,
    kPrediction,
    kRollback,
    kLeak,
    kAbort,
  };
  double t = 0;
  uint32_t vehicle = 0;  // fleet index of the vehicle it happened on
  Kind kind = Kind::kMineFound;
  // Where to draw it: the target's or mine's position, or (at_vehicle)
  // where the vehicle was at t.
  Vec3 at;
  bool at_vehicle = false;
  std::string text;  // the timeline's words
};

struct Replay {
  std::vector<Vec3> mines;
  // By vehicle: positions where its velocity changed (straight-line
  // motion between them), first at 0, last at the run's end.
  std::vector<std::vector<TimedPoint>> tracks;
  std::vector<ReplayEvent> events;  // in time order
  double end_s = 0;
};

// A SimTrace that keeps what a replay draws.
class ReplayRecorder final : public executor::sim::SimTrace {
 public:
  explicit ReplayRecorder(const Plan& plan) : plan_(plan) {}
  void MinesPlaced(std::span<const Vec3> mines) override;
  void Positions(double t, std::span<const Vec3> positions) override;
  void MineFound(double t, uint32_t vehicle, size_t mine) override;
  void Leak(double t, uint32_t vehicle) override;
  void Happened(const executor::sim::LogLine& line,
                const executor::Blackboard& board) override;
  [[nodiscard]] const Replay& replay() const { return replay_; }

 private:
  const Plan& plan_;
  Replay replay_;
};

enum class ReplayFormat : uint8_t { kSvg, kHtml };

// By the path's extension (.svg, .html, .htm; any case); nullopt else.
std::optional<ReplayFormat> ReplayFormatOf(std::string_view path);

// The replay drawn on the plan's map; HTML adds the slider and script.
std::string WriteReplay(const Plan& plan, const Replay& replay,
                        ReplayFormat format);

// Runs `config` on `plan` again with a recorder (the simulator is
// deterministic: the same run as one without it) and writes its replay
// to `path` atomically, in the format of its extension. Returns the
// error message on failure (nothing written).
std::optional<std::string> WriteReplayFile(const Plan& plan,
                                           executor::sim::SimConfig config,
                                           const std::string& path);

}  // namespace biimaps::map

#endif  // BIIMAPS_MAP_REPLAY_H_
