// SPDX-License-Identifier: Apache-2.0
// The options that describe a family of generated MCM plans
// (executor/sim/mcm_family.h), shared by `biimaps generate mcm` and
// `biimaps study --plans N`. Defined in cli/generate_command.cc.
#ifndef BIIMAPS_CLI_MCM_FAMILY_OPTIONS_H_
#define BIIMAPS_CLI_MCM_FAMILY_OPTIONS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/status.h"
#include "executor/sim/mcm_family.h"

namespace CLI {
class App;
}  // namespace CLI

namespace biimaps::cli {

// The options as given; an empty string keeps the spec's default.
struct McmFamilyOptions {
  std::vector<std::string> ranges;  // per McmFamilyParams() entry
  std::string fleet;
  uint32_t fleet_size = 0;  // 0: the default
  // True when any option was given (so a command can refuse them where
  // they do not apply).
  [[nodiscard]] bool AnyGiven() const;
};

// Adds --legs ... --inspect, --fleet and --fleet-size to `app`.
void AddMcmFamilyOptions(CLI::App& app, McmFamilyOptions& options);

// The spec the options describe, or kInvalidArgument naming the option
// ("--legs: ...").
StatusOr<executor::sim::McmFamilySpec> McmFamilySpecOf(
    const McmFamilyOptions& options);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_MCM_FAMILY_OPTIONS_H_
