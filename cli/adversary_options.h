// SPDX-License-Identifier: Apache-2.0
// The options of keyed status frames and of the simulated adversary, for
// `biimaps sim` and `biimaps sweep` (docs/security.md,
// "The adversary in the simulator"): --fleet-key FILE (from `biimaps keygen
// --fleet`), --spoof RATE and --replay-attack RATE. One binding for both
// commands.
#ifndef BIIMAPS_CLI_ADVERSARY_OPTIONS_H_
#define BIIMAPS_CLI_ADVERSARY_OPTIONS_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/command.h"
#include "compiler/frame_auth.h"
#include "executor/sim/simulation.h"

namespace CLI {
class App;
}

namespace biimaps::cli {

struct AdversaryOptions {
  std::string fleet_key;  // key file; empty: frames are not keyed
  double spoof = 0;
  double replay = 0;
};
void AddAdversaryOptions(CLI::App& app, AdversaryOptions& options);
// Reads the key file (refused, with exit 2 to follow, when it cannot be
// read, is not a fleet key file or other users may read it) and sets
// config's key, spoof and replay rates; false after saying why on io.err.
[[nodiscard]] bool ApplyAdversaryOptions(const AdversaryOptions& options,
                                         executor::sim::SimConfig& config,
                                         const Io& io);
// The options as arguments (the key file as an absolute path), for the
// commands a Slurm task runs and the sweep's grid fingerprint.
std::vector<std::string> AdversaryArgs(const AdversaryOptions& options);
// Whether anything in the run's report is about keys or the adversary.
[[nodiscard]] bool ReportsAdversary(const executor::sim::SimConfig& config);
// The lines `sim` adds to its text report, and the keys to its JSON,
// when ReportsAdversary (docs/cli.md, "biimaps sim").
std::string AdversaryText(const executor::sim::SimConfig& config,
                          const executor::sim::RunResult& run);
void AddAdversaryJson(const executor::sim::SimConfig& config,
                      const executor::sim::RunResult& run,
                      nlohmann::ordered_json& doc);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_ADVERSARY_OPTIONS_H_
