// SPDX-License-Identifier: Apache-2.0
#include "compiler/diagnostic.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace biimaps {
namespace {

constexpr std::array kRules = {
#define BIIMAPS_DIAG(number, name, severity, phase, slug, summary, format) \
  Rule{Code::name, Severity::severity, Phase::phase, slug, summary, format},
#include "compiler/diagnostics.def"
#undef BIIMAPS_DIAG
};

constexpr bool RulesAreSorted() {
  for (size_t i = 1; i < kRules.size(); ++i) {
    if (kRules[i - 1].code >= kRules[i].code) return false;
  }
  return true;
}
static_assert(RulesAreSorted(), "diagnostics.def rows must be in code order");

}  // namespace

std::string_view SeverityName(Severity severity) {
  switch (severity) {
    case Severity::kNote:
      return "note";
    case Severity::kWarning:
      return "warning";
    case Severity::kError:
      return "error";
  }
  return "error";
}

std::string_view PhaseName(Phase phase) {
  switch (phase) {
    case Phase::kDocument:
      return "document";
    case Phase::kNames:
      return "names";
    case Phase::kLint:
      return "lint";
    case Phase::kDeep:
      return "deep";
    case Phase::kBinary:
      return "binary";
    case Phase::kScript:
      return "script";
    case Phase::kConfig:
      return "config";
    case Phase::kRender:
      return "render";
  }
  return "lint";
}

std::span<const Rule> AllRules() { return kRules; }

std::vector<Code> CodesOf(Phase phase) {
  std::vector<Code> codes;
  for (const Rule& rule : kRules) {
    if (rule.phase == phase) codes.push_back(rule.code);
  }
  return codes;
}

const Rule& RuleOf(Code code) {
  auto it =
      std::lower_bound(kRules.begin(), kRules.end(), code,
                       [](const Rule& rule, Code c) { return rule.code < c; });
  return *it;
}

std::optional<Code> ParseCode(std::string_view text) {
  std::string upper(text);
  for (char& c : upper)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const Rule& rule : kRules) {
    if (CodeName(rule.code) == upper || rule.slug == text) return rule.code;
  }
  return std::nullopt;
}

std::string CodeName(Code code) {
  return fmt::format("BIM{:03}", static_cast<int>(code));
}

void DiagnosticList::Report(Diagnostic diagnostic) {
  items_.push_back(std::move(diagnostic));
}

size_t DiagnosticList::Count(Severity severity) const {
  return static_cast<size_t>(std::count_if(
      items_.begin(), items_.end(),
      [severity](const Diagnostic& d) { return d.severity == severity; }));
}

void ErrorCounter::Report(Diagnostic diagnostic) {
  if (diagnostic.severity == Severity::kError) ++errors_;
  next_.Report(std::move(diagnostic));
}

void SortDiagnostics(std::vector<Diagnostic>& diagnostics) {
  std::stable_sort(diagnostics.begin(), diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) {
                     if (a.file != b.file) return a.file < b.file;
                     if (a.loc != b.loc) return a.loc < b.loc;
                     return a.code < b.code;
                   });
}

void CappedSink::Report(Diagnostic diagnostic) {
  const bool error = diagnostic.severity == Severity::kError;
  if (error && !error_kept_) {
    // Whoever counts errors downstream must see one: forwarded even past
    // the cap (after the held one, which would otherwise come later).
    error_kept_ = true;
    if (forwarded_ + 1 >= max_ && last_) {
      ++forwarded_;
      next_.Report(std::move(*last_));
      last_ = std::move(diagnostic);
      return;
    }
  }
  if (forwarded_ + 1 < max_) {
    ++forwarded_;
    next_.Report(std::move(diagnostic));
  } else if (!last_) {
    last_ = std::move(diagnostic);
  } else {
    ++dropped_;
  }
}

void CappedSink::Finish() {
  if (!last_) return;
  if (dropped_ > 0) {
    last_->notes.push_back(Note{
        "", SourceLoc{},
        fmt::format("{} more diagnostic{} in this file not shown (at most {} "
                    "are reported)",
                    dropped_, dropped_ == 1 ? "" : "s", max_)});
  }
  ++forwarded_;
  next_.Report(std::move(*last_));
  last_.reset();
}

}  // namespace biimaps
