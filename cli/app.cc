// SPDX-License-Identifier: Apache-2.0
// RunCli: the `biimaps` command line, one CLI11 subcommand per row of the
// command table (cli/commands.cc).
#include <CLI/CLI.hpp>
#include <exception>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "biimaps/version.h"
#include "cli/command.h"
#include "cli/command_tree.h"
#include "cli/output_paths.h"
#include "compiler/spelling.h"

namespace biimaps::cli {

std::unique_ptr<CLI::App> MakeCommandTree(std::vector<Subcommand>* subs,
                                          std::string_view only) {
  auto app = std::make_unique<CLI::App>(
      "biimaps: lint, compile, render and simulate BIIMAPS "
      "multi-vehicle mission plans",
      "biimaps");
  app->set_version_flag("--version", std::string("biimaps ") + BIIMAPS_VERSION);
  app->require_subcommand(1);
  // Lets `biimaps lint --version` (and so `biimaps-lint --version`) work.
  app->fallthrough();
  for (const Command& command : AllCommands()) {
    if (!only.empty() && command.name != only) continue;
    CLI::App* sub = app->add_subcommand(std::string(command.name),
                                        std::string(command.summary));
    RunFn run = command.setup(*sub);
    if (subs != nullptr) subs->push_back({sub, std::move(run)});
  }
  return app;
}

namespace {
// The long options of `sub` and of the program, for suggestions.
ClosestName ClosestOption(const std::string& word, const CLI::App& app,
                          const CLI::App* sub) {
  ClosestName closest(word);
  for (const CLI::App* owner : {&app, sub}) {
    if (owner == nullptr) continue;
    for (const CLI::Option* option : owner->get_options()) {
      for (const std::string& name : option->get_lnames()) {
        closest.Consider("--" + name);
      }
    }
  }
  return closest;
}

// For an argument CLI11 did not expect: "did you mean '--werror'?" for
// each misspelt long option, from the options of the command given.
std::string OptionSuggestions(std::span<const std::string> args,
                              const CLI::App& app,
                              std::span<const Subcommand> subcommands) {
  const CLI::App* sub = nullptr;
  std::string said;
  for (const std::string& arg : args) {
    if (sub == nullptr && !arg.empty() && arg[0] != '-') {
      for (const Subcommand& candidate : subcommands) {
        if (candidate.app->get_name() == arg) sub = candidate.app;
      }
      continue;
    }
    if (arg.size() < 3 || arg.substr(0, 2) != "--") continue;
    const std::string word = arg.substr(0, arg.find('='));
    ClosestName closest = ClosestOption(word, app, sub);
    // An option that exists was not the problem.
    if (closest.best().empty()) continue;
    bool known = false;
    for (const CLI::App* owner : {&app, sub}) {
      if (owner != nullptr && owner->get_option_no_throw(word) != nullptr) {
        known = true;
      }
    }
    if (!known)
      said += "unknown option '" + word + "'; " + closest.DidYouMean() + '\n';
  }
  return said;
}

// Help and --version are successful "errors" in CLI11: print them to out
// and return 0. Real parse errors print CLI11's message to err (with a
// suggestion for a misspelt option).
int ReportParseError(const CLI::App& app, const CLI::ParseError& error,
                     std::span<const std::string> args,
                     std::span<const Subcommand> subcommands, const Io& io) {
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    if (std::string said = OptionSuggestions(args, app, subcommands);
        !said.empty()) {
      io.err << error.what() << '\n'
             << said << "Run with --help for more information.\n";
      return kExitUsage;
    }
  }
  int code = app.exit(error, io.out, io.err);
  io.out.flush();
  return code == static_cast<int>(CLI::ExitCodes::Success) ? kExitOk
                                                           : kExitUsage;
}

// CLI11 reports a mistyped command as "A subcommand is required"; say
// what is wrong instead. Only the first word that is not an option can be
// the command.
bool ReportUnknownCommand(std::span<const std::string> args, const Io& io) {
  for (const std::string& arg : args) {
    if (arg.empty() || arg[0] == '-') continue;
    for (const Command& command : AllCommands()) {
      if (command.name == arg) return false;
    }
    ClosestName closest(arg);
    for (const Command& command : AllCommands()) closest.Consider(command.name);
    io.err << "unknown command '" << arg << "'";
    if (!closest.best().empty()) io.err << "; " << closest.DidYouMean();
    io.err << "\nRun with --help for more information.\n";
    return true;
  }
  return false;
}

// The output-path rule (cli/output_paths.h) for every file option a
// command writes (-o/--output, --log, --plot) against every file it reads
// (its positional arguments, --from and the key files of --sign,
// --verify, --trust and --fleet-key): checked here, once, for all
// commands. Prints the first problem and returns false.
bool OutputsAllowed(const CLI::App& sub, const Io& io) {
  std::vector<std::string> inputs;
  for (const CLI::Option* option : sub.get_options()) {
    if (option->get_positional() || option->check_lname("from") ||
        option->check_lname("sign") || option->check_lname("verify") ||
        option->check_lname("trust") || option->check_lname("fleet-key")) {
      for (const std::string& value : option->results())
        inputs.push_back(value);
    }
  }
  for (const CLI::Option* option : sub.get_options()) {
    if (option->count() == 0) continue;
    for (const char* name : {"output", "log", "plot"}) {
      if (!option->check_lname(name)) continue;
      for (const std::string& value : option->results()) {
        if (auto problem =
                OutputPathProblem("--" + std::string(name), value, inputs)) {
          io.err << "error: " << *problem << '\n';
          return false;
        }
      }
    }
  }
  return true;
}

int ParseAndRun(std::span<const std::string> args, const Io& io) {
  if (ReportUnknownCommand(args, io)) return kExitUsage;
  // A line that starts with its command needs no other command's options
  // (ReportUnknownCommand has checked the name). One that starts with an
  // option (`--help`, which lists every command) gets the whole tree.
  const std::string_view only =
      !args.empty() && !args[0].empty() && args[0][0] != '-'
          ? std::string_view(args[0])
          : std::string_view();
  std::vector<Subcommand> subcommands;
  std::unique_ptr<CLI::App> app = MakeCommandTree(&subcommands, only);
  // CLI11 consumes its argument vector from the back.
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  try {
    app->parse(reversed);
  } catch (const CLI::ParseError& error) {
    return ReportParseError(*app, error, args, subcommands, io);
  }
  for (const Subcommand& sub : subcommands) {
    if (!sub.app->parsed()) continue;
    if (!OutputsAllowed(*sub.app, io)) return kExitUsage;
    return sub.run(io);
  }
  return kExitUsage;  // unreachable: require_subcommand(1)
}

}  // namespace

int RunCli(std::span<const std::string> args, const Io& io) {
  try {
    return ParseAndRun(args, io);
  } catch (const std::exception& e) {
    io.out.flush();
    io.err << "biimaps: " << e.what() << '\n';
    return kExitUsage;
  } catch (...) {
    io.err << "biimaps: unknown internal error\n";
    return kExitUsage;
  }
}

}  // namespace biimaps::cli
