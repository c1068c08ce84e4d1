// SPDX-License-Identifier: Apache-2.0
// The `biimaps` command tree as CLI11 objects: what RunCli parses, and
// what the man pages and shell completions are generated from
// (cli/manual.h), so the three never disagree about an option.
#ifndef BIIMAPS_CLI_COMMAND_TREE_H_
#define BIIMAPS_CLI_COMMAND_TREE_H_

#include <CLI/CLI.hpp>
#include <memory>
#include <vector>

#include "cli/command.h"

namespace biimaps::cli {

struct Subcommand {
  CLI::App* app;
  RunFn run;
};

// The top-level app with one subcommand per row of the command table
// (cli/commands.cc), every option bound. When `subs` is given, each
// subcommand's run function is appended to it in table order.
std::unique_ptr<CLI::App> MakeCommandTree(std::vector<Subcommand>* subs);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_COMMAND_TREE_H_
