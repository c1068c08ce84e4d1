// SPDX-License-Identifier: Apache-2.0
#include "render/goal_label.h"

#include <fmt/format.h>

#include <algorithm>

#include "render/dot_style.h"
#include "render/dot_text.h"
#include "render/marks.h"
#include "render/plan_text.h"

namespace biimaps::render {

std::string Font(std::string_view html, int point_size,
                 std::string_view color) {
  return fmt::format(R"(<FONT POINT-SIZE="{}" COLOR="{}">{}</FONT>)",
                     point_size, color, html);
}

std::string WrappedHtml(std::string_view text, size_t width) {
  std::string out;
  for (const std::string& line : WrapText(CleanText(text), width)) {
    if (!out.empty()) out += "<BR/>";
    out += HtmlText(line);
  }
  return out;
}

std::string MetaText(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  int priority = goal.priority;
  std::string id = fmt::format("id {}", goal.id);
  if (goal.in_template) {
    id = fmt::format("id +{}", goal.id);
    if (plan.targets && plan.targets->root == g) {
      priority = plan.targets->priority;
    }
  }
  std::string text = fmt::format("{} · priority {}", id, priority);
  if (goal.floating) text += " · floating";
  return text;
}

namespace {

std::string Row(std::string_view cell) {
  return fmt::format("<TR><TD>{}</TD></TR>", cell);
}

std::string LockRow(const Goal& goal) {
  std::string cells;
  const auto badge = [&](std::string_view text) {
    cells += fmt::format(R"(<TD BGCOLOR="{}">{}</TD>)", style::kLockFill,
                         Font(fmt::format("<B>{}</B>", text), 7, "white"));
  };
  if (goal.execution_lock) badge("EXECUTION LOCK");
  if (goal.completion_lock) badge("COMPLETION LOCK");
  if (cells.empty()) return "";
  return Row(fmt::format(
      R"(<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="2" CELLPADDING="2"><TR>{}</TR></TABLE>)",
      cells));
}

std::string OperationRow(const Plan& plan, const Goal& goal) {
  const OperationText text =
      DescribeOperation(plan, *goal.operation, goal.in_template);
  std::string rows =
      Row(Font(WrappedHtml(text.summary, style::kTextWidth), 10, style::kInk));
  if (!text.detail.empty()) {
    rows += Row(
        Font(WrappedHtml(text.detail, style::kTextWidth), 8, style::kMuted));
  }
  return fmt::format(
      R"(<TR><TD><TABLE BORDER="1" STYLE="rounded" COLOR="{}" BGCOLOR="white" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1">{}</TABLE></TD></TR>)",
      style::kOperationBorder, rows);
}

// "∧ and", "∨ or", "≥ at least 2 of 3", or "done when <expression>".
std::string ConditionRow(const Plan& plan, GoalIndex g) {
  using Kind = ConditionSummary::Kind;
  const ConditionSummary condition = DescribeCondition(plan, g);
  std::string shown;
  switch (condition.kind) {
    case Kind::kDefault:
      return "";
    case Kind::kAnd:
      shown = "∧ and";
      break;
    case Kind::kOr:
      shown = "∨ or";
      break;
    case Kind::kAtLeast:
      shown = "≥ " + condition.text;
      break;
    case Kind::kExpression:
      shown = "done when " + condition.text;
      break;
  }
  return Row(Font("<I>" + WrappedHtml(shown, style::kTextWidth) + "</I>", 9,
                  style::kInk));
}

std::string ConstraintRow(const Plan& plan, const Goal& goal) {
  const std::string text = ConstraintText(plan, goal);
  if (text.empty()) return "";
  if (goal.floating) {
    return Row(Font(WrappedHtml("when " + text, style::kTextWidth), 9,
                    style::kFloatingInk));
  }
  return Row(Font(WrappedHtml("only if " + text, style::kTextWidth), 9,
                  style::kMuted));
}

}  // namespace

std::string MarkRow(std::span<const Mark> marks) {
  if (marks.empty()) return "";
  std::vector<std::string> codes;
  for (const Mark& mark : marks) {
    std::string code = CodeName(mark.code);
    if (std::find(codes.begin(), codes.end(), code) == codes.end()) {
      codes.push_back(std::move(code));
    }
  }
  std::string text(style::MarkGlyph(WorstSeverity(marks)));
  for (const std::string& code : codes) text += " " + code;
  const std::string_view ink = style::MarkInk(WorstSeverity(marks));
  return Row(
      Font("<B>" + WrappedHtml(text, style::kTextWidth) + "</B>", 9, ink));
}

std::string GoalLabel(const Plan& plan, GoalIndex g,
                      const GoalLabelOptions& options,
                      std::span<const Mark> marks) {
  const Goal& goal = plan.goals[g];
  const std::string_view ink =
      options.context ? style::kContextInk : style::kInk;
  std::string rows = Row(Font(
      "<B>" + WrappedHtml(goal.name, style::kNameWidth) + "</B>", 11, ink));
  rows += Row(Font(HtmlText(MetaText(plan, g)), 8,
                   options.context ? style::kContextInk : style::kMuted));
  if (!options.context) {
    rows += ConditionRow(plan, g);
    rows += ConstraintRow(plan, goal);
    rows += LockRow(goal);
    if (options.operations && goal.operation) {
      rows += OperationRow(plan, goal);
    }
  }
  rows += MarkRow(marks);
  return fmt::format(
      R"(<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1">{}</TABLE>)",
      rows);
}

namespace {

void AppendMarks(std::span<const Mark> marks, std::string& text) {
  for (const Mark& mark : marks) {
    text += fmt::format("\n{} {}: {}", CodeName(mark.code),
                        SeverityName(mark.severity),
                        Truncate(CleanText(mark.message), kMaxExprText));
  }
}

}  // namespace

std::string GoalTooltip(const Plan& plan, GoalIndex g,
                        std::span<const Mark> marks) {
  const Goal& goal = plan.goals[g];
  std::string text = goal.name + "\n" + MetaText(plan, g);
  if (goal.execution_lock) text += "\nexecution lock";
  if (goal.completion_lock) text += "\ncompletion lock";
  if (DescribeCondition(plan, g).kind != ConditionSummary::Kind::kDefault) {
    text += "\ncompletes when: " + ConditionText(plan, g);
  }
  const std::string constraint = ConstraintText(plan, goal);
  if (!constraint.empty()) text += "\nconstraint: " + constraint;
  if (goal.operation) {
    const OperationText op =
        DescribeOperation(plan, *goal.operation, goal.in_template);
    text += "\noperation: " + op.summary;
    if (!op.detail.empty()) text += ", " + op.detail;
  }
  AppendMarks(marks, text);
  return text;
}

std::string FoldedLabel(uint32_t goals, uint32_t floating,
                        std::span<const Mark> marks) {
  std::string rows =
      Row(Font(fmt::format("<B>{} goal{}</B>", goals, goals == 1 ? "" : "s"),
               11, style::kInk));
  if (floating > 0) {
    rows += Row(Font(fmt::format("{} floating", floating), 8, style::kMuted));
  }
  rows += MarkRow(marks);
  return fmt::format(
      R"(<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1">{}</TABLE>)",
      rows);
}

std::string FoldedTooltip(const Plan& plan, std::span<const GoalIndex> goals,
                          std::span<const Mark> marks) {
  constexpr size_t kMaxNames = 12;
  std::string text = fmt::format("{} folded goals:", goals.size());
  for (size_t i = 0; i < goals.size() && i < kMaxNames; ++i) {
    text += "\n" + plan.goals[goals[i]].name;
  }
  if (goals.size() > kMaxNames) {
    text += fmt::format("\n… and {} more", goals.size() - kMaxNames);
  }
  AppendMarks(marks, text);
  return text;
}

}  // namespace biimaps::render
