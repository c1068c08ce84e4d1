// The legend: one row per symbol the drawing uses, each with a sample
// drawn the way dot_writer.cc and goal_label.cc draw the real thing.
#include <fmt/format.h>

#include "render/dot_style.h"
#include "render/goal_label.h"
#include "render/title_block.h"

namespace biimaps::render {
namespace {

struct Box {
  std::string_view fill = style::kGoalFill;
  std::string_view border = style::kInk;
  int width = 1;
  bool dashed = false;
  bool twice = false;  // double border
};

std::string SampleBox(std::string_view html, const Box& box) {
  std::string table = fmt::format(
      R"(<TABLE BORDER="{}" STYLE="rounded{}" COLOR="{}" BGCOLOR="{}" CELLBORDER="0" CELLPADDING="2"><TR><TD>{}</TD></TR></TABLE>)",
      box.width, box.dashed ? ",dashed" : "", box.border, box.fill, html);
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

std::string LegendRow(std::string_view sample, std::string_view text) {
  return fmt::format(
      R"(<TR><TD ALIGN="CENTER">{}</TD><TD ALIGN="LEFT" BALIGN="LEFT">{}</TD></TR>)", sample,
      Font(text, 9, style::kMuted));
}

void StructureRows(const Features& f, std::string& rows) {
  rows += LegendRow(SampleBox(Small("<B>goal</B><BR/>id · priority"), {}),
                    "goal: name, id, priority (10 is chosen first)");
  if (f.operations) {
    rows += LegendRow(SampleBox(Small("operation"),
                                {.fill = "white", .border = style::kOperationBorder}),
                      "its operation; on a goal with sub-goals, a payload<BR/>that runs while they do");
  }
  rows += LegendRow(Font("──────", 10, style::kTreeEdge), "sub-goal");
  if (f.non_leaf) {
    rows += LegendRow(Small("<I>∧ and  ∨ or  ≥ at least k</I>"),
                      "which sub-goals complete the goal");
  }
  if (f.dependencies) {
    rows += LegendRow(Font("┈┈┈┈▸", 10, style::kDependency),
                      "dependency: the goal at the tail completes first");
  }
  if (f.junctions) {
    rows += LegendRow(
        SampleBox(Font("or", 9, style::kDependency),
                  {.fill = "white", .border = style::kDependency}),
        "dependency on alternatives (or, k of n)");
  }
  if (f.constraints) {
    rows += LegendRow(Font("only if battery ≥ 40", 9, style::kMuted),
                      "constraint: ready only while the world allows");
  }
}

void BehaviourRows(const Features& f, std::string& rows) {
  if (f.floating) {
    rows += LegendRow(
        SampleBox(Small("floating") + "<BR/>" +
                      Font("when leak = true", 8, style::kFloatingInk),
                  {.fill = style::kFloatingFill,
                   .border = style::kFloatingInk,
                   .dashed = true}),
        "floating goal: an event handler that runs while its<BR/>constraint holds; its parent does not wait for it");
  }
  if (f.execution_lock) {
    rows += LegendRow(SampleBox(Badge("EXECUTION LOCK"), {.width = 3}),
                      "execution lock: one vehicle at a time inside");
  }
  if (f.completion_lock) {
    rows += LegendRow(SampleBox(Badge("COMPLETION LOCK"), {.twice = true}),
                      "completion lock: the vehicle that starts inside<BR/>finishes it before anything else");
  }
  if (f.template_cluster) {
    rows += LegendRow(SampleBox(Small("target template"),
                                {.fill = style::kTemplateFill,
                                 .border = style::kTemplateInk,
                                 .dashed = true}),
                      "copied under the root for each target found");
  }
  if (f.folded) {
    rows += LegendRow(SampleBox(Small("<B>N goals</B>"),
                                {.fill = style::kFoldedFill,
                                 .border = style::kMuted,
                                 .dashed = true}),
                      "a subtree folded by --depth");
  }
  if (f.context) {
    rows += LegendRow(SampleBox(Font("goal", 9, style::kContextInk),
                                {.fill = style::kContextFill,
                                 .border = style::kContextInk}),
                      "outside the focus, shown for context");
  }
}

void LintRows(const Features& f, std::string& rows) {
  const auto row = [&](Severity severity, std::string_view fill,
                       std::string_view text) {
    const std::string_view ink = style::MarkInk(severity);
    rows += LegendRow(
        SampleBox(Font(fmt::format("<B>{} BIMnnn</B>", style::MarkGlyph(severity)),
                       9, ink),
                  {.fill = fill, .border = ink, .width = 2}),
        text);
  };
  if (f.errors) row(Severity::kError, style::kErrorFill, "lint error (messages in the tooltip)");
  if (f.warnings) row(Severity::kWarning, style::kWarningFill, "lint warning");
  if (f.notes) row(Severity::kNote, style::kGoalFill, "lint note");
}

}  // namespace

std::string LegendTable(const Features& features) {
  std::string rows = fmt::format(R"(<TR><TD COLSPAN="2" ALIGN="LEFT">{}</TD></TR>)",
                                 Font("<B>legend</B>", 10, style::kInk));
  StructureRows(features, rows);
  BehaviourRows(features, rows);
  LintRows(features, rows);
  return fmt::format(
      R"(<TABLE BORDER="1" COLOR="#d5d8dc" CELLBORDER="0" CELLSPACING="2" CELLPADDING="2">{}</TABLE>)",
      rows);
}

}  // namespace biimaps::render
