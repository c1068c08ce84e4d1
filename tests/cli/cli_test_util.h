// SPDX-License-Identifier: Apache-2.0
// Helpers for the cli tests: run `biimaps ARGS...` in-process and capture
// what it writes. Tests run from the repository root (tests/CMakeLists.txt
// sets it; RepoRootEnvironment makes sure when the binary is run by hand),
// so paths like tests/data/cli/text-output.xml resolve.
#ifndef BIIMAPS_TESTS_CLI_CLI_TEST_UTIL_H_
#define BIIMAPS_TESTS_CLI_CLI_TEST_UTIL_H_

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli/command.h"
#include "tests/cli/draw_module_env.h"

namespace biimaps::cli::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline CliRun RunBiimaps(const std::vector<std::string>& args,
                         bool color = false) {
  std::ostringstream out;
  std::ostringstream err;
  Io io{out, err, color, false};
  CliRun run;
  run.exit_code = RunCli(args, io);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// RunBiimaps with `input` as standard input.
inline CliRun RunBiimapsWithInput(const std::vector<std::string>& args,
                                  const std::string& input) {
  std::ostringstream out;
  std::ostringstream err;
  std::istringstream in(input);
  Io io{out, err, false, false, &in};
  CliRun run;
  run.exit_code = RunCli(args, io);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// A fixture with a fresh scratch directory for each test, removed after
// it: <tmp>/biimaps-<prefix>-<pid>-<test name>.
class ScratchDirTest : public ::testing::Test {
 protected:
  explicit ScratchDirTest(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("biimaps-" + prefix_ + "-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // `name` in the scratch directory.
  [[nodiscard]] std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }
  std::filesystem::path dir_;

 private:
  std::string prefix_;
};

class RepoRootEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { std::filesystem::current_path(BIIMAPS_SOURCE_DIR); }
};

inline ::testing::Environment* const kRepoRoot =
    ::testing::AddGlobalTestEnvironment(new RepoRootEnvironment);

}  // namespace biimaps::cli::testing

#endif  // BIIMAPS_TESTS_CLI_CLI_TEST_UTIL_H_
