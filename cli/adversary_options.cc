// SPDX-License-Identifier: Apache-2.0
#include "cli/adversary_options.h"

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <ostream>

#include "cli/slurm_array.h"
#include "compiler/key_file.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

// The fleet key file, as `compile --sign` reads its key: at most 4096
// bytes, its text never echoed. It must not be readable by other users
// (keygen writes it 0600): a key others could read is no secret.
std::optional<FleetKey> ReadFleetKeyFile(const std::string& path,
                                         const Io& io) {
  std::string why;
  std::optional<FleetKey> key;
  struct stat st {};
  StatusOr<std::string> text = ReadKeyFileText(path, "fleet");
  if (!text.ok()) {
    why = text.status().message();
  } else if (StatusOr<FleetKey> parsed = ParseFleetKeyFile(*text);
             !parsed.ok()) {
    why = fmt::format("'{}' is not a fleet key file: {}", path,
                      parsed.status().message());
  } else if (::stat(path.c_str(), &st) == 0 && (st.st_mode & 077) != 0) {
    why = fmt::format(
        "'{}' may be read by other users (mode {:04o}): a fleet key must be "
        "private (chmod 600)",
        path, st.st_mode & 07777);
  } else {
    key = *parsed;
  }
  if (!key) io.err << "error: " << report::EscapeControls(why) << '\n';
  return key;
}

std::string RateText(double rate) { return fmt::format("{}", rate); }

}  // namespace

void AddAdversaryOptions(CLI::App& app, AdversaryOptions& options) {
  app.add_option("--fleet-key", options.fleet_key,
                 "key status frames with this fleet key (from `biimaps "
                 "keygen --fleet`): forged, stale, replayed and reordered "
                 "frames are dropped and counted")
      ->type_name("FILE");
  app.add_option("--spoof", options.spoof,
                 "an adversary sends a forged frame (claiming goals "
                 "complete) after each frame with this chance")
      ->check(CLI::Range(0.0, 1.0))
      ->type_name("RATE");
  app.add_option("--replay-attack", options.replay,
                 "an adversary replays a frame it recorded over a broadcast "
                 "period earlier after each frame with this chance")
      ->check(CLI::Range(0.0, 1.0))
      ->type_name("RATE");
}

bool ApplyAdversaryOptions(const AdversaryOptions& options,
                           executor::sim::SimConfig& config, const Io& io) {
  config.spoof = options.spoof;
  config.replay = options.replay;
  if (options.fleet_key.empty()) return true;
  config.fleet_key = ReadFleetKeyFile(options.fleet_key, io);
  return config.fleet_key.has_value();
}

std::vector<std::string> AdversaryArgs(const AdversaryOptions& options) {
  std::vector<std::string> args;
  if (!options.fleet_key.empty()) {
    args.push_back("--fleet-key=" + AbsolutePath(options.fleet_key));
  }
  if (options.spoof > 0) args.push_back("--spoof=" + RateText(options.spoof));
  if (options.replay > 0) {
    args.push_back("--replay-attack=" + RateText(options.replay));
  }
  return args;
}

bool ReportsAdversary(const executor::sim::SimConfig& config) {
  return config.fleet_key || config.spoof > 0 || config.replay > 0;
}

std::string AdversaryText(const executor::sim::SimConfig& config,
                          const executor::sim::RunResult& run) {
  if (!ReportsAdversary(config)) return "";
  const executor::sim::ChannelStats& c = run.channel;
  const FrameCounters& g = c.gates;
  std::string out = fmt::format(
      "keyed       {}\n",
      config.fleet_key
          ? fmt::format("yes (fleet key {}): 32-bit tag, 24-bit stamp",
                        FleetKeyId(*config.fleet_key))
          : std::string("no"));
  out += fmt::format(
      "adversary   {} forged and {} replayed frames sent, {} deliveries "
      "merged\n",
      c.spoofed_sent, c.replayed_sent, c.adversary_merged);
  out += fmt::format(
      "dropped     {} forged, {} replayed, {} reordered, {} stale, {} "
      "truncated, {} malformed\n",
      g.forged, g.replayed, g.reordered, g.stale, g.truncated, g.malformed);
  return out;
}

void AddAdversaryJson(const executor::sim::SimConfig& config,
                      const executor::sim::RunResult& run,
                      nlohmann::ordered_json& doc) {
  if (!ReportsAdversary(config)) return;
  const executor::sim::ChannelStats& c = run.channel;
  doc["keyed"] = config.fleet_key.has_value();
  doc["spoofed_sent"] = c.spoofed_sent;
  doc["replayed_sent"] = c.replayed_sent;
  doc["adversary_merged"] = c.adversary_merged;
  doc["dropped"] = {
      {"forged", c.gates.forged},       {"replayed", c.gates.replayed},
      {"reordered", c.gates.reordered}, {"stale", c.gates.stale},
      {"truncated", c.gates.truncated}, {"malformed", c.gates.malformed}};
}

}  // namespace biimaps::cli
