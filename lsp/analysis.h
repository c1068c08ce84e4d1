// SPDX-License-Identifier: Apache-2.0
// What the editor features know about one version of a document: the
// diagnostics of the real front end and linter (the chain of
// `biimaps lint`, report/lint_run.h: front end with the embedded schema,
// then the linter when the front end found no error), the plan when the front
// end built one, and the tolerant outline of the text. The deep check (BIM305)
// is separate, because it is slow: the server runs it on a worker thread.
#ifndef BIIMAPS_LSP_ANALYSIS_H_
#define BIIMAPS_LSP_ANALYSIS_H_

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/effective_priority.h"
#include "compiler/plan.h"
#include "compiler/source_loc.h"
#include "executor/explorer.h"
#include "lsp/name_index.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {

struct Analysis {
  std::vector<Diagnostic> diagnostics;  // front end, then linter
  // The plan, when the front end's document phase passed (names may still
  // be in error). Shared so the deep check's worker can hold it.
  std::shared_ptr<const Plan> plan;
  bool linted = false;  // the front end found no error; the linter ran
  // The schema accepted the text: the front end reported no
  // document-phase diagnostic (BIM001-BIM005) and none of those codes is
  // disabled, or the caller knew it valid (known_schema_valid). What the
  // schema shortcut of the next edit starts from (lsp/schema_shortcut.h).
  bool schema_valid = false;
  XmlOutline outline;
  NameIndex names;
  // Byte offset of each goal's '<' -> its index in plan->goals.
  std::unordered_map<size_t, GoalIndex> goal_at;
  // SourceLoc <-> byte offset over the analysed text (valid while that
  // text is unchanged: the server re-analyses before any feature runs).
  // Shared with the document's LineIndex when the caller passes it.
  std::shared_ptr<const LineMap> locations;
  // Reanalyze carried the outline over from the last version instead of
  // scanning the text again (what the tests check it does).
  bool outline_reused = false;
  // Reanalyze patched the last version's plan and re-ran only the lint
  // checks the edit can affect (lsp/plan_patch.h).
  bool plan_patched = false;
  // The codes the analysis dropped (AnalyzeOptions::disabled).
  std::vector<Code> disabled;
  // Built on first use (hover).
  mutable std::unique_ptr<EffectivePriority> priority;
};

struct AnalyzeOptions {
  // The caller knows the text is valid against the schema
  // (lsp/schema_shortcut.h), which is then not checked.
  bool known_schema_valid = false;
  // The LineMap of the text, when the caller has one (the document's);
  // else one is built.
  std::shared_ptr<const LineMap> lines;
  // Codes dropped wherever they come from (biimaps.toml's `disable`).
  std::vector<Code> disabled;
  // Reanalyze may patch the last version's plan (lsp/plan_patch.h).
  bool patch_plan = true;
};

// Runs the front end and the linter on `text`: report::LintXml
// (report/lint_run.h), the chain `biimaps lint` runs, without its deep
// check, with the schema check on a second thread at every size; `path`
// is the name the diagnostics carry. `text` must outlive the result (see
// locations).
[[nodiscard]] Analysis Analyze(std::string_view text, const std::string& path,
                               const AnalyzeOptions& options = {});

// The analysis of `text` after an edit of `old_text`, whose analysis (with
// the same path) was `previous`: equal to Analyze(text, path, options) in
// every field but outline_reused, built with what `previous` allows
// (docs/editors.md, "Edit speed"): the schema check is skipped when
// lsp/schema_shortcut.h proves the verdict unchanged (and
// `schema_shortcut`), the outline and the name index are carried over
// when lsp/incremental.h can, and for a priority edit that
// lsp/plan_patch.h can absorb (and options.patch_plan) the plan is the
// last one patched and only the lint checks that read priorities run;
// otherwise the front end and the whole linter run.
//
// `base` (may be null) carries the last version the schema accepted over
// versions it did not: when an edit the outline cannot be carried over
// (a '>' deleted, a '<' typed) makes a schema-valid version invalid, its
// text, outline and names are kept there; when a later text differs from
// that one as lsp/schema_shortcut.h's KnownSchemaValid accepts (the '>'
// typed again: no difference at all), it starts from them instead of
// from the invalid last version, with the same proof. Once a version is
// schema-valid, the base is dropped.
struct SchemaBase {
  bool valid = false;
  std::string text;
  XmlOutline outline;
  NameIndex names;
};
[[nodiscard]] Analysis Reanalyze(Analysis previous, std::string_view old_text,
                                 std::string_view text, const std::string& path,
                                 const AnalyzeOptions& options,
                                 bool schema_shortcut = true,
                                 SchemaBase* base = nullptr);

// Whether the deep check applies: a linted plan with a fleet and no
// error among `diagnostics`.
[[nodiscard]] bool WantsDeepCheck(const Analysis& analysis);

// The deep check's BIM305 findings on a linted plan, leaving out those on
// goals that suppress BIM305: report::DeepCheck, as `biimaps lint` runs it.
// `stop` (may be null): once true, the explorer ends early
// (executor::ExploreOptions::stop); the findings are then partial and
// `stopped` says so.
struct DeepSettings {
  std::vector<Code> disabled;                      // biimaps.toml's `disable`
  uint64_t budget = executor::kDefaultDeepBudget;  // `deep-budget`
  const std::atomic<bool>* stop = nullptr;
};
struct DeepOutcome {
  std::vector<Diagnostic> diagnostics;
  bool stopped = false;
};
[[nodiscard]] DeepOutcome DeepCheck(const Plan& plan,
                                    const DeepSettings& settings = {});

// The byte range a diagnostic's location stands for in `text`: from '<'
// to the end of the element name, an attribute from its name to its
// closing quote, or else the word (or the one character) there. `begin` is
// the location's offset.
struct ByteRange {
  size_t begin = 0;
  size_t end = 0;
};
[[nodiscard]] ByteRange ExtentAt(std::string_view text, size_t begin);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_ANALYSIS_H_
