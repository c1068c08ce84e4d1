// SPDX-License-Identifier: Apache-2.0
// WriteManPage and WriteCompletion (manual.h): both walk the CLI11 tree
// MakeCommandTree builds, reduced first to the plain OptionDoc records
// below so the roff and the three shells' syntax stay apart from CLI11.
#include "cli/manual.h"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <ostream>

#include "biimaps/version.h"
#include "cli/command.h"
#include "cli/command_tree.h"

namespace biimaps::cli {
namespace {

// One option or positional argument as the docs show it.
struct OptionDoc {
  std::vector<std::string> names;    // "-o", "--output"; empty: positional
  std::string value;                 // metavariable ("FILE"); empty: a flag
  std::vector<std::string> choices;  // the values IsMember allows
  std::string description;
  std::string default_value;
  std::string positional;  // its name, for positionals
  bool many = false;       // takes several values (FILE...)
};

struct CommandDoc {
  std::string name;  // "lint"; empty for the top level
  std::string summary;
  std::vector<OptionDoc> options;
};

// "TEXT:{text,json,sarif}" -> "TEXT" and the set. CLI11 appends each
// validator's description to the type name; IsMember's is the braced set.
void SplitTypeName(const std::string& type, OptionDoc& doc) {
  doc.value = type.substr(0, type.find(':'));
  const size_t open = type.find('{');
  const size_t close = type.find('}', open);
  if (open == std::string::npos || close == std::string::npos) return;
  std::string_view set(type);
  set = set.substr(open + 1, close - open - 1);
  while (!set.empty()) {
    const size_t comma = set.find(',');
    doc.choices.emplace_back(set.substr(0, comma));
    if (comma == std::string_view::npos) break;
    set.remove_prefix(comma + 1);
  }
}

OptionDoc DocOf(const CLI::Option& option) {
  OptionDoc doc;
  for (const std::string& s : option.get_snames()) doc.names.push_back("-" + s);
  for (const std::string& l : option.get_lnames())
    doc.names.push_back("--" + l);
  doc.description = option.get_description();
  doc.default_value = option.get_default_str();
  if (doc.names.empty()) doc.positional = option.get_name();
  if (option.get_items_expected_max() > 0)
    SplitTypeName(option.get_type_name(), doc);
  doc.many = option.get_items_expected_max() > 1;
  return doc;
}

std::vector<OptionDoc> DocsOf(const CLI::App& app) {
  std::vector<OptionDoc> docs;
  for (const CLI::Option* option : app.get_options()) {
    if (option->get_group().empty()) continue;  // hidden
    docs.push_back(DocOf(*option));
  }
  return docs;
}

std::vector<CommandDoc> CommandDocs() {
  std::unique_ptr<CLI::App> app = MakeCommandTree(nullptr);
  std::vector<CommandDoc> docs;
  docs.push_back({"", app->get_description(), DocsOf(*app)});
  for (const Command& command : AllCommands()) {
    const CLI::App* sub = app->get_subcommand(std::string(command.name));
    docs.push_back({std::string(command.name), std::string(command.summary),
                    DocsOf(*sub)});
  }
  return docs;
}

std::string PageName(const CommandDoc& command) {
  return command.name.empty() ? "biimaps" : "biimaps-" + command.name;
}

// ---- roff

// Text for a roff line: backslashes and hyphens escaped (an unescaped "-"
// may print as a hyphen, not the minus an option needs), and a line that
// starts with a request character made literal.
std::string Roff(std::string_view text) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && (c == '.' || c == '\'')) out += "\\&";
    line_start = c == '\n';
    if (c == '\\') {
      out += "\\e";
    } else if (c == '-') {
      out += "\\-";
    } else {
      out += c;
    }
  }
  return out;
}

std::string RoffUpper(std::string_view text) {
  std::string upper(text);
  for (char& c : upper) c = static_cast<char>(std::toupper(c));
  return Roff(upper);
}

std::string Sentence(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(text[0]));
  if (!text.empty() && text.back() != '.') text += '.';
  return text;
}

void WriteOptionItem(const OptionDoc& option, std::ostream& out) {
  out << ".TP\n";
  if (option.names.empty()) {
    out << "\\fI" << Roff(option.positional) << "\\fR"
        << (option.many ? "..." : "") << '\n';
  } else {
    std::vector<std::string> names;
    for (const std::string& name : option.names)
      names.push_back("\\fB" + Roff(name) + "\\fR");
    out << fmt::format("{}", fmt::join(names, ", "));
    if (!option.value.empty()) out << " \\fI" << Roff(option.value) << "\\fR";
    out << '\n';
  }
  std::string text = Sentence(option.description);
  if (!option.choices.empty())
    text += fmt::format(" One of: {}.", fmt::join(option.choices, ", "));
  if (!option.default_value.empty())
    text += fmt::format(" Default: {}.", option.default_value);
  out << Roff(text) << '\n';
}

void WriteSynopsis(const CommandDoc& command, std::ostream& out) {
  const std::string name =
      command.name.empty() ? "biimaps" : "biimaps " + command.name;
  std::string positionals;
  for (const OptionDoc& option : command.options) {
    if (!option.names.empty()) continue;
    positionals +=
        " \\fI" + Roff(option.positional) + "\\fR" + (option.many ? "..." : "");
  }
  out << ".SH SYNOPSIS\n";
  if (command.name.empty()) {
    out << "\\fBbiimaps\\fR \\fIcommand\\fR [\\fIoptions\\fR] "
           "[\\fIarguments\\fR]\n";
    return;
  }
  out << "\\fB" << Roff(name) << R"(\fR [\fIoptions\fR])" << positionals
      << '\n';
  if (command.name == "lint" || command.name == "compile") {
    out << ".br\n\\fB" << Roff(PageName(command)) << R"(\fR [\fIoptions\fR])"
        << positionals << '\n';
  }
}

void WriteCommandList(const std::vector<CommandDoc>& commands,
                      std::ostream& out) {
  out << ".SH COMMANDS\n";
  for (const CommandDoc& command : commands) {
    if (command.name.empty()) continue;
    out << ".TP\n\\fB" << Roff(command.name) << "\\fR\n"
        << Roff(Sentence(command.summary)) << " See \\fB"
        << Roff(PageName(command)) << "\\fR(1).\n";
  }
}

void WritePage(const CommandDoc& command, const std::vector<CommandDoc>& all,
               std::ostream& out) {
  const std::string page = PageName(command);
  out << ".\\\" Generated by biimaps-docgen from the command line's own "
         "definitions; do not edit.\n";
  out << ".TH " << RoffUpper(page) << R"( 1 "" "biimaps )" << BIIMAPS_VERSION
      << "\" \"biimaps manual\"\n";
  out << ".SH NAME\n" << Roff(page) << " \\- " << Roff(command.summary) << '\n';
  WriteSynopsis(command, out);
  out << ".SH DESCRIPTION\n" << Roff(Sentence(command.summary)) << '\n';
  out << "The full reference is docs/cli.md, installed as "
         "/usr/share/doc/biimaps/cli.md by the Debian package.\n";
  if (command.name.empty()) WriteCommandList(all, out);
  bool any_positional = false;
  out << ".SH OPTIONS\n";
  for (const OptionDoc& option : command.options) {
    if (option.names.empty()) {
      any_positional = true;
    } else {
      WriteOptionItem(option, out);
    }
  }
  if (any_positional) {
    out << ".SH ARGUMENTS\n";
    for (const OptionDoc& option : command.options) {
      if (option.names.empty()) WriteOptionItem(option, out);
    }
  }
  out << ".SH EXIT STATUS\n"
      << ".TP\n"
      << kExitOk << "\nSuccess: nothing to report at error level.\n"
      << ".TP\n"
      << kExitFindings << "\nThe input has errors (or warnings, with "
      << Roff("--werror") << ").\n"
      << ".TP\n"
      << kExitUsage << "\nA usage error, or a file that could not "
      << "be read or written.\n";
  out << ".SH SEE ALSO\n";
  std::vector<std::string> others;
  for (const CommandDoc& other : all) {
    if (PageName(other) != page)
      others.push_back("\\fB" + Roff(PageName(other)) + "\\fR(1)");
  }
  out << fmt::format("{}", fmt::join(others, ",\n")) << '\n';
}

// ---- shells

// Every option name and a space-separated word list of them.
std::string Words(const std::vector<OptionDoc>& options) {
  std::vector<std::string> words;
  for (const OptionDoc& option : options) {
    for (const std::string& name : option.names) words.push_back(name);
  }
  return fmt::format("{}", fmt::join(words, " "));
}

std::string FirstLine(std::string_view text) {
  return std::string(text.substr(0, text.find('\n')));
}

void WriteBashCommand(const CommandDoc& command, std::ostream& out) {
  out << "    " << command.name << ")\n      case $prev in\n";
  for (const OptionDoc& option : command.options) {
    if (option.names.empty() || option.value.empty()) continue;
    out << "        " << fmt::format("{}", fmt::join(option.names, "|"))
        << ")\n";
    if (option.choices.empty()) {
      out << "          COMPREPLY=($(compgen -f -- \"$cur\")); return ;;\n";
    } else {
      out << "          COMPREPLY=($(compgen -W \""
          << fmt::format("{}", fmt::join(option.choices, " "))
          << "\" -- \"$cur\")); return ;;\n";
    }
  }
  out << "      esac\n      opts=\"" << Words(command.options) << "\" ;;\n";
}

void WriteBash(const std::vector<CommandDoc>& commands, std::ostream& out) {
  std::vector<std::string> names;
  for (const CommandDoc& command : commands) {
    if (!command.name.empty()) names.push_back(command.name);
  }
  out << "# bash completion for biimaps, biimaps-lint and biimaps-compile.\n"
         "# Generated by biimaps-docgen from the command line's own "
         "definitions.\n"
         "_biimaps() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} "
         "prev=${COMP_WORDS[COMP_CWORD-1]}\n"
         "  local cmd=\"\" opts=\"\" i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    case ${COMP_WORDS[i]} in -*) ;; *) cmd=${COMP_WORDS[i]}; break "
         ";; esac\n"
         "  done\n"
         "  if [[ -z $cmd ]]; then\n"
         "    COMPREPLY=($(compgen -W \""
      << fmt::format("{}", fmt::join(names, " ")) << ' '
      << Words(commands[0].options)
      << "\" -- \"$cur\"))\n    return\n  fi\n  case $cmd in\n";
  for (const CommandDoc& command : commands) {
    if (!command.name.empty()) WriteBashCommand(command, out);
  }
  out << "  esac\n"
         "  if [[ $cur == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$opts\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "# The fixed-command programs complete as `biimaps <command>`.\n"
         "_biimaps_fixed() {\n"
         "  local command=$1\n"
         "  COMP_WORDS=(biimaps \"$command\" \"${COMP_WORDS[@]:1}\")\n"
         "  COMP_CWORD=$((COMP_CWORD + 1))\n"
         "  _biimaps\n"
         "}\n"
         "_biimaps_lint() { _biimaps_fixed lint; }\n"
         "_biimaps_compile() { _biimaps_fixed compile; }\n"
         "complete -o filenames -F _biimaps biimaps\n"
         "complete -o filenames -F _biimaps_lint biimaps-lint\n"
         "complete -o filenames -F _biimaps_compile biimaps-compile\n";
}

// Text inside a single-quoted zsh _arguments spec: the quote closed and
// reopened, and the characters the spec syntax gives meaning escaped.
std::string ZshText(std::string_view text) {
  std::string out;
  for (char c : FirstLine(text)) {
    if (c == '\'') {
      out += "'\\''";
    } else if (c == '[' || c == ']' || c == ':' || c == '\\') {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out;
}

void WriteZshSpecs(const CommandDoc& command, std::ostream& out) {
  for (const OptionDoc& option : command.options) {
    if (option.names.empty()) {
      out << "    '" << (option.many ? "*" : "") << ":"
          << ZshText(option.positional) << ":_files' \\\n";
      continue;
    }
    for (const std::string& name : option.names) {
      out << "    '" << name << '[' << ZshText(option.description) << ']';
      if (!option.value.empty()) {
        out << ':' << ZshText(option.value) << ':';
        if (option.choices.empty()) {
          out << "_files";
        } else {
          out << '(' << fmt::format("{}", fmt::join(option.choices, " "))
              << ')';
        }
      }
      out << "' \\\n";
    }
  }
  out << "    && return 0\n";
}

void WriteZsh(const std::vector<CommandDoc>& commands, std::ostream& out) {
  out << "#compdef biimaps biimaps-lint biimaps-compile\n"
         "# zsh completion, generated by biimaps-docgen from the command "
         "line's own definitions.\n";
  for (const CommandDoc& command : commands) {
    if (command.name.empty()) continue;
    out << "_biimaps_cmd_" << command.name << "() {\n  _arguments -s \\\n";
    WriteZshSpecs(command, out);
    out << "}\n";
  }
  out << "_biimaps() {\n"
         "  case $service in\n"
         "    biimaps-lint) _biimaps_cmd_lint; return ;;\n"
         "    biimaps-compile) _biimaps_cmd_compile; return ;;\n"
         "  esac\n"
         "  local -a commands\n"
         "  commands=(\n";
  for (const CommandDoc& command : commands) {
    if (!command.name.empty())
      out << "    '" << command.name << ':' << ZshText(command.summary)
          << "'\n";
  }
  out << "  )\n"
         "  local curcontext=$curcontext state line\n"
         "  _arguments -C '--help[print help]' '--version[print the version]' "
         "\\\n"
         "    '1:command:->command' '*::argument:->argument' && return 0\n"
         "  case $state in\n"
         "    command) _describe command commands ;;\n"
         "    argument) (( $+functions[_biimaps_cmd_$line[1]] )) && "
         "_biimaps_cmd_$line[1] ;;\n"
         "  esac\n"
         "}\n"
         "_biimaps \"$@\"\n";
}

std::string FishText(std::string_view text) {
  std::string out = "'";
  for (char c : FirstLine(text)) {
    if (c == '\'' || c == '\\') out += '\\';
    out += c;
  }
  return out + "'";
}

void WriteFishOptions(std::string_view program, std::string_view condition,
                      const CommandDoc& command, std::ostream& out) {
  for (const OptionDoc& option : command.options) {
    out << "complete -c " << program << condition;
    if (option.names.empty()) {
      out << " -F\n";
      continue;
    }
    for (const std::string& name : option.names) {
      out << (name.size() == 2 ? " -s " + name.substr(1)
                               : " -l " + name.substr(2));
    }
    if (!option.value.empty()) {
      out << " -r";
      if (!option.choices.empty()) {
        out << " -f -a "
            << FishText(fmt::format("{}", fmt::join(option.choices, " ")));
      }
    }
    out << " -d " << FishText(option.description) << '\n';
  }
}

void WriteFish(const std::vector<CommandDoc>& commands,
               std::string_view program, std::ostream& out) {
  out << "# fish completion for " << program
      << ", generated by biimaps-docgen from the command line's own "
         "definitions.\n";
  if (program != "biimaps") {
    const std::string fixed(
        program.substr(std::string_view("biimaps-").size()));
    for (const CommandDoc& command : commands) {
      if (command.name == fixed) WriteFishOptions(program, "", command, out);
    }
    return;
  }
  out << "complete -c biimaps -f\n";
  for (const CommandDoc& command : commands) {
    if (command.name.empty()) continue;
    out << "complete -c biimaps -n __fish_use_subcommand -a " << command.name
        << " -d " << FishText(command.summary) << '\n';
  }
  for (const CommandDoc& command : commands) {
    if (command.name.empty()) continue;
    WriteFishOptions("biimaps",
                     " -n '__fish_seen_subcommand_from " + command.name + "'",
                     command, out);
  }
}

}  // namespace

std::vector<std::string> ManPageNames() {
  std::vector<std::string> names;
  for (const CommandDoc& command : CommandDocs())
    names.push_back(PageName(command));
  return names;
}

bool WriteManPage(std::string_view page, std::ostream& out) {
  const std::vector<CommandDoc> commands = CommandDocs();
  for (const CommandDoc& command : commands) {
    if (PageName(command) != page) continue;
    WritePage(command, commands, out);
    return true;
  }
  return false;
}

std::optional<Shell> ParseShell(std::string_view name) {
  if (name == "bash") return Shell::kBash;
  if (name == "zsh") return Shell::kZsh;
  if (name == "fish") return Shell::kFish;
  return std::nullopt;
}

std::vector<std::string> CompletedPrograms() {
  return {"biimaps", "biimaps-lint", "biimaps-compile"};
}

bool WriteCompletion(Shell shell, std::string_view program, std::ostream& out) {
  const std::vector<std::string> programs = CompletedPrograms();
  if (std::find(programs.begin(), programs.end(), program) == programs.end())
    return false;
  const std::vector<CommandDoc> commands = CommandDocs();
  switch (shell) {
    case Shell::kBash:
      WriteBash(commands, out);
      break;
    case Shell::kZsh:
      WriteZsh(commands, out);
      break;
    case Shell::kFish:
      WriteFish(commands, program, out);
      break;
  }
  return true;
}

}  // namespace biimaps::cli
