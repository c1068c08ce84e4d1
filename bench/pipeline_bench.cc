// SPDX-License-Identifier: Apache-2.0
// Google Benchmark over plan files: each library stage on each file.
// scripts/bench.sh generates the plans with tools/plangen and runs this
// with BIIMAPS_BENCH_PLANS set to a colon-separated list of plan files.
//
//   parse_validate/F   XML front end: xerces SAX2 + XSD validation + IR
//                      (the grammar is cached after the first parse)
//   lint/F             every lint check (lint::Lint)
//   check/NAME/F       one check with the analyses it needs, on a fresh
//                      context (goal-structure, cycles, achievability, ...)
//   compile/F          binary plan writer
//   decompile_read/F   binary plan reader (with its canonical re-encoding)
//   decompile_xml/F    IR -> XML printer
//   render_dot/F       DOT writer
// Items per second count goals.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/xml_writer.h"
#include "lint/check.h"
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

// A sink that only counts: a benchmark measures the analysis, not the
// storage of findings.
class CountingSink : public biimaps::DiagnosticSink {
 public:
  void Report(biimaps::Diagnostic) override { ++count; }
  size_t count = 0;
};

biimaps::Plan MustParse(const std::string& xml, const std::string& path) {
  biimaps::DiagnosticList list;
  auto plan =
      biimaps::ParsePlan(xml, path, biimaps::schema::ValidatingOptions(), list);
  if (!plan || list.HasErrors()) {
    std::fprintf(stderr, "%s does not parse cleanly\n", path.c_str());
    std::exit(1);
  }
  return std::move(*plan);
}

void Register(const std::string& path) {
  auto xml = std::make_shared<std::string>(Slurp(path));
  auto plan = std::make_shared<biimaps::Plan>(MustParse(*xml, path));
  auto bytes =
      std::make_shared<std::string>(biimaps::WriteBinaryPlan(*plan)->bytes);
  const std::string name = path.substr(path.find_last_of('/') + 1);
  const auto goals = static_cast<int64_t>(plan->goals.size());
  auto per_goal = [goals](benchmark::State& state) {
    state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * goals);
  };
  auto add = [](const std::string& label, auto body) {
    benchmark::RegisterBenchmark(label.c_str(), body)
        ->Unit(benchmark::kMillisecond);
  };
  add("parse_validate/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(biimaps::ParsePlan(
          *xml, path, biimaps::schema::ValidatingOptions(), list));
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                            static_cast<int64_t>(xml->size()));
    per_goal(state);
  });
  // The two halves of LoadPlanFileThen's fast path (lint and compile on
  // big plans): validation alone, and the build beside it.
  add("schema_accepts/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      benchmark::DoNotOptimize(
          biimaps::SchemaAccepts(*xml, biimaps::schema::ValidatingOptions()));
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                            static_cast<int64_t>(xml->size()));
    per_goal(state);
  });
  add("build_accepted/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(
          biimaps::BuildAccepted(*xml, path, biimaps::FrontEndOptions{}, list));
    }
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                            static_cast<int64_t>(xml->size()));
    per_goal(state);
  });
  add("lint/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      CountingSink sink;
      benchmark::DoNotOptimize(biimaps::lint::Lint(*plan, {}, sink));
    }
    per_goal(state);
  });
  for (const biimaps::lint::Check& check : biimaps::lint::AllChecks()) {
    add("check/" + std::string(check.name) + "/" + name,
        [=](benchmark::State& state) {
          for (auto _ : state) {
            CountingSink sink;
            biimaps::lint::Reporter reporter(*plan, {}, sink);
            biimaps::lint::LintContext context(*plan);
            check.run(context, reporter);
            benchmark::DoNotOptimize(sink.count);
          }
          per_goal(state);
        });
  }
  add("compile/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      benchmark::DoNotOptimize(biimaps::WriteBinaryPlan(*plan));
    }
    per_goal(state);
  });
  add("decompile_read/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      biimaps::DiagnosticList list;
      benchmark::DoNotOptimize(biimaps::ReadBinaryPlan(*bytes, name, list));
    }
    per_goal(state);
  });
  add("decompile_xml/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      benchmark::DoNotOptimize(biimaps::WritePlanXml(*plan, ""));
    }
    per_goal(state);
  });
  add("render_dot/" + name, [=](benchmark::State& state) {
    for (auto _ : state) {
      std::ostringstream out;
      biimaps::render::WriteDot(*plan, {}, out);
      benchmark::DoNotOptimize(out.str());
    }
    per_goal(state);
  });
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
