// SPDX-License-Identifier: Apache-2.0
// What the editor features know about one version of a document: the
// diagnostics of the real front end and linter (the same chain as
// `biimaps lint`: front end with the embedded schema, then the linter when
// the front end found no error), the plan when the front end built one,
// and the tolerant outline of the text. The deep check (BIM305) is
// separate, because it is slow: the server runs it on a worker thread.
#ifndef BIIMAPS_LSP_ANALYSIS_H_
#define BIIMAPS_LSP_ANALYSIS_H_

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
#include "lsp/name_index.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {

struct Analysis {
  std::vector<Diagnostic> diagnostics;  // front end, then linter
  // The plan, when the front end's document phase passed (names may still
  // be in error). Shared so the deep check's worker can hold it.
  std::shared_ptr<const Plan> plan;
  bool linted = false;  // the front end found no error; the linter ran
  XmlOutline outline;
  NameIndex names;
  // Byte offset of each goal's '<' -> its index in plan->goals.
  std::unordered_map<size_t, GoalIndex> goal_at;
  // SourceLoc <-> byte offset over the analysed text (valid while that
  // text is unchanged: the server re-analyses before any feature runs).
  std::unique_ptr<LineMap> locations;
  // Built on first use (hover).
  mutable std::unique_ptr<EffectivePriority> priority;
};

// Runs the front end and the linter on `text`; `path` is the name the
// diagnostics carry. `text` must outlive the result (see locations). As
// `biimaps lint` does with big files (compiler/xml_frontend.h,
// LoadPlanFileThen), a second thread checks the text against the schema
// while this one builds the plan without it, lints it and scans the
// outline; when the schema rejects the text, the reference parse runs
// instead, so the diagnostics are always those of ParsePlan.
[[nodiscard]] Analysis Analyze(std::string_view text, const std::string& path);

// Whether the deep check applies: a linted plan with a fleet and no
// error among `diagnostics`.
[[nodiscard]] bool WantsDeepCheck(const Analysis& analysis);

// The deep check's BIM305 findings on a linted plan, leaving out those on
// goals that suppress BIM305 (as `biimaps lint` does).
[[nodiscard]] std::vector<Diagnostic> DeepCheck(const Plan& plan);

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
