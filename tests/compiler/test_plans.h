// SPDX-License-Identifier: Apache-2.0
// Helpers for tests that parse small plans from strings (ParseText and
// Parsed are tests/test_plan_parse.h's).
#ifndef BIIMAPS_TESTS_COMPILER_TEST_PLANS_H_
#define BIIMAPS_TESTS_COMPILER_TEST_PLANS_H_

#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "tests/test_plan_parse.h"

namespace biimaps::testing {

// "3:5 BIM101 duplicate goal name 'a'" per diagnostic, in order.
inline std::vector<std::string> Summaries(const std::vector<Diagnostic>& ds) {
  std::vector<std::string> out;
  for (const Diagnostic& d : ds) {
    out.push_back(std::to_string(d.loc.line) + ":" +
                  std::to_string(d.loc.column) + " " + CodeName(d.code) + " " +
                  d.message);
  }
  return out;
}

// Wraps goal XML in a plan element.
inline std::string InPlan(std::string_view body, std::string_view attrs = "") {
  return "<plan name=\"t\" format=\"1\"" + std::string(attrs) + ">\n" +
         std::string(body) + "\n</plan>\n";
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_COMPILER_TEST_PLANS_H_
