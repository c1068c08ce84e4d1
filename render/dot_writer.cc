// SPDX-License-Identifier: Apache-2.0
#include "render/dot_writer.h"

#include <fmt/format.h>

#include <map>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/dot_style.h"
#include "render/dot_text.h"
#include "render/goal_label.h"
#include "render/marks.h"
#include "render/plan_text.h"
#include "render/plan_view.h"
#include "render/title_block.h"

namespace biimaps::render {
namespace {

// The junction nodes of or / at-least dependencies.
struct Junctions {
  std::vector<std::string> nodes;  // "d6 [label=..., tooltip=...]"
  // Per goal with junctions: "g14; d5; d6" for a rank=same group, so the
  // junctions sit beside the goal rather than floating to the top.
  std::vector<std::string> ranks;
};

// Dependency arrows and their junctions. A template goal's junctions are
// declared inside the template's cluster: a rank=same group that crosses
// the cluster's border would pull the goal out of it.
struct Dependencies {
  Junctions junctions;
  Junctions template_junctions;
  // The junctions in front of each goal, innermost first (the order the
  // arrows run): they join the goal's sibling chain, just left of it.
  std::map<GoalIndex, std::vector<std::string>> chain;
  std::vector<std::pair<std::string, std::string>> edges;
  std::set<std::pair<std::string, std::string>> seen;

  void Add(const std::string& from, const std::string& to) {
    if (from.empty() || to.empty() || from == to) return;
    if (seen.emplace(from, to).second) edges.emplace_back(from, to);
  }
};

struct Context {
  const Plan& plan;
  const RenderOptions& options;
  PlanView view;
  std::map<GoalIndex, std::vector<GoalIndex>> folded_goals;  // by owner
  std::map<GoalIndex, std::vector<Mark>> folded_marks;       // by owner
  Dependencies dependencies;
  Features features;
};

std::span<const Mark> GoalMarks(const Context& c, GoalIndex g) {
  if (!c.options.marks) return {};
  auto it = c.options.marks->goals.find(g);
  if (it == c.options.marks->goals.end()) return {};
  return it->second;
}

std::span<const Mark> FoldedMarks(const Context& c, GoalIndex owner) {
  auto it = c.folded_marks.find(owner);
  if (it == c.folded_marks.end()) return {};
  return it->second;
}

bool IsDrawn(Role role) {
  return role == Role::kGoal || role == Role::kContext;
}

std::string JunctionLabel(const Expr& e) {
  if (e.kind == ExprKind::kOr) return "or";
  if (e.kind == ExprKind::kAnd) return "and";
  return fmt::format("{} of {}", e.n, e.children.size());
}

// The arrows of one dependency expression of a drawn goal: "completed X"
// is an arrow from X; and-ed operands arrow straight into the goal; an
// or / at-least gets a junction node that its operands arrow into.
void AddExpression(Context& c, GoalIndex owner, ExprIndex root,
                   const std::string& target, Junctions& junctions) {
  const Plan& plan = c.plan;
  std::vector<std::pair<ExprIndex, std::string>> stack{{root, target}};
  while (!stack.empty()) {
    auto [index, to] = std::move(stack.back());
    stack.pop_back();
    if (index >= plan.exprs.size()) continue;
    const Expr& e = plan.exprs[index];
    if (e.kind == ExprKind::kCompleted) {
      if (!e.is_this && e.goal < plan.goals.size()) {
        c.dependencies.Add(NodeId(c.view, e.goal), to);
      }
      continue;
    }
    if (e.kind != ExprKind::kAnd && e.kind != ExprKind::kOr &&
        e.kind != ExprKind::kAtLeast) {
      continue;  // not goal logic; the front end reported it
    }
    std::string into = to;
    if (e.kind != ExprKind::kAnd || to != target) {
      into = fmt::format("d{}", index);
      junctions.ranks.back() += "; " + into;
      std::vector<std::string>& chain = c.dependencies.chain[owner];
      chain.insert(chain.begin(), into);
      junctions.nodes.push_back(fmt::format(
          "{} [label={}, tooltip={}]", into, TooltipString(JunctionLabel(e)),
          TooltipString(ExprText(plan, index))));
      c.dependencies.Add(into, to);
    }
    for (size_t k = e.children.size(); k-- > 0;) {
      const ExprIndex child = e.children[k];
      if (child > index) stack.emplace_back(child, into);
    }
  }
}

void CollectDependencies(Context& c) {
  for (GoalIndex g = 0; g < c.plan.goals.size(); ++g) {
    const Role role = c.view.role[g];
    if (role == Role::kHidden) continue;
    const std::string target = NodeId(c.view, g);
    if (role == Role::kCollapsed) {  // structure is folded away too
      for (GoalIndex t : DependencyGoals(c.plan, g)) {
        c.dependencies.Add(NodeId(c.view, t), target);
      }
      continue;
    }
    Junctions& junctions = c.plan.goals[g].in_template
                               ? c.dependencies.template_junctions
                               : c.dependencies.junctions;
    junctions.ranks.push_back(target);
    for (ExprIndex root : c.plan.goals[g].dependencies) {
      AddExpression(c, g, root, target, junctions);
    }
    if (junctions.ranks.back() == target) junctions.ranks.pop_back();
  }
}

void CollectFolded(Context& c) {
  for (GoalIndex g = 0; g < c.plan.goals.size(); ++g) {
    if (c.view.role[g] != Role::kCollapsed) continue;
    const GoalIndex owner = c.view.group[g];
    c.folded_goals[owner].push_back(g);
    for (const Mark& mark : GoalMarks(c, g))
      c.folded_marks[owner].push_back(mark);
  }
}

void NoteMarks(std::span<const Mark> marks, Features& f) {
  for (const Mark& mark : marks) {
    f.errors |= mark.severity == Severity::kError;
    f.warnings |= mark.severity == Severity::kWarning;
    f.notes |= mark.severity == Severity::kNote;
  }
}

Features CollectFeatures(const Context& c) {
  Features f;
  for (GoalIndex g = 0; g < c.plan.goals.size(); ++g) {
    const Role role = c.view.role[g];
    if (role == Role::kHidden) continue;
    NoteMarks(GoalMarks(c, g), f);
    if (role == Role::kCollapsed) continue;
    ++f.drawn_goals;
    const Goal& goal = c.plan.goals[g];
    f.template_cluster |= goal.in_template;
    f.folded |= c.view.folded[g] > 0;
    if (role == Role::kContext) {
      f.context = true;
      continue;
    }
    f.operations |= c.options.operations && goal.operation.has_value();
    f.non_leaf |= !IsLeaf(goal);
    f.floating |= goal.floating;
    f.constraints |= !goal.floating && !goal.constraints.empty();
    f.execution_lock |= goal.execution_lock;
    f.completion_lock |= goal.completion_lock;
  }
  if (c.options.marks) NoteMarks(c.options.marks->plan, f);
  f.dependencies = !c.dependencies.edges.empty();
  f.junctions = !c.dependencies.junctions.nodes.empty() ||
                !c.dependencies.template_junctions.nodes.empty();
  return f;
}

struct Look {
  std::string_view fill;    // "" = the default
  std::string_view border;  // "" = the default
  std::string_view pen;     // "" = the default
  bool dashed = false;
};

// Errors and warnings recolour the node; notes only add their code.
void ApplyMarks(std::span<const Mark> marks, Look& look) {
  if (marks.empty() || WorstSeverity(marks) == Severity::kNote) return;
  const bool error = WorstSeverity(marks) == Severity::kError;
  look.fill = error ? style::kErrorFill : style::kWarningFill;
  look.border = error ? style::kErrorInk : style::kWarningInk;
  look.pen = style::kMarkPenWidth;
}

Look GoalLook(const Context& c, GoalIndex g) {
  const Goal& goal = c.plan.goals[g];
  Look look;
  if (c.view.role[g] == Role::kContext) {
    look = {style::kContextFill, style::kContextInk, "", false};
  } else if (goal.floating) {
    look = {style::kFloatingFill, style::kFloatingInk, "", true};
  } else if (goal.in_template) {
    look = {style::kTemplateFill, style::kTemplateInk, "", false};
  } else if (g == 0) {
    look.fill = style::kRootFill;
  }
  ApplyMarks(GoalMarks(c, g), look);
  if (goal.execution_lock && c.view.role[g] == Role::kGoal) {
    look.pen = style::kLockPenWidth;
  }
  return look;
}

std::string Attributes(const Look& look) {
  std::string out;
  if (!look.fill.empty()) out += fmt::format(", fillcolor=\"{}\"", look.fill);
  if (!look.border.empty()) out += fmt::format(", color=\"{}\"", look.border);
  if (!look.pen.empty()) out += fmt::format(", penwidth={}", look.pen);
  if (look.dashed) out += ", style=\"rounded,filled,dashed\"";
  return out;
}

void WriteGoalNode(const Context& c, GoalIndex g, std::string_view indent,
                   std::ostream& out) {
  const Goal& goal = c.plan.goals[g];
  const bool context = c.view.role[g] == Role::kContext;
  const std::span<const Mark> marks = GoalMarks(c, g);
  const std::string label = GoalLabel(
      c.plan, g, {.operations = c.options.operations, .context = context},
      marks);
  out << fmt::format("{}g{} [label=<{}>, tooltip={}{}{}];\n", indent, g, label,
                     TooltipString(GoalTooltip(c.plan, g, marks)),
                     Attributes(GoalLook(c, g)),
                     goal.completion_lock && !context ? ", peripheries=2" : "");
  if (c.view.folded[g] == 0) return;
  const std::vector<GoalIndex>& folded = c.folded_goals.at(g);
  uint32_t floating = 0;
  for (GoalIndex f : folded) floating += c.plan.goals[f].floating ? 1 : 0;
  const std::span<const Mark> folded_marks = FoldedMarks(c, g);
  Look look{style::kFoldedFill, style::kMuted, "", true};
  ApplyMarks(folded_marks, look);
  out << fmt::format(
      "{}c{} [label=<{}>, tooltip={}{}];\n", indent, g,
      FoldedLabel(static_cast<uint32_t>(folded.size()), floating, folded_marks),
      TooltipString(FoldedTooltip(c.plan, folded, folded_marks)),
      Attributes(look));
}

// Junction nodes with their style, and their rank=same groups.
void WriteJunctions(const Junctions& junctions, std::string_view indent,
                    std::ostream& out) {
  if (junctions.nodes.empty()) return;
  out << fmt::format(
      "{0}node [shape=ellipse, style=\"dotted,filled\", fillcolor=white, "
      "color=\"{1}\", fontcolor=\"{1}\", fontsize=9, width=0.3, "
      "height=0.2, margin=\"0.04,0.02\"];\n",
      indent, style::kDependency);
  for (const std::string& node : junctions.nodes) {
    out << indent << node << ";\n";
  }
  for (const std::string& rank : junctions.ranks) {
    out << indent << "{rank=same; " << rank << ";}\n";
  }
}

// "{rank=same; g2 -> g3 -> g4 [style=invis];}" for each drawn goal with
// several drawn children in `in_template`'s part of the plan: invisible
// edges that keep siblings in document order, which `ordering=out` alone
// does not guarantee once dependency arrows cross the tree.
void WriteSiblingOrder(const Context& c, bool in_template,
                       std::string_view indent, std::ostream& out) {
  for (GoalIndex p = 0; p < c.plan.goals.size(); ++p) {
    const Goal& parent = c.plan.goals[p];
    if (!IsDrawn(c.view.role[p]) || parent.in_template != in_template) continue;
    std::string chain;
    size_t count = 0;
    const auto link = [&](std::string_view node) {
      chain += fmt::format("{}{}", count++ == 0 ? "" : " -> ", node);
    };
    for (GoalIndex child : parent.children) {
      if (child <= p || child >= c.plan.goals.size()) continue;
      if (!IsDrawn(c.view.role[child])) continue;
      if (c.plan.goals[child].in_template != in_template) continue;
      auto junctions = c.dependencies.chain.find(child);
      if (junctions != c.dependencies.chain.end()) {
        for (const std::string& junction : junctions->second) link(junction);
      }
      link(fmt::format("g{}", child));
    }
    if (count > 1) {
      out << fmt::format("{}{{rank=same; {} [style=invis];}}\n", indent, chain);
    }
  }
}

void WriteTemplateCluster(const Context& c, std::ostream& out) {
  const TargetTemplate& t = *c.plan.targets;
  const std::string root_name =
      c.plan.goals.empty() ? std::string("the root") : c.plan.goals[0].name;
  const std::string note = fmt::format(
      "one copy under {} per discovered target\npriority {} · up to {} per "
      "vehicle",
      root_name, t.priority, t.max_per_vehicle);
  out << "  subgraph cluster_targets {\n";
  out << fmt::format(
      "    graph [label=<{}<BR/>{}>, style=\"rounded,dashed\", "
      "color=\"{}\", fontcolor=\"{}\", labeljust=l, margin=12];\n",
      Font("<B>target template</B>", 11, style::kTemplateInk),
      Font(WrappedHtml(note, 44), 9, style::kTemplateInk), style::kTemplateInk,
      style::kTemplateInk);
  for (GoalIndex g = 0; g < c.plan.goals.size(); ++g) {
    if (IsDrawn(c.view.role[g]) && c.plan.goals[g].in_template) {
      WriteGoalNode(c, g, "    ", out);
    }
  }
  WriteJunctions(c.dependencies.template_junctions, "    ", out);
  WriteSiblingOrder(c, /*in_template=*/true, "    ", out);
  out << "  }\n";
}

// Parent to child, in child order so that `ordering=out` keeps the
// document's left-to-right order; floating children dashed; each folded
// group under its owner; the template hung under the root.
void WriteHierarchy(const Context& c, std::ostream& out) {
  const Plan& plan = c.plan;
  for (GoalIndex g = 1; g < plan.goals.size(); ++g) {
    const GoalIndex p = plan.goals[g].parent;
    if (!IsDrawn(c.view.role[g]) || p >= g || !IsDrawn(c.view.role[p])) {
      continue;
    }
    if (plan.goals[g].in_template != plan.goals[p].in_template) continue;
    out << fmt::format(
        "  g{} -> g{}{};\n", p, g,
        plan.goals[g].floating
            ? fmt::format(" [style=dashed, color=\"{}\"]", style::kFloatingInk)
            : "");
  }
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    if (c.view.folded[g] > 0 && IsDrawn(c.view.role[g])) {
      out << fmt::format("  g{} -> c{} [style=dashed];\n", g, g);
    }
  }
  if (plan.targets && plan.targets->root < plan.goals.size() &&
      plan.targets->root != 0 && IsDrawn(c.view.role[0]) &&
      IsDrawn(c.view.role[plan.targets->root])) {
    out << fmt::format(
        "  g0 -> g{} [lhead=cluster_targets, style=dashed, color=\"{}\", "
        "fontcolor=\"{}\", label=\" per target\"];\n",
        plan.targets->root, style::kTemplateInk, style::kTemplateInk);
  }
  WriteSiblingOrder(c, /*in_template=*/false, "  ", out);
}

// Dotted arrows. They do not rank the goals (constraint=false), so the
// tree keeps its levels; junctions share their goal's level.
void WriteDependencies(const Context& c, std::ostream& out) {
  const Dependencies& d = c.dependencies;
  if (d.edges.empty()) return;
  out << "  subgraph dependencies {\n";
  out << fmt::format(
      "    edge [style=dotted, color=\"{}\", penwidth=1.5, arrowhead=vee, "
      "arrowsize=0.8, constraint=false];\n",
      style::kDependency);
  for (const auto& [from, to] : d.edges) {
    // A junction's arrow into its goal is ranked: with the rank=same
    // group, that keeps the junction right beside the goal.
    out << fmt::format("    {} -> {}{};\n", from, to,
                       from.starts_with('d') ? " [constraint=true]" : "");
  }
  out << "  }\n";
}

void WriteHeader(const Context& c, std::ostream& out) {
  out << "digraph biimaps {\n";
  out << fmt::format(
      "  graph [rankdir={}, ordering=out, compound=true, nodesep=0.3, "
      "ranksep=0.45, "
      "fontname=\"{}\", labelloc=t, labeljust=l, label=<{}>];\n",
      c.options.rankdir == RankDir::kLeftToRight ? "LR" : "TB", style::kFont,
      TitleBlock(c.plan, c.options, c.features));
  out << fmt::format(
      "  node [shape=box, style=\"rounded,filled\", fontname=\"{}\", "
      "fontsize=11, color=\"{}\", fillcolor=\"{}\", margin=\"0.1,0.05\"];\n",
      style::kFont, style::kInk, style::kGoalFill);
  out << fmt::format(
      "  edge [color=\"{}\", arrowhead=none, fontname=\"{}\", "
      "fontsize=9];\n",
      style::kTreeEdge, style::kFont);
}

}  // namespace

void WriteDot(const Plan& plan, const RenderOptions& options,
              std::ostream& out) {
  Context c{plan, options, BuildView(plan, options), {}, {}, {}, {}};
  CollectFolded(c);
  CollectDependencies(c);
  c.features = CollectFeatures(c);
  WriteHeader(c, out);
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    if (IsDrawn(c.view.role[g]) && !plan.goals[g].in_template) {
      WriteGoalNode(c, g, "  ", out);
    }
  }
  if (c.features.template_cluster && plan.targets) WriteTemplateCluster(c, out);
  if (!c.dependencies.junctions.nodes.empty()) {
    out << "  subgraph junctions {\n";
    WriteJunctions(c.dependencies.junctions, "    ", out);
    out << "  }\n";
  }
  WriteHierarchy(c, out);
  WriteDependencies(c, out);
  out << "}\n";
}

}  // namespace biimaps::render
