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
// `-` reads the plan (XML or binary) from standard input, and diagnostics
// call it `stdin_name` (cli/plan_input.h).
[[nodiscard]] SimPlan LoadSimPlan(
    const std::string& path, const Io& io,
    const std::string& stdin_name = std::string(kDefaultStdinName));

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
