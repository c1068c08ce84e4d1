// Google Benchmark over generated plans: parse+validate, lint, compile,
// decompile (binary read), DOT rendering. scripts/bench.sh generates the
// plans with tools/plangen and runs this with BIIMAPS_BENCH_PLANS set to a
// colon-separated list of plan files; one benchmark per stage and file.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "lint/linter.h"
#include "render/dot_writer.h"
#include "schema/plan_schema.h"

namespace {

std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

biimaps::Plan MustParse(const std::string& xml, const std::string& path) {
  biimaps::DiagnosticList list;
  auto plan = biimaps::ParsePlan(xml, path, biimaps::schema::ValidatingOptions(), list);
  if (!plan || list.HasErrors()) {
    std::fprintf(stderr, "%s does not parse cleanly\n", path.c_str());
    std::exit(1);
  }
  return std::move(*plan);
}

void Register(const std::string& path) {
  auto xml = std::make_shared<std::string>(Slurp(path));
  auto plan = std::make_shared<biimaps::Plan>(MustParse(*xml, path));
  auto bytes = std::make_shared<std::string>(biimaps::WriteBinaryPlan(*plan).bytes);
  const std::string name = path.substr(path.find_last_of('/') + 1);
  auto per_goal = [plan](benchmark::State& state) {
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * plan->goals.size()));
  };
  benchmark::RegisterBenchmark(("parse_validate/" + name).c_str(), [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(
          biimaps::ParsePlan(*xml, path, biimaps::schema::ValidatingOptions(), list));
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * xml->size()));
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("lint/" + name).c_str(), [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(biimaps::lint::Lint(*plan, {}, list));
    }
    per_goal(state);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("compile/" + name).c_str(), [=](benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(biimaps::WriteBinaryPlan(*plan));
    per_goal(state);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("decompile_read/" + name).c_str(), [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(biimaps::ReadBinaryPlan(*bytes, name, list));
    }
    per_goal(state);
  })->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark(("render_dot/" + name).c_str(), [=](benchmark::State& state) {
    for (auto _ : state) {
      std::ostringstream out;
      biimaps::render::WriteDot(*plan, {}, out);
      benchmark::DoNotOptimize(out.str());
    }
    per_goal(state);
  })->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  const char* plans = std::getenv("BIIMAPS_BENCH_PLANS");
  if (plans == nullptr || *plans == '\0') {
    std::fprintf(stderr, "set BIIMAPS_BENCH_PLANS=plan.xml[:plan.xml...]\n");
    return 2;
  }
  std::stringstream list(plans);
  for (std::string path; std::getline(list, path, ':');) {
    if (!path.empty()) Register(path);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
