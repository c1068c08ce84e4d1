// SPDX-License-Identifier: Apache-2.0
// Helpers shared by the schema/front-end tests.
#ifndef BIIMAPS_TESTS_SCHEMA_SCHEMA_TEST_UTIL_H_
#define BIIMAPS_TESTS_SCHEMA_SCHEMA_TEST_UTIL_H_

#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::testing {

// A GoogleTest parameter name for a data file:
// "tests/data/hostile/two-roots.xml" gives "two_roots".
inline std::string TestNameFromPath(std::string_view path) {
  path.remove_prefix(path.rfind('/') + 1);
  path.remove_suffix(4);  // ".xml"
  std::string name;
  for (char c : path) name += c == '-' ? '_' : c;
  return name;
}

// "line:col: BIMnnn: message" per diagnostic, one per line (notes left out).
inline std::string Summary(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    out += std::to_string(d.loc.line) + ":" + std::to_string(d.loc.column) +
           ": " + CodeName(d.code) + ": " + d.message + "\n";
  }
  return out;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_SCHEMA_SCHEMA_TEST_UTIL_H_
