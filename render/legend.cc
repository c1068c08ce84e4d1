// SPDX-License-Identifier: Apache-2.0
// The legend: one row per symbol the drawing uses, each with a sample
// drawn the way dot_writer.cc and goal_label.cc draw the real thing.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "render/dot_style.h"
#include "render/goal_label.h"
#include "render/title_block.h"

namespace biimaps::render {
namespace {

struct Box {
  std::string_view fill = style::kGoalFill;
  std::string_view border = style::kInk;
  int width = 1;
  std::string_view line = "";  // "", "dashed" or "dotted"
  bool twice = false;          // double border
};

std::string SampleBox(std::string_view html, const Box& box) {
  std::string table = fmt::format(
      R"(<TABLE BORDER="{}" STYLE="rounded{}{}" COLOR="{}" BGCOLOR="{}" CELLBORDER="0" CELLPADDING="2"><TR><TD>{}</TD></TR></TABLE>)",
      box.width, box.line.empty() ? "" : ",", box.line, box.border, box.fill,
      html);
  if (!box.twice) return table;
  return fmt::format(
      R"(<TABLE BORDER="1" STYLE="rounded" COLOR="{}" CELLBORDER="0" CELLPADDING="1" CELLSPACING="0"><TR><TD>{}</TD></TR></TABLE>)",
      box.border, table);
}

std::string Small(std::string_view html) { return Font(html, 9, style::kInk); }

std::string Badge(std::string_view text) {
  return fmt::format(
      R"(<TABLE BORDER="0" CELLPADDING="2"><TR><TD BGCOLOR="{}">{}</TD></TR></TABLE>)",
      style::kLockFill, Font(fmt::format("<B>{}</B>", text), 7, "white"));
}

// One entry: a sample cell and its explanation.
std::string LegendRow(std::string_view sample, std::string_view text) {
  return fmt::format(
      R"(<TD ALIGN="CENTER">{}</TD><TD ALIGN="LEFT" BALIGN="LEFT">{}</TD>)",
      sample, Font(text, 9, style::kMuted));
}

// The legend's entries, laid out two to a row to keep the legend short.
struct Entries {
  std::vector<std::string> cells;
  void operator+=(std::string entry) { cells.push_back(std::move(entry)); }
};

void StructureRows(const Features& f, Entries& rows) {
  rows += LegendRow(SampleBox(Small("<B>goal</B><BR/>id · priority"), {}),
                    "goal: name, id, priority (10 is chosen first)");
  if (f.operations) {
    rows += LegendRow(
        SampleBox(Small("operation"),
                  {.fill = "white", .border = style::kOperationBorder}),
        "its operation; on a goal with sub-goals, a payload<BR/>that runs "
        "while they do");
  }
  rows += LegendRow(Font("──────", 10, style::kTreeEdge), "sub-goal");
  if (f.non_leaf) {
    rows += LegendRow(Small("<I>∧ and  ∨ or  ≥ at least k</I>"),
                      "which sub-goals complete the goal");
  }
  if (f.dependencies) {
    rows += LegendRow(Font("<B>· · · · ▸</B>", 10, style::kDependency),
                      "dependency: the goal at the tail completes first");
  }
  if (f.junctions) {
    rows += LegendRow(
        SampleBox(
            Font("or", 9, style::kDependency),
            {.fill = "white", .border = style::kDependency, .line = "dotted"}),
        "dependency on alternatives (or, k of n)");
  }
  if (f.constraints) {
    rows += LegendRow(Font("only if battery ≥ 40", 9, style::kMuted),
                      "constraint: ready only while the world allows");
  }
}

void BehaviourRows(const Features& f, Entries& rows) {
  if (f.floating) {
    rows += LegendRow(
        SampleBox(Small("floating") + "<BR/>" +
                      Font("when leak = true", 8, style::kFloatingInk),
                  {.fill = style::kFloatingFill,
                   .border = style::kFloatingInk,
                   .line = "dashed"}),
        "floating goal: an event handler that runs while its<BR/>constraint "
        "holds; its parent does not wait for it");
  }
  if (f.execution_lock) {
    rows += LegendRow(SampleBox(Badge("EXECUTION LOCK"), {.width = 3}),
                      "execution lock: one vehicle at a time inside");
  }
  if (f.completion_lock) {
    rows += LegendRow(SampleBox(Badge("COMPLETION LOCK"), {.twice = true}),
                      "completion lock: the vehicle that starts "
                      "inside<BR/>finishes it before anything else");
  }
  if (f.template_cluster) {
    rows += LegendRow(
        SampleBox(Small("target template"), {.fill = style::kTemplateFill,
                                             .border = style::kTemplateInk,
                                             .line = "dashed"}),
        "copied under the root for each target found");
  }
  if (f.folded) {
    rows += LegendRow(
        SampleBox(Small("<B>N goals</B>"), {.fill = style::kFoldedFill,
                                            .border = style::kMuted,
                                            .line = "dashed"}),
        "a subtree folded by --depth");
  }
  if (f.context) {
    rows += LegendRow(
        SampleBox(Font("goal", 9, style::kContextInk),
                  {.fill = style::kContextFill, .border = style::kContextInk}),
        "outside the focus, shown for context");
  }
}

void LintRows(const Features& f, Entries& rows) {
  const auto row = [&](Severity severity, std::string_view fill,
                       std::string_view text) {
    const std::string_view ink = style::MarkInk(severity);
    rows += LegendRow(SampleBox(Font(fmt::format("<B>{} BIMnnn</B>",
                                                 style::MarkGlyph(severity)),
                                     9, ink),
                                {.fill = fill, .border = ink, .width = 2}),
                      text);
  };
  if (f.errors)
    row(Severity::kError, style::kErrorFill,
        "lint error (messages beside the title and in the tooltip)");
  if (f.warnings) row(Severity::kWarning, style::kWarningFill, "lint warning");
  if (f.notes) row(Severity::kNote, style::kGoalFill, "lint note");
}

}  // namespace

std::string LegendTable(const Features& features) {
  Entries entries;
  StructureRows(features, entries);
  BehaviourRows(features, entries);
  LintRows(features, entries);
  std::string rows =
      fmt::format(R"(<TR><TD COLSPAN="5" ALIGN="LEFT">{}</TD></TR>)",
                  Font("<B>legend</B>", 10, style::kInk));
  const size_t half = (entries.cells.size() + 1) / 2;
  for (size_t i = 0; i < half; ++i) {
    const size_t j = half + i;  // fill the left column first
    rows += "<TR>" + entries.cells[i] + R"(<TD WIDTH="8"></TD>)" +
            (j < entries.cells.size() ? entries.cells[j]
                                      : std::string(R"(<TD></TD><TD></TD>)")) +
            "</TR>";
  }
  return fmt::format(
      R"(<TABLE BORDER="1" COLOR="#d5d8dc" CELLBORDER="0" CELLSPACING="2" CELLPADDING="2">{}</TABLE>)",
      rows);
}

}  // namespace biimaps::render
