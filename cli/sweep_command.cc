// SPDX-License-Identifier: Apache-2.0
// `biimaps sweep PLAN --systems ... --vehicles 2,3,4 --comm 1.0,...,0.1
//  --trials K --seed S -o results.csv [--plot chart.svg] [--jobs J]
//  [--shard I/N] [--script FILE...]`: the paper's experiment
//  (docs/experiment.md). The CSV
// is the same bytes whatever --jobs is; shards 0..N-1 concatenated in
// order are the CSV of the whole sweep (only shard 0 writes the header).
// `--from results.csv --plot chart.svg` draws the chart of an existing
// CSV (e.g. concatenated shards) without simulating. A shard's output
// starts with the line of a part (executor/sim/sweep_parts.h);
// `--merge PART... -o CSV` checks and joins the parts into the CSV of the
// whole sweep, and `--emit-slurm DIR --shards N` writes the Slurm job
// array that runs them (cli/slurm_array.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/adversary_options.h"
#include "cli/command.h"
#include "cli/sim_plan_io.h"
#include "cli/slurm_array.h"
#include "cli/stoplight_script_io.h"
#include "compiler/atomic_file.h"
#include "compiler/xml_frontend.h"
#include "executor/sim/chart.h"
#include "executor/sim/sweep.h"
#include "executor/sim/sweep_parts.h"

namespace biimaps::cli {
namespace {

using executor::sim::Shard;
using executor::sim::SweepSpec;

struct SweepCommandOptions {
  std::string plan;
  std::vector<std::string> systems = {"biimaps", "biimaps-2x", "stoplight"};
  std::vector<uint32_t> vehicles = {2, 3, 4};
  std::vector<double> comms = {1.0, 0.9, 0.8, 0.7, 0.6,
                               0.5, 0.4, 0.3, 0.2, 0.1};
  uint32_t trials = 10;
  uint64_t seed = 1;
  std::string output;  // empty: stdout
  std::string plot;
  unsigned jobs = 0;
  std::string shard = "0/1";
  bool sharded = false;  // --shard given: the output is a part
  std::string from;
  std::vector<std::string> merge;    // parts to merge
  std::string emit_slurm;            // directory of the job array
  uint32_t shards = 0;               // its task count
  SimWorldOptions world;             // applied to every run
  std::vector<std::string> scripts;  // stoplight scripts, docs/stoplight.md
  std::vector<std::string> trust;    // --trust: public key files
  AdversaryOptions adversary;        // --fleet-key, --spoof, --replay-attack
};

std::optional<Shard> ParseShard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos) return std::nullopt;
  Shard shard;
  auto parse = [](std::string_view s, uint32_t& v) {
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && p == s.data() + s.size();
  };
  if (!parse(std::string_view(text).substr(0, slash), shard.index) ||
      !parse(std::string_view(text).substr(slash + 1), shard.count) ||
      shard.count == 0 || shard.index >= shard.count) {
    return std::nullopt;
  }
  return shard;
}

// "[=========>          ] 450/900 runs" on stderr, redrawn in place.
void DrawProgress(size_t done, size_t total, std::ostream& err) {
  constexpr size_t kWidth = 30;
  const size_t filled = total == 0 ? kWidth : done * kWidth / total;
  std::string bar(filled, '=');
  if (filled < kWidth) bar += '>' + std::string(kWidth - filled - 1, ' ');
  err << fmt::format("\r[{}] {}/{} runs", bar, done, total) << std::flush;
}

int SweepUsage(const std::string& message, const Io& io) {
  io.err << "error: " << message << '\n';
  return kExitUsage;
}

int WriteOut(const std::string& path, const std::string& bytes, const Io& io) {
  if (Status error = WriteFileAtomically(path, bytes); !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}

int PlotFromCsv(const SweepCommandOptions& o, const Io& io) {
  std::string csv;
  bool too_large = false;
  if (Status error = ReadFileBytes(o.from, 1ull << 30, csv, too_large);
      !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  size_t undefined = 0;
  auto points = executor::sim::ParseSweepCsv(csv, &undefined);
  if (!points.ok()) {
    io.err << "error: " << o.from << ": " << points.status().message() << '\n';
    return kExitFindings;
  }
  if (undefined > 0) {
    io.err << fmt::format(
        "note: {}: {} rows have no efficiency (undefined) and are not "
        "plotted\n",
        o.from, undefined);
  }
  return WriteOut(o.plot,
                  executor::sim::EfficiencyChartSvg(*points, "Efficiency"), io);
}

SweepSpec SpecFor(const SweepCommandOptions& o) {
  SweepSpec spec;  // the world options are applied by the caller
  for (const std::string& s : o.systems) {
    spec.systems.push_back(*executor::sim::ParseSystem(s));  // checked by CLI11
  }
  spec.vehicles = o.vehicles;
  spec.comms = o.comms;
  spec.trials = o.trials;
  spec.seed = o.seed;
  return spec;
}

// What the CSV's reader must not miss, on stderr (nothing when every run
// ended in time): runs that hit the time limit, and fleet sizes whose
// t and efficiency are undefined.
void ReportLimits(const executor::sim::SweepSummary& s, double max_time,
                  const Io& io) {
  if (s.timed_out > 0) {
    io.err << fmt::format(
        "note: {} of {} runs hit the time limit ({:g} s; timed_out = 1): "
        "their t and efficiency, where defined, are upper bounds\n",
        s.timed_out, s.runs, max_time);
  }
  for (uint32_t n : s.no_reference) {
    io.err << fmt::format(
        "note: no biimaps run at 100% comms with {} vehicles finished: t and "
        "efficiency are undefined (empty) for {} vehicles\n",
        n, n);
  }
}

// The sweep's own options as arguments, the same for every shard: what
// the Slurm tasks run after the plan, and (with the plan's and scripts'
// bytes in place of their paths) what a part's grid fingerprint covers.
std::vector<std::string> GridArgs(const SweepCommandOptions& o) {
  auto join = [](const auto& values) {
    std::string text;
    for (const auto& v : values) {
      text += (text.empty() ? "" : ",") + fmt::format("{}", v);
    }
    return text;
  };
  std::vector<std::string> args = {
      "--systems",  join(o.systems),
      "--vehicles", join(o.vehicles),
      "--comm",     join(o.comms),
      "--trials",   std::to_string(o.trials),
      "--seed",     std::to_string(o.seed),
      "--mines",    std::to_string(o.world.mines),
      "--max-time", fmt::format("{}", o.world.max_time)};
  // --name=VALUE: a value may start with '-'.
  for (const std::string& w : o.world.world) args.push_back("--world=" + w);
  for (const std::string& m : o.world.messages) {
    args.push_back("--message=" + m);
  }
  if (o.world.check_invariants) args.emplace_back("--check-invariants");
  if (o.world.comm_restore >= 0) {
    args.push_back(fmt::format("--comm-restore-at={}", o.world.comm_restore));
  }
  for (std::string& a : AdversaryArgs(o.adversary)) args.push_back(a);
  return args;
}

// The fingerprint of the sweep: its options and the bytes of its plan and
// scripts (not their paths, which differ between hosts). nullopt after
// saying why when a file cannot be read.
std::optional<uint64_t> GridFingerprint(const SweepCommandOptions& o,
                                        const Io& io) {
  std::string text;
  for (const std::string& arg : GridArgs(o)) text += arg + '\0';
  std::vector<std::string> files = {o.plan};
  files.insert(files.end(), o.scripts.begin(), o.scripts.end());
  for (const std::string& file : files) {
    std::string bytes;
    bool too_large = false;
    if (Status error = ReadFileBytes(file, 1ull << 30, bytes, too_large);
        !error.ok()) {
      io.err << "error: " << error.message() << '\n';
      return std::nullopt;
    }
    text += fmt::format("file {}", bytes.size()) + '\0' + bytes;
  }
  return executor::sim::Fingerprint(text);
}

// The CSV (header only in shard 0, after the part line `part`, if any) to
// -o or stdout, the chart to --plot.
int WriteResults(const SweepCommandOptions& o, const Plan& plan, Shard shard,
                 const std::string& part,
                 const std::vector<executor::sim::SweepRow>& rows,
                 const Io& io) {
  std::string csv = part;
  if (shard.index == 0) {
    csv += std::string(executor::sim::kSweepCsvHeader) + '\n';
  }
  for (const auto& row : rows) csv += executor::sim::SweepCsvLine(row);
  if (o.output.empty()) {
    io.out << csv;
  } else if (int rc = WriteOut(o.output, csv, io); rc != kExitOk) {
    return rc;
  }
  if (o.plot.empty()) return kExitOk;
  const std::string title =
      fmt::format("{} - efficiency ({} trials)", plan.name, o.trials);
  return WriteOut(
      o.plot,
      executor::sim::EfficiencyChartSvg(executor::sim::PointsOf(rows), title),
      io);
}

// The plan, spec and scripts of a sweep, checked. Filled in place: the
// spec points at the scripts.
struct PreparedSweep {
  SimPlan loaded;
  SweepSpec spec;
  LoadedScripts scripts;
};

int PrepareSweep(const SweepCommandOptions& o, PreparedSweep& p, const Io& io) {
  p.loaded = LoadSimPlan(o.plan, o.trust, io);
  if (!p.loaded.plan) return p.loaded.exit_code;
  p.spec = SpecFor(o);
  if (!ApplySimWorldOptions(o.world, *p.loaded.plan, p.spec.base, io) ||
      !ApplyAdversaryOptions(o.adversary, p.spec.base, io)) {
    return kExitUsage;
  }
  // Stoplight scripts, one per fleet size; other sizes run the default.
  p.scripts = LoadStoplightScripts(o.scripts, *p.loaded.plan, 0, io);
  if (p.scripts.exit_code != kExitOk) return p.scripts.exit_code;
  if (!o.scripts.empty() &&
      std::count(o.systems.begin(), o.systems.end(), "stoplight") == 0) {
    io.err << "error: --script is for the stoplight system\n";
    return kExitUsage;
  }
  for (const auto& script : p.scripts.scripts) {
    if (std::count(o.vehicles.begin(), o.vehicles.end(),
                   script.vehicles.size()) == 0) {
      io.err << "error: a --script is for " << script.vehicles.size()
             << " vehicles, which --vehicles does not sweep\n";
      return kExitUsage;
    }
  }
  p.spec.base.stoplight_scripts = &p.scripts.scripts;
  return kExitOk;
}

// The part line of `shard`, or "" when the output is not a part.
std::optional<std::string> PartLineFor(const SweepCommandOptions& o,
                                       const SweepSpec& spec, Shard shard,
                                       const Io& io) {
  if (!o.sharded) return std::string();
  const std::optional<uint64_t> grid = GridFingerprint(o, io);
  if (!grid) return std::nullopt;
  const auto [first, last] = executor::sim::ShardRange(spec, shard);
  return executor::sim::PartLine(
      {shard, first, last, executor::sim::RowCount(spec), *grid});
}

int SimulateSweep(const SweepCommandOptions& o, const Io& io) {
  const std::optional<Shard> shard = ParseShard(o.shard);
  if (!shard) {
    io.err << "error: --shard wants I/N with 0 <= I < N, got '" << o.shard
           << "'\n";
    return kExitUsage;
  }
  PreparedSweep p;
  if (int rc = PrepareSweep(o, p, io); rc != kExitOk) return rc;
  const std::optional<std::string> part = PartLineFor(o, p.spec, *shard, io);
  if (!part) return kExitUsage;
  executor::sim::SweepProgress progress;
  if (io.tty) {
    progress = [&io](size_t done, size_t total) {
      DrawProgress(done, total, io.err);
    };
  }
  auto rows =
      executor::sim::RunSweep(*p.loaded.plan, p.spec, *shard, o.jobs, progress);
  if (io.tty) io.err << '\n';
  if (!rows.ok()) {
    io.err << "error: cannot simulate '" << o.plan
           << "': " << rows.status().message() << '\n';
    return kExitUsage;
  }
  ReportLimits(executor::sim::Summarize(*rows), o.world.max_time, io);
  return WriteResults(o, *p.loaded.plan, *shard, *part, *rows, io);
}

// --merge: the parts, checked and joined, to -o (or stdout), and the chart
// of the whole to --plot.
int MergeParts(const SweepCommandOptions& o, const Io& io) {
  std::vector<executor::sim::SweepPart> parts;
  for (const std::string& path : o.merge) {
    executor::sim::SweepPart part{path, {}};
    bool too_large = false;
    if (Status error = ReadFileBytes(path, 1ull << 30, part.bytes, too_large);
        !error.ok()) {
      io.err << "error: " << error.message() << '\n';
      return kExitUsage;
    }
    parts.push_back(std::move(part));
  }
  const StatusOr<std::string> csv = executor::sim::MergeSweepParts(parts);
  if (!csv.ok()) {
    io.err << "error: " << csv.status().message() << "; nothing written\n";
    return kExitFindings;
  }
  if (o.output.empty()) {
    io.out << *csv;
  } else if (int rc = WriteOut(o.output, *csv, io); rc != kExitOk) {
    return rc;
  }
  if (o.plot.empty()) return kExitOk;
  auto points = executor::sim::ParseSweepCsv(*csv);
  if (!points.ok()) {
    io.err << "error: merged CSV: " << points.status().message() << '\n';
    return kExitFindings;
  }
  return WriteOut(o.plot,
                  executor::sim::EfficiencyChartSvg(*points, "Efficiency"), io);
}

// --emit-slurm DIR --shards N: the job array of this sweep, after checking
// the plan, world and scripts here rather than in N failed tasks.
int EmitSlurm(const SweepCommandOptions& o, const Io& io) {
  PreparedSweep p;
  if (int rc = PrepareSweep(o, p, io); rc != kExitOk) return rc;
  const std::optional<uint64_t> grid = GridFingerprint(o, io);
  if (!grid) return kExitUsage;
  SlurmArraySpec spec;
  spec.dir = AbsolutePath(o.emit_slurm);
  spec.biimaps = RunningBinary();
  spec.subcommand = "sweep";
  spec.command = {AbsolutePath(o.plan)};
  for (const std::string& arg : GridArgs(o)) spec.command.push_back(arg);
  for (const std::string& script : o.scripts) {
    spec.command.insert(spec.command.end(), {"--script", AbsolutePath(script)});
  }
  // A task loads the plan as this command did: against the same keys.
  for (const std::string& key : o.trust) {
    spec.command.insert(spec.command.end(), {"--trust", AbsolutePath(key)});
  }
  const size_t rows = executor::sim::RowCount(p.spec);
  for (uint32_t i = 0; i < o.shards; ++i) {
    const auto [first, last] = executor::sim::ShardRows(rows, {i, o.shards});
    std::string line =
        executor::sim::PartLine({{i, o.shards}, first, last, rows, *grid});
    line.pop_back();  // '\n'
    spec.part_lines.push_back(std::move(line));
  }
  spec.results =
      o.output.empty() ? spec.dir + "/results.csv" : AbsolutePath(o.output);
  spec.chart = o.plot.empty() ? spec.dir + "/chart.svg" : AbsolutePath(o.plot);
  spec.jobs = o.jobs;
  return WriteSlurmArray(spec, io);
}

// Which of the modes the options ask for, or a usage error.
int RunSweepCommand(const SweepCommandOptions& o, const Io& io) {
  const int modes = !o.from.empty() + !o.merge.empty() + !o.emit_slurm.empty();
  if (modes > 1) {
    return SweepUsage("--from, --merge and --emit-slurm exclude each other",
                      io);
  }
  if (o.shards > 0 && o.emit_slurm.empty()) {
    return SweepUsage("--shards N is the task count of --emit-slurm", io);
  }
  if (!o.from.empty()) {
    if (o.plot.empty()) {
      return SweepUsage("--from draws a chart: give --plot FILE", io);
    }
    return PlotFromCsv(o, io);
  }
  if (!o.merge.empty()) {
    if (!o.plan.empty() || o.sharded) {
      return SweepUsage("--merge takes parts, not a PLAN or --shard", io);
    }
    return MergeParts(o, io);
  }
  if (o.plan.empty()) {
    return SweepUsage(
        "a PLAN is required (or --from CSV with --plot, or --merge PART...)",
        io);
  }
  if (!o.emit_slurm.empty()) {
    if (o.shards == 0 || o.sharded) {
      return SweepUsage(
          "--emit-slurm DIR wants --shards N (the tasks), not --shard", io);
    }
    return EmitSlurm(o, io);
  }
  return SimulateSweep(o, io);
}

}  // namespace

RunFn SetupSweep(CLI::App& sub) {
  auto o = std::make_shared<SweepCommandOptions>();
  sub.add_option("plan", o->plan, "plan to run (XML or compiled .bpl)")
      ->type_name("PLAN");
  AddGridOptions(sub, o->systems, o->vehicles, o->comms, o->trials,
                 "the plan's", "cell");
  sub.add_option("--seed", o->seed,
                 "seed of the sweep (trial seeds derive from it)")
      ->capture_default_str();
  sub.add_option("-o,--output", o->output,
                 "CSV to write (atomically); default: stdout")
      ->type_name("FILE");
  sub.add_option("--plot", o->plot, "also write the efficiency chart (SVG)")
      ->type_name("FILE");
  sub.add_option("--jobs", o->jobs, "threads (default: one per core)")
      ->type_name("J");
  CLI::Option* shard =
      sub.add_option("--shard", o->shard,
                     "run only slice I of N (0-based) of the rows; write it "
                     "as a part for --merge")
          ->type_name("I/N")
          ->capture_default_str();
  sub.add_option("--merge", o->merge,
                 "check that the parts are every shard of one sweep, once "
                 "and complete, and join them into its CSV (-o)")
      ->type_name("PART...");
  sub.add_option("--emit-slurm", o->emit_slurm,
                 "write the Slurm job array of this sweep (--shards tasks, "
                 "and the merge after them) to DIR")
      ->type_name("DIR");
  sub.add_option("--shards", o->shards, "tasks of --emit-slurm")
      ->check(CLI::Range(1u, 1000000u))
      ->type_name("N");
  sub.add_option("--from", o->from,
                 "draw --plot from this CSV instead of simulating")
      ->type_name("CSV");
  AddSimWorldOptions(sub, o->world);
  AddTrustOption(sub, o->trust);
  AddAdversaryOptions(sub, o->adversary);
  sub.add_option("--script", o->scripts,
                 "stoplight script (docs/stoplight.md) for the fleet size it "
                 "scripts (repeatable); other sizes run the default rule's")
      ->type_name("FILE");
  return [o, shard](const Io& io) {
    o->sharded = shard->count() > 0;
    return RunSweepCommand(*o, io);
  };
}

}  // namespace biimaps::cli
