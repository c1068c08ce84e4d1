// SPDX-License-Identifier: Apache-2.0
#include "lsp/analysis.h"

#include <algorithm>
#include <future>
#include <utility>

#include "compiler/source_loc.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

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

// The front end, then the linter when it found no error.
void Check(std::optional<Plan> plan, size_t errors, DiagnosticList& list,
           Analysis& analysis) {
  if (plan && errors == 0) {
    lint::Lint(*plan, lint::LintOptions{}, list);
    analysis.linted = true;
  }
  if (plan) analysis.plan = std::make_shared<const Plan>(std::move(*plan));
}

}  // namespace

Analysis Analyze(std::string_view text, const std::string& path) {
  Analysis analysis;
  const FrontEndOptions options = schema::ValidatingOptions();
  std::future<bool> accepted = std::async(
      std::launch::async, [&] { return SchemaAccepts(text, options); });
  DiagnosticList list;
  {
    ErrorCounter counter(list);
    std::optional<Plan> plan = BuildAccepted(text, path, options, counter);
    Check(std::move(plan), counter.errors(), list, analysis);
  }
  analysis.outline = ScanOutline(text);
  analysis.names = IndexNames(analysis.outline);
  analysis.locations = std::make_unique<LineMap>(text);
  if (!accepted.get()) {
    // BuildAccepted means nothing on a document the schema rejects.
    list = DiagnosticList();
    analysis.plan.reset();
    analysis.linted = false;
    ErrorCounter counter(list);
    std::optional<Plan> plan = ParsePlan(text, path, options, counter);
    Check(std::move(plan), counter.errors(), list, analysis);
  }
  analysis.diagnostics = list.Take();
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
  std::vector<Diagnostic> out;
  const executor::ExploreResult explored = executor::Explore(plan);
  for (const executor::Deadlock& d : explored.deadlocks) {
    const std::vector<Code>& quiet = plan.goals[d.blame].suppressed;
    if (std::find(quiet.begin(), quiet.end(), Code::kLockDeadlock) !=
        quiet.end()) {
      continue;
    }
    out.push_back(executor::DeadlockDiagnostic(plan, d));
  }
  return out;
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
