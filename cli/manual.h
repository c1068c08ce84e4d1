// SPDX-License-Identifier: Apache-2.0
// Man pages and shell completions, generated from the command tree that
// RunCli parses (cli/command_tree.h): every option a command accepts is on
// its page and completes, with no second list to keep in step. The build
// writes them with biimaps-docgen (cli/docgen_main.cc); `cmake --install`
// and the Debian package put them where man and the shells look.
#ifndef BIIMAPS_CLI_MANUAL_H_
#define BIIMAPS_CLI_MANUAL_H_

#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps::cli {

// The pages there are: "biimaps" and "biimaps-<command>" for each command,
// in table order.
std::vector<std::string> ManPageNames();

// The roff source of one page (`man -l` reads it). `page` is one of
// ManPageNames(); false when it is not. No date in it: the same build
// writes the same bytes.
bool WriteManPage(std::string_view page, std::ostream& out);

enum class Shell { kBash, kZsh, kFish };
std::optional<Shell> ParseShell(std::string_view name);

// The completion script of `shell` for `program` ("biimaps", or an
// installed fixed-command name, "biimaps-lint" / "biimaps-compile"). Bash
// and zsh scripts cover all three programs (install one file under each
// name bash-completion looks for); fish wants one file a program.
// False when `program` is not one of the three.
bool WriteCompletion(Shell shell, std::string_view program, std::ostream& out);

// The programs that get completions: "biimaps", "biimaps-lint",
// "biimaps-compile".
std::vector<std::string> CompletedPrograms();

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_MANUAL_H_
