// SPDX-License-Identifier: Apache-2.0
// Keyed frames and the adversary through the command line: keygen
// --fleet, sim and sweep with --fleet-key, --spoof and --replay-attack, the
// counters in the text and JSON reports, key files refused with exit 2,
// and sweep --check-invariants handing its check to the Slurm tasks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using ::testing::Not;

namespace biimaps::cli {
namespace {

using ::biimaps::cli::testing::CliRun;
using ::biimaps::cli::testing::RunBiimaps;
using ::biimaps::testing::ReadFile;

const std::string kPlan =
    std::string(BIIMAPS_SOURCE_DIR) + "/plans/mcm-4auv.xml";

class AdversaryCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("biimaps-adversary-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }
  // A fleet key made by keygen --fleet.
  std::string Key() {
    const CliRun r = RunBiimaps({"keygen", "--fleet", "-o", Path("fleet")});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return Path("fleet.fleet");
  }
  std::filesystem::path dir_;
};

TEST_F(AdversaryCommandTest, KeygenFleetWritesAPrivateKeyFile) {
  const CliRun r = RunBiimaps({"keygen", "--fleet", "-o", Path("fleet")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, MatchesRegex(".*fleet\\.fleet: fleet key [0-9a-f]{16}\n"));
  struct stat st {};
  ASSERT_EQ(::stat(Path("fleet.fleet").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(ReadFile(Path("fleet.fleet")).rfind("biimaps-fleet-key 1\n", 0),
            0u);
  EXPECT_FALSE(std::filesystem::exists(Path("fleet.key")));
  const CliRun again = RunBiimaps({"keygen", "--fleet", "-o", Path("fleet")});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_THAT(again.err, HasSubstr("exists; nothing written"));
}

TEST_F(AdversaryCommandTest, SimCountsWhatTheKeyedGatesDrop) {
  const std::string key = Key();
  const std::vector<std::string> run = {"sim",    kPlan, "--vehicles", "2",
                                        "--seed", "3",   "--comm",     "0.8"};
  std::vector<std::string> honest = run;
  honest.insert(honest.end(), {"--fleet-key", key});
  const CliRun plain = RunBiimaps(honest);
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_THAT(plain.out, HasSubstr("\nkeyed       yes (fleet key "));
  EXPECT_THAT(plain.out, HasSubstr(": 32-bit tag, 24-bit stamp\n"));
  EXPECT_THAT(plain.out, HasSubstr("\ndropped     0 forged, 0 replayed"));
  std::vector<std::string> attacked = honest;
  attacked.insert(attacked.end(), {"--spoof", "0.5", "--replay-attack", "0.5"});
  const CliRun a = RunBiimaps(attacked);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_THAT(a.out, HasSubstr(" deliveries merged"));
  EXPECT_THAT(a.out, HasSubstr("sent, 0 deliveries merged\n"));
  EXPECT_THAT(a.out, Not(HasSubstr("dropped     0 forged")));
  // Everything above the three lines is the honest run's.
  const std::string head = plain.out.substr(0, plain.out.find("\nkeyed"));
  EXPECT_EQ(a.out.substr(0, a.out.find("\nkeyed")), head);

  attacked.insert(attacked.end(), {"--format", "json"});
  const CliRun j = RunBiimaps(attacked);
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const auto doc = nlohmann::json::parse(j.out);
  EXPECT_EQ(doc["keyed"], true);
  EXPECT_GT(doc["spoofed_sent"].get<int>(), 0);
  EXPECT_GT(doc["replayed_sent"].get<int>(), 0);
  EXPECT_EQ(doc["adversary_merged"], 0);
  EXPECT_GT(doc["dropped"]["forged"].get<int>(), 0);
  EXPECT_GT(doc["dropped"]["stale"].get<int>(), 0);
  for (const char* k : {"replayed", "reordered", "truncated", "malformed"}) {
    EXPECT_TRUE(doc["dropped"].contains(k)) << k;
  }
}

TEST_F(AdversaryCommandTest, UnkeyedTheForgeriesAreMerged) {
  const CliRun r = RunBiimaps({"sim", kPlan, "--vehicles", "2", "--seed", "3",
                               "--spoof", "0.5", "--format", "json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["keyed"], false);
  EXPECT_GT(doc["adversary_merged"].get<int>(), 0);
  EXPECT_EQ(doc["dropped"]["forged"], 0);
  // Without any of the options the report is as it was.
  const CliRun plain =
      RunBiimaps({"sim", kPlan, "--vehicles", "2", "--seed", "3"});
  EXPECT_THAT(plain.out, Not(HasSubstr("keyed")));
}

TEST_F(AdversaryCommandTest, BadKeyFilesAreUsageErrors) {
  const std::string key = Key();
  auto sim = [&](const std::string& file) {
    return RunBiimaps({"sim", kPlan, "--vehicles", "2", "--fleet-key", file});
  };
  CliRun r = sim(Path("missing.fleet"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("error: "));
  EXPECT_THAT(r.err, HasSubstr("missing.fleet"));
  std::ofstream(Path("wrong.fleet")) << "biimaps-ed25519-secret-key 1\n";
  ::chmod(Path("wrong.fleet").c_str(), 0600);
  r = sim(Path("wrong.fleet"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("is not a fleet key file: line 1: expected "
                               "'biimaps-fleet-key 1'"));
  ::chmod(key.c_str(), 0644);
  r = sim(key);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("may be read by other users (mode 0644)"));
  // sweep reads it with the same code.
  r = RunBiimaps({"sweep", kPlan, "--vehicles", "2", "--comm", "1", "--trials",
                  "1", "--systems", "biimaps", "--fleet-key", key});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("may be read by other users"));
}

TEST_F(AdversaryCommandTest, KeyedTheSweepIsTheSameWithTheAdversary) {
  const std::string key = Key();
  const std::vector<std::string> sweep = {
      "sweep",  kPlan,     "--systems",   "biimaps", "--vehicles", "2,3",
      "--comm", "1.0,0.5", "--trials",    "2",       "--seed",     "4",
      "--jobs", "2",       "--fleet-key", key};
  const CliRun honest = RunBiimaps(sweep);
  ASSERT_EQ(honest.exit_code, 0) << honest.err;
  std::vector<std::string> attacked = sweep;
  attacked.insert(attacked.end(), {"--spoof", "0.3", "--replay-attack", "0.3"});
  const CliRun a = RunBiimaps(attacked);
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, honest.out);
  std::vector<std::string> unkeyed(sweep.begin(), sweep.end() - 2);
  const CliRun u = RunBiimaps(unkeyed);
  unkeyed.insert(unkeyed.end(), {"--spoof", "0.3", "--replay-attack", "0.3"});
  const CliRun ua = RunBiimaps(unkeyed);
  ASSERT_EQ(ua.exit_code, 0) << ua.err;
  EXPECT_NE(ua.out, u.out);
}

TEST_F(AdversaryCommandTest, TheSlurmTasksCheckWhatTheSweepChecks) {
  const std::string key = Key();
  const CliRun r = RunBiimaps({"sweep",
                               kPlan,
                               "--systems",
                               "biimaps",
                               "--vehicles",
                               "2",
                               "--comm",
                               "1.0",
                               "--trials",
                               "2",
                               "--check-invariants",
                               "--comm-restore-at",
                               "600",
                               "--fleet-key",
                               key,
                               "--spoof",
                               "0.25",
                               "--emit-slurm",
                               Path("slurm"),
                               "--shards",
                               "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string scripts;
  for (const auto& entry : std::filesystem::directory_iterator(Path("slurm"))) {
    if (entry.is_regular_file()) scripts += ReadFile(entry.path().string());
  }
  EXPECT_THAT(scripts, HasSubstr("--check-invariants"));
  EXPECT_THAT(scripts, HasSubstr("--comm-restore-at=600"));
  EXPECT_THAT(scripts, HasSubstr("--fleet-key=" + key));
  EXPECT_THAT(scripts, HasSubstr("--spoof=0.25"));
}

TEST_F(AdversaryCommandTest, SweepWithTheInvariantCheckRunsClean) {
  const CliRun r = RunBiimaps(
      {"sweep", kPlan, "--systems", "biimaps,biimaps-2x", "--vehicles", "2,3",
       "--comm", "1.0,0.3", "--trials", "2", "--check-invariants",
       "--comm-restore-at", "900", "--spoof", "0.3", "--replay-attack", "0.3"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 17);
}

}  // namespace
}  // namespace biimaps::cli
