// SPDX-License-Identifier: Apache-2.0
// Diagnostics: the table of codes (diagnostics.def), the Diagnostic value,
// and sinks that receive them. Findings about a plan go to a sink; they
// never abort the phase that found them.
#ifndef BIIMAPS_COMPILER_DIAGNOSTIC_H_
#define BIIMAPS_COMPILER_DIAGNOSTIC_H_

#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compiler/source_loc.h"

namespace biimaps {

enum class Severity : uint8_t { kNote, kWarning, kError };

// "note", "warning", "error".
std::string_view SeverityName(Severity severity);

// The part of biimaps that reports a code: the phase column of
// diagnostics.def (docs/design.md, "Diagnostics"). A code belongs to
// exactly one phase.
enum class Phase : uint8_t {
  kDocument,  // the XML front end on the document: BIM001-BIM005
  kNames,     // the front end's names, references and ids: BIM1xx
  kLint,      // lint::Lint, the static checks: BIM2xx-BIM5xx but BIM305
  kDeep,      // the deep check for the declared fleet (executor/explorer.h)
  kBinary,    // the binary plan reader: BIM6xx
  kScript,    // the stoplight script check: BIM7xx
  kConfig,    // the project configuration, biimaps.toml: BIM8xx
  kRender,    // the drawings of `biimaps render`: BIM9xx
};

inline constexpr Phase kAllPhases[] = {
    Phase::kDocument, Phase::kNames,  Phase::kLint,   Phase::kDeep,
    Phase::kBinary,   Phase::kScript, Phase::kConfig, Phase::kRender};

// "document", "names", "lint", "deep", "binary", "script", "config",
// "render".
std::string_view PhaseName(Phase phase);

enum class Code : uint16_t {
#define BIIMAPS_DIAG(number, name, severity, phase, slug, summary, format) \
  name = (number),
#include "compiler/diagnostics.def"
#undef BIIMAPS_DIAG
};

// One row of the table.
struct Rule {
  Code code;
  Severity severity;      // default severity
  Phase phase;            // who reports it
  std::string_view slug;  // e.g. "duplicate-goal-name"
  std::string_view summary;
  std::string_view format;  // fmt format string of the message
};

// Every row, in code order.
std::span<const Rule> AllRules();
// REQUIRES: code is a row of the table.
const Rule& RuleOf(Code code);
// Accepts "BIM101" (any case) or the slug; nullopt when unknown.
std::optional<Code> ParseCode(std::string_view text);
// "BIM101".
std::string CodeName(Code code);
// The codes of one phase, in code order.
std::vector<Code> CodesOf(Phase phase);

struct Note {
  std::string file;  // empty: same file as the diagnostic
  SourceLoc loc;
  std::string message;
};

struct Diagnostic {
  Code code{};
  Severity severity = Severity::kError;
  std::string file;
  SourceLoc loc;
  std::string message;
  std::vector<Note> notes;  // related locations, in the order to print
  std::string help;         // the usual fix, one line; may be empty
};

namespace internal {
constexpr const char* FormatOf(Code code) {
  switch (code) {
#define BIIMAPS_DIAG(number, name, severity, phase, slug, summary, format) \
  case Code::name:                                                         \
    return (format);
#include "compiler/diagnostics.def"
#undef BIIMAPS_DIAG
  }
  return "";
}
constexpr Severity SeverityOf(Code code) {
  switch (code) {
#define BIIMAPS_DIAG(number, name, severity, phase, slug, summary, format) \
  case Code::name:                                                         \
    return Severity::severity;
#include "compiler/diagnostics.def"
#undef BIIMAPS_DIAG
  }
  return Severity::kError;
}
}  // namespace internal

// Builds a diagnostic of code C with the table's severity and message
// format; the arguments are checked against the format at compile time.
template <Code C, typename... Args>
Diagnostic MakeDiagnostic(std::string file, SourceLoc loc, Args&&... args) {
  Diagnostic d;
  d.code = C;
  d.severity = internal::SeverityOf(C);
  d.file = std::move(file);
  d.loc = loc;
  d.message = fmt::format(fmt::format_string<Args...>(internal::FormatOf(C)),
                          std::forward<Args>(args)...);
  return d;
}

// Receives findings. Implementations decide what to keep.
class DiagnosticSink {
 public:
  virtual ~DiagnosticSink() = default;
  virtual void Report(Diagnostic diagnostic) = 0;
};

// Keeps every diagnostic in arrival order.
class DiagnosticList : public DiagnosticSink {
 public:
  void Report(Diagnostic diagnostic) override;

  [[nodiscard]] const std::vector<Diagnostic>& items() const { return items_; }
  [[nodiscard]] std::vector<Diagnostic> Take() { return std::move(items_); }
  [[nodiscard]] size_t Count(Severity severity) const;
  [[nodiscard]] bool HasErrors() const { return Count(Severity::kError) > 0; }

 private:
  std::vector<Diagnostic> items_;
};

// Counts errors that pass through to another sink, so a phase can tell
// whether it found any.
class ErrorCounter : public DiagnosticSink {
 public:
  explicit ErrorCounter(DiagnosticSink& next) : next_(next) {}
  void Report(Diagnostic diagnostic) override;
  [[nodiscard]] size_t errors() const { return errors_; }

 private:
  DiagnosticSink& next_;
  size_t errors_ = 0;
};

// Forwards the first `max` diagnostics to another sink and counts the
// rest: a hostile plan can make a million findings (one per attribute of
// an 80,000-attribute element) and nobody reads past the first screen.
// The last one forwarded is held until Finish, which adds to it a note
// saying how many more there were. The first error is never dropped (a
// counter downstream decides on it), so at most max + 1 are forwarded.
// REQUIRES: max >= 1.
class CappedSink : public DiagnosticSink {
 public:
  CappedSink(DiagnosticSink& next, size_t max) : next_(next), max_(max) {}
  void Report(Diagnostic diagnostic) override;
  // Forwards the held diagnostic, with the note when some were dropped.
  void Finish();
  [[nodiscard]] size_t dropped() const { return dropped_; }

 private:
  DiagnosticSink& next_;
  size_t max_;
  size_t forwarded_ = 0;
  size_t dropped_ = 0;
  bool error_kept_ = false;
  std::optional<Diagnostic> last_;
};

// Sorts by file, then location, then code; stable for equal keys. Output is
// printed in this order so it does not depend on the order of the checks.
void SortDiagnostics(std::vector<Diagnostic>& diagnostics);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_DIAGNOSTIC_H_
