// SPDX-License-Identifier: Apache-2.0
// The project configuration file, biimaps.toml (docs/configuration.md):
// the lint settings a repository keeps beside its plans, found by walking
// up from each plan, with per-path overrides. Every key that is unknown,
// of the wrong type or out of range is a located BIM8xx diagnostic.
#ifndef BIIMAPS_LINT_CONFIG_H_
#define BIIMAPS_LINT_CONFIG_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::lint {

// The settings one table of the file holds; a key not given is nullopt
// (or empty), so that tables can be laid over each other.
struct ConfigSettings {
  std::vector<Code> disable;            // `disable`: codes or slugs
  std::optional<bool> werror;           // `werror`
  std::optional<uint64_t> deep_budget;  // `deep-budget`, >= 1
  std::optional<bool> deep;             // `deep`: false skips BIM305
};

// One `[[override]]` table: settings for the plans one of its `files`
// globs matches (compiler/plan_files.h's ExcludedPath rules, relative to
// the directory of the configuration file).
struct ConfigOverride {
  std::vector<std::string> files;
  ConfigSettings settings;
};

struct Config {
  std::string path;  // the file it was read from
  std::string dir;   // its directory: globs are relative to it
  ConfigSettings settings;
  std::vector<std::string> exclude;  // `exclude`: globs, for directories
  std::vector<ConfigOverride> overrides;
};

// The name looked for: "biimaps.toml".
inline constexpr std::string_view kConfigFileName = "biimaps.toml";

// Parses `text`, read from `path`. Reports every problem to `sink` (BIM801
// for TOML syntax, BIM802 for an unknown key, BIM803 for a bad value) and
// returns nullopt when there was any.
[[nodiscard]] std::optional<Config> ParseConfig(std::string_view text,
                                                const std::string& path,
                                                DiagnosticSink& sink);

// The nearest biimaps.toml in `dir` or a directory above it (lexically,
// from the absolute form of `dir`), or nullopt.
[[nodiscard]] std::optional<std::string> FindConfig(const std::string& dir);

// The settings for the plan at `plan_path`: the file's own, then every
// override whose glob matches the plan's path relative to config.dir, in
// the file's order (a later one wins; `disable` lists add up).
[[nodiscard]] ConfigSettings SettingsFor(const Config& config,
                                         const std::string& plan_path);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_CONFIG_H_
