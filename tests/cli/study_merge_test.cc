// SPDX-License-Identifier: Apache-2.0
// `biimaps study --shard`, `--merge` and `--emit-slurm` end to end,
// in-process: a study merged from its parts writes the one-process
// study's summary, runs CSV, chart and table byte for byte (generated
// plans and a directory of plans, labels with '%'), a bad set of parts is
// refused naming the shard with nothing written, and the Slurm scripts
// expect the very part lines the shards write.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;
using testing::CliRun;
using ::testing::HasSubstr;
using testing::RunBiimaps;

const std::vector<std::string> kGrid = {
    "--systems", "biimaps,stoplight", "--vehicles", "2",      "--comm",
    "1.0,0.5",   "--trials",          "2",          "--seed", "4"};

class StudyMergeTest : public testing::ScratchDirTest {
 protected:
  StudyMergeTest() : ScratchDirTest("study-merge-test") {}
  // `biimaps study PLANS... GRID EXTRA...`.
  CliRun Study(const std::vector<std::string>& plans,
               const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"study"};
    args.insert(args.end(), plans.begin(), plans.end());
    args.insert(args.end(), kGrid.begin(), kGrid.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return RunBiimaps(args);
  }
  // Parts 0..count-1 of the study of `plans`; their paths.
  std::vector<std::string> Parts(const std::vector<std::string>& plans,
                                 uint32_t count) {
    std::vector<std::string> paths;
    for (uint32_t i = 0; i < count; ++i) {
      paths.push_back(Path("part-" + std::to_string(i) + ".csv"));
      const CliRun run = Study(
          plans, {"--shard", std::to_string(i) + "/" + std::to_string(count),
                  "-o", paths.back()});
      EXPECT_EQ(run.exit_code, 0) << run.err;
      EXPECT_EQ(run.out, "");
    }
    return paths;
  }
  // The study's files and table, whole and merged from `count` parts.
  void ExpectMergedIsWhole(const std::vector<std::string>& plans,
                           uint32_t count) {
    const CliRun whole =
        Study(plans, {"-o", Path("summary.csv"), "--runs-csv", Path("runs.csv"),
                      "--plot", Path("chart.svg")});
    ASSERT_EQ(whole.exit_code, 0) << whole.err;
    std::vector<std::string> args = {"study", "--merge"};
    std::vector<std::string> parts = Parts(plans, count);
    args.insert(args.end(), parts.rbegin(), parts.rend());  // any order
    args.insert(args.end(),
                {"-o", Path("m-summary.csv"), "--runs-csv", Path("m-runs.csv"),
                 "--plot", Path("m-chart.svg")});
    const CliRun merged = RunBiimaps(args);
    ASSERT_EQ(merged.exit_code, 0) << merged.err;
    EXPECT_EQ(merged.out, whole.out);  // the table
    EXPECT_EQ(merged.err, whole.err);
    for (const char* f : {"summary.csv", "runs.csv", "chart.svg"}) {
      EXPECT_EQ(ReadFile(Path(std::string("m-") + f)), ReadFile(Path(f))) << f;
    }
  }
};

TEST_F(StudyMergeTest, GeneratedPlansMergeToTheOneProcessStudy) {
  ExpectMergedIsWhole({"--plans", "5", "--family-seed", "3"}, 3);
  EXPECT_EQ(ReadFile(Path("part-1.csv"))
                .rfind("# biimaps study part 1/3 plans 1-3 of 5 rows 8 "
                       "trials 2 grid ",
                       0),
            0u);
}

TEST_F(StudyMergeTest, ADirectoryOfPlansMergesToTheOneProcessStudy) {
  fs::create_directories(Path("plans"));
  fs::copy_file("plans/mcm-4auv.xml", Path("plans/a%0Ab.xml"));
  fs::copy_file("plans/mcm-4auv.xml", Path("plans/b.xml"));
  ExpectMergedIsWhole({Path("plans")}, 2);
  EXPECT_NE(ReadFile(Path("runs.csv")).find("\na%0Ab,biimaps,"),
            std::string::npos);
}

TEST_F(StudyMergeTest, ABadSetOfPartsIsRefusedAndNothingWritten) {
  const std::vector<std::string> plans = {"--plans", "4"};
  const std::vector<std::string> parts = Parts(plans, 2);
  auto refused = [&](const std::vector<std::string>& given,
                     const std::string& message) {
    std::vector<std::string> args = {"study", "--merge"};
    args.insert(args.end(), given.begin(), given.end());
    args.insert(args.end(), {"-o", Path("summary.csv")});
    const CliRun run = RunBiimaps(args);
    EXPECT_EQ(run.exit_code, 1) << message;
    EXPECT_EQ(run.err.rfind("error: " + message, 0), 0u) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_FALSE(fs::exists(Path("summary.csv")));
  };
  refused({parts[1]}, "shard 0/2 (plans 0-2 of 4) is missing; nothing written");
  refused({parts[0], parts[1], parts[0]},
          "shard 0/2 is given twice: " + parts[0] + " and " + parts[0]);
  std::vector<std::string> args = {"study",  "--plans", "4",
                                   "--seed", "5",       "--shard",
                                   "1/2",    "-o",      Path("seed5.csv")};
  args.insert(args.end(), kGrid.begin(), kGrid.end() - 2);  // not --seed 4
  ASSERT_EQ(RunBiimaps(args).exit_code, 0);
  refused(
      {parts[0], Path("seed5.csv")},
      Path("seed5.csv") + ": shard 1/2 is of another study than " + parts[0]);
}

TEST_F(StudyMergeTest, SlurmScriptsExpectThePartsTheShardsWrite) {
  const std::vector<std::string> plans = {"--plans", "4", "--legs", "8:10"};
  const CliRun run = Study(plans, {"--emit-slurm", Path("array"), "--shards",
                                   "3", "--runs-csv", Path("runs.csv")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string task = ReadFile(Path("array/task.sbatch"));
  const std::string merge = ReadFile(Path("array/merge.sbatch"));
  ASSERT_EQ(Study(plans, {"--emit-slurm", Path("array"), "--shards", "3",
                          "--runs-csv", Path("runs.csv")})
                .exit_code,
            0);
  EXPECT_EQ(ReadFile(Path("array/task.sbatch")), task);  // deterministic
  std::string expected;
  for (const std::string& part : Parts(plans, 3)) {
    const std::string bytes = ReadFile(part);
    expected += bytes.substr(0, bytes.find('\n') + 1);
  }
  EXPECT_EQ(ReadFile(Path("array/parts.txt")), expected);
  EXPECT_NE(task.find("\"$BIIMAPS\" study --plans=4 --legs=8:10 "
                      "--systems=biimaps --systems=stoplight --vehicles=2 "
                      "--comm=1.0 --comm=0.5 --trials=2 --seed=4 --jobs "
                      "\"${SLURM_CPUS_PER_TASK:-1}\" --shard \"$i/3\" -o "
                      "\"$part\"\n"),
            std::string::npos)
      << task;
  EXPECT_NE(merge.find("study --merge \"${parts[@]}\" -o " + Path("array") +
                       "/summary.csv --plot " + Path("array") +
                       "/chart.svg --runs-csv " + Path("runs.csv") + "\n"),
            std::string::npos)
      << merge;
}

// The tasks of a study of signed plans trust the keys the study trusts,
// by absolute path (they run from another directory).
TEST_F(StudyMergeTest, SlurmTasksTrustTheKeysTheStudyTrusts) {
  ASSERT_EQ(RunBiimaps({"keygen", "-o", Path("my key")}).exit_code, 0);
  const CliRun signed_plan =
      RunBiimaps({"compile", "plans/mcm-4auv.xml", "-o", Path("mcm.bpl"),
                  "--sign", Path("my key.key")});
  ASSERT_EQ(signed_plan.exit_code, 0) << signed_plan.err;
  const std::string key =
      fs::relative(Path("my key.pub"), fs::current_path()).string();
  ASSERT_FALSE(fs::path(key).is_absolute());
  const CliRun run = Study({Path("mcm.bpl")}, {"--trust", key, "--emit-slurm",
                                               Path("array"), "--shards", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(ReadFile(Path("array/task.sbatch")),
              HasSubstr(" '--trust=" + Path("my key.pub") + "'"));
}

TEST_F(StudyMergeTest, ModesAreUsageErrorsWhenMixed) {
  auto usage = [](const std::vector<std::string>& args,
                  const std::string& message) {
    const CliRun run = RunBiimaps(args);
    EXPECT_EQ(run.exit_code, 2) << message;
    EXPECT_EQ(run.err, "error: " + message + "\n");
  };
  usage({"study", "--plans", "2", "--shards", "2"},
        "--shards N is the task count of --emit-slurm");
  usage({"study", "--plans", "2", "--emit-slurm", "x"},
        "--emit-slurm DIR wants --shards N (the tasks)");
  usage({"study", "--plans", "2", "--shard", "0/2", "--merge", "a"},
        "--shard, --merge and --emit-slurm exclude each other");
  usage({"study", "--plans", "2", "--merge", "a"},
        "--merge takes parts, not plans or --plans");
  usage({"study", "--plans", "2", "--shard", "2/2"},
        "--shard wants I/N with 0 <= I < N, got '2/2'");
  usage({"study", "--plans", "2", "--shard", "0/2", "--plot", "x.svg"},
        "--shard writes a part (-o): --runs-csv and --plot are for --merge");
  EXPECT_FALSE(fs::exists("x"));
}

}  // namespace
}  // namespace biimaps::cli
