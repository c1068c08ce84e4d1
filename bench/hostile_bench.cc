// SPDX-License-Identifier: Apache-2.0
// Google Benchmark of the hostile shapes (docs/security.md), each at x1,
// x2 and x4 of its size, so that a cost growing faster than the input
// shows as a ratio above 2 between neighbours:
//
//   hostile_deep/N         LoadPlanFileThen on a goal nested N <and>s deep
//                          (over 1 MiB: the validating thread is cancelled
//                          at BIM004)
//   hostile_attributes/N   ParsePlan on one element with N unknown
//                          attributes (one tag-start lookup per tag, and
//                          at most 100 diagnostics)
//   hostile_one_line/N     the text report of N diagnostics on one long
//                          non-ASCII line (LineMap's checkpoints)
//   hostile_fleet/N        the deep check of 3 goals and N identical
//                          vehicles (moves of idle twins tried once; 120
//                          is near the size limit, beyond it nothing runs)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "report/diagnostic_printer.h"
#include "schema/plan_schema.h"
#include "tests/compiler/hostile_shapes.h"

namespace {

namespace fs = std::filesystem;

class NullSink : public biimaps::DiagnosticSink {
 public:
  void Report(biimaps::Diagnostic) override {}
};

void Deep(benchmark::State& state) {
  const auto depth = static_cast<size_t>(state.range(0));
  const fs::path path = fs::temp_directory_path() /
                        ("biimaps-bench-deep-" + std::to_string(::getpid()));
  std::ofstream(path) << biimaps::testing::DeepPlan(depth);
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores): `_` only counts
  for (auto _ : state) {
    NullSink sink;
    benchmark::DoNotOptimize(biimaps::LoadPlanFileThen(
        path.string(), biimaps::schema::ValidatingOptions(), sink,
        [](const biimaps::Plan&, biimaps::DiagnosticSink&) {}));
  }
  fs::remove(path);
}

void Attributes(benchmark::State& state) {
  const std::string xml =
      biimaps::testing::ManyAttributesPlan(static_cast<size_t>(state.range(0)));
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores): `_` only counts
  for (auto _ : state) {
    NullSink sink;
    benchmark::DoNotOptimize(biimaps::ParsePlan(
        xml, "p.xml", biimaps::schema::ValidatingOptions(), sink));
  }
}

void OneLine(benchmark::State& state) {
  const auto count = static_cast<size_t>(state.range(0));
  const std::string xml = biimaps::testing::OneLinePlan(count);
  biimaps::report::LintReport report;
  report.files.push_back({"p.xml", std::nullopt});
  // One diagnostic at each goal's '<', as the front end would place them.
  biimaps::LineMap lines(xml);
  for (size_t at = xml.find("<goal", 1); at != std::string::npos;
       at = xml.find("<goal", at + 1)) {
    report.diagnostics.push_back(
        biimaps::MakeDiagnostic<biimaps::Code::kSchemaViolation>(
            "p.xml", lines.LocOf(at), "x"));
  }
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores): `_` only counts
  for (auto _ : state) {
    biimaps::report::SourceCache sources;
    sources.Add("p.xml", xml);
    std::ostringstream out;
    biimaps::report::PrintTextReport(report, sources, false, out);
    benchmark::DoNotOptimize(out.str().size());
  }
}

void Fleet(benchmark::State& state) {
  NullSink sink;
  const std::optional<biimaps::Plan> plan = biimaps::ParsePlan(
      biimaps::testing::FleetPlan(3, static_cast<size_t>(state.range(0))),
      "fleet.xml", biimaps::schema::ValidatingOptions(), sink);
  // NOLINTNEXTLINE(clang-analyzer-deadcode.DeadStores): `_` only counts
  for (auto _ : state) {
    benchmark::DoNotOptimize(biimaps::executor::Explore(*plan));
  }
}

}  // namespace

BENCHMARK(Deep)
    ->Name("hostile_deep")
    ->Arg(100'000)
    ->Arg(200'000)
    ->Arg(400'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(Attributes)
    ->Name("hostile_attributes")
    ->Arg(20'000)
    ->Arg(40'000)
    ->Arg(80'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(OneLine)
    ->Name("hostile_one_line")
    ->Arg(10'000)
    ->Arg(20'000)
    ->Arg(40'000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(Fleet)
    ->Name("hostile_fleet")
    ->Arg(30)
    ->Arg(60)
    ->Arg(120)
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
