// SPDX-License-Identifier: Apache-2.0
// `biimaps render PLAN`: the plan as a diagram, DOT from render/'s writer,
// SVG and PNG laid out in-process by Graphviz in the drawing module
// (cli/draw_module.h); with --view map, the plan's geometry on a chart,
// SVG from map/ and PNG from librsvg in the module. A plan with errors (front
// end or lint) is not drawn unless --lint asks for the drawing as a lint
// report, with the findings marked on their goals.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/draw_module.h"
#include "cli/plan_input.h"
#include "compiler/atomic_file.h"
#include "compiler/spelling.h"
#include "lint/linter.h"
#include "map/map_view.h"
#include "render/dot_writer.h"
#include "render/marks.h"
#include "render/plan_view.h"
#include "report/diagnostic_printer.h"
#include "report/lint_report.h"
#include "report/source_cache.h"
#include "schema/plan_schema.h"

namespace biimaps::cli {
using report::LintReport;
using report::PrintTextReport;
using report::SourceCache;

namespace {

struct RenderCommandOptions {
  std::string file;
  std::string stdin_name;  // --stdin-filename
  std::string format = "dot";
  const CLI::Option* format_option = nullptr;  // -T given?
  std::string view = "tree";
  std::string output;
  std::string focus;
  uint32_t depth = 0;
  const CLI::Option* depth_option = nullptr;  // depth given?
  uint32_t max_nodes = render::kDefaultMaxNodes;
  const CLI::Option* max_nodes_option = nullptr;  // --max-nodes given?
  bool no_operations = false;
  std::string rankdir = "TB";
  bool lint = false;
};

// A loaded plan and everything the front end and the linter said.
struct Checked {
  PlanSource source;
  std::optional<Plan> plan;
  std::vector<Diagnostic> diagnostics;  // sorted
  bool errors = false;
  std::vector<Diagnostic> drawing_notes;  // what drawing it said (BIM9xx)
};

// Front end, then (on a plan it accepted) the linter, as `biimaps lint`
// does. Returns nullopt after printing an I/O failure.
std::optional<Checked> LoadAndLint(const RenderCommandOptions& options,
                                   const Io& io) {
  std::optional<PlanSource> source =
      OpenPlanArgument(options.file, options.stdin_name, io);
  if (!source) return std::nullopt;
  DiagnosticList list;
  ErrorCounter counter(list);
  LoadResult loaded;
  if (source->text) {
    loaded.plan = ParsePlan(*source->text, source->name,
                            schema::ValidatingOptions(), counter);
  } else {
    loaded = schema::LoadPlan(source->name, counter);
  }
  if (!loaded.status.ok()) {
    io.err << "error: " << loaded.status.message() << '\n';
    return std::nullopt;
  }
  if (loaded.plan && counter.errors() == 0) {
    (void)lint::Lint(*loaded.plan, lint::LintOptions{}, counter);
  }
  Checked checked{std::move(*source),
                  std::move(loaded.plan),
                  list.Take(),
                  counter.errors() > 0,
                  {}};
  SortDiagnostics(checked.diagnostics);
  return checked;
}

void PrintDiagnostics(const PlanSource& source, std::vector<Diagnostic> d,
                      const Io& io) {
  LintReport report;
  report.files.push_back({source.name, std::nullopt});
  report.diagnostics = std::move(d);
  SourceCache sources;
  if (source.text) sources.Add(source.name, *source.text);
  PrintTextReport(report, sources, /*color=*/false, io.err);
}

// The DOT, or nullopt after printing why the options do not fit the plan.
std::optional<std::string> MakeDot(const RenderCommandOptions& options,
                                   Checked& checked, const Io& io) {
  const Plan& plan = *checked.plan;
  render::RenderOptions render;
  if (!options.focus.empty()) {
    render.focus = FindGoal(plan, options.focus);
    if (render.focus == kNone) {
      ClosestName closest(options.focus);
      for (const Goal& goal : plan.goals) closest.Consider(goal.name);
      io.err << "error: --focus: no goal named '" << options.focus << "'";
      if (!closest.best().empty()) io.err << "; " << closest.DidYouMean();
      io.err << '\n';
      return std::nullopt;
    }
  }
  if (options.depth_option->count() > 0) render.depth = options.depth;
  render.operations = !options.no_operations;
  render.rankdir = options.rankdir == "LR" ? render::RankDir::kLeftToRight
                                           : render::RankDir::kTopToBottom;
  if (options.lint) {
    render.marks = render::MarksFromDiagnostics(plan, checked.diagnostics);
  }
  DiagnosticList notes;
  render::FoldToBudget(plan, options.max_nodes, render, notes);
  checked.drawing_notes = notes.Take();
  std::ostringstream dot;
  render::WriteDot(plan, render, dot);
  return dot.str();
}

// The tree view: DOT, or SVG/PNG laid out by Graphviz; nullopt after
// printing why not.
std::optional<std::string> DrawTree(const RenderCommandOptions& options,
                                    Checked& checked, const Io& io) {
  std::optional<std::string> dot = MakeDot(options, checked, io);
  if (!dot || options.format == "dot") return dot;
  std::string image;
  if (Status error =
          RenderDotInModule(*dot, /*png=*/options.format == "png", image);
      !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return std::nullopt;
  }
  return image;
}

// The map view (map/): SVG, or that SVG rasterised to PNG.
std::optional<std::string> DrawMap(const RenderCommandOptions& options,
                                   const Checked& checked, const Io& io) {
  map::MapOptions view;
  view.executable = !checked.errors;
  if (options.lint) {
    view.marks =
        render::MarksFromDiagnostics(*checked.plan, checked.diagnostics);
  }
  std::string svg = map::WriteMapSvg(*checked.plan, view);
  if (options.format == "svg") return svg;
  std::string png;
  if (Status error = SvgToPngInModule(svg, png); !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return std::nullopt;
  }
  return png;
}

// Writes the drawing to -o FILE or stdout; returns the exit code.
int Emit(const RenderCommandOptions& options, const std::string& bytes,
         const Io& io) {
  if (options.output.empty()) {
    io.out << bytes;
    io.out.flush();
    return kExitOk;
  }
  if (Status error = WriteFileAtomically(options.output, bytes); !error.ok()) {
    io.err << "error: " << error.message() << '\n';
    return kExitUsage;
  }
  return kExitOk;
}

// --view map draws SVG (the default there) or PNG, and takes none of the
// tree's options. False after printing why the options do not fit.
bool CheckMapOptions(RenderCommandOptions& options, const Io& io) {
  if (options.view != "map") return true;
  if (options.format_option->count() == 0) options.format = "svg";
  if (options.format == "dot") {
    io.err << "error: --view map draws -T svg or -T png, not dot\n";
    return false;
  }
  if (!options.focus.empty() || options.depth_option->count() > 0 ||
      options.max_nodes_option->count() > 0 || options.no_operations ||
      options.rankdir != "TB") {
    io.err << "error: --focus, --depth, --max-nodes, --no-operations and "
              "--rankdir are for the tree view\n";
    return false;
  }
  return true;
}

int RunRender(RenderCommandOptions options, const Io& io) {
  if (!CheckMapOptions(options, io)) return kExitUsage;
  if (options.format == "png" && options.output.empty()) {
    io.err << "error: PNG output needs -o FILE (it is binary)\n";
    return kExitUsage;
  }
  std::optional<Checked> checked = LoadAndLint(options, io);
  if (!checked) return kExitUsage;
  if (!checked->plan || (checked->errors && !options.lint)) {
    PrintDiagnostics(checked->source, std::move(checked->diagnostics), io);
    return kExitFindings;
  }
  std::optional<std::string> drawing = options.view == "map"
                                           ? DrawMap(options, *checked, io)
                                           : DrawTree(options, *checked, io);
  if (!drawing) return kExitUsage;
  std::vector<Diagnostic> printed = checked->drawing_notes;
  if (options.lint) {
    printed.insert(printed.end(), checked->diagnostics.begin(),
                   checked->diagnostics.end());
    SortDiagnostics(printed);
  }
  if (options.lint || !printed.empty())
    PrintDiagnostics(checked->source, printed, io);
  const int code = Emit(options, *drawing, io);
  if (code != kExitOk) return code;
  return checked->errors ? kExitFindings : kExitOk;
}

}  // namespace

RunFn SetupRender(CLI::App& sub) {
  auto options = std::make_shared<RenderCommandOptions>();
  sub.add_option("plan", options->file,
                 "plan file (XML) to draw; - reads it from standard input")
      ->required()
      ->type_name("PLAN");
  options->format_option =
      sub.add_option("-T,--format", options->format,
                     "output format: dot, svg or png (default dot; svg for "
                     "--view map)")
          ->check(CLI::IsMember({"dot", "svg", "png"}))
          ->type_name("FORMAT");
  sub.add_option("--view", options->view,
                 "tree: the goal tree (default); map: the mission geometry "
                 "on a chart in plan metres")
      ->check(CLI::IsMember({"tree", "map"}))
      ->type_name("VIEW");
  sub.add_option("-o,--output", options->output,
                 "write to FILE (replaced atomically) instead of stdout; "
                 "required for png")
      ->type_name("FILE");
  sub.add_option("--focus", options->focus,
                 "draw only GOAL's subtree, its ancestors and the goals its "
                 "dependencies touch")
      ->type_name("GOAL");
  options->depth_option =
      sub.add_option("--depth", options->depth,
                     "fold goals more than N levels below the root into one "
                     "node per subtree")
          ->check(CLI::Range(0u, 1000000u))
          ->type_name("N");
  options->max_nodes_option =
      sub.add_option("--max-nodes", options->max_nodes,
                     "fold a plan of more goals than N, when neither --focus "
                     "nor --depth is given, at the deepest level that draws "
                     "at most N goal nodes (default " +
                         std::to_string(render::kDefaultMaxNodes) +
                         "; 0: never fold)")
          ->check(CLI::Range(0u, 100000000u))
          ->type_name("N");
  sub.add_flag("--no-operations", options->no_operations,
               "leave out the goals' operations");
  sub.add_option("--rankdir", options->rankdir,
                 "tree direction: TB (top to bottom, default) or LR")
      ->check(CLI::IsMember({"TB", "LR"}))
      ->type_name("DIR");
  sub.add_flag("--lint", options->lint,
               "run the linter and mark findings on the goals (errors red, "
               "warnings amber); draws plans with errors; exit 1 if any");
  AddStdinFilenameOption(sub, options->stdin_name);
  return [options](const Io& io) { return RunRender(*options, io); };
}

}  // namespace biimaps::cli
