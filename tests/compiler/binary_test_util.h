// SPDX-License-Identifier: Apache-2.0
// Helpers for the binary-format tests: the corpus of plans that lint
// clean, compiling, and hex files.
#ifndef BIIMAPS_TESTS_COMPILER_BINARY_TEST_UTIL_H_
#define BIIMAPS_TESTS_COMPILER_BINARY_TEST_UTIL_H_

#include <cctype>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"

namespace biimaps::testing {

// Loads `path` and lints it; nullopt unless there is no error at all.
inline std::optional<Plan> LoadCleanPlan(const std::string& path) {
  DiagnosticList list;
  LoadResult loaded = schema::LoadPlan(path, list);
  if (!loaded.status.ok() || !loaded.plan || list.HasErrors())
    return std::nullopt;
  lint::Lint(*loaded.plan, {}, list);
  if (list.HasErrors()) return std::nullopt;
  return std::move(loaded.plan);
}

// Parses XML text and lints it; nullopt unless error-free. Diagnostics
// go to `list`.
inline std::optional<Plan> ParseCleanPlan(const std::string& xml,
                                          DiagnosticList& list) {
  std::optional<Plan> plan =
      ParsePlan(xml, "decompiled.xml", schema::ValidatingOptions(), list);
  if (!plan || list.HasErrors()) return std::nullopt;
  lint::Lint(*plan, {}, list);
  if (list.HasErrors()) return std::nullopt;
  return plan;
}

// Hex digits to bytes; whitespace is ignored and '#' starts a comment
// that runs to the end of the line.
inline std::string FromHex(const std::string& text) {
  std::string bytes;
  int nibble = -1;
  bool comment = false;
  for (char c : text) {
    if (c == '\n') comment = false;
    if (comment || std::isspace(static_cast<unsigned char>(c))) continue;
    if (c == '#') {
      comment = true;
      continue;
    }
    int v = std::isdigit(static_cast<unsigned char>(c))
                ? c - '0'
                : std::tolower(c) - 'a' + 10;
    if (nibble < 0) {
      nibble = v;
    } else {
      bytes.push_back(static_cast<char>(nibble * 16 + v));
      nibble = -1;
    }
  }
  return bytes;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_COMPILER_BINARY_TEST_UTIL_H_
