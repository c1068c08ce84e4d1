// SPDX-License-Identifier: Apache-2.0
// Helpers for the render tests: plans from XML strings or files, DOT text,
// and golden files under tests/render/golden/ (regenerate them with
// BIIMAPS_UPDATE_GOLDEN=1 after a deliberate change, then review the diff).
#ifndef BIIMAPS_TESTS_RENDER_RENDER_TEST_UTIL_H_
#define BIIMAPS_TESTS_RENDER_RENDER_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"
#include "render/dot_writer.h"
#include "render/render_options.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"
#include "tests/test_plan_parse.h"

namespace biimaps::render::testing {

class RepoRoot : public ::testing::Environment {
 public:
  void SetUp() override { std::filesystem::current_path(BIIMAPS_SOURCE_DIR); }
};
inline ::testing::Environment* const kRepoRoot =
    ::testing::AddGlobalTestEnvironment(new RepoRoot);

// Plans from XML text, and from files relative to the repository root
// (the working directory here), without front-end errors.
using ::biimaps::testing::LoadOk;
using ::biimaps::testing::ParseOk;

inline std::string Dot(const Plan& plan, const RenderOptions& options = {}) {
  std::ostringstream out;
  WriteDot(plan, options, out);
  return out.str();
}

// The shared reader, so render tests say testing::ReadFile too.
using ::biimaps::testing::ReadFile;

// The first line where the texts differ, for a readable failure.
inline std::string FirstDifference(const std::string& expected,
                                   const std::string& actual) {
  std::istringstream a(expected);
  std::istringstream b(actual);
  std::string x;
  std::string y;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, x));
    const bool more_b = static_cast<bool>(std::getline(b, y));
    if (!more_a && !more_b) return "no difference";
    if (!more_a || !more_b || x != y) {
      return "line " + std::to_string(line) +
             ":\n  expected: " + (more_a ? x : "<end>") +
             "\n  actual:   " + (more_b ? y : "<end>");
    }
  }
}

// `dir`: the golden directory, from the repository root.
inline void ExpectGolden(const std::string& name, const std::string& actual,
                         std::string_view dir = "tests/render/golden/") {
  const std::string path = std::string(dir) + name;
  if (std::getenv("BIIMAPS_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(path, std::ios::binary) << actual;
    return;
  }
  const std::string expected = ReadFile(path);
  EXPECT_TRUE(expected == actual)
      << path << " differs (BIIMAPS_UPDATE_GOLDEN=1 rewrites it), "
      << FirstDifference(expected, actual);
}

}  // namespace biimaps::render::testing

#endif  // BIIMAPS_TESTS_RENDER_RENDER_TEST_UTIL_H_
