// Loading the plan that `biimaps sim` and `biimaps sweep` run: XML (front
// end with the embedded schema, then the linter) or a compiled binary
// (.bpl, told apart by its magic). A plan with errors is refused.
#ifndef BIIMAPS_CLI_SIM_PLAN_IO_H_
#define BIIMAPS_CLI_SIM_PLAN_IO_H_

#include <optional>
#include <string>

#include "cli/command.h"
#include "compiler/plan.h"

namespace biimaps::cli {

struct SimPlan {
  std::optional<Plan> plan;
  int exit_code = kExitOk;  // when !plan: kExitUsage (I/O) or kExitFindings
};

// Reads and checks `path`, printing diagnostics and failures to io.err.
[[nodiscard]] SimPlan LoadSimPlan(const std::string& path, const Io& io);

// A JSON string literal for `text` (quotes, backslashes, control
// characters escaped).
std::string JsonString(const std::string& text);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_SIM_PLAN_IO_H_
