// SPDX-License-Identifier: Apache-2.0
#include "cli/sim_plan_io.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <ostream>
#include <vector>

#include "cli/binary_plan_io.h"
#include "cli/plan_input.h"
#include "compiler/binary_reader.h"
#include "compiler/diagnostic.h"
#include "compiler/spelling.h"
#include "compiler/xml_frontend.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

// "visibility=12", "surface-traffic=false": a declared world variable.
std::optional<executor::sim::WorldSetting> ParseWorld(const std::string& text,
                                                      const Plan& plan) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) return std::nullopt;
  const uint32_t var = FindVariable(plan, text.substr(0, eq));
  if (var == kNone) return std::nullopt;
  const std::string value = text.substr(eq + 1);
  if (value == "true") return executor::sim::WorldSetting{var, 1};
  if (value == "false") return executor::sim::WorldSetting{var, 0};
  double number = 0;
  auto [ptr, ec] =
      std::from_chars(value.data(), value.data() + value.size(), number);
  if (ec != std::errc() || ptr != value.data() + value.size() ||
      !std::isfinite(number)) {
    return std::nullopt;
  }
  return executor::sim::WorldSetting{var, number};
}

// "hull-clear/cad-cac@600": a message type, optionally its module.
std::optional<executor::sim::MessageEvent> ParseMessage(
    const std::string& text) {
  const size_t at = text.rfind('@');
  if (at == std::string::npos || at == 0) return std::nullopt;
  executor::sim::MessageEvent m;
  const std::string what = text.substr(0, at);
  const size_t slash = what.find('/');
  m.type = what.substr(0, slash);
  if (slash != std::string::npos) m.source = what.substr(slash + 1);
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data() + at + 1, end, m.time_s);
  if (ec != std::errc() || ptr != end || !(m.time_s >= 0) ||
      !std::isfinite(m.time_s) || m.type.empty()) {
    return std::nullopt;
  }
  return m;
}

SimPlan Refuse(const std::string& path, std::vector<Diagnostic> diagnostics,
               const Io& io, const std::string* text = nullptr) {
  if (!diagnostics.empty())
    PrintFileDiagnostics(path, std::move(diagnostics), io, text);
  io.err << "error: '" << path << "' has errors; not simulated\n";
  return SimPlan{std::nullopt, kExitFindings};
}

// A plan read from standard input: binary or XML, as a file would be.
SimPlan LoadStdinPlan(const PlanSource& source, const Io& io) {
  const std::string& bytes = *source.text;
  DiagnosticList list;
  ErrorCounter counter(list);
  std::optional<Plan> plan;
  if (bytes.size() <= kMaxBinaryPlanBytes && LooksLikeBinaryPlan(bytes)) {
    plan = ReadBinaryPlan(bytes, source.name, counter);
  } else {
    plan = ParsePlan(bytes, source.name, schema::ValidatingOptions(), counter);
  }
  if (plan && counter.errors() == 0) {
    (void)lint::Lint(*plan, lint::LintOptions{}, counter);
  }
  if (!plan || counter.errors() > 0) {
    return Refuse(source.name, list.Take(), io, &bytes);
  }
  return SimPlan{std::move(plan), kExitOk};
}

}  // namespace

SimPlan LoadSimPlan(const std::string& path, const Io& io,
                    const std::string& stdin_name) {
  if (IsStdinArgument(path)) {
    std::optional<PlanSource> source = OpenPlanArgument(path, stdin_name, io);
    if (!source) return SimPlan{std::nullopt, kExitUsage};
    return LoadStdinPlan(*source, io);
  }
  std::string bytes;
  bool too_large = false;
  if (auto error = ReadFileBytes(path, kMaxBinaryPlanBytes, bytes, too_large);
      error && !too_large) {
    io.err << "error: " << error->message << '\n';
    return SimPlan{std::nullopt, kExitUsage};
  }
  DiagnosticList list;
  ErrorCounter counter(list);
  std::optional<Plan> plan;
  if (!too_large && LooksLikeBinaryPlan(bytes)) {
    plan = ReadBinaryPlan(bytes, path, counter);
  } else {
    LoadResult loaded = schema::LoadPlan(path, counter);
    if (loaded.io_error) {
      io.err << "error: " << loaded.io_error->message << '\n';
      return SimPlan{std::nullopt, kExitUsage};
    }
    plan = std::move(loaded.plan);
  }
  if (plan && counter.errors() == 0) {
    (void)lint::Lint(*plan, lint::LintOptions{}, counter);
  }
  if (!plan || counter.errors() > 0) return Refuse(path, list.Take(), io);
  return SimPlan{std::move(plan), kExitOk};
}

void AddSimWorldOptions(CLI::App& app, SimWorldOptions& options) {
  app.add_option("--mines", options.mines,
                 "mines placed over the survey's operating area (per run)")
      ->capture_default_str()
      ->type_name("N");
  app.add_option("--world", options.world,
                 "hold a world variable the simulator does not model at a "
                 "value (repeatable)")
      ->type_name("NAME=VALUE");
  app.add_option("--message", options.messages,
                 "deliver a module's message to every vehicle at a time "
                 "(repeatable)")
      ->type_name("TYPE[/SOURCE]@SECONDS");
  app.add_option("--max-time", options.max_time, "time limit of a mission")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->type_name("SECONDS");
  app.add_flag("--check-invariants", options.check_invariants,
               "check the executor's invariants after every step "
               "(docs/executor.md); a violation fails the run");
  app.add_option("--comm-restore-at", options.comm_restore,
                 "from this time every frame gets through; with "
                 "--check-invariants, beliefs must then converge")
      ->check(CLI::NonNegativeNumber)
      ->type_name("SECONDS");
}

bool ApplySimWorldOptions(const SimWorldOptions& options, const Plan& plan,
                          executor::sim::SimConfig& config, const Io& io) {
  config.mines = options.mines;
  config.max_time_s = options.max_time;
  config.check_invariants = options.check_invariants;
  config.comm_restore_s = options.comm_restore;
  for (const std::string& w : options.world) {
    auto setting = ParseWorld(w, plan);
    if (!setting) {
      ClosestName closest(w.substr(0, w.find('=')));
      for (const WorldVariable& v : plan.variables) closest.Consider(v.name);
      io.err << "error: --world wants NAME=VALUE with a world variable of the "
                "plan, got '"
             << w << "'";
      if (!closest.best().empty()) io.err << "; " << closest.DidYouMean();
      io.err << '\n';
      return false;
    }
    config.world.push_back(*setting);
  }
  for (const std::string& m : options.messages) {
    auto message = ParseMessage(m);
    if (!message) {
      io.err << "error: --message wants TYPE[/SOURCE]@SECONDS, got '" << m
             << "'\n";
      return false;
    }
    config.messages.push_back(*message);
  }
  return true;
}

}  // namespace biimaps::cli
