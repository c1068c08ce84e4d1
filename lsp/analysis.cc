// SPDX-License-Identifier: Apache-2.0
#include "lsp/analysis.h"

#include <algorithm>
#include <utility>

#include "compiler/source_loc.h"
#include "lsp/incremental.h"
#include "lsp/plan_patch.h"
#include "lsp/schema_shortcut.h"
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

Phase PhaseOf(Code code) { return RuleOf(code).phase; }
Phase PhaseOf(const Diagnostic& d) { return RuleOf(d.code).phase; }

// No document-phase code (BIM001-BIM005: the XML parser, the schema, the
// input screen) among `items`.
template <typename Items>
bool NoDocumentCode(const Items& items) {
  return std::none_of(items.begin(), items.end(), [](const auto& item) {
    return PhaseOf(item) == Phase::kDocument;
  });
}

// The front end and the linter (the part every version runs), and the
// line map.
Analysis LintText(std::string_view text, const std::string& path,
                  const AnalyzeOptions& options) {
  Analysis analysis;
  // The lint chain of `biimaps lint` (report/lint_run.h), without the deep
  // check, which the server runs later; the schema check overlaps the
  // build at every size, as typing wants the answer soonest.
  report::DeepCheckOptions no_deep;
  no_deep.enabled = false;
  report::XmlLintOptions how;
  how.overlap_min_bytes = 0;
  how.known_valid = options.known_schema_valid;
  report::FileResult linted =
      report::LintXml(text, path, options.disabled, no_deep, how);
  analysis.diagnostics = std::move(linted.diagnostics);
  analysis.plan = std::move(linted.plan);
  analysis.linted = linted.linted;
  analysis.schema_valid =
      options.known_schema_valid || (NoDocumentCode(analysis.diagnostics) &&
                                     NoDocumentCode(options.disabled));
  analysis.disabled = options.disabled;
  analysis.locations =
      options.lines ? options.lines : std::make_shared<const LineMap>(text);
  return analysis;
}

// The outline and names of `text` into `analysis`, from `previous` (of
// the text before `edit`) when lsp/incremental.h allows: `value_edit`
// found, or `neutral` (KnownNeutral on a schema-valid last version).
void CarryOutline(Analysis previous, std::string_view text,
                  const TextEdit& edit,
                  const std::optional<ValueEdit>& value_edit, bool neutral,
                  Analysis& analysis) {
  if (edit.empty()) {
    analysis.outline = std::move(previous.outline);
    analysis.names = std::move(previous.names);
  } else if (value_edit) {
    analysis.outline = std::move(previous.outline);
    PatchOutline(analysis.outline, *value_edit);
    analysis.names = std::move(previous.names);
    const auto delta = static_cast<ptrdiff_t>(edit.new_end) -
                       static_cast<ptrdiff_t>(edit.old_end);
    if (EditsNames(analysis.outline, *value_edit)) {
      analysis.names.Reindex(analysis.outline, value_edit->element,
                             value_edit->old_value_end, delta);
    } else {
      analysis.names.Shift(value_edit->old_value_end, delta);
    }
  } else if (neutral) {
    analysis.outline = std::move(previous.outline);
    ShiftOutline(analysis.outline, edit);
    analysis.names = std::move(previous.names);
    analysis.names.Shift(edit.old_end,
                         static_cast<ptrdiff_t>(edit.new_end) -
                             static_cast<ptrdiff_t>(edit.old_end));
  } else {
    analysis.outline = ScanOutline(text);
    analysis.names = IndexNames(analysis.outline);
    return;
  }
  analysis.outline_reused = true;
}

// The analysis of `text` when `value_edit` is a priority edit that
// lsp/plan_patch.h can absorb into `previous` (whose schema verdict the
// caller knows carries over); else nullopt, and `previous` is untouched.
std::optional<Analysis> PatchPriority(Analysis& previous, std::string_view text,
                                      const TextEdit& edit,
                                      const ValueEdit& value_edit,
                                      const AnalyzeOptions& options) {
  if (!previous.linted || !previous.plan ||
      previous.disabled != options.disabled) {
    return std::nullopt;
  }
  const std::optional<PriorityEdit> priority = FindPriorityEdit(
      previous.outline, value_edit, previous.goal_at, *previous.plan);
  if (!priority) return std::nullopt;
  std::optional<PatchedPlan> patched = PatchPlan(
      *previous.plan, previous.diagnostics, options.disabled, *priority);
  if (!patched) return std::nullopt;
  Analysis analysis;
  analysis.diagnostics = std::move(patched->diagnostics);
  analysis.plan = std::move(patched->plan);
  analysis.linted = true;
  analysis.schema_valid = true;  // known (the caller's condition)
  analysis.disabled = options.disabled;
  analysis.locations =
      options.lines ? options.lines : std::make_shared<const LineMap>(text);
  analysis.goal_at = std::move(previous.goal_at);  // no byte moved
  analysis.plan_patched = true;
  CarryOutline(std::move(previous), text, edit, value_edit, false, analysis);
  return analysis;
}

}  // namespace

Analysis Analyze(std::string_view text, const std::string& path,
                 const AnalyzeOptions& options) {
  Analysis analysis = LintText(text, path, options);
  analysis.outline = ScanOutline(text);
  analysis.names = IndexNames(analysis.outline);
  IndexGoals(analysis);
  return analysis;
}

Analysis Reanalyze(Analysis previous, std::string_view old_text,
                   std::string_view text, const std::string& path,
                   const AnalyzeOptions& options, bool schema_shortcut,
                   SchemaBase* base) {
  if (base != nullptr && base->valid && !previous.schema_valid &&
      schema_shortcut && KnownSchemaValid(base->text, base->outline, text)) {
    // Back to the last valid version, or one edit from it: start there.
    Analysis start;
    start.outline = std::move(base->outline);
    start.names = std::move(base->names);
    start.schema_valid = true;
    const std::string base_text = std::move(base->text);
    *base = SchemaBase{};
    return Reanalyze(std::move(start), base_text, text, path, options, true);
  }
  const TextEdit edit = Difference(old_text, text);
  const std::optional<ValueEdit> value_edit =
      FindValueEdit(old_text, previous.outline, text, edit);
  // Whitespace between markup or in a tag, or inside a comment, of a text
  // the schema accepted (lsp/schema_shortcut.h): the schema's verdict and
  // the outline carry over.
  const bool neutral = !value_edit && previous.schema_valid &&
                       KnownNeutral(old_text, previous.outline, text, edit);
  AnalyzeOptions how = options;
  // The last version was valid against the schema when its front end
  // reported no document-phase problem (schema_valid); an edit inside one
  // attribute value, or a neutral one, may then not need the schema pass.
  if (schema_shortcut && previous.schema_valid && !how.known_schema_valid) {
    how.known_schema_valid =
        value_edit ? KnownSchemaValid(previous.outline, *value_edit) : neutral;
  }
  if (how.known_schema_valid && value_edit && options.patch_plan) {
    std::optional<Analysis> patched =
        PatchPriority(previous, text, edit, *value_edit, options);
    if (patched) {
      if (base != nullptr) *base = SchemaBase{};
      return std::move(*patched);
    }
  }
  Analysis analysis = LintText(text, path, how);
  const bool rescan = !edit.empty() && !value_edit && !neutral;
  if (base != nullptr && analysis.schema_valid) {
    *base = SchemaBase{};
  } else if (base != nullptr && previous.schema_valid && rescan) {
    // The outline is scanned again, so the valid one can be kept.
    base->valid = true;
    base->text = std::string(old_text);
    base->outline = std::move(previous.outline);
    base->names = std::move(previous.names);
  }
  CarryOutline(std::move(previous), text, edit, value_edit, neutral, analysis);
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

DeepOutcome DeepCheck(const Plan& plan, const DeepSettings& settings) {
  report::DeepCheckOptions options;
  options.budget = settings.budget;
  options.stop = settings.stop;
  report::DeepResult result =
      report::DeepCheck(plan, settings.disabled, options);
  DeepOutcome out;
  out.stopped = result.summary && result.summary->stopped;
  out.diagnostics = std::move(result.diagnostics);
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
