// SPDX-License-Identifier: Apache-2.0
// A subcommand of `biimaps`: one file per command (cli/<name>_command.cc)
// with an options struct, a setup function that binds CLI11 flags to it,
// and a run function that calls the libraries and returns an exit code.
#ifndef BIIMAPS_CLI_COMMAND_H_
#define BIIMAPS_CLI_COMMAND_H_

#include <functional>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>

namespace CLI {
class App;
}  // namespace CLI

namespace biimaps::cli {

// Exit codes (docs/design.md, "Phases and exit codes").
inline constexpr int kExitOk = 0;
inline constexpr int kExitFindings = 1;  // errors in the input
inline constexpr int kExitUsage = 2;     // usage or I/O failure

// Where a command writes. Commands never touch std::cout directly, so
// every command has golden tests in-process.
struct Io {
  std::ostream& out;
  std::ostream& err;
  bool color = false;  // stdout is a tty and NO_COLOR is unset
  bool tty = false;    // stderr is a tty (progress bars)
  // Standard input, for a plan given as `-` (cli/plan_input.h); null: none.
  std::istream* in = nullptr;
};

using RunFn = std::function<int(const Io&)>;

// Binds the command's options to `sub` and returns the function that runs
// it once parsing is done. The options live in the closure.
using SetupFn = RunFn (*)(CLI::App& sub);

struct Command {
  std::string_view name;
  std::string_view summary;
  SetupFn setup;
};

// Every subcommand, in the order `biimaps --help` lists them
// (cli/commands.cc).
std::span<const Command> AllCommands();

// Runs `biimaps args...` (args excludes the program name). Never throws.
int RunCli(std::span<const std::string> args, const Io& io);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_COMMAND_H_
