// `biimaps sim PLAN --system biimaps|biimaps-2x|stoplight --vehicles N
//  --comm P --seed K [--log FILE] [--format text|json] [--script FILE]
//  [--print-script]`: one simulated
// mission (docs/experiment.md) and its scores. The expected time that t
// compares against is the biimaps time at 100 % comms for the same seed
// and fleet (one run more, unless this is that run).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <memory>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/sim_plan_io.h"
#include "cli/stoplight_script_io.h"
#include "compiler/atomic_file.h"
#include "executor/sim/simulation.h"

namespace biimaps::cli {
namespace {

using executor::sim::RunResult;
using executor::sim::Scores;
using executor::sim::SimConfig;

struct SimCommandOptions {
  std::string plan;
  std::string system = "biimaps";
  uint32_t vehicles = 0;
  double comm = 1.0;
  uint64_t seed = 1;
  std::string log;
  std::string format = "text";
  uint32_t mines = 6;
  std::string leak;  // VEHICLE@SECONDS
  double max_time = 6 * 3600;
  std::vector<std::string> world;     // NAME=VALUE
  std::vector<std::string> messages;  // TYPE[/SOURCE]@SECONDS
  std::string script;                 // the stoplight script, docs/stoplight.md
  bool print_script = false;
};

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
  if (ec != std::errc() || ptr != value.data() + value.size()) {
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
  if (ec != std::errc() || ptr != end || !(m.time_s >= 0) || m.type.empty()) {
    return std::nullopt;
  }
  return m;
}

// "Nessie III@600" or "2@600": the vehicle by name or fleet index.
std::optional<executor::sim::LeakEvent> ParseLeak(const std::string& text,
                                                  const Plan& plan) {
  const size_t at = text.rfind('@');
  if (at == std::string::npos) return std::nullopt;
  const std::string who = text.substr(0, at);
  double time = 0;
  const char* begin = text.data() + at + 1;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(begin, end, time);
  if (ec != std::errc() || ptr != end || !(time >= 0)) return std::nullopt;
  for (uint32_t v = 0; v < plan.fleet.size(); ++v) {
    if (plan.fleet[v].name == who || std::to_string(v) == who) {
      return executor::sim::LeakEvent{v, time};
    }
  }
  return std::nullopt;
}

void PrintText(const Plan& plan, const SimConfig& c, const RunResult& run,
               double expected, const Scores& s, std::ostream& out) {
  out << fmt::format("plan '{}': {}, {} vehicles, comm {:.2f}, seed {}\n",
                     plan.name, executor::sim::SystemName(c.system), c.vehicles,
                     c.comm, c.seed);
  out << fmt::format(
      "time_s      {:.1f}{} (expected {:.1f}: biimaps at 100% "
      "comms, same seed)\n",
      run.time_s, run.timed_out ? " (time limit)" : "", expected);
  out << fmt::format("t           {:.4f}\n", s.t);
  out << fmt::format("r           {:.4f} ({} of {} achieved goals only once)\n",
                     s.r, run.achieved - run.redundant, run.achieved);
  out << fmt::format("m           {:.4f} ({} of {} goals achieved)\n", s.m,
                     run.achieved, run.goals);
  out << fmt::format("x           {:.4f} ({} of {} mines found)\n", s.x,
                     run.mines_found, run.mines);
  out << fmt::format("efficiency  {:.2f}\n", s.efficiency);
  out << fmt::format("frames      {} sent, {} received, largest {} bytes\n",
                     run.channel.frames_sent, run.channel.frames_received,
                     run.channel.max_frame_bytes);
  out << fmt::format("beliefs     {} predictions, {} rolled back\n",
                     run.predictions, run.rollbacks);
}

void PrintJson(const Plan& plan, const SimConfig& c, const RunResult& run,
               double expected, const Scores& s, std::ostream& out) {
  out << "{\n";
  out << fmt::format("  \"plan\": {},\n", JsonString(plan.name));
  out << fmt::format("  \"system\": \"{}\",\n",
                     executor::sim::SystemName(c.system));
  out << fmt::format(
      "  \"vehicles\": {},\n  \"comm\": {:.2f},\n  \"seed\": {},\n", c.vehicles,
      c.comm, c.seed);
  out << fmt::format("  \"time_s\": {:.1f},\n  \"expected_time_s\": {:.1f},\n",
                     run.time_s, expected);
  out << fmt::format("  \"timed_out\": {},\n", run.timed_out);
  out << fmt::format(
      "  \"t\": {:.4f},\n  \"r\": {:.4f},\n  \"m\": {:.4f},\n  \"x\": "
      "{:.4f},\n",
      s.t, s.r, s.m, s.x);
  out << fmt::format("  \"efficiency\": {:.2f},\n", s.efficiency);
  out << fmt::format(
      "  \"goals\": {},\n  \"achieved\": {},\n  \"redundant\": {},\n",
      run.goals, run.achieved, run.redundant);
  out << fmt::format("  \"mines\": {},\n  \"mines_found\": {},\n", run.mines,
                     run.mines_found);
  out << fmt::format(
      "  \"frames_sent\": {},\n  \"frames_received\": {},\n"
      "  \"max_frame_bytes\": {},\n",
      run.channel.frames_sent, run.channel.frames_received,
      run.channel.max_frame_bytes);
  out << fmt::format("  \"predictions\": {},\n  \"rollbacks\": {}\n}}\n",
                     run.predictions, run.rollbacks);
}

// The run's configuration from the options; nullopt after printing why
// an option is wrong.
std::optional<SimConfig> ConfigFor(const SimCommandOptions& o, const Plan& plan,
                                   const Io& io) {
  SimConfig c;
  c.system = *executor::sim::ParseSystem(o.system);  // checked by CLI11
  c.vehicles =
      o.vehicles == 0 ? static_cast<uint32_t>(plan.fleet.size()) : o.vehicles;
  c.comm = o.comm;
  c.seed = o.seed;
  c.mines = o.mines;
  c.max_time_s = o.max_time;
  if (!o.leak.empty() && !(c.leak = ParseLeak(o.leak, plan))) {
    io.err << "error: --leak wants VEHICLE@SECONDS with a vehicle of the "
              "plan's fleet (name or index), got '"
           << o.leak << "'\n";
    return std::nullopt;
  }
  for (const std::string& w : o.world) {
    auto setting = ParseWorld(w, plan);
    if (!setting) {
      io.err << "error: --world wants NAME=VALUE with a world variable of the "
                "plan, got '"
             << w << "'\n";
      return std::nullopt;
    }
    c.world.push_back(*setting);
  }
  for (const std::string& m : o.messages) {
    auto message = ParseMessage(m);
    if (!message) {
      io.err << "error: --message wants TYPE[/SOURCE]@SECONDS, got '" << m
             << "'\n";
      return std::nullopt;
    }
    c.messages.push_back(*message);
  }
  return c;
}

int RunSim(const SimCommandOptions& o, const Io& io) {
  SimPlan loaded = LoadSimPlan(o.plan, io);
  if (!loaded.plan) return loaded.exit_code;
  const Plan& plan = *loaded.plan;
  std::optional<SimConfig> c = ConfigFor(o, plan, io);
  if (!c) return kExitUsage;
  // The stoplight script (docs/stoplight.md): the user's, or the default
  // rule's; --print-script shows it instead of running it.
  LoadedScripts scripts;
  if (!o.script.empty() || o.print_script) {
    if (c->system != executor::sim::System::kStoplight) {
      io.err << "error: --script and --print-script are for --system "
                "stoplight\n";
      return kExitUsage;
    }
    if (!o.script.empty()) {
      scripts = LoadStoplightScripts({o.script}, plan, o.vehicles, io);
      if (scripts.exit_code != kExitOk) return scripts.exit_code;
      c->vehicles = static_cast<uint32_t>(scripts.scripts[0].vehicles.size());
      c->stoplight_scripts = &scripts.scripts;
    }
    if (o.print_script) {
      io.out << executor::sim::WriteStoplightScript(
          plan, scripts.scripts.empty()
                    ? executor::sim::DefaultStoplightScript(plan, c->vehicles)
                    : scripts.scripts[0]);
      return kExitOk;
    }
  }
  std::ostringstream log;
  std::string error;
  std::optional<RunResult> run =
      executor::sim::Simulate(plan, *c, o.log.empty() ? nullptr : &log, &error);
  if (!run) {
    io.err << "error: cannot simulate '" << o.plan << "': " << error << '\n';
    return kExitUsage;
  }
  double expected = run->time_s;
  if (c->system != executor::sim::System::kBiimaps || c->comm != 1.0) {
    SimConfig reference = *c;  // the same run, as biimaps at 100 % comms
    reference.system = executor::sim::System::kBiimaps;
    reference.comm = 1.0;
    expected = executor::sim::Simulate(plan, reference, nullptr, &error)
                   .value_or(*run)
                   .time_s;
  }
  if (o.log == "-") {
    io.out << log.str();
  } else if (!o.log.empty()) {
    if (auto failure = WriteFileAtomically(o.log, log.str())) {
      io.err << "error: " << failure->message << '\n';
      return kExitUsage;
    }
  }
  const Scores scores = executor::sim::Score(*run, expected);
  if (o.format == "json") {
    PrintJson(plan, *c, *run, expected, scores, io.out);
  } else {
    PrintText(plan, *c, *run, expected, scores, io.out);
  }
  return kExitOk;
}

}  // namespace

RunFn SetupSim(CLI::App& sub) {
  auto o = std::make_shared<SimCommandOptions>();
  sub.add_option("plan", o->plan, "plan to run (XML or compiled .bpl)")
      ->required()
      ->type_name("PLAN");
  sub.add_option("--system", o->system, "coordination system")
      ->check(CLI::IsMember({"biimaps", "biimaps-2x", "stoplight"}))
      ->capture_default_str();
  sub.add_option("--vehicles", o->vehicles,
                 "take the first N vehicles of the plan's fleet (default: all)")
      ->type_name("N");
  sub.add_option("--comm", o->comm,
                 "chance that each receiver hears each status frame")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->type_name("P");
  sub.add_option("--seed", o->seed, "seed of the run (mines, losses, noise)")
      ->capture_default_str()
      ->type_name("K");
  sub.add_option("--log", o->log,
                 "write the timeline (as the paper's Figure 11) to FILE, or "
                 "'-' for stdout")
      ->type_name("FILE");
  sub.add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub.add_option("--mines", o->mines, "mines placed in the survey area")
      ->capture_default_str()
      ->type_name("N");
  sub.add_option("--leak", o->leak,
                 "inject a leak on one vehicle (name or fleet index) at a time")
      ->type_name("VEHICLE@SECONDS");
  sub.add_option("--world", o->world,
                 "hold a world variable the simulator does not model at a "
                 "value (repeatable)")
      ->type_name("NAME=VALUE");
  sub.add_option("--message", o->messages,
                 "deliver a module's message to every vehicle at a time "
                 "(repeatable)")
      ->type_name("TYPE[/SOURCE]@SECONDS");
  sub.add_option("--script", o->script,
                 "run this stoplight script (docs/stoplight.md) instead of "
                 "the default rule's")
      ->type_name("FILE");
  sub.add_flag("--print-script", o->print_script,
               "print the stoplight script the run would use, and stop");
  sub.add_option("--max-time", o->max_time, "time limit of the mission")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->type_name("SECONDS");
  return [o](const Io& io) { return RunSim(*o, io); };
}

}  // namespace biimaps::cli
