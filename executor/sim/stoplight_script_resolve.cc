// SPDX-License-Identifier: Apache-2.0
// ResolveStoplightScript and WriteStoplightScript (stoplight_script.h):
// the user's file against the plan, and a script back to a file.
#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

#include "compiler/xml_escape.h"
#include "executor/sim/stoplight_script.h"

namespace biimaps::executor::sim {
namespace {

// Where a leaf was scripted: by whom, at which goal step (counting goal
// steps only) and where in the file.
struct Placed {
  uint32_t vehicle = kNone;
  size_t position = 0;
  SourceLoc loc;
};

class Resolver {
 public:
  Resolver(const Plan& plan, const StoplightScriptFile& file,
           DiagnosticSink& sink)
      : plan_(plan), graph_(plan), file_(file), sink_(sink) {}

  std::optional<StoplightScript> Run(uint32_t vehicles);

 private:
  template <Code C, typename... Args>
  void Report(SourceLoc loc, Args&&... args) {
    Diagnostic d =
        MakeDiagnostic<C>(file_.file, loc, std::forward<Args>(args)...);
    if (d.severity == Severity::kError) ++errors_;
    sink_.Report(std::move(d));
  }
  void ReportWithNote(Diagnostic d, SourceLoc note_at, std::string note) {
    d.notes.push_back(Note{"", note_at, std::move(note)});
    if (d.severity == Severity::kError) ++errors_;
    sink_.Report(std::move(d));
  }
  std::vector<uint32_t> Vehicles(uint32_t run);
  void Steps(const ScriptVehicleEntry& entry, uint32_t v, VehicleScript& out);
  std::optional<NodeIndex> Goal(const ScriptStepEntry& step);
  void CheckCapabilities(const ScriptVehicleEntry& entry, uint32_t v,
                         const ScriptStepEntry& step, NodeIndex leaf);
  void CheckRole(const ScriptVehicleEntry& entry, uint32_t v);
  static std::string Missing(const GoalGraph& graph, uint32_t v, NodeIndex n);
  void CheckLocks();
  void CheckWhole(NodeIndex lock, const std::vector<Placed>& in);
  void CheckUnscripted();

  const Plan& plan_;
  GoalGraph graph_;
  const StoplightScriptFile& file_;
  DiagnosticSink& sink_;
  size_t errors_ = 0;
  StoplightScript script_;
  std::unordered_map<NodeIndex, Placed> placed_;  // by leaf
};

std::optional<StoplightScript> Resolver::Run(uint32_t vehicles) {
  const auto count = static_cast<uint32_t>(file_.vehicles.size());
  const uint32_t run = vehicles == 0 ? count : vehicles;
  if (run != count) {
    Report<Code::kBadScriptVehicle>(
        file_.loc,
        fmt::format("the script is for {} vehicles, but the run takes {}",
                    count, run));
  }
  const std::vector<uint32_t> index = Vehicles(run);
  script_.vehicles.resize(run);
  for (size_t i = 0; i < file_.vehicles.size(); ++i) {
    if (index[i] == kNone) continue;
    VehicleScript& out = script_.vehicles[index[i]];
    out.role = file_.vehicles[i].role;
    CheckRole(file_.vehicles[i], index[i]);
    Steps(file_.vehicles[i], index[i], out);
  }
  CheckLocks();
  CheckUnscripted();
  if (errors_ > 0) return std::nullopt;
  return std::move(script_);
}

// The fleet index of each entry (kNone when reported): a vehicle of the
// fleet among the first `run`, each once.
std::vector<uint32_t> Resolver::Vehicles(uint32_t run) {
  std::vector<uint32_t> index;
  std::unordered_map<uint32_t, SourceLoc> seen;
  for (const ScriptVehicleEntry& e : file_.vehicles) {
    uint32_t v = 0;
    while (v < plan_.fleet.size() && plan_.fleet[v].name != e.name) ++v;
    index.push_back(kNone);
    if (v == plan_.fleet.size()) {
      Report<Code::kBadScriptVehicle>(
          e.name_loc,
          fmt::format("no vehicle of the fleet is named '{}'", e.name));
    } else if (v >= run) {
      Report<Code::kBadScriptVehicle>(
          e.name_loc,
          fmt::format("'{}' is vehicle {} of the fleet; a run of {} vehicles "
                      "takes the first {}",
                      e.name, v + 1, run, run));
    } else if (auto it = seen.find(v); it != seen.end()) {
      ReportWithNote(MakeDiagnostic<Code::kRepeatedScriptEntry>(
                         file_.file, e.name_loc,
                         fmt::format("vehicle '{}' is scripted twice", e.name)),
                     it->second, "its first script is here");
    } else {
      seen.emplace(v, e.name_loc);
      index.back() = v;
    }
  }
  return index;
}

// The goal a step names: a static, non-floating goal.
std::optional<NodeIndex> Resolver::Goal(const ScriptStepEntry& step) {
  const GoalIndex g = FindGoal(plan_, step.ref);
  if (g == kNone) {
    Report<Code::kUnknownScriptGoal>(
        step.ref_loc, fmt::format("the plan has no goal named '{}'", step.ref));
  } else if (g >= plan_.static_goal_count) {
    Report<Code::kUnknownScriptGoal>(
        step.ref_loc,
        fmt::format("'{}' is in the target template: targets are taken as "
                    "they come by the inspecting vehicles, not scripted",
                    step.ref));
  } else if (graph_.node(g).in_floating) {
    Report<Code::kUnknownScriptGoal>(
        step.ref_loc,
        fmt::format("'{}' is a floating goal: it runs as an event handler, "
                    "not from a script",
                    step.ref));
  } else {
    return g;
  }
  return std::nullopt;
}

void Resolver::Steps(const ScriptVehicleEntry& entry, uint32_t v,
                     VehicleScript& out) {
  for (const ScriptStepEntry& step : entry.steps) {
    if (step.stoplight) {
      out.steps.push_back(StoplightStep{true, kNone});
      continue;
    }
    const std::optional<NodeIndex> g = Goal(step);
    if (!g) continue;
    for (NodeIndex n = *g; n < graph_.SubtreeEnd(*g); ++n) {
      const Node& node = graph_.node(n);
      if (!node.leaf || node.in_floating) continue;
      if (auto it = placed_.find(n); it != placed_.end()) {
        ReportWithNote(
            MakeDiagnostic<Code::kRepeatedScriptEntry>(
                file_.file, step.ref_loc,
                fmt::format("goal '{}' is scripted twice", node.name)),
            it->second.loc, "it is first scripted here");
        continue;
      }
      CheckCapabilities(entry, v, step, n);
      placed_[n] = Placed{v, out.steps.size(), step.ref_loc};
      out.steps.push_back(StoplightStep{false, n});
    }
  }
}

// The capabilities node n of `graph` needs that v lacks, "'camera',
// 'hover'".
std::string Resolver::Missing(const GoalGraph& graph, uint32_t v, NodeIndex n) {
  const std::vector<uint32_t>& has = graph.VehicleCapabilities(v);
  std::string out;
  for (uint32_t c : graph.node(n).capabilities) {
    if (std::binary_search(has.begin(), has.end(), c)) continue;
    if (!out.empty()) out += ", ";
    out += fmt::format("'{}'", graph.capability_names()[c]);
  }
  return out;
}

void Resolver::CheckCapabilities(const ScriptVehicleEntry& entry, uint32_t v,
                                 const ScriptStepEntry& step, NodeIndex leaf) {
  if (graph_.CanDo(v, leaf)) return;
  Report<Code::kIncapableScriptVehicle>(
      step.ref_loc,
      fmt::format("'{}' cannot do '{}': it lacks {}", entry.name,
                  graph_.node(leaf).name, Missing(graph_, v, leaf)));
}

// A vehicle that takes targets must be able to do the template's leaves.
void Resolver::CheckRole(const ScriptVehicleEntry& entry, uint32_t v) {
  if (entry.role == ScriptRole::kSurvey || !plan_.targets ||
      !graph_.ValidBlock(0, 0)) {
    return;
  }
  GoalGraph graph(plan_);
  const Instance& inst = graph.instances()[graph.Instantiate(0, 0, {})];
  for (NodeIndex n = inst.first; n < graph.SubtreeEnd(inst.first); ++n) {
    if (!graph.node(n).leaf || graph.CanDo(v, n)) continue;
    Report<Code::kIncapableScriptVehicle>(
        entry.role_loc,
        fmt::format("'{}' has role '{}' but cannot do the target template's "
                    "'{}': it lacks {}",
                    entry.name, ScriptRoleName(entry.role),
                    plan_.goals[graph.node(n).goal].name,
                    Missing(graph, v, n)));
    return;
  }
}

// Every locked goal with scripted leaves: all of them on one vehicle, one
// after another among its goal steps.
void Resolver::CheckLocks() {
  for (NodeIndex g = 0; g < plan_.static_goal_count; ++g) {
    const biimaps::Goal& goal = plan_.goals[g];
    if (!(goal.execution_lock || goal.completion_lock) || IsLeaf(goal)) {
      continue;
    }
    std::vector<Placed> in;
    for (NodeIndex n = g; n < graph_.SubtreeEnd(g); ++n) {
      if (auto it = placed_.find(n); it != placed_.end()) {
        in.push_back(it->second);
      }
    }
    if (in.empty()) continue;
    const Placed& first = in.front();
    for (const Placed& p : in) {
      if (p.vehicle != first.vehicle) {
        ReportWithNote(
            MakeDiagnostic<Code::kSplitLockedGoal>(
                file_.file, p.loc,
                fmt::format("locked goal '{}' is split between '{}' and '{}'",
                            goal.name, plan_.fleet[first.vehicle].name,
                            plan_.fleet[p.vehicle].name)),
            first.loc, "its first leaf is scripted here");
        return;
      }
    }
    CheckWhole(g, in);
  }
}

// The leaves of `lock` scripted to one vehicle: nothing else between them.
void Resolver::CheckWhole(NodeIndex lock, const std::vector<Placed>& in) {
  size_t lo = in.front().position;
  size_t hi = lo;
  for (const Placed& p : in) {
    lo = std::min(lo, p.position);
    hi = std::max(hi, p.position);
  }
  const std::vector<StoplightStep>& steps =
      script_.vehicles[in.front().vehicle].steps;
  for (size_t i = lo; i <= hi; ++i) {
    if (steps[i].stoplight || graph_.Contains(lock, steps[i].goal)) continue;
    const Placed& inside = placed_.at(steps[i].goal);
    ReportWithNote(
        MakeDiagnostic<Code::kSplitLockedGoal>(
            file_.file, inside.loc,
            fmt::format("'{}' interrupts locked goal '{}' in the script of "
                        "'{}'",
                        graph_.node(steps[i].goal).name, plan_.goals[lock].name,
                        plan_.fleet[in.front().vehicle].name)),
        in.front().loc, "the locked goal's first leaf is scripted here");
    return;
  }
}

// A leaf that nobody does is missed: worth a warning, not a refusal (the
// user may mean to leave it).
void Resolver::CheckUnscripted() {
  for (NodeIndex n = 0; n < plan_.static_goal_count; ++n) {
    const Node& node = graph_.node(n);
    if (!node.leaf || node.in_floating || placed_.count(n) > 0) continue;
    Report<Code::kUnscriptedGoal>(file_.loc, node.name);
  }
}

// Text for inside an XML comment, which may not hold "--".
std::string CommentText(std::string_view text) {
  std::string out = EscapeXml(text);
  for (size_t at = out.find("--"); at != std::string::npos;
       at = out.find("--", at)) {
    out.replace(at, 2, "- -");
  }
  return out;
}

}  // namespace

std::optional<StoplightScript> ResolveStoplightScript(
    const Plan& plan, const StoplightScriptFile& script, uint32_t vehicles,
    DiagnosticSink& sink) {
  return Resolver(plan, script, sink).Run(vehicles);
}

std::string WriteStoplightScript(const Plan& plan,
                                 const StoplightScript& script) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += fmt::format(
      "<!-- Stoplight script for plan '{}', {} vehicles (docs/stoplight.md).\n"
      "     Every vehicle first waits at the start stoplight until it has\n"
      "     heard every other vehicle. -->\n",
      CommentText(plan.name), script.vehicles.size());
  out += "<stoplight-script format=\"1\">\n";
  for (uint32_t v = 0; v < script.vehicles.size(); ++v) {
    const VehicleScript& vs = script.vehicles[v];
    out += fmt::format("  <vehicle name=\"{}\" role=\"{}\"{}>\n",
                       EscapeXml(plan.fleet[v].name), ScriptRoleName(vs.role),
                       vs.steps.empty() ? "/" : "");
    if (vs.steps.empty()) continue;
    for (const StoplightStep& step : vs.steps) {
      if (step.stoplight) {
        out += "    <stoplight/>\n";
      } else {
        out += fmt::format("    <goal ref=\"{}\"/>\n",
                           EscapeXml(plan.goals[step.goal].name));
      }
    }
    out += "  </vehicle>\n";
  }
  out += "</stoplight-script>\n";
  return out;
}

}  // namespace biimaps::executor::sim
