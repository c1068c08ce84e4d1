// SPDX-License-Identifier: Apache-2.0
// `biimaps sim PLAN --system biimaps|biimaps-2x|stoplight --vehicles N
//  --comm P --seed K [--log FILE [--log-format lines|columns] [--start T]
//  [--no-status-lines]] [--format text|json] [--script FILE]
//  [--print-script]`: one simulated mission (docs/experiment.md) and its
// scores. The expected time that t compares against is the biimaps time at
// 100 % comms for the same seed and fleet (one run more, unless this is
// that run); undefined when that run hit the time limit.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/adversary_options.h"
#include "cli/command.h"
#include "cli/sim_plan_io.h"
#include "cli/sim_track_io.h"
#include "cli/stoplight_script_io.h"
#include "compiler/atomic_file.h"
#include "compiler/spelling.h"
#include "executor/sim/simulation.h"
#include "map/replay.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

using executor::sim::RunResult;
using executor::sim::Scores;
using executor::sim::SimConfig;

struct SimCommandOptions {
  std::string plan;
  std::string stdin_name;  // --stdin-filename
  std::string system = "biimaps";
  uint32_t vehicles = 0;
  double comm = 1.0;
  uint64_t seed = 1;
  std::string log;
  std::string log_format = "lines";
  std::string start;  // YYYY-MM-DDTHH:MM:SS
  bool no_status_lines = false;
  std::string format = "text";
  std::string leak;  // VEHICLE@SECONDS
  SimWorldOptions world;
  std::string script;  // the stoplight script, docs/stoplight.md
  bool print_script = false;
  std::vector<std::string> trust;  // --trust: public key files
  AdversaryOptions adversary;      // --fleet-key, --spoof, --replay-attack
  std::string track;               // --track FILE.geojson
  std::string replay;              // FILE.svg or FILE.html (map/replay.h)
};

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

// "0.2133", "0.2133 (at most: ...)" or "undefined (...)".
std::string Bounded(const std::optional<double>& value, int precision,
                    bool timed_out) {
  if (!value) {
    return "undefined (no expected time: the biimaps run at 100% comms hit "
           "the time limit)";
  }
  return fmt::format("{:.{}f}{}", *value, precision,
                     timed_out ? " (at most: the run hit the time limit)" : "");
}

void PrintText(const Plan& plan, const SimConfig& c, const RunResult& run,
               std::optional<double> expected, const Scores& s,
               std::ostream& out) {
  out << fmt::format("plan '{}': {}, {} vehicles, comm {:.2f}, seed {}\n",
                     plan.name, executor::sim::SystemName(c.system), c.vehicles,
                     c.comm, c.seed);
  out << fmt::format(
      "time_s      {:.1f}{} (expected {}: biimaps at 100% "
      "comms, same seed)\n",
      run.time_s, run.timed_out ? " (time limit: the mission did not end)" : "",
      expected ? fmt::format("{:.1f}", *expected) : std::string("undefined"));
  out << fmt::format("t           {}\n", Bounded(s.t, 4, run.timed_out));
  out << fmt::format("r           {:.4f} ({} of {} achieved goals only once)\n",
                     s.r, run.achieved - run.redundant, run.achieved);
  out << fmt::format("m           {:.4f} ({} of {} goals achieved)\n", s.m,
                     run.achieved, run.goals);
  out << fmt::format("x           {:.4f} ({} of {} mines found)\n", s.x,
                     run.mines_found, run.mines);
  out << fmt::format("efficiency  {}\n",
                     Bounded(s.efficiency, 2, run.timed_out));
  out << fmt::format("frames      {} sent, {} received, largest {} bytes\n",
                     run.channel.frames_sent, run.channel.frames_received,
                     run.channel.max_frame_bytes);
  out << fmt::format("beliefs     {} predictions, {} rolled back\n",
                     run.predictions, run.rollbacks);
  out << AdversaryText(c, run);
}

using Json = nlohmann::ordered_json;

// `value` rounded to `decimals` places as the text report rounds it (the
// double nearest fmt's fixed-point text), so both reports agree; JSON
// prints it without trailing zeros. null when undefined.
Json Rounded(std::optional<double> value, int decimals) {
  if (!value) return nullptr;
  const std::string text = fmt::format("{:.{}f}", *value, decimals);
  double rounded = 0;
  std::from_chars(text.data(), text.data() + text.size(), rounded);
  return rounded;
}

void PrintJson(const Plan& plan, const SimConfig& c, const RunResult& run,
               std::optional<double> expected, const Scores& s,
               std::ostream& out) {
  Json doc;
  doc["plan"] = plan.name;
  doc["system"] = executor::sim::SystemName(c.system);
  doc["vehicles"] = c.vehicles;
  doc["comm"] = Rounded(c.comm, 2);
  doc["seed"] = c.seed;
  doc["time_s"] = Rounded(run.time_s, 1);
  doc["expected_time_s"] = Rounded(expected, 1);
  doc["timed_out"] = run.timed_out;
  doc["t"] = Rounded(s.t, 4);
  doc["r"] = Rounded(s.r, 4);
  doc["m"] = Rounded(s.m, 4);
  doc["x"] = Rounded(s.x, 4);
  doc["efficiency"] = Rounded(s.efficiency, 2);
  doc["goals"] = run.goals;
  doc["achieved"] = run.achieved;
  doc["redundant"] = run.redundant;
  doc["mines"] = run.mines;
  doc["mines_found"] = run.mines_found;
  doc["frames_sent"] = run.channel.frames_sent;
  doc["frames_received"] = run.channel.frames_received;
  doc["max_frame_bytes"] = run.channel.max_frame_bytes;
  doc["predictions"] = run.predictions;
  doc["rollbacks"] = run.rollbacks;
  AddAdversaryJson(c, run, doc);
  out << doc.dump(2, ' ', false, Json::error_handler_t::replace) << '\n';
}

// The run's configuration from the options; nullopt after printing why
// an option is wrong.
std::optional<SimConfig> ConfigFor(const SimCommandOptions& o, const Plan& plan,
                                   const Io& io) {
  SimConfig c;
  ApplyRunOptions(o.system, o.vehicles, o.comm, plan, c);
  c.seed = o.seed;
  if (!o.leak.empty() && !(c.leak = ParseLeak(o.leak, plan))) {
    ClosestName closest(o.leak.substr(0, o.leak.rfind('@')));
    for (const Vehicle& vehicle : plan.fleet) closest.Consider(vehicle.name);
    io.err << "error: --leak wants VEHICLE@SECONDS with a vehicle of the "
              "plan's fleet (name or index), got '"
           << o.leak << "'";
    if (!closest.best().empty()) io.err << "; " << closest.DidYouMean();
    io.err << '\n';
    return std::nullopt;
  }
  if (!ApplySimWorldOptions(o.world, plan, c, io)) return std::nullopt;
  if (!ApplyAdversaryOptions(o.adversary, c, io)) return std::nullopt;
  if (!o.track.empty()) c.track_period_s = kTrackPeriodS;
  return c;
}

// The timeline's layout from the options; nullopt after printing why.
std::optional<executor::sim::TimelineOptions> TimelineFor(
    const SimCommandOptions& o, const Io& io) {
  executor::sim::TimelineOptions t;
  if (o.log.empty() &&
      (o.log_format != "lines" || !o.start.empty() || o.no_status_lines)) {
    io.err << "error: --log-format, --start and --no-status-lines lay out the "
              "timeline: give --log FILE too\n";
    return std::nullopt;
  }
  t.format = o.log_format == "columns" ? executor::sim::TimelineFormat::kColumns
                                       : executor::sim::TimelineFormat::kLines;
  t.status_lines = !o.no_status_lines;
  if (!o.start.empty() &&
      !(t.start_s = executor::sim::ParseStartTime(o.start))) {
    io.err << "error: --start wants a date and time YYYY-MM-DDTHH:MM:SS "
              "(1970 or later), got '"
           << o.start << "'\n";
    return std::nullopt;
  }
  return t;
}

int RunSim(const SimCommandOptions& o, const Io& io) {
  SimPlan loaded = LoadSimPlan(o.plan, o.trust, io, o.stdin_name);
  if (!loaded.plan) return loaded.exit_code;
  const Plan& plan = *loaded.plan;
  std::optional<SimConfig> c = ConfigFor(o, plan, io);
  const auto timeline = TimelineFor(o, io);
  if (!c || !timeline) return kExitUsage;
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
  StatusOr<RunResult> run = executor::sim::Simulate(
      plan, *c, *timeline, o.log.empty() ? nullptr : &log);
  if (!run.ok()) {
    io.err << "error: cannot simulate '"
           << (IsStdinArgument(o.plan) ? o.stdin_name : o.plan)
           << "': " << run.status().message() << '\n';
    return kExitUsage;
  }
  if (!run->invariant_violation.empty()) {
    io.err << "error: " << report::EscapeControls(run->invariant_violation)
           << '\n';
    return kExitFindings;
  }
  RunResult reference = *run;
  if (c->system != executor::sim::System::kBiimaps || c->comm != 1.0 ||
      c->spoof > 0 || c->replay > 0) {
    reference = executor::sim::Simulate(
                    plan, executor::sim::ReferenceConfig(*c), nullptr)
                    .value_or(*run);
  }
  // A reference that hit the time limit has no time to compare against.
  const std::optional<double> expected =
      reference.timed_out ? std::nullopt
                          : std::optional<double>(reference.time_s);
  // Names come from the plan: no control character of theirs reaches a
  // terminal (docs/security.md).
  const std::string timeline_text = report::EscapeControlsByLine(log.str());
  if (o.log == "-") {
    io.out << timeline_text;
  } else if (!o.log.empty()) {
    if (Status failure = WriteFileAtomically(o.log, timeline_text);
        !failure.ok()) {
      io.err << "error: " << failure.message() << '\n';
      return kExitUsage;
    }
  }
  if (int rc = WriteTrackFile(o.track, plan, *run, io)) return rc;
  if (auto failure = o.replay.empty()
                         ? std::nullopt
                         : map::WriteReplayFile(plan, *c, o.replay)) {
    io.err << "error: " << *failure << '\n';
    return kExitUsage;
  }
  const Scores scores = executor::sim::Score(*run, expected);
  if (o.format == "json") {
    PrintJson(plan, *c, *run, expected, scores, io.out);
  } else {
    std::ostringstream text;
    PrintText(plan, *c, *run, expected, scores, text);
    io.out << report::EscapeControlsByLine(text.str());
  }
  return kExitOk;
}

}  // namespace

RunFn SetupSim(CLI::App& sub) {
  auto o = std::make_shared<SimCommandOptions>();
  sub.add_option("plan", o->plan,
                 "plan to run (XML or compiled .bpl); - reads it from "
                 "standard input")
      ->required()
      ->type_name("PLAN");
  AddStdinFilenameOption(sub, o->stdin_name);
  AddSystemOption(sub, o->system);
  AddVehiclesOption(sub, o->vehicles);
  AddCommOption(sub, o->comm);
  sub.add_option("--seed", o->seed, "seed of the run (mines, losses, noise)")
      ->capture_default_str()
      ->type_name("K");
  sub.add_option("--log", o->log,
                 "write the timeline (as the paper's Figure 11) to FILE, or "
                 "'-' for stdout")
      ->type_name("FILE");
  sub.add_option("--log-format", o->log_format,
                 "timeline layout: one line per event, or a time column and "
                 "one column per vehicle")
      ->check(CLI::IsMember({"lines", "columns"}))
      ->capture_default_str();
  sub.add_option("--start", o->start,
                 "clock time of mission time 0: stamps become "
                 "[YYYY-MM-DD hh:mm:ss]")
      ->type_name("YYYY-MM-DDTHH:MM:SS");
  sub.add_flag("--no-status-lines", o->no_status_lines,
               "leave the 'Got a status update from' lines out of the "
               "timeline");
  sub.add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  sub.add_option("--leak", o->leak,
                 "inject a leak on one vehicle (name or fleet index) at a time")
      ->type_name("VEHICLE@SECONDS");
  AddSimWorldOptions(sub, o->world);
  AddTrustOption(sub, o->trust);
  AddAdversaryOptions(sub, o->adversary);
  sub.add_option("--script", o->script,
                 "run this stoplight script (docs/stoplight.md) instead of "
                 "the default rule's")
      ->type_name("FILE");
  sub.add_flag("--print-script", o->print_script,
               "print the stoplight script the run would use, and stop");
  AddTrackOption(sub, o->track);
  sub.add_option("--replay", o->replay,
                 "draw the run on the plan's map: FILE.svg, or FILE.html "
                 "with a time slider")
      ->type_name("FILE");
  return [o](const Io& io) { return RunSim(*o, io); };
}

}  // namespace biimaps::cli
