// SPDX-License-Identifier: Apache-2.0
// The table of subcommands: help, dispatch and docs come from it.
#include <array>

#include "cli/command.h"

namespace biimaps::cli {

RunFn SetupLint(CLI::App& sub);
RunFn SetupRules(CLI::App& sub);
RunFn SetupExplain(CLI::App& sub);
RunFn SetupSchema(CLI::App& sub);
RunFn SetupRender(CLI::App& sub);
RunFn SetupCompile(CLI::App& sub);
RunFn SetupDecompile(CLI::App& sub);
RunFn SetupInspect(CLI::App& sub);
RunFn SetupSim(CLI::App& sub);
RunFn SetupSweep(CLI::App& sub);
RunFn SetupStudy(CLI::App& sub);
RunFn SetupGenerate(CLI::App& sub);
RunFn SetupLsp(CLI::App& sub);
RunFn SetupKeygen(CLI::App& sub);
RunFn SetupEstimate(CLI::App& sub);
RunFn SetupExport(CLI::App& sub);

namespace {
constexpr std::array kCommands = {
    Command{"lint", "check plans for errors and report diagnostics", SetupLint},
    Command{"rules", "list every diagnostic code", SetupRules},
    Command{"explain", "explain one diagnostic code with examples",
            SetupExplain},
    Command{"schema", "print the plan language's XSD", SetupSchema},
    Command{"render", "draw a plan as a diagram (DOT, SVG or PNG)",
            SetupRender},
    Command{"export",
            "export a plan's geometry for GIS tools (GeoJSON or KML, WGS84)",
            SetupExport},
    Command{"compile", "compile a plan to a compact binary for vehicle upload",
            SetupCompile},
    Command{"decompile", "turn a binary plan back into canonical XML",
            SetupDecompile},
    Command{"inspect", "show a binary plan's header, sections and status frame",
            SetupInspect},
    Command{"keygen", "make an Ed25519 key pair for signing binary plans",
            SetupKeygen},
    Command{"sim", "dry-run a plan against simulated vehicles and lossy comms",
            SetupSim},
    Command{"sweep",
            "run the paper's experiment: many seeded dry-runs, CSV "
            "and chart",
            SetupSweep},
    Command{"generate",
            "generate plans from a seeded family (generate mcm: MCM "
            "surveys)",
            SetupGenerate},
    Command{"study",
            "the experiment on many plans: mean efficiency with 95 % "
            "intervals across plans",
            SetupStudy},
    Command{"lsp",
            "serve the Language Server Protocol on stdin/stdout for editors",
            SetupLsp},
    Command{"estimate",
            "expected mission time (95 % CI) and workload per vehicle from "
            "seeded dry runs",
            SetupEstimate},
};
}  // namespace

std::span<const Command> AllCommands() { return kCommands; }

}  // namespace biimaps::cli
