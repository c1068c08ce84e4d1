// SPDX-License-Identifier: Apache-2.0
// One simulated mission (docs/experiment.md): the plan's first N vehicles
// at their fleet speeds and start positions, straight-line kinematics, a
// sidescan that detects mines abeam with a chance that depends on their
// distance across the track, mines over the survey's operating area,
// inspections that hold position,
// battery drain, an injectable leak, and the acoustic channel. Driven by
// the BIIMAPS executor (with prediction at factor 1 or 2) or by the
// stoplight baseline. Deterministic: the same plan and config give the
// same result and the same log, byte for byte.
#ifndef BIIMAPS_EXECUTOR_SIM_SIMULATION_H_
#define BIIMAPS_EXECUTOR_SIM_SIMULATION_H_

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/plan.h"
#include "compiler/status.h"
#include "executor/goal_state.h"
#include "executor/sim/acoustic_channel.h"
#include "executor/sim/survey.h"
#include "executor/sim/timeline.h"

namespace biimaps::executor::sim {

// kBiimapsOpt: the executor with mission-cost selection
// (executor/opt_selection.h), predicting others with the same policy.
enum class System : uint8_t { kBiimaps, kBiimaps2x, kStoplight, kBiimapsOpt };

struct StoplightScript;  // executor/sim/stoplight_script.h
class SimTrace;          // executor/sim/trace.h

// "biimaps", "biimaps-2x", "stoplight", "biimaps-opt".
std::string_view SystemName(System system);
std::optional<System> ParseSystem(std::string_view name);

struct LeakEvent {
  uint32_t vehicle = 0;  // fleet index
  double time_s = 0;
};

// A world variable held at a value for the whole run (for modules the
// simulator does not model; "power" and "leak-detector" it does).
struct WorldSetting {
  uint32_t variable = 0;  // index in Plan::variables
  double value = 0;
};

// A message from a vehicle module (a CAD/CAC classification, ...) that
// every vehicle receives at a time.
struct MessageEvent {
  std::string type;
  std::string source;
  double time_s = 0;
};

struct SimConfig {
  System system = System::kBiimaps;
  uint32_t vehicles = 0;  // the first N of the fleet; 0 = all
  double comm = 1.0;      // each receiver hears each frame with this chance
  uint64_t seed = 0;
  uint32_t mines = 6;
  double mine_separation_m = 30;
  double broadcast_period_s = 10;  // per vehicle, slots staggered
  double step_s = 1;
  double max_time_s = 6 * 3600;
  double speed_noise = 0.05;  // each goal runs at plan speed * U(1 +- this)
  SidescanModel sidescan;     // the chance of a detection across the track
  double battery_hours = 8;   // full to empty
  std::optional<LeakEvent> leak;
  std::vector<WorldSetting> world;
  std::vector<MessageEvent> messages;
  // The stoplight system's scripts given by the user, at most one per
  // fleet size, each checked against the plan (ResolveStoplightScript): a
  // run of N vehicles runs the one for N, or the default rule's when there
  // is none (stoplight_script.h). Must outlive the run.
  const std::vector<StoplightScript>* stoplight_scripts = nullptr;
  // Check the executor's invariants after every step (executor/sim/
  // invariants.h; the BIIMAPS systems only). A violation stops the run.
  bool check_invariants = false;
  // From this time on every frame gets through (comm 1); the invariants
  // then include convergence. Negative: never.
  double comm_restore_s = -1;
  // Keyed status frames (compiler/frame_auth.h): every vehicle holds this
  // fleet key; frames are then tagged and stamped, and receivers drop and
  // count what does not verify, is stale, replayed or out of order.
  std::optional<FleetKey> fleet_key;
  // The adversary in modem range (ChannelSecurity, docs/security.md): per
  // genuine frame, the chance of a forged frame and of a replayed one.
  double spoof = 0;
  double replay = 0;
  // Above 0: record every vehicle's position at mission time 0 and every
  // this many seconds after, and at the end (RunResult::tracks).
  double track_period_s = 0;
  // Told what happens as it happens (executor/sim/trace.h), for drawing
  // the run; changes nothing in it. Must outlive the run.
  SimTrace* trace = nullptr;
  // How every board and the truth re-evaluate (BlackboardOptions::
  // evaluation); kFull exists so tests can check that kDirty gives the
  // same runs, byte for byte.
  EvaluationMode evaluation = EvaluationMode::kDirty;
};

// Where a vehicle was at mission time t_s.
struct TrackSample {
  double t_s = 0;
  Vec3 at;
};

// The run `config` is scored against: the same run as biimaps at 100 %
// comms, without the adversary (the expected time is the honest one), with
// the same fleet key.
SimConfig ReferenceConfig(const SimConfig& config);

// Ground truth of one run (docs/experiment.md, "The metrics"). The truth
// is the plan evaluated on what happened: the goals vehicles completed,
// the messages delivered, the --world values, and one target instance per
// discovered mine. Goals counted: every static, non-floating leaf that was
// achieved or is still needed, and the same for each discovered mine's
// instance; a goal whose condition the truth met without any vehicle
// completing it (a message, ...) counts as achieved once; a non-leaf goal
// so met with no work done under it counts as one goal instead of its
// leaves. A mine's goals count once however many instances name it.
// What one vehicle did in a run (biimaps estimate's workload).
struct VehicleWork {
  double busy_s = 0;      // seconds moving or holding for a goal
  double distance_m = 0;  // metres travelled
  uint32_t goals = 0;     // goals it completed (a redone goal twice)
};

struct RunResult {
  double time_s = 0;
  bool timed_out = false;
  uint32_t mines = 0;
  uint32_t mines_found = 0;
  uint32_t goals = 0;      // the universe above
  uint32_t achieved = 0;   // achieved at least once
  uint32_t redundant = 0;  // achieved more than once
  uint32_t rollbacks = 0;
  uint32_t predictions = 0;
  ChannelStats channel;
  // The first invariant violation (SimConfig::check_invariants), naming
  // step, vehicle and goal; empty when none.
  std::string invariant_violation;
  std::vector<VehicleWork> work;  // by fleet index, the run's vehicles
  // By fleet index, when SimConfig::track_period_s > 0; times ascending.
  std::vector<std::vector<TrackSample>> tracks;
  // achieved exactly once / achieved (1 when none)
  [[nodiscard]] double r() const;
  [[nodiscard]] double m() const;  // achieved / goals (1 when none)
  [[nodiscard]] double x() const;  // found / mines (1 when none)
};

// kInvalidArgument, its message saying why, when the plan cannot be
// simulated: no fleet, vehicles out of range, a vehicle without positive
// speed, a bad config value; kEncodeError when no status-frame layout fits
// the plan. With `log`, writes the timeline in `timeline`'s format (the
// default: one line per event).
StatusOr<RunResult> Simulate(const Plan& plan, const SimConfig& config,
                             std::ostream* log);
StatusOr<RunResult> Simulate(const Plan& plan, const SimConfig& config,
                             const TimelineOptions& timeline,
                             std::ostream* log);

// The paper's efficiency: t = expected / mission time, e = 100 t r m x.
// t and e are undefined (nullopt) when there is no expected time (no
// reference run finished). A run that hit the time limit has only a lower
// bound for its time, so its t and e are upper bounds, at most
// expected / max_time (docs/experiment.md, "The metrics").
struct Scores {
  std::optional<double> t;
  double r = 0;
  double m = 0;
  double x = 0;
  std::optional<double> efficiency;
};
Scores Score(const RunResult& run, std::optional<double> expected_time_s);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_SIMULATION_H_
