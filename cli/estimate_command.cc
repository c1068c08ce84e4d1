// SPDX-License-Identifier: Apache-2.0
// `biimaps estimate PLAN [--vehicles N] [--comm P] [--trials K] [--seed S]
//  [--system ...] [--format text|json]`: the expected mission duration
// with its 95 % confidence interval and each vehicle's workload, from K
// seeded dry runs (executor/sim/estimate.h, docs/cli.md).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <string>

#include "cli/command.h"
#include "cli/sim_plan_io.h"
#include "executor/sim/estimate.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

using executor::sim::ClusteredMean;
using executor::sim::MissionEstimate;

struct EstimateCommandOptions {
  std::string plan;
  std::string system = "biimaps";
  uint32_t vehicles = 0;
  double comm = 1.0;
  uint32_t trials = 20;
  uint64_t seed = 1;
  std::string format = "text";
  SimWorldOptions world;
  std::vector<std::string> trust;  // --trust: public key files
};

// "1234.5 [1200.1, 1268.9]", or "1234.5 [n/a: 1 trial]".
std::string EstimateInterval(const ClusteredMean& m, int precision) {
  if (!m.half_width)
    return fmt::format("{:.{}f} [n/a: 1 trial]", m.mean, precision);
  return fmt::format("{:.{}f} [{:.{}f}, {:.{}f}]", m.mean, precision,
                     m.mean - *m.half_width, precision, m.mean + *m.half_width,
                     precision);
}

void PrintEstimateText(const std::string& plan_name,
                       const executor::sim::SimConfig& c,
                       const EstimateCommandOptions& o,
                       const MissionEstimate& e, std::ostream& out) {
  out << fmt::format(
      "plan '{}': {}, {} vehicles, comm {:.2f}, {} trials from seed {}\n",
      plan_name, executor::sim::SystemName(c.system), c.vehicles, c.comm,
      e.runs, o.seed);
  out << fmt::format(
      "mission time  {} s (mean, 95% CI; min {:.1f}, max {:.1f})\n",
      EstimateInterval(e.time_s, 1), e.min_time_s, e.max_time_s);
  if (e.timed_out > 0) {
    out << fmt::format(
        "              {} of {} runs hit the time limit: the mean is a lower "
        "bound\n",
        e.timed_out, e.runs);
  }
  out << "workload per vehicle (mean, 95% CI):\n";
  for (const auto& v : e.vehicles) {
    out << fmt::format(
        "  {}\n    busy      {} s\n    distance  {} m\n"
        "    goals     {}\n",
        v.name, EstimateInterval(v.busy_s, 1),
        EstimateInterval(v.distance_m, 1), EstimateInterval(v.goals, 2));
  }
}

nlohmann::ordered_json EstimateJsonOf(const ClusteredMean& m) {
  nlohmann::ordered_json j;
  j["mean"] = m.mean;
  if (m.half_width) {
    j["ci_low"] = m.mean - *m.half_width;
    j["ci_high"] = m.mean + *m.half_width;
    j["sd"] = *m.sd;
  } else {
    j["ci_low"] = nullptr;
    j["ci_high"] = nullptr;
    j["sd"] = nullptr;
  }
  return j;
}

void PrintEstimateJson(const std::string& plan_name,
                       const executor::sim::SimConfig& c,
                       const EstimateCommandOptions& o,
                       const MissionEstimate& e, std::ostream& out) {
  nlohmann::ordered_json j;
  j["plan"] = plan_name;
  j["system"] = std::string(executor::sim::SystemName(c.system));
  j["vehicles"] = c.vehicles;
  j["comm"] = c.comm;
  j["trials"] = e.runs;
  j["seed"] = o.seed;
  j["time_s"] = EstimateJsonOf(e.time_s);
  j["time_s"]["min"] = e.min_time_s;
  j["time_s"]["max"] = e.max_time_s;
  j["timed_out"] = e.timed_out;
  j["fleet"] = nlohmann::ordered_json::array();
  for (const auto& v : e.vehicles) {
    nlohmann::ordered_json w;
    w["name"] = v.name;
    w["busy_s"] = EstimateJsonOf(v.busy_s);
    w["distance_m"] = EstimateJsonOf(v.distance_m);
    w["goals"] = EstimateJsonOf(v.goals);
    j["fleet"].push_back(std::move(w));
  }
  // Plan and vehicle names may hold any byte: replace what is not UTF-8.
  out << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
      << '\n';
}

int RunEstimate(const EstimateCommandOptions& o, const Io& io) {
  SimPlan loaded = LoadSimPlan(o.plan, o.trust, io);
  if (!loaded.plan) return loaded.exit_code;
  const Plan& plan = *loaded.plan;
  executor::sim::EstimateSpec spec;
  spec.trials = o.trials;
  spec.seed = o.seed;
  ApplyRunOptions(o.system, o.vehicles, o.comm, plan, spec.base);
  if (!ApplySimWorldOptions(o.world, plan, spec.base, io)) return kExitUsage;
  const auto estimate = executor::sim::EstimateMission(plan, spec);
  if (!estimate.ok()) {
    io.err << "error: cannot estimate '" << o.plan
           << "': " << estimate.status().message() << '\n';
    return kExitUsage;
  }
  if (o.format == "json") {
    PrintEstimateJson(plan.name, spec.base, o, *estimate, io.out);
  } else {
    std::ostringstream text;
    PrintEstimateText(plan.name, spec.base, o, *estimate, text);
    io.out << report::EscapeControlsByLine(text.str());
  }
  return kExitOk;
}

}  // namespace

RunFn SetupEstimate(CLI::App& sub) {
  auto o = std::make_shared<EstimateCommandOptions>();
  sub.add_option("plan", o->plan, "plan to estimate (XML or compiled .bpl)")
      ->required()
      ->type_name("PLAN");
  AddVehiclesOption(sub, o->vehicles);
  AddCommOption(sub, o->comm);
  sub.add_option("--trials", o->trials, "seeded dry runs to average")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str()
      ->type_name("K");
  sub.add_option("--seed", o->seed, "seed of the estimate (trial k: as sweep)")
      ->capture_default_str()
      ->type_name("S");
  AddSystemOption(sub, o->system);
  sub.add_option("--format", o->format, "output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  AddSimWorldOptions(sub, o->world);
  AddTrustOption(sub, o->trust);
  return [o](const Io& io) { return RunEstimate(*o, io); };
}

}  // namespace biimaps::cli
