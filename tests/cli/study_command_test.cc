// SPDX-License-Identifier: Apache-2.0
// `biimaps generate mcm` and `biimaps study` end to end, in-process: the
// same bytes for the same options, a family member is the same file
// whichever way it is asked for, bad options are usage errors (exit 2)
// that name the option, and a study's files do not depend on --jobs or on
// whether its plans were generated in memory or read from a directory.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;
using testing::CliRun;
using testing::RunBiimaps;

class GenerateStudyTest : public testing::ScratchDirTest {
 protected:
  GenerateStudyTest() : ScratchDirTest("study-test") {}
};

// Tiny plans (2-3 legs of 100-150 m) keep a study to a fraction of a second.
const std::vector<std::string> kTiny = {"--legs", "2:3", "--leg-length",
                                        "100:150"};

std::vector<std::string> Args(std::vector<std::string> head,
                              const std::vector<std::string>& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

TEST_F(GenerateStudyTest, GenerateIsDeterministicAndWritesAtomically) {
  CliRun a = RunBiimaps({"generate", "mcm", "--seed", "12"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out.rfind("<?xml", 0), 0u);
  EXPECT_THAT(a.out, HasSubstr("<plan name=\"mcm-seed-12\""));
  EXPECT_EQ(RunBiimaps({"generate", "mcm", "--seed", "12"}).out, a.out);
  EXPECT_NE(RunBiimaps({"generate", "mcm", "--seed", "13"}).out, a.out);
  CliRun file =
      RunBiimaps({"generate", "mcm", "--seed", "12", "-o", Path("p.xml")});
  ASSERT_EQ(file.exit_code, 0) << file.err;
  EXPECT_EQ(file.out, "");
  EXPECT_EQ(ReadFile(Path("p.xml")), a.out);
  // The plan lints clean and runs.
  CliRun lint = RunBiimaps({"lint", "--format", "json", Path("p.xml")});
  EXPECT_EQ(lint.exit_code, 0) << lint.out;
  EXPECT_THAT(lint.out, HasSubstr("\"errors\": 0,\n    \"warnings\": 0"))
      << lint.out;
  EXPECT_EQ(RunBiimaps({"sim", Path("p.xml"), "--vehicles", "2"}).exit_code, 0);
  // A parent that is a file: an error, nothing written.
  CliRun bad = RunBiimaps(
      {"generate", "mcm", "--seed", "12", "-o", Path("p.xml") + "/x.xml"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("cannot write")) << bad.err;
}

TEST_F(GenerateStudyTest, AMemberIsTheSameFileWhicheverWayItIsAskedFor) {
  CliRun family = RunBiimaps(Args({"generate", "mcm", "--family-seed", "4",
                                   "--count", "3", "-o", Path("f")},
                                  kTiny));
  ASSERT_EQ(family.exit_code, 0) << family.err;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(Path("f"))) {
    names.push_back(e.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"mcm-4-000.xml", "mcm-4-001.xml",
                                             "mcm-4-002.xml"}));
  CliRun one = RunBiimaps(
      Args({"generate", "mcm", "--family-seed", "4", "--index", "1"}, kTiny));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_EQ(ReadFile(Path("f/mcm-4-001.xml")), one.out);
  EXPECT_NE(ReadFile(Path("f/mcm-4-000.xml")), one.out);
  EXPECT_THAT(one.out, HasSubstr("<plan name=\"mcm-4-001\""));
}

TEST_F(GenerateStudyTest, BadGeneratorOptionsAreUsageErrors) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--legs", "1"}, "error: --legs: 1:1 is outside the allowed 2..60\n"},
      {{"--legs", "ten"}, "error: --legs: want a number or LO:HI, got 'ten'\n"},
      {{"--legs", "9:3"},
       "error: --legs: 9:3 is not a range (want V or LO:HI with LO <= HI)\n"},
      {{"--spacing", "100"},
       "error: --spacing: up to 100 m leaves gaps between swaths when --range "
       "is 35 m; spacing must be at most twice the smallest range\n"},
      {{"--fleet-size", "3"},
       "error: --fleet-size: 3 is outside the allowed 4..8\n"},
      {{"--count", "2"}, "error: --count writes a directory: give -o DIR\n"},
      {{"--index", "2"},
       "error: --index picks a member of a family: give --family-seed too\n"},
  };
  for (const Case& c : cases) {
    CliRun run = RunBiimaps(Args({"generate", "mcm"}, c.args));
    EXPECT_EQ(run.exit_code, 2) << c.args[0];
    EXPECT_EQ(run.err, c.message);
    EXPECT_EQ(run.out, "");
  }
  // CLI11's own checks: the message names the option.
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{
           {"--fleet", "submarines"},
           {"--seed", "1", "--family-seed", "2"},
           {"--count", "0", "-o", "x"},
           {"--index", "1", "--count", "2"}}) {
    CliRun run = RunBiimaps(Args({"generate", "mcm"}, args));
    EXPECT_EQ(run.exit_code, 2) << args[0];
    EXPECT_THAT(run.err, HasSubstr(args[0])) << run.err;
  }
  CliRun run = RunBiimaps({"generate"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("subcommand")) << run.err;
}

// `study` on the tiny family, writing every output into `out`.
CliRun Study(const std::vector<std::string>& plans, const std::string& out,
             const std::string& jobs) {
  return RunBiimaps(
      Args(Args({"study"}, plans),
           {"--systems", "biimaps,stoplight", "--vehicles", "2,4", "--comm",
            "1,0.4", "--trials", "2", "--seed", "3", "--jobs", jobs, "-o",
            out + "-summary.csv", "--runs-csv", out + "-runs.csv", "--plot",
            out + "-chart.svg"}));
}

TEST_F(GenerateStudyTest, StudyOfThreePlansTheSameBytesWhateverTheJobs) {
  const std::vector<std::string> plans =
      Args({"--plans", "3", "--family-seed", "4"}, kTiny);
  CliRun one = Study(plans, Path("one"), "1");
  ASSERT_EQ(one.exit_code, 0) << one.err;
  CliRun two = Study(plans, Path("two"), "2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
  for (const char* file : {"-summary.csv", "-runs.csv", "-chart.svg"}) {
    EXPECT_EQ(ReadFile(Path("one") + file), ReadFile(Path("two") + file))
        << file;
  }
  const std::string summary = ReadFile(Path("one-summary.csv"));
  EXPECT_EQ(summary.rfind("system,vehicles,comm,plans,runs,mean,ci_low,", 0),
            0u);
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 2 * 2 * 2);
  EXPECT_THAT(summary, HasSubstr("\nbiimaps,2,1.00,3,6,")) << summary;
  const std::string runs = ReadFile(Path("one-runs.csv"));
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 1 + 3 * 2 * 2 * 2 * 2);
  EXPECT_THAT(runs, HasSubstr("\nmcm-4-002,stoplight,4,0.40,2,"));
  const std::string svg = ReadFile(Path("one-chart.svg"));
  EXPECT_THAT(svg, HasSubstr("bands: 95% confidence interval across plans"));
  EXPECT_THAT(svg, HasSubstr("(n=3)"));
  EXPECT_THAT(one.out, HasSubstr("95% CI")) << one.out;
}

TEST_F(GenerateStudyTest, AStudyOfADirectoryIsTheStudyOfTheSameFamily) {
  ASSERT_EQ(RunBiimaps(Args({"generate", "mcm", "--family-seed", "4", "--count",
                             "3", "-o", Path("f")},
                            kTiny))
                .exit_code,
            0);
  CliRun memory = Study(Args({"--plans", "3", "--family-seed", "4"}, kTiny),
                        Path("m"), "2");
  ASSERT_EQ(memory.exit_code, 0) << memory.err;
  CliRun files = Study({Path("f")}, Path("d"), "2");
  ASSERT_EQ(files.exit_code, 0) << files.err;
  EXPECT_EQ(files.out, memory.out);
  for (const char* file : {"-summary.csv", "-runs.csv", "-chart.svg"}) {
    EXPECT_EQ(ReadFile(Path("d") + file), ReadFile(Path("m") + file)) << file;
  }
}

TEST_F(GenerateStudyTest, ADirectoryIsReadWithNumbersInOrder) {
  ASSERT_EQ(RunBiimaps(Args({"generate", "mcm", "--family-seed", "4", "--count",
                             "3", "-o", Path("f")},
                            kTiny))
                .exit_code,
            0);
  fs::create_directories(Path("n"));
  fs::copy_file(Path("f/mcm-4-000.xml"), Path("n/p10.xml"));
  fs::copy_file(Path("f/mcm-4-001.xml"), Path("n/p2.xml"));
  fs::copy_file(Path("f/mcm-4-002.xml"), Path("n/p010a.xml"));
  std::ofstream(Path("n/notes.txt")) << "not a plan\n";
  CliRun run = RunBiimaps({"study", Path("n"), "--systems", "biimaps",
                           "--vehicles", "2", "--comm", "1", "--trials", "1",
                           "--runs-csv", Path("runs.csv")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string runs = ReadFile(Path("runs.csv"));
  const size_t p2 = runs.find("\np2,");
  const size_t p10 = runs.find("\np10,");
  const size_t p010a = runs.find("\np010a,");
  ASSERT_NE(p2, std::string::npos) << runs;
  ASSERT_NE(p10, std::string::npos) << runs;
  ASSERT_NE(p010a, std::string::npos) << runs;
  EXPECT_LT(p2, p10);
  EXPECT_LT(p10, p010a);
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 4);
}

TEST_F(GenerateStudyTest, OnePlanHasNoInterval) {
  CliRun run = Study({"plans/mcm-4auv.xml"}, Path("s"), "2");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr("n/a (1 plan)")) << run.out;
  EXPECT_THAT(ReadFile(Path("s-summary.csv")),
              HasSubstr("\nbiimaps,2,1.00,1,2,"));
  EXPECT_THAT(ReadFile(Path("s-runs.csv")),
              HasSubstr("\nmcm-4auv,biimaps,2,1.00,1,"));
}

TEST_F(GenerateStudyTest, StudyUsageErrors) {
  fs::create_directories(Path("empty"));
  struct Case {
    std::vector<std::string> args;
    int code;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{}, 2, "error: give plans (files or directories) or --plans N\n"},
      {{"plans/mcm-4auv.xml", "--plans", "2"},
       2,
       "error: give plans (files or directories) or --plans N, not both\n"},
      {{"plans/mcm-4auv.xml", "--legs", "4"},
       2,
       "error: the family options (--legs, --fleet, ...) shape generated "
       "plans: they need --plans N\n"},
      {{"--plans", "2", "--legs", "70"},
       2,
       "error: --legs: 70:70 is outside the allowed 2..60\n"},
      {{Path("empty")},
       2,
       "error: directory '" + Path("empty") + "' holds no .xml or .bpl plan\n"},
      {{"--plans", "1", "--vehicles", "9", "--trials", "1"},
       2,
       "error: cannot simulate mcm-1-000: "},
      {{"tests/data/lint/bim502-bad-operation-parameter.xml"}, 1, "BIM502"},
      {{Path("missing.xml")}, 2, "missing.xml"},
  };
  for (const Case& c : cases) {
    CliRun run = RunBiimaps(Args({"study"}, c.args));
    EXPECT_EQ(run.exit_code, c.code) << ::testing::PrintToString(c.args);
    EXPECT_THAT(run.err, HasSubstr(c.message)) << run.err;
    EXPECT_EQ(run.out, "");
  }
}

}  // namespace
}  // namespace biimaps::cli
