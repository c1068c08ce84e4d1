// SPDX-License-Identifier: Apache-2.0
#include "lsp/analysis.h"

#include <algorithm>
#include <utility>

#include "compiler/source_loc.h"
#include "report/lint_run.h"

namespace biimaps::lsp {
namespace {

bool IsNameByte(char c) {
  auto u = static_cast<unsigned char>(c);
  return u >= 0x80 || (u >= 'a' && u <= 'z') || (u >= 'A' && u <= 'Z') ||
         (u >= '0' && u <= '9') || c == '-' || c == '_' || c == ':' || c == '.';
}

size_t NameEnd(std::string_view text, size_t i) {
  while (i < text.size() && IsNameByte(text[i])) ++i;
  return i;
}

// name="value": past the closing quote; else the name's end.
size_t AttributeEnd(std::string_view text, size_t name_end) {
  size_t j = name_end;
  while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
  if (j >= text.size() || text[j] != '=') return name_end;
  ++j;
  while (j < text.size() && (text[j] == ' ' || text[j] == '\t')) ++j;
  if (j >= text.size() || (text[j] != '"' && text[j] != '\'')) return name_end;
  size_t close = text.find(text[j], j + 1);
  size_t newline = text.find('\n', j + 1);
  if (close == std::string_view::npos || close > newline) return name_end;
  return close + 1;
}

void IndexGoals(Analysis& analysis) {
  if (!analysis.plan) return;
  for (GoalIndex g = 0; g < analysis.plan->goals.size(); ++g) {
    const SourceLoc loc = analysis.plan->goals[g].loc;
    if (loc.valid()) {
      analysis.goal_at.emplace(analysis.locations->OffsetOf(loc), g);
    }
  }
}

}  // namespace

Analysis Analyze(std::string_view text, const std::string& path,
                 bool known_schema_valid) {
  Analysis analysis;
  // The lint chain of `biimaps lint` (report/lint_run.h), without the deep
  // check, which the server runs later; the schema check overlaps the
  // build at every size, as typing wants the answer soonest.
  report::DeepCheckOptions no_deep;
  no_deep.enabled = false;
  report::XmlLintOptions how;
  how.overlap_min_bytes = 0;
  how.known_valid = known_schema_valid;
  report::FileResult linted = report::LintXml(text, path, {}, no_deep, how);
  analysis.diagnostics = std::move(linted.diagnostics);
  analysis.plan = std::move(linted.plan);
  analysis.linted = linted.linted;
  analysis.outline = ScanOutline(text);
  analysis.names = IndexNames(analysis.outline);
  analysis.locations = std::make_unique<LineMap>(text);
  IndexGoals(analysis);
  return analysis;
}

bool WantsDeepCheck(const Analysis& analysis) {
  if (!analysis.linted || !analysis.plan || analysis.plan->fleet.empty()) {
    return false;
  }
  return std::none_of(
      analysis.diagnostics.begin(), analysis.diagnostics.end(),
      [](const Diagnostic& d) { return d.severity == Severity::kError; });
}

std::vector<Diagnostic> DeepCheck(const Plan& plan) {
  return report::DeepCheck(plan, {}).diagnostics;
}

ByteRange ExtentAt(std::string_view text, size_t begin) {
  begin = std::min(begin, text.size());
  if (begin == text.size()) return {begin, begin};
  if (text[begin] == '<') {
    size_t i = begin + 1;
    if (i < text.size() && (text[i] == '/' || text[i] == '?')) ++i;
    size_t end = NameEnd(text, i);
    return {begin, std::max(end, begin + 1)};
  }
  if (IsNameByte(text[begin])) {
    size_t name_end = NameEnd(text, begin);
    return {begin, AttributeEnd(text, name_end)};
  }
  return {begin, begin + 1};
}

}  // namespace biimaps::lsp
