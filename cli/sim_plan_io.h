// SPDX-License-Identifier: Apache-2.0
// What `biimaps sim` and `biimaps sweep` share: loading the plan they run
// (XML through the front end with the embedded schema, then the linter, or
// a compiled binary, .bpl, told apart by its magic; a plan with errors is
// refused), and the options of the simulated world (docs/experiment.md),
// parsed by the same code for both.
#ifndef BIIMAPS_CLI_SIM_PLAN_IO_H_
#define BIIMAPS_CLI_SIM_PLAN_IO_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/plan_input.h"
#include "compiler/plan.h"
#include "executor/sim/simulation.h"

namespace CLI {
class App;
}

namespace biimaps::cli {

struct SimPlan {
  std::optional<Plan> plan;
  int exit_code = kExitOk;  // when !plan: kExitUsage (I/O) or kExitFindings
};

// Reads and checks `path`, printing diagnostics and failures to io.err.
// With `trust` (public key files, --trust), the plan must be a binary
// signed by one of those keys (BIM605-608, compiler/plan_signature.h); an
// XML plan is then refused (kExitUsage). Without, a binary may be signed
// or not and its signature is not checked.
// `-` reads the plan (XML or binary) from standard input, and diagnostics
// call it `stdin_name` (cli/plan_input.h).
[[nodiscard]] SimPlan LoadSimPlan(
    const std::string& path, const std::vector<std::string>& trust,
    const Io& io,
    const std::string& stdin_name = std::string(kDefaultStdinName));

// Adds --trust NAME.pub (repeatable), for LoadSimPlan's `trust`.
void AddTrustOption(CLI::App& app, std::vector<std::string>& trust);

// The options of one run that `sim` and `estimate` bind alike, each added
// where the command lists it: --system, --vehicles N, --comm P.
void AddSystemOption(CLI::App& app, std::string& system);
void AddVehiclesOption(CLI::App& app, uint32_t& vehicles);
void AddCommOption(CLI::App& app, double& comm);
// Sets config's system, vehicles (0: the whole fleet) and comm from them.
// REQUIRES: `system` passed AddSystemOption's check.
void ApplyRunOptions(const std::string& system, uint32_t vehicles, double comm,
                     const Plan& plan, executor::sim::SimConfig& config);

// The grid that `sweep` and `study` bind alike: --systems, --vehicles,
// --comm (comma lists) and --trials. `fleet` names whose fleet the sizes
// take from ("the plan's"), `cell` what a trial is per ("cell").
void AddGridOptions(CLI::App& app, std::vector<std::string>& systems,
                    std::vector<uint32_t>& vehicles, std::vector<double>& comms,
                    uint32_t& trials, const std::string& fleet,
                    const std::string& cell);

// --mines, --max-time, --world NAME=VALUE, --message TYPE[/SOURCE]@SECONDS.
struct SimWorldOptions {
  uint32_t mines = 6;
  double max_time = 6 * 3600;
  std::vector<std::string> world;
  std::vector<std::string> messages;
  bool check_invariants = false;  // executor/sim/invariants.h
  double comm_restore = -1;       // seconds; negative: never
};
void AddSimWorldOptions(CLI::App& app, SimWorldOptions& options);
// Sets config's mines, time limit, world settings and messages from the
// options; false, after saying which value is wrong on io.err.
[[nodiscard]] bool ApplySimWorldOptions(const SimWorldOptions& options,
                                        const Plan& plan,
                                        executor::sim::SimConfig& config,
                                        const Io& io);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_SIM_PLAN_IO_H_
