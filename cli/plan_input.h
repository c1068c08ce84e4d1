// SPDX-License-Identifier: Apache-2.0
// A plan argument of lint, compile, render and sim: a path, or `-` for
// standard input (docs/cli.md#standard-input), named in diagnostics by
// --stdin-filename (default `<stdin>`).
#ifndef BIIMAPS_CLI_PLAN_INPUT_H_
#define BIIMAPS_CLI_PLAN_INPUT_H_

#include <optional>
#include <string>
#include <string_view>

#include "cli/command.h"

namespace CLI {
class App;
}  // namespace CLI

namespace biimaps::cli {

inline constexpr std::string_view kStdinArgument = "-";
inline constexpr std::string_view kDefaultStdinName = "<stdin>";

[[nodiscard]] inline bool IsStdinArgument(std::string_view arg) {
  return arg == kStdinArgument;
}

// What a plan argument names.
struct PlanSource {
  std::string name;                 // the path, or the --stdin-filename
  std::optional<std::string> text;  // set: read from standard input
};

// For a path: {path, nullopt}, nothing read. For `-`: all of io.in, at
// most the front end's file limit plus one byte (so a longer input still
// gets the front end's BIM004). Returns nullopt after printing an error
// when there is no standard input or reading it fails.
[[nodiscard]] std::optional<PlanSource> OpenPlanArgument(
    const std::string& arg, const std::string& stdin_name, const Io& io);

// Adds --stdin-filename NAME, bound to `name` (default kDefaultStdinName).
void AddStdinFilenameOption(CLI::App& sub, std::string& name);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_PLAN_INPUT_H_
