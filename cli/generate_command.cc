// SPDX-License-Identifier: Apache-2.0
// `biimaps generate mcm [--seed S | --family-seed S (--index I | --count N)]
//  [--legs LO:HI ...] [-o PLAN.xml | -o DIR]`: MCM plans drawn from a
// family (executor/sim/mcm_family.h, docs/experiment.md). One plan goes
// to -o or stdout; --count N writes members 0..N-1 into DIR as
// mcm-<S>-<index>.xml, each file atomically. Same options, same bytes.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <system_error>

#include "cli/command.h"
#include "cli/mcm_family_options.h"
#include "compiler/atomic_file.h"
#include "executor/sim/mcm_family.h"

namespace biimaps::cli {

namespace sim = executor::sim;

bool McmFamilyOptions::AnyGiven() const {
  for (const std::string& r : ranges) {
    if (!r.empty()) return true;
  }
  return !fleet.empty() || fleet_size != 0;
}

void AddMcmFamilyOptions(CLI::App& app, McmFamilyOptions& options) {
  const sim::McmFamilySpec defaults;
  const auto params = sim::McmFamilyParams();
  options.ranges.assign(params.size(), "");
  for (size_t i = 0; i < params.size(); ++i) {
    const sim::McmParamInfo& p = params[i];
    app.add_option(std::string(p.option), options.ranges[i],
                   fmt::format("{}: a value or LO:HI, within {:g}..{:g}",
                               p.help, p.min, p.max))
        ->type_name("V|LO:HI")
        ->default_str(sim::FormatParamRange(defaults.*p.field));
  }
  app.add_option("--fleet", options.fleet,
                 "identical (all hover), remus-nessie (alternating), random, "
                 "or any (one of the three per plan)")
      ->check(CLI::IsMember({"identical", "remus-nessie", "random", "any"}))
      ->default_str(std::string(sim::FleetKindName(defaults.fleet)));
  app.add_option("--fleet-size", options.fleet_size,
                 "vehicles in each plan's fleet, 4..8")
      ->default_str(std::to_string(defaults.fleet_size));
}

StatusOr<sim::McmFamilySpec> McmFamilySpecOf(const McmFamilyOptions& options) {
  sim::McmFamilySpec spec;
  const auto params = sim::McmFamilyParams();
  for (size_t i = 0; i < params.size() && i < options.ranges.size(); ++i) {
    if (options.ranges[i].empty()) continue;
    const auto range = sim::ParseParamRange(options.ranges[i]);
    if (!range) {
      return Status(StatusCode::kInvalidArgument,
                    fmt::format("{}: want a number or LO:HI, got '{}'",
                                params[i].option, options.ranges[i]));
    }
    spec.*params[i].field = *range;
  }
  if (!options.fleet.empty()) spec.fleet = *sim::ParseFleetKind(options.fleet);
  if (options.fleet_size != 0) spec.fleet_size = options.fleet_size;
  if (auto problem = sim::ValidateMcmFamily(spec)) {
    return Status(StatusCode::kInvalidArgument, *problem);
  }
  return spec;
}

namespace {

struct GenerateOptions {
  McmFamilyOptions family;
  uint64_t seed = 1;
  uint64_t family_seed = 1;
  uint32_t index = 0;
  uint32_t count = 0;
  std::string output;  // a file, a directory with --count, or stdout
  CLI::Option* family_seed_option = nullptr;
  CLI::Option* index_option = nullptr;
};

int GenerateFailed(const std::string& message, const Io& io) {
  io.err << "error: " << message << '\n';
  return kExitUsage;
}

int GenerateFamily(const GenerateOptions& o, const sim::McmFamilySpec& spec,
                   const Io& io) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.output, ec);
  if (ec || !fs::is_directory(o.output)) {
    return GenerateFailed(
        fmt::format("cannot make directory '{}': {}", o.output,
                    ec ? ec.message() : "a file is in the way"),
        io);
  }
  for (uint32_t i = 0; i < o.count; ++i) {
    const std::string name = sim::FamilyMemberName(o.family_seed, i);
    const std::string xml = sim::McmPlanXml(
        sim::DrawMcmPlan(spec, sim::FamilyMemberSeed(o.family_seed, i)), name);
    const std::string path = (fs::path(o.output) / (name + ".xml")).string();
    if (Status error = WriteFileAtomically(path, xml); !error.ok()) {
      return GenerateFailed(error.message(), io);
    }
  }
  return kExitOk;
}

int RunGenerateMcm(const GenerateOptions& o, const Io& io) {
  const auto spec = McmFamilySpecOf(o.family);
  if (!spec.ok()) return GenerateFailed(spec.status().message(), io);
  const bool member = o.family_seed_option->count() > 0;
  if (o.count > 0) {
    if (o.output.empty()) {
      return GenerateFailed("--count writes a directory: give -o DIR", io);
    }
    return GenerateFamily(o, *spec, io);
  }
  if (o.index_option->count() > 0 && !member) {
    return GenerateFailed(
        "--index picks a member of a family: give "
        "--family-seed too",
        io);
  }
  const uint64_t seed =
      member ? sim::FamilyMemberSeed(o.family_seed, o.index) : o.seed;
  const std::string name = member
                               ? sim::FamilyMemberName(o.family_seed, o.index)
                               : sim::SeededPlanName(o.seed);
  const std::string xml = sim::McmPlanXml(sim::DrawMcmPlan(*spec, seed), name);
  if (o.output.empty()) {
    io.out << xml;
    return kExitOk;
  }
  if (Status error = WriteFileAtomically(o.output, xml); !error.ok()) {
    return GenerateFailed(error.message(), io);
  }
  return kExitOk;
}

}  // namespace

RunFn SetupGenerate(CLI::App& sub) {
  auto o = std::make_shared<GenerateOptions>();
  sub.require_subcommand(1);
  CLI::App* mcm = sub.add_subcommand(
      "mcm", "a lawnmower MCM plan like plans/mcm-4auv.xml, drawn from a seed");
  AddMcmFamilyOptions(*mcm, o->family);
  CLI::Option* seed =
      mcm->add_option("--seed", o->seed, "seed of a single plan")
          ->capture_default_str();
  o->family_seed_option =
      mcm->add_option("--family-seed", o->family_seed,
                      "seed of a family: with --index I its member I, with "
                      "--count N members 0..N-1")
          ->excludes(seed);
  o->index_option =
      mcm->add_option("--index", o->index, "the family member to write")
          ->type_name("I");
  mcm->add_option("--count", o->count,
                  "write members 0..N-1 into the directory -o, as "
                  "mcm-<family-seed>-<index>.xml")
      ->check(CLI::Range(1u, 100000u))
      ->excludes(o->index_option)
      ->excludes(seed)
      ->type_name("N");
  mcm->add_option("-o,--output", o->output,
                  "file to write (atomically), or the directory of --count; "
                  "default: stdout")
      ->type_name("PATH");
  return [o](const Io& io) { return RunGenerateMcm(*o, io); };
}

}  // namespace biimaps::cli
