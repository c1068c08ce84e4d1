// SPDX-License-Identifier: Apache-2.0
// The `biimaps` command tree as CLI11 objects: what RunCli parses, and
// what the man pages and shell completions are generated from
// (cli/manual.h), so the three never disagree about an option.
#ifndef BIIMAPS_CLI_COMMAND_TREE_H_
#define BIIMAPS_CLI_COMMAND_TREE_H_

#include <CLI/CLI.hpp>
#include <memory>
#include <string_view>
#include <vector>

#include "cli/command.h"

namespace biimaps::cli {

struct Subcommand {
  CLI::App* app;
  RunFn run;
};

// The top-level app with one subcommand per row of the command table
// (cli/commands.cc), every option bound. When `subs` is given, each
// subcommand's run function is appended to it in table order. With
// `only`, the name of a command, the app has that subcommand alone:
// enough to parse a command line that starts with it (its options, its
// --help, --version), and cheaper to build than all of them, which is a
// start-up cost of every run (docs/performance.md, "Start-up").
std::unique_ptr<CLI::App> MakeCommandTree(std::vector<Subcommand>* subs,
                                          std::string_view only = {});

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_COMMAND_TREE_H_
