// SPDX-License-Identifier: Apache-2.0
// `biimaps lint --format sarif` on plans with errors (notes, help, code
// flows for a cycle and a lock deadlock, an unreadable file) validates
// against the official OASIS SARIF 2.1.0 schema, which the repository
// ships (tests/data/sarif/), through tests/cli/validate_sarif.py and
// Debian's python3-jsonschema.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;

struct ShellResult {
  int status = -1;
  std::string output;
};

ShellResult RunCommand(const std::string& command) {
  ShellResult result;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) {
    result.output.append(buffer, n);
  }
  int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string Quote(const std::string& path) { return "'" + path + "'"; }

TEST(SarifSchemaTest, LintOutputValidates) {
  const fs::path schema =
      fs::path(BIIMAPS_SOURCE_DIR) / "tests/data/sarif/sarif-schema-2.1.0.json";
  ASSERT_TRUE(fs::exists(schema)) << schema.string();
  testing::CliRun run = testing::RunBiimaps(
      {"lint", "--format", "sarif", "tests/data/cli/text-output.xml",
       "tests/data/cli/disable.xml",
       "tests/data/lint/bim201-deadlock-cycle.xml",
       "tests/data/lint/bim305-cross-locked.xml",
       "tests/data/cli/no-such-plan.xml"});
  ASSERT_EQ(run.exit_code, 2);  // the missing file
  ASSERT_NE(run.out.find("\"ruleId\": \"BIM101\""), std::string::npos);
  // Both traces are code flows, and every rule links its docs section.
  ASSERT_NE(run.out.find("\"ruleId\": \"BIM201\""), std::string::npos);
  ASSERT_NE(run.out.find("\"ruleId\": \"BIM305\""), std::string::npos);
  ASSERT_NE(run.out.find("\"threadFlows\""), std::string::npos);
  ASSERT_NE(run.out.find("diagnostics.md#bim201-deadlock-cycle\""),
            std::string::npos);
  const fs::path log =
      fs::path(BIIMAPS_BINARY_DIR) / "tests/cli/lint-output.sarif";
  fs::create_directories(log.parent_path());
  std::ofstream(log, std::ios::binary) << run.out;
  ShellResult check = RunCommand(
      "/usr/bin/python3 " +
      Quote(std::string(BIIMAPS_SOURCE_DIR) + "/tests/cli/validate_sarif.py") +
      " " + Quote(schema.string()) + " " + Quote(log.string()));
  EXPECT_EQ(check.status, 0) << check.output;
  EXPECT_EQ(check.output, "");
}

}  // namespace
}  // namespace biimaps::cli
