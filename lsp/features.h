// SPDX-License-Identifier: Apache-2.0
// The editor features on one analysed document: each takes the request's
// params and returns the result JSON (null when there is nothing there).
// Positions are converted with the document's line index in the
// negotiated encoding. Requests only read; rename returns the edit.
#ifndef BIIMAPS_LSP_FEATURES_H_
#define BIIMAPS_LSP_FEATURES_H_

#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "lsp/analysis.h"
#include "lsp/cancel.h"
#include "lsp/document.h"
#include "lsp/json_rpc.h"
#include "lsp/text_position.h"

namespace biimaps::lsp {

struct FeatureContext {
  const Document& document;
  const Analysis& analysis;
  PositionEncoding encoding;
  // What was last published, deep check included (hover explains them).
  const std::vector<Diagnostic>& diagnostics;
  // The request's cancellation: the features that loop over a whole
  // document (references, rename, symbols, formatting) check it.
  CancelToken cancel;
};

// Thrown by a feature for a request it must refuse (rename onto a name
// that clashes): answered as an error response with `code`.
struct RequestError : std::runtime_error {
  RequestError(int error_code, const std::string& message)
      : std::runtime_error(message), code(error_code) {}
  int code;
};

[[nodiscard]] Json Hover(const FeatureContext& context, const Json& params);
[[nodiscard]] Json Definition(const FeatureContext& context,
                              const Json& params);
[[nodiscard]] Json References(const FeatureContext& context,
                              const Json& params);
[[nodiscard]] Json PrepareRename(const FeatureContext& context,
                                 const Json& params);
[[nodiscard]] Json Rename(const FeatureContext& context, const Json& params);
[[nodiscard]] Json Completion(const FeatureContext& context,
                              const Json& params);
[[nodiscard]] Json DocumentSymbols(const FeatureContext& context);
// Quick fixes for the published diagnostics in params.range, where the fix
// has one obvious answer: the front end's "did you mean 'X'?" (BIM103,
// BIM104, BIM108) replaces the name; BIM107 deletes the unused
// definition; BIM401 inserts a <constraint> skeleton into the goal.
[[nodiscard]] Json CodeActions(const FeatureContext& context,
                               const Json& params);

// textDocument/formatting: one edit replacing the whole text with
// FormatPlan's (lsp/format.h), none when it is formatted already; a
// document FormatPlan refuses is answered with RequestFailed.
[[nodiscard]] Json Formatting(const FeatureContext& context,
                              const Json& params);

// The LSP Diagnostic for `d` (range end derived from the text, notes as
// relatedInformation, codeDescription linking the rule's section: see
// RuleLink).
// `locations` maps the diagnostics' SourceLocs over the document's text.
[[nodiscard]] Json DiagnosticJson(const Diagnostic& d, const Document& document,
                                  const LineMap& locations,
                                  PositionEncoding encoding,
                                  const std::string& doc_url);

// Where a diagnostic's codeDescription links: RuleDocsUri(code)
// (compiler/rule_help.h, as SARIF's helpUri), or, when `doc_url` is not
// empty, that URL with RuleDocsUri's anchor ("#bim101-duplicate-goal-name").
[[nodiscard]] std::string RuleLink(Code code, const std::string& doc_url);

// LSP Position <-> JSON.
[[nodiscard]] Position PositionFromJson(const Json& json);
[[nodiscard]] Json PositionJson(Position position);
[[nodiscard]] Json RangeJson(Range range);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_FEATURES_H_
