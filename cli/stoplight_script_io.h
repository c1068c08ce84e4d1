// SPDX-License-Identifier: Apache-2.0
// Loading the stoplight scripts that `biimaps sim --script` and `biimaps
// sweep --script` run (docs/stoplight.md): each file read and validated
// against the embedded schema (schema/stoplight-script.xsd), then checked
// against the plan (BIM7xx). Diagnostics print as lint prints them.
#ifndef BIIMAPS_CLI_STOPLIGHT_SCRIPT_IO_H_
#define BIIMAPS_CLI_STOPLIGHT_SCRIPT_IO_H_

#include <cstdint>
#include <string>
#include <vector>

#include "cli/command.h"
#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "executor/sim/stoplight_script.h"

namespace biimaps::cli {

struct LoadedScripts {
  std::vector<executor::sim::StoplightScript> scripts;  // in `paths` order
  // kExitFindings: a script has errors (printed); kExitUsage: a file
  // cannot be read, or two scripts are for the same fleet size.
  int exit_code = kExitOk;
};

// Each of `paths` for a run of `vehicles` (0: of the size it scripts).
// Findings go to io.err; warnings do not stop it.
[[nodiscard]] LoadedScripts LoadStoplightScripts(
    const std::vector<std::string>& paths, const Plan& plan, uint32_t vehicles,
    const Io& io);

// One script file's findings, for the tests of the BIM7xx examples: the
// schema's and the resolver's, for a run of as many vehicles as it
// scripts. `xml` is the script's text, named `file`.
[[nodiscard]] std::vector<Diagnostic> CheckStoplightScript(
    const Plan& plan, std::string_view xml, const std::string& file);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_STOPLIGHT_SCRIPT_IO_H_
