// SPDX-License-Identifier: Apache-2.0
// `biimaps study (PLAN|DIR ... | --plans N [--family-seed S] [family
//  options]) --systems ... --vehicles ... --comm ... --trials K --seed S
//  [-o summary.csv] [--runs-csv runs.csv] [--plot chart.svg] [--jobs J]`:
// the sweep of the paper's experiment on many plans, summarised per
// system x fleet size x comm across plans and trials (executor/sim/
// study.h, docs/experiment.md). The text table goes to stdout; every
// file is written atomically and is the same bytes whatever --jobs is.
// `--shard I/N -o PART` sweeps only slice I of N of the plans and writes it
// as a part (executor/sim/study_parts.h); `--merge PART...` summarises the
// parts into the one-process study's files and table, byte for byte; and
// `--emit-slurm DIR --shards N` writes the Slurm job array that runs them
// (cli/slurm_array.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <iterator>
#include <memory>
#include <ostream>
#include <string>
#include <system_error>
#include <vector>

#include "cli/binary_plan_io.h"
#include "cli/command.h"
#include "cli/mcm_family_options.h"
#include "cli/sim_plan_io.h"
#include "cli/slurm_array.h"
#include "compiler/atomic_file.h"
#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/sim/chart.h"
#include "executor/sim/mcm_family.h"
#include "executor/sim/study.h"
#include "executor/sim/study_parts.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
namespace {

namespace sim = executor::sim;

struct StudyCommandOptions {
  std::vector<std::string> inputs;  // plans and directories of plans
  uint32_t plans = 0;               // generate this many instead
  uint64_t family_seed = 1;
  McmFamilyOptions family;
  std::vector<std::string> systems = {"biimaps", "biimaps-2x", "stoplight"};
  std::vector<uint32_t> vehicles = {2, 3, 4};
  std::vector<double> comms = {1.0, 0.9, 0.8, 0.7, 0.6,
                               0.5, 0.4, 0.3, 0.2, 0.1};
  uint32_t trials = 10;
  uint64_t seed = 1;
  uint32_t mines = 6;
  unsigned jobs = 0;
  std::string output;
  std::string runs_csv;
  std::string plot;
  std::string shard = "0/1";
  bool sharded = false;             // --shard given: the output is a part
  std::vector<std::string> merge;   // parts to merge
  std::string emit_slurm;           // directory of the job array
  uint32_t shards = 0;              // its task count
  std::vector<std::string> replay;  // the options as given, for the tasks
  std::vector<std::string> trust;   // --trust: public key files
};

int StudyUsage(const std::string& message, const Io& io) {
  io.err << "error: " << message << '\n';
  return kExitUsage;
}

// "mcm-1-2" before "mcm-1-10": digit runs compare as numbers, so a
// directory of generated plans is read in index order.
bool NaturalLess(const std::string& a, const std::string& b) {
  size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) &&
        std::isdigit(static_cast<unsigned char>(b[j]))) {
      size_t ei = i, ej = j;
      while (ei < a.size() && std::isdigit(static_cast<unsigned char>(a[ei])))
        ++ei;
      while (ej < b.size() && std::isdigit(static_cast<unsigned char>(b[ej])))
        ++ej;
      const std::string_view da = std::string_view(a).substr(i, ei - i);
      const std::string_view db = std::string_view(b).substr(j, ej - j);
      const size_t za = std::min(da.find_first_not_of('0'), da.size() - 1);
      const size_t zb = std::min(db.find_first_not_of('0'), db.size() - 1);
      const std::string_view na = da.substr(za), nb = db.substr(zb);
      if (na.size() != nb.size()) return na.size() < nb.size();
      if (na != nb) return na < nb;
      i = ei;
      j = ej;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((a.size() - i) != (b.size() - j)) return a.size() - i < b.size() - j;
  return a < b;
}

// The files to study: each PLAN as given, each DIR's .xml and .bpl files
// in natural order. False, with a message, when a path is missing or a
// directory holds no plan.
bool ExpandInputs(const std::vector<std::string>& inputs,
                  std::vector<std::string>& files, const Io& io) {
  namespace fs = std::filesystem;
  for (const std::string& input : inputs) {
    std::error_code ec;
    if (!fs::is_directory(input, ec)) {
      files.push_back(input);
      continue;
    }
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator(input, ec)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".xml" || ext == ".bpl")) {
        found.push_back(entry.path().filename().string());
      }
    }
    if (ec || found.empty()) {
      io.err << "error: directory '" << input << "' holds no .xml or .bpl "
             << "plan" << (ec ? ": " + ec.message() : "") << '\n';
      return false;
    }
    std::sort(found.begin(), found.end(), NaturalLess);
    for (const std::string& f : found) {
      files.push_back((fs::path(input) / f).string());
    }
  }
  return true;
}

// A generated plan through the same checks as a file: the front end with
// the schema, then the linter. A failure is a generator bug; say so.
std::optional<Plan> CheckGenerated(const std::string& name,
                                   const std::string& xml, const Io& io) {
  DiagnosticList list;
  ErrorCounter counter(list);
  std::optional<Plan> plan =
      ParsePlan(xml, name + ".xml", schema::ValidatingOptions(), counter);
  if (plan && counter.errors() == 0) {
    (void)lint::Lint(*plan, lint::LintOptions{}, counter);
  }
  if (plan && counter.errors() == 0) return plan;
  PrintFileDiagnostics(name + ".xml", list.Take(), io);
  io.err << "error: generated plan '" << name
         << "' has errors (a bug in the generator); not simulated\n";
  return std::nullopt;
}

// Appends a plan's label and bytes to the study's identity (what the grid
// fingerprint of its parts covers).
void AddIdentity(const std::string& label, std::string_view bytes,
                 std::string& identity) {
  identity += label + '\0' + std::to_string(bytes.size()) + '\0';
  identity += bytes;
}

// The study's plans, or an exit code; `identity` gets each plan's label
// and bytes (the generated XML, or the file's).
int LoadStudyPlans(const StudyCommandOptions& o,
                   std::vector<sim::StudyPlan>& plans, std::string& identity,
                   const Io& io) {
  if (o.plans > 0) {
    const auto spec = McmFamilySpecOf(o.family);
    if (!spec.ok()) return StudyUsage(spec.status().message(), io);
    for (uint32_t i = 0; i < o.plans; ++i) {
      const std::string name = sim::FamilyMemberName(o.family_seed, i);
      const std::string xml = sim::McmPlanXml(
          sim::DrawMcmPlan(*spec, sim::FamilyMemberSeed(o.family_seed, i)),
          name);
      std::optional<Plan> plan = CheckGenerated(name, xml, io);
      if (!plan) return kExitFindings;
      AddIdentity(name, xml, identity);
      plans.push_back({name, std::move(*plan)});
    }
    return kExitOk;
  }
  std::vector<std::string> files;
  if (!ExpandInputs(o.inputs, files, io)) return kExitUsage;
  for (const std::string& file : files) {
    SimPlan loaded = LoadSimPlan(file, o.trust, io);
    if (!loaded.plan) return loaded.exit_code;
    const std::string label = std::filesystem::path(file).stem().string();
    std::string bytes;
    bool too_large = false;
    if (Status error = ReadFileBytes(file, 1ull << 30, bytes, too_large);
        !error.ok()) {
      return StudyUsage(error.message(), io);
    }
    AddIdentity(label, bytes, identity);
    plans.push_back({label, std::move(*loaded.plan)});
  }
  return kExitOk;
}

sim::StudySpec StudySpecOf(const StudyCommandOptions& o) {
  sim::StudySpec spec;
  for (const std::string& s : o.systems) {
    spec.systems.push_back(*sim::ParseSystem(s));  // checked by CLI11
  }
  spec.vehicles = o.vehicles;
  spec.comms = o.comms;
  spec.trials = o.trials;
  spec.seed = o.seed;
  spec.base.mines = o.mines;
  return spec;
}

// "[=====>     ] plan 3/20, 450/930 runs" on stderr, redrawn in place.
void DrawStudyProgress(size_t plan, size_t plans, size_t done, size_t total,
                       std::ostream& err) {
  constexpr size_t kWidth = 30;
  const double whole = plans == 0
                           ? 1
                           : (static_cast<double>(plan) +
                              (total == 0 ? 1
                                          : static_cast<double>(done) /
                                                static_cast<double>(total))) /
                                 static_cast<double>(plans);
  const auto filled = std::min(
      kWidth, static_cast<size_t>(whole * static_cast<double>(kWidth)));
  std::string bar(filled, '=');
  if (filled < kWidth) bar += '>' + std::string(kWidth - filled - 1, ' ');
  err << fmt::format("\r[{}] plan {}/{}, {}/{} runs", bar, plan + 1, plans,
                     done, total)
      << std::flush;
}

int WriteStudyFile(const std::string& path, const std::string& bytes,
                   const Io& io) {
  if (path.empty()) return kExitOk;
  if (Status error = WriteFileAtomically(path, bytes); !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}

int WriteStudy(const StudyCommandOptions& o, const sim::StudyResult& result,
               const Io& io) {
  const std::string title = fmt::format("efficiency over {} plans x {} trials",
                                        result.labels.size(), o.trials);
  const std::string note =
      "lines: mean of the plans' means; bands: 95% confidence interval "
      "across plans";
  if (int rc = WriteStudyFile(o.output, sim::StudySummaryCsv(result.cells), io);
      rc != kExitOk) {
    return rc;
  }
  if (int rc = WriteStudyFile(o.runs_csv, sim::StudyRunsCsv(result), io);
      rc != kExitOk) {
    return rc;
  }
  if (!o.plot.empty()) {
    const std::string svg = sim::EfficiencyCellsChartSvg(
        sim::StudyChartCells(result.cells), title, note);
    if (int rc = WriteStudyFile(o.plot, svg, io); rc != kExitOk) return rc;
  }
  io.out << sim::StudyTable(result.cells);
  return kExitOk;
}

// The plan source's usage errors, or kExitOk.
int CheckStudyPlanSource(const StudyCommandOptions& o, const Io& io) {
  if (o.plans > 0 && !o.inputs.empty()) {
    return StudyUsage(
        "give plans (files or directories) or --plans N, not "
        "both",
        io);
  }
  if (o.plans == 0 && o.inputs.empty()) {
    return StudyUsage("give plans (files or directories) or --plans N", io);
  }
  if (o.plans == 0 && o.family.AnyGiven()) {
    return StudyUsage(
        "the family options (--legs, --fleet, ...) shape "
        "generated plans: they need --plans N",
        io);
  }
  return kExitOk;
}

std::optional<sim::Shard> StudyShardOf(const std::string& text) {
  const size_t slash = text.find('/');
  sim::Shard shard;
  auto parse = [](std::string_view t, uint32_t& v) {
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && p == t.data() + t.size() && !t.empty();
  };
  if (slash == std::string::npos ||
      !parse(std::string_view(text).substr(0, slash), shard.index) ||
      !parse(std::string_view(text).substr(slash + 1), shard.count) ||
      shard.count == 0 || shard.index >= shard.count) {
    return std::nullopt;
  }
  return shard;
}

// The line of shard `shard` of the study of `plans` plans: the grid
// fingerprint covers the grid, the seeds, the mines and every plan's label
// and bytes (`identity`), not --jobs or the output paths.
sim::StudyPartHeader StudyHeaderOf(const StudyCommandOptions& o,
                                   sim::Shard shard, size_t plans,
                                   const std::string& identity) {
  std::string text =
      fmt::format("seed {} mines {} trials {}", o.seed, o.mines, o.trials) +
      '\0';
  for (const std::string& s : o.systems) text += s + ',';
  for (uint32_t v : o.vehicles) text += fmt::format("{},", v);
  for (double c : o.comms) text += fmt::format("{},", c);
  text += '\0' + identity;
  const auto [first, last] = sim::ShardRows(plans, shard);
  const size_t rows =
      o.systems.size() * o.vehicles.size() * o.comms.size() * o.trials;
  return {shard, first, last, plans, rows, o.trials, sim::Fingerprint(text)};
}

sim::StudyProgress StudyProgressOf(const Io& io) {
  if (!io.tty) return {};
  return [&io](size_t plan, size_t count, size_t done, size_t total) {
    DrawStudyProgress(plan, count, done, total, io.err);
  };
}

// --shard I/N: the slice's plans, as a part, to -o or stdout.
int RunStudyShard(const StudyCommandOptions& o,
                  std::vector<sim::StudyPlan>& plans,
                  const std::string& identity, const Io& io) {
  const std::optional<sim::Shard> shard = StudyShardOf(o.shard);
  if (!shard) {
    return StudyUsage(
        "--shard wants I/N with 0 <= I < N, got '" + o.shard + "'", io);
  }
  if (!o.runs_csv.empty() || !o.plot.empty()) {
    return StudyUsage(
        "--shard writes a part (-o): --runs-csv and --plot are for --merge",
        io);
  }
  const sim::StudyPartHeader header =
      StudyHeaderOf(o, *shard, plans.size(), identity);
  std::vector<sim::StudyPlan> slice(
      std::make_move_iterator(plans.begin() + header.first),
      std::make_move_iterator(plans.begin() + header.last));
  auto result = sim::RunStudyPlans(slice, StudySpecOf(o), header.first, o.jobs,
                                   StudyProgressOf(io));
  if (io.tty) io.err << '\n';
  if (!result.ok()) {
    return StudyUsage("cannot simulate " + result.status().message(), io);
  }
  const std::string part = sim::StudyPartText(header, *result);
  if (o.output.empty()) {
    io.out << part;
    return kExitOk;
  }
  return WriteStudyFile(o.output, part, io);
}

// --merge: the parts summarised into the files and table of the study.
int MergeStudy(const StudyCommandOptions& o, const Io& io) {
  std::vector<sim::SweepPart> parts;
  for (const std::string& path : o.merge) {
    sim::SweepPart part{path, {}};
    bool too_large = false;
    if (Status error = ReadFileBytes(path, 1ull << 30, part.bytes, too_large);
        !error.ok()) {
      return StudyUsage(error.message(), io);
    }
    parts.push_back(std::move(part));
  }
  StudyCommandOptions merged = o;
  auto result = sim::MergeStudyParts(parts, &merged.trials);
  if (!result.ok()) {
    io.err << "error: " << result.status().message() << "; nothing written\n";
    return kExitFindings;
  }
  result->cells = sim::SummariseStudy(result->rows);
  return WriteStudy(merged, *result, io);
}

// --emit-slurm DIR --shards N: the job array of this study.
int EmitStudySlurm(const StudyCommandOptions& o, size_t plans,
                   const std::string& identity, const Io& io) {
  SlurmArraySpec spec;
  spec.dir = AbsolutePath(o.emit_slurm);
  spec.biimaps = RunningBinary();
  spec.subcommand = "study";
  spec.command = o.replay;
  for (uint32_t i = 0; i < o.shards; ++i) {
    std::string line =
        sim::StudyPartLine(StudyHeaderOf(o, {i, o.shards}, plans, identity));
    line.pop_back();  // '\n'
    spec.part_lines.push_back(std::move(line));
  }
  spec.results =
      o.output.empty() ? spec.dir + "/summary.csv" : AbsolutePath(o.output);
  spec.chart = o.plot.empty() ? spec.dir + "/chart.svg" : AbsolutePath(o.plot);
  spec.merge_options = {"-o", spec.results, "--plot", spec.chart};
  if (!o.runs_csv.empty()) {
    spec.merge_options.insert(spec.merge_options.end(),
                              {"--runs-csv", AbsolutePath(o.runs_csv)});
  }
  spec.jobs = o.jobs;
  return WriteSlurmArray(spec, io);
}

// The mode's usage errors, or kExitOk.
int CheckStudyModes(const StudyCommandOptions& o, const Io& io) {
  if (!o.merge.empty() + !o.emit_slurm.empty() + o.sharded > 1) {
    return StudyUsage("--shard, --merge and --emit-slurm exclude each other",
                      io);
  }
  if (o.shards > 0 && o.emit_slurm.empty()) {
    return StudyUsage("--shards N is the task count of --emit-slurm", io);
  }
  if (!o.emit_slurm.empty() && o.shards == 0) {
    return StudyUsage("--emit-slurm DIR wants --shards N (the tasks)", io);
  }
  if (!o.merge.empty() && (o.plans > 0 || !o.inputs.empty())) {
    return StudyUsage("--merge takes parts, not plans or --plans", io);
  }
  return kExitOk;
}

int RunStudyCommand(const StudyCommandOptions& o, const Io& io) {
  if (int rc = CheckStudyModes(o, io); rc != kExitOk) return rc;
  if (!o.merge.empty()) return MergeStudy(o, io);
  if (int rc = CheckStudyPlanSource(o, io); rc != kExitOk) return rc;
  std::vector<sim::StudyPlan> plans;
  std::string identity;
  if (int rc = LoadStudyPlans(o, plans, identity, io); rc != kExitOk) {
    return rc;
  }
  if (!o.emit_slurm.empty()) {
    return EmitStudySlurm(o, plans.size(), identity, io);
  }
  if (o.sharded) return RunStudyShard(o, plans, identity, io);
  auto result =
      sim::RunStudy(plans, StudySpecOf(o), o.jobs, StudyProgressOf(io));
  if (io.tty) io.err << '\n';
  if (!result.ok()) {
    return StudyUsage("cannot simulate " + result.status().message(), io);
  }
  return WriteStudy(o, *result, io);
}

// The options as given, for the Slurm tasks: every option but the outputs,
// --jobs and the modes' own, as --name=value (a value may start with '-'),
// and the plans and directories made absolute.
std::vector<std::string> StudyReplay(const CLI::App& app) {
  static const std::vector<std::string> kSkip = {
      "output", "runs-csv", "plot",       "jobs",
      "shard",  "merge",    "emit-slurm", "shards"};
  std::vector<std::string> args;
  for (const CLI::Option* opt : app.get_options()) {
    if (opt->count() == 0) continue;
    if (!opt->nonpositional()) {
      for (const std::string& r : opt->results()) {
        args.push_back(AbsolutePath(r));
      }
      continue;
    }
    if (opt->get_lnames().empty()) continue;  // -h
    const std::string& name = opt->get_lnames().front();
    if (std::count(kSkip.begin(), kSkip.end(), name) != 0) continue;
    // A key file is a path: the tasks run from another directory.
    const bool path = name == "trust";
    for (const std::string& r : opt->results()) {
      args.push_back("--" + name + "=" + (path ? AbsolutePath(r) : r));
    }
  }
  return args;
}

}  // namespace

RunFn SetupStudy(CLI::App& sub) {
  auto o = std::make_shared<StudyCommandOptions>();
  sub.add_option("inputs", o->inputs,
                 "plans (XML or .bpl) and directories of plans to study")
      ->type_name("PLAN|DIR");
  sub.add_option("--plans", o->plans,
                 "study N plans generated in memory (as `generate mcm "
                 "--family-seed S --count N` writes them)")
      ->check(CLI::Range(1u, 100000u))
      ->type_name("N");
  sub.add_option("--family-seed", o->family_seed,
                 "seed of the generated family")
      ->capture_default_str();
  AddMcmFamilyOptions(sub, o->family);
  AddGridOptions(sub, o->systems, o->vehicles, o->comms, o->trials,
                 "each plan's", "plan and cell");
  sub.add_option("--seed", o->seed,
                 "seed of the study (each plan's sweep seed derives from it)")
      ->capture_default_str();
  sub.add_option("--mines", o->mines, "mines placed in the survey area per run")
      ->capture_default_str();
  sub.add_option("--jobs", o->jobs, "threads (default: one per core)")
      ->type_name("J");
  sub.add_option("-o,--output", o->output,
                 "summary CSV to write (atomically), one row per cell")
      ->type_name("FILE");
  sub.add_option("--runs-csv", o->runs_csv,
                 "also write every run (the sweep's columns after 'plan')")
      ->type_name("FILE");
  sub.add_option("--plot", o->plot,
                 "also write the efficiency chart with the intervals (SVG)")
      ->type_name("FILE");
  sub.add_option("--shard", o->shard,
                 "sweep only slice I of N (0-based) of the plans; write it "
                 "as a part for --merge (-o)")
      ->type_name("I/N");
  sub.add_option("--merge", o->merge,
                 "check that the parts are every shard of one study, once "
                 "and complete, and summarise them as the study does")
      ->type_name("PART...");
  sub.add_option("--emit-slurm", o->emit_slurm,
                 "write the Slurm job array of this study (--shards tasks, "
                 "and the merge after them) to DIR")
      ->type_name("DIR");
  sub.add_option("--shards", o->shards, "tasks of --emit-slurm")
      ->check(CLI::Range(1u, 1000000u))
      ->type_name("N");
  AddTrustOption(sub, o->trust);
  return [o, &sub](const Io& io) {
    o->sharded = sub.get_option("--shard")->count() > 0;
    o->replay = StudyReplay(sub);
    return RunStudyCommand(*o, io);
  };
}

}  // namespace biimaps::cli
