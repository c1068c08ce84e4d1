// SPDX-License-Identifier: Apache-2.0
// `biimaps sim --track FILE.geojson` (docs/cli.md, "biimaps sim"): each
// vehicle's track as GeoJSON, written by cli/export_command.cc through
// gis/geo_export.h, so the sim command needs only these calls.
#ifndef BIIMAPS_CLI_SIM_TRACK_IO_H_
#define BIIMAPS_CLI_SIM_TRACK_IO_H_

#include <string>

#include "cli/command.h"
#include "compiler/plan.h"
#include "executor/sim/simulation.h"

namespace CLI {
class App;
}

namespace biimaps::cli {

// How often a --track run samples each vehicle's position, in seconds.
inline constexpr double kTrackPeriodS = 10;

// Adds --track FILE to `sub`.
void AddTrackOption(CLI::App& sub, std::string& path);

// Nothing (kExitOk) when `path` is empty; otherwise writes run.tracks
// (recorded with SimConfig::track_period_s = kTrackPeriodS) to `path`
// atomically. kExitUsage, after saying why on io.err, when the plan has no
// <geo-origin> or the file cannot be written.
[[nodiscard]] int WriteTrackFile(const std::string& path, const Plan& plan,
                                 const executor::sim::RunResult& run,
                                 const Io& io);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_SIM_TRACK_IO_H_
