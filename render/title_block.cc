// SPDX-License-Identifier: Apache-2.0
#include "render/title_block.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <vector>

#include "render/dot_style.h"
#include "render/dot_text.h"
#include "render/goal_label.h"
#include "render/plan_text.h"

namespace biimaps::render {
namespace {

constexpr size_t kInfoWidth = 70;
constexpr size_t kMaxListedMarks = 12;

// One line of the info column (a single cell, so Graphviz does not
// spread the lines over the legend's height).
std::string LeftRow(std::string_view html) {
  return fmt::format(R"({}<BR ALIGN="LEFT"/>)", html);
}

std::string FleetText(const Plan& plan) {
  std::string text;
  for (const Vehicle& v : plan.fleet) {
    if (!text.empty()) text += "; ";
    text += fmt::format("{} ({} m/s", v.name, NumberText(v.speed));
    for (const std::string& capability : v.capabilities)
      text += ", " + capability;
    text += ")";
  }
  return "fleet: " + (text.empty() ? "none declared" : text);
}

std::string WorldText(const Plan& plan) {
  std::string text;
  for (const WorldVariable& v : plan.variables) {
    if (!text.empty()) text += "; ";
    text += v.name + " (" + (v.source.empty() ? "no source" : v.source) + ")";
  }
  return "world: " + text;
}

std::string LintSummary(const Marks& marks) {
  size_t counts[3] = {0, 0, 0};
  const auto count = [&](const std::vector<Mark>& list) {
    for (const Mark& m : list) ++counts[static_cast<int>(m.severity)];
  };
  count(marks.plan);
  for (const auto& [goal, list] : marks.goals) count(list);
  const size_t errors = counts[static_cast<int>(Severity::kError)];
  const size_t warnings = counts[static_cast<int>(Severity::kWarning)];
  const size_t notes = counts[static_cast<int>(Severity::kNote)];
  if (errors + warnings + notes == 0) return "lint: no findings";
  std::vector<std::string> parts;
  const auto part = [&](size_t n, std::string_view what) {
    if (n > 0)
      parts.push_back(fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"));
  };
  part(errors, "error");
  part(warnings, "warning");
  part(notes, "note");
  return "lint: " + fmt::format("{}", fmt::join(parts, ", "));
}

// The summary, then the findings themselves (plan-wide ones first, then
// by goal), so a PNG, which has no tooltips, still says what is wrong.
std::string LintRows(const Plan& plan, const Marks& marks) {
  std::string rows = LeftRow(
      Font("<B>" + HtmlText(LintSummary(marks)) + "</B>", 10, style::kInk));
  size_t shown = 0;
  size_t total = 0;
  const auto list = [&](const std::vector<Mark>& found, std::string_view goal) {
    for (const Mark& m : found) {
      if (++total > kMaxListedMarks) continue;
      ++shown;
      std::string text =
          fmt::format("{} {} ", style::MarkGlyph(m.severity), CodeName(m.code));
      if (!goal.empty()) text += std::string(goal) + ": ";
      text += Truncate(CleanText(m.message), kMaxExprText);
      rows += LeftRow(
          Font(WrappedHtml(text, kInfoWidth), 9, style::MarkInk(m.severity)));
    }
  };
  list(marks.plan, "");
  for (const auto& [goal, found] : marks.goals) {
    list(found, goal < plan.goals.size() ? plan.goals[goal].name : "?");
  }
  if (total > shown) {
    rows += LeftRow(
        Font(fmt::format("… and {} more", total - shown), 9, style::kMuted));
  }
  return rows;
}

std::string InfoLines(const Plan& plan, const RenderOptions& options,
                      const Features& features) {
  std::string rows = LeftRow(Font(
      "<B>" + WrappedHtml(plan.name, kInfoWidth) + "</B>", 16, style::kInk));
  std::string facts = fmt::format("{} goals drawn of {}", features.drawn_goals,
                                  plan.goals.size());
  if (!plan.file.empty()) facts = plan.file + " · " + facts;
  rows += LeftRow(Font(WrappedHtml(facts, kInfoWidth), 9, style::kMuted));
  if (plan.has_fleet) {
    rows += LeftRow(
        Font(WrappedHtml(FleetText(plan), kInfoWidth), 9, style::kMuted));
  }
  if (!plan.variables.empty()) {
    rows += LeftRow(
        Font(WrappedHtml(WorldText(plan), kInfoWidth), 9, style::kMuted));
  }
  if (options.focus < plan.goals.size()) {
    rows += LeftRow(Font(
        WrappedHtml("focus: " + plan.goals[options.focus].name, kInfoWidth), 9,
        style::kMuted));
  }
  if (options.depth && options.auto_folded) {
    rows += LeftRow(Font(
        WrappedHtml(fmt::format("folded below depth {} to stay readable (a "
                                "big plan; --depth, --focus or --max-nodes 0 "
                                "choose)",
                                *options.depth),
                    kInfoWidth),
        9, style::kMuted));
  } else if (options.depth) {
    rows += LeftRow(
        Font(fmt::format("folded below depth {} (--depth)", *options.depth), 9,
             style::kMuted));
  }
  if (options.marks) rows += LintRows(plan, *options.marks);
  constexpr std::string_view kBreak = R"(<BR ALIGN="LEFT"/>)";
  if (rows.ends_with(kBreak)) rows.resize(rows.size() - kBreak.size());
  return rows;
}

}  // namespace

std::string TitleBlock(const Plan& plan, const RenderOptions& options,
                       const Features& features) {
  std::string cells =
      fmt::format(R"(<TD ALIGN="LEFT" BALIGN="LEFT" VALIGN="TOP">{}</TD>)",
                  InfoLines(plan, options, features));
  if (options.legend) {
    cells += fmt::format(R"(<TD ALIGN="LEFT" VALIGN="TOP">{}</TD>)",
                         LegendTable(features));
  }
  return fmt::format(
      R"(<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="12" CELLPADDING="0"><TR>{}</TR></TABLE>)",
      cells);
}

}  // namespace biimaps::render
