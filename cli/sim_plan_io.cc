// SPDX-License-Identifier: Apache-2.0
#include "cli/sim_plan_io.h"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <vector>

#include "cli/binary_plan_io.h"
#include "cli/plan_input.h"
#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/diagnostic.h"
#include "compiler/file_io.h"
#include "compiler/plan_signature.h"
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

// Whether `path` is a regular file that does not begin with the binary
// plan's magic: then it is XML (or no plan) for the front end, which reads
// it itself, and reading it whole here first would read it twice (a
// 10,000-goal plan is 3 MB). Anything else (no such file, not a regular
// file, a binary) takes the whole read, as before.
bool BeginsAsXml(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string head(bpl::kMagic.size(), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<size_t>(in.gcount()));
  return !LooksLikeBinaryPlan(head);
}

}  // namespace

SimPlan LoadSimPlan(const std::string& path,
                    const std::vector<std::string>& trust, const Io& io,
                    const std::string& stdin_name) {
  std::optional<std::vector<PublicKey>> trusted = ReadPublicKeyFiles(trust, io);
  if (!trusted) return SimPlan{std::nullopt, kExitUsage};
  // A binary is told from XML by its magic: a file that does not begin
  // with it goes to the front end unread; a binary is read whole here and
  // checked from these bytes.
  std::optional<PlanSource> source = OpenPlanArgument(path, stdin_name, io);
  if (!source) return SimPlan{std::nullopt, kExitUsage};
  const std::string& name = source->name;
  std::string bytes;
  bool too_large = false;
  if (source->text) {
    bytes = *source->text;
  } else if (!BeginsAsXml(path)) {
    if (Status read =
            ReadFileBytes(path, kMaxBinaryPlanBytes + kSignatureTrailerBytes,
                          bytes, too_large);
        !read.ok()) {
      io.err << "error: " << read.message() << '\n';
      return SimPlan{std::nullopt, kExitUsage};
    }
  }
  const bool binary =
      !too_large &&
      bytes.size() <= kMaxBinaryPlanBytes + kSignatureTrailerBytes &&
      LooksLikeBinaryPlan(bytes);
  if (!binary && !trusted->empty()) {
    io.err << "error: --trust needs a signed binary plan (.bpl), and '" << name
           << "' is not one\n";
    return SimPlan{std::nullopt, kExitUsage};
  }
  DiagnosticList list;
  ErrorCounter counter(list);
  std::optional<Plan> plan;
  bool linted = false;
  if (binary) {
    plan = CheckBinaryPlanFile(std::move(bytes), name, *trusted, counter).plan;
  } else if (source->text) {
    plan = ParsePlan(*source->text, name, schema::ValidatingOptions(), counter);
  } else {
    // On a big plan the linter runs while the schema validation is still
    // going, as for lint and compile (LoadPlanFileThen).
    LoadResult loaded =
        LoadPlanFileThen(path, schema::ValidatingOptions(), counter,
                         [](const Plan& built, DiagnosticSink& sink) {
                           (void)lint::Lint(built, lint::LintOptions{}, sink);
                         });
    if (!loaded.status.ok()) {
      io.err << "error: " << loaded.status.message() << '\n';
      return SimPlan{std::nullopt, kExitUsage};
    }
    plan = std::move(loaded.plan);
    linted = loaded.then_ran;
  }
  if (plan && counter.errors() == 0 && !linted) {
    (void)lint::Lint(*plan, lint::LintOptions{}, counter);
  }
  if (!plan || counter.errors() > 0) {
    return Refuse(name, list.Take(), io,
                  source->text ? &*source->text : nullptr);
  }
  return SimPlan{std::move(plan), kExitOk};
}

void AddTrustOption(CLI::App& app, std::vector<std::string>& trust) {
  app.add_option("--trust", trust,
                 "require a binary plan signed by this Ed25519 public key "
                 "(from `biimaps keygen`; repeat for several trusted keys): "
                 "an XML, unsigned or wrongly signed plan is refused")
      ->type_name("NAME.pub")
      ->allow_extra_args(false);
}

namespace {

const std::vector<std::string> kSystems = {"biimaps", "biimaps-2x", "stoplight",
                                           "biimaps-opt"};

}  // namespace

void AddSystemOption(CLI::App& app, std::string& system) {
  app.add_option("--system", system, "coordination system")
      ->check(CLI::IsMember(kSystems))
      ->capture_default_str();
}

void AddVehiclesOption(CLI::App& app, uint32_t& vehicles) {
  app.add_option("--vehicles", vehicles,
                 "take the first N vehicles of the plan's fleet (default: all)")
      ->type_name("N");
}

void AddCommOption(CLI::App& app, double& comm) {
  app.add_option("--comm", comm,
                 "chance that each receiver hears each status frame")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->type_name("P");
}

void ApplyRunOptions(const std::string& system, uint32_t vehicles, double comm,
                     const Plan& plan, executor::sim::SimConfig& config) {
  config.system = *executor::sim::ParseSystem(system);
  config.vehicles =
      vehicles == 0 ? static_cast<uint32_t>(plan.fleet.size()) : vehicles;
  config.comm = comm;
}

void AddGridOptions(CLI::App& app, std::vector<std::string>& systems,
                    std::vector<uint32_t>& vehicles, std::vector<double>& comms,
                    uint32_t& trials, const std::string& fleet,
                    const std::string& cell) {
  app.add_option("--systems", systems, "coordination systems to compare")
      ->delimiter(',')
      ->check(CLI::IsMember(kSystems))
      ->capture_default_str();
  app.add_option("--vehicles", vehicles,
                 "fleet sizes (the first N vehicles of " + fleet + " fleet)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--comm", comms, "communication success levels")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--trials", trials, "trials per " + cell)
      ->check(CLI::Range(1u, 1000000u))
      ->capture_default_str();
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
