// SPDX-License-Identifier: Apache-2.0
// Vehicle software and a CI tool in one, built only from the installed
// package: parses a plan, lints it, compiles it to a binary plan, prints
// the findings as SARIF, and dry-runs it once. Prints one line:
//   <goals> goals, <findings> findings, <bytes> bytes, sarif <results>, sim
//   <time> s
#include <biimaps/version.h>

#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "compiler/binary_writer.h"
#include "compiler/diagnostic.h"
#include "executor/sim/simulation.h"
#include "lint/linter.h"
#include "report/lint_report.h"
#include "report/sarif_output.h"
#include "report/source_cache.h"
#include "schema/plan_schema.h"

int main(int argc, char** argv) {
  if (argc != 3) return 2;
  biimaps::DiagnosticList list;
  biimaps::LoadResult loaded = biimaps::schema::LoadPlan(argv[1], list);
  if (!loaded.status.ok() || !loaded.plan || list.HasErrors()) return 1;
  const biimaps::Plan& plan = *loaded.plan;
  biimaps::lint::Lint(plan, {}, list);

  biimaps::BinaryWriteResult binary = biimaps::WriteBinaryPlan(plan);
  if (!binary.ok()) return 1;

  biimaps::report::LintReport report;
  report.files.push_back({argv[1], std::nullopt});
  report.diagnostics = list.items();
  biimaps::report::SourceCache sources;
  std::ostringstream sarif;
  biimaps::report::WriteSarifReport(report, sources, BIIMAPS_VERSION, sarif);
  std::ofstream(argv[2]) << sarif.str();

  biimaps::executor::sim::SimConfig config;
  config.vehicles = 2;
  config.seed = 1;
  biimaps::StatusOr<biimaps::executor::sim::RunResult> run =
      biimaps::executor::sim::Simulate(plan, config, nullptr);
  if (!run.ok()) {
    std::cerr << run.status().message() << '\n';
    return 1;
  }
  std::cout << plan.goals.size() << " goals, " << list.items().size()
            << " findings, " << binary->bytes.size() << " bytes, sarif "
            << report.diagnostics.size() << ", sim " << std::fixed
            << std::setprecision(1) << run->time_s << " s\n";
  return 0;
}
