// SPDX-License-Identifier: Apache-2.0
// The one way tests turn plan XML into a Plan: the real front end with the
// embedded schema (schema::ValidatingOptions), from a string or a file.
// ParseText keeps every diagnostic for tests that look at them; ParseOk,
// ParseClean and LoadOk are for tests that build on the plan and fail the
// current test (non-fatally, listing the diagnostics) when the front end
// did not accept it.
#ifndef BIIMAPS_TESTS_TEST_PLAN_PARSE_H_
#define BIIMAPS_TESTS_TEST_PLAN_PARSE_H_

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"
#include "schema/plan_schema.h"

namespace biimaps::testing {

// What the front end made of one document: the plan, if it built one, and
// every diagnostic, sorted as the CLI sorts them (SortDiagnostics).
struct Parsed {
  std::optional<Plan> plan;
  std::vector<Diagnostic> diagnostics;
};

// Parses `xml` as the file `file` with `options` (by default validating
// against the embedded schema).
inline Parsed ParseText(
    std::string_view xml, std::string file = "test.xml",
    const FrontEndOptions& options = schema::ValidatingOptions()) {
  DiagnosticList list;
  Parsed parsed;
  parsed.plan = ParsePlan(xml, std::move(file), options, list);
  parsed.diagnostics = list.Take();
  SortDiagnostics(parsed.diagnostics);
  return parsed;
}

// "file:line:col: severity: message [BIMnnn]" per diagnostic, one a line:
// what a failing test prints.
inline std::string DiagnosticLines(const std::vector<Diagnostic>& list) {
  std::string text;
  for (const Diagnostic& d : list) {
    text +=
        fmt::format("{}:{}:{}: {}: {} [{}]\n", d.file, d.loc.line, d.loc.column,
                    SeverityName(d.severity), d.message, CodeName(d.code));
  }
  return text;
}

namespace internal {

// The plan of `parsed`, or Plan{} after a test failure naming `what` when
// there is no plan, an error, or (unless `warnings_pass`) any diagnostic.
inline Plan Accepted(Parsed parsed, std::string_view what, bool warnings_pass) {
  bool fails = !parsed.plan.has_value();
  for (const Diagnostic& d : parsed.diagnostics) {
    fails = fails || !warnings_pass || d.severity == Severity::kError;
  }
  EXPECT_FALSE(fails) << what << ": the front end did not accept the plan\n"
                      << DiagnosticLines(parsed.diagnostics);
  if (fails || !parsed.plan) return Plan{};
  return std::move(*parsed.plan);
}

}  // namespace internal

// The plan of `xml`, which must have no front-end error (warnings pass).
inline Plan ParseOk(std::string_view xml, std::string file = "test.xml") {
  std::string what = file;
  return internal::Accepted(ParseText(xml, std::move(file)), what, true);
}

// The plan of `xml`, which must have no front-end diagnostic at all.
inline Plan ParseClean(std::string_view xml, std::string file = "test.xml") {
  std::string what = file;
  return internal::Accepted(ParseText(xml, std::move(file)), what, false);
}

// The plan in the file `path` (as given: a relative path resolves against
// the working directory), which must have no front-end error.
inline Plan LoadOk(const std::string& path) {
  DiagnosticList list;
  LoadResult loaded = schema::LoadPlan(path, list);
  Parsed parsed{std::move(loaded.plan), list.Take()};
  SortDiagnostics(parsed.diagnostics);
  return internal::Accepted(std::move(parsed), path, true);
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_TEST_PLAN_PARSE_H_
