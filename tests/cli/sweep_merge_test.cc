// SPDX-License-Identifier: Apache-2.0
// `biimaps sweep --shard`, `--merge` and `--emit-slurm` end to end,
// in-process: parts merge to the bytes of the one-process sweep (and its
// chart), a bad set of parts is refused naming the shard with nothing
// written, a part knows its sweep (another seed, plan or world is
// another grid), and the Slurm scripts are deterministic and expect the
// very part lines the shards write. tests/scripts/slurm_test.sh runs the
// scripts on a real Slurm.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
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

const std::vector<std::string> kSweep = {"sweep",      "plans/mcm-4auv.xml",
                                         "--systems",  "biimaps,stoplight",
                                         "--vehicles", "2,3",
                                         "--comm",     "1.0,0.3",
                                         "--trials",   "2",
                                         "--seed",     "5"};

class SweepMergeTest : public testing::ScratchDirTest {
 protected:
  SweepMergeTest() : ScratchDirTest("merge-test") {}
  // The sweep with `extra` options; its output file's bytes.
  // An option of `extra` that kSweep has replaces its value there.
  std::string Sweep(const std::vector<std::string>& extra,
                    const std::string& out) {
    std::vector<std::string> args = kSweep;
    for (size_t i = 0; i < extra.size(); ++i) {
      auto at = std::find(args.begin(), args.end(), extra[i]);
      if (at != args.end() && i + 1 < extra.size()) {
        *(at + 1) = extra[++i];
      } else {
        args.push_back(extra[i]);
      }
    }
    args.insert(args.end(), {"-o", Path(out)});
    const CliRun run = RunBiimaps(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return ReadFile(Path(out));
  }
  // Parts 0..count-1 of the sweep, as part-I.csv; their paths.
  std::vector<std::string> Parts(uint32_t count) {
    std::vector<std::string> paths;
    for (uint32_t i = 0; i < count; ++i) {
      const std::string name = "part-" + std::to_string(i) + ".csv";
      Sweep({"--shard", std::to_string(i) + "/" + std::to_string(count)}, name);
      paths.push_back(Path(name));
    }
    return paths;
  }
  CliRun Merge(const std::vector<std::string>& parts,
               const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"sweep", "--merge"};
    args.insert(args.end(), parts.begin(), parts.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return RunBiimaps(args);
  }
};

TEST_F(SweepMergeTest, PartsMergeToTheOneProcessCsvAndChart) {
  const std::string whole = Sweep({}, "whole.csv");
  ASSERT_TRUE(RunBiimaps({"sweep", "--from", Path("whole.csv"), "--plot",
                          Path("whole.svg")})
                  .exit_code == 0);
  std::vector<std::string> parts = Parts(4);
  EXPECT_EQ(ReadFile(parts[1]).rfind("# biimaps sweep part 1/4 rows 4-8 of "
                                     "16 grid ",
                                     0),
            0u);
  std::swap(parts[0], parts[3]);  // any order
  CliRun run =
      Merge(parts, {"-o", Path("merged.csv"), "--plot", Path("merged.svg")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(ReadFile(Path("merged.csv")), whole);
  EXPECT_EQ(ReadFile(Path("merged.svg")), ReadFile(Path("whole.svg")));
  run = Merge(parts, {});  // to stdout
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, whole);
  // --from reads a part, or parts concatenated, skipping their lines.
  EXPECT_EQ(
      RunBiimaps({"sweep", "--from", parts[1], "--plot", Path("part.svg")})
          .exit_code,
      0);
}

TEST_F(SweepMergeTest, ABadSetOfPartsIsRefusedAndNothingWritten) {
  const std::vector<std::string> parts = Parts(3);
  std::ofstream(Path("merged.csv")) << "earlier\n";
  auto refused = [&](const std::vector<std::string>& given,
                     const std::string& message) {
    const CliRun run = Merge(given, {"-o", Path("merged.csv")});
    EXPECT_EQ(run.exit_code, 1) << message;
    EXPECT_EQ(run.err, "error: " + message + "; nothing written\n");
    EXPECT_EQ(ReadFile(Path("merged.csv")), "earlier\n");
  };
  refused({parts[0], parts[2]}, "shard 1/3 (rows 5-10 of 16) is missing");
  refused({parts[0], parts[1], parts[2], parts[1]},
          "shard 1/3 is given twice: " + parts[1] + " and " + parts[1]);
  const std::string bytes = ReadFile(parts[2]);
  std::ofstream(Path("cut.csv"), std::ios::binary)
      << bytes.substr(0, bytes.size() - 10);
  refused({parts[0], parts[1], Path("cut.csv")},
          Path("cut.csv") +
              ": shard 2/3 is truncated: 5 of 6 rows, then a cut row");
  Sweep({"--seed", "6", "--shard", "1/3"}, "seed6.csv");
  const CliRun run = Merge({parts[0], Path("seed6.csv"), parts[2]}, {});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find(Path("seed6.csv") +
                         ": shard 1/3 is of another sweep than " + parts[0]),
            std::string::npos)
      << run.err;
  EXPECT_EQ(Merge({parts[0], Path("absent.csv")}, {}).exit_code, 2);
}

TEST_F(SweepMergeTest, APartKnowsItsSweep) {
  // The grid fingerprint changes with the seed, the grid, the world and
  // the plan's bytes, not with --jobs, the spelling of a number, or the
  // plan's path.
  auto line = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"--shard", "0/2"};
    args.insert(args.end(), extra.begin(), extra.end());
    const std::string part = Sweep(args, "p.csv");
    return part.substr(0, part.find('\n'));
  };
  const std::string base = line({});
  EXPECT_EQ(line({"--jobs", "3"}), base);
  EXPECT_EQ(line({"--comm", "1,0.30"}), base);
  for (const std::vector<std::string>& other :
       {std::vector<std::string>{"--seed", "6"},
        {"--comm", "1.0,0.4"},
        {"--mines", "5"},
        {"--max-time", "20000"},
        {"--world", "battery=50"}}) {
    EXPECT_NE(line(other), base) << other[0];
  }
  fs::copy_file("plans/mcm-4auv.xml", Path("copy.xml"));
  std::vector<std::string> args = kSweep;
  args[1] = Path("copy.xml");
  args.insert(args.end(), {"--shard", "0/2", "-o", Path("copy.csv")});
  ASSERT_EQ(RunBiimaps(args).exit_code, 0);
  const std::string copy = ReadFile(Path("copy.csv"));
  EXPECT_EQ(copy.substr(0, copy.find('\n')), base);
  std::ofstream(Path("copy.xml"), std::ios::app) << "<!-- edited -->\n";
  ASSERT_EQ(RunBiimaps(args).exit_code, 0);
  const std::string edited = ReadFile(Path("copy.csv"));
  EXPECT_NE(edited.substr(0, edited.find('\n')), base);
}

TEST_F(SweepMergeTest, SlurmScriptsAreDeterministicAndExpectTheParts) {
  std::vector<std::string> args = kSweep;
  args.insert(args.end(), {"--emit-slurm", Path("array"), "--shards", "3"});
  CliRun run = RunBiimaps(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "wrote a 3-task Slurm array to " + Path("array") +
                         "; submit with " + Path("array/submit.sh") + "\n");
  std::vector<std::string> first;
  for (const char* f :
       {"task.sbatch", "merge.sbatch", "submit.sh", "parts.txt"}) {
    first.push_back(ReadFile(Path("array") + "/" + f));
  }
  EXPECT_TRUE(fs::is_directory(Path("array/parts")));
  EXPECT_TRUE(fs::is_directory(Path("array/logs")));
  EXPECT_NE(
      fs::status(Path("array/submit.sh")).permissions() & fs::perms::owner_exec,
      fs::perms::none);
  ASSERT_EQ(RunBiimaps(args).exit_code, 0);  // again: the same bytes
  EXPECT_EQ(ReadFile(Path("array/task.sbatch")), first[0]);
  EXPECT_EQ(ReadFile(Path("array/merge.sbatch")), first[1]);
  EXPECT_EQ(ReadFile(Path("array/submit.sh")), first[2]);
  // parts.txt holds the line each shard's part starts with.
  std::string expected;
  for (const std::string& part : Parts(3)) {
    const std::string bytes = ReadFile(part);
    expected += bytes.substr(0, bytes.find('\n') + 1);
  }
  EXPECT_EQ(first[3], expected);
  const std::string plan = fs::absolute("plans/mcm-4auv.xml").string();
  EXPECT_NE(first[0].find("sweep " + plan +
                          " --systems biimaps,stoplight --vehicles 2,3 "
                          "--comm 1,0.3 --trials 2 --seed 5 --mines 6 "
                          "--max-time 21600 --jobs "
                          "\"${SLURM_CPUS_PER_TASK:-1}\" --shard \"$i/3\" "
                          "-o \"$part\"\n"),
            std::string::npos)
      << first[0];
  EXPECT_NE(first[1].find("sweep --merge \"${parts[@]}\" -o " + Path("array") +
                          "/results.csv\n"),
            std::string::npos)
      << first[1];
  EXPECT_NE(first[2].find("sbatch --parsable \"${after[@]}\" \"$@\" "
                          "\"$dir/merge.sbatch\""),
            std::string::npos);
}

// A sweep of a signed plan: each task checks the signature against the keys
// the sweep was given, by absolute path, quoted like every other path.
TEST_F(SweepMergeTest, SlurmTasksTrustTheKeysTheSweepTrusts) {
  ASSERT_EQ(RunBiimaps({"keygen", "-o", Path("my key")}).exit_code, 0);
  CliRun run = RunBiimaps({"compile", "plans/mcm-4auv.xml", "-o",
                           Path("mcm.bpl"), "--sign", Path("my key.key")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string key =
      fs::relative(Path("my key.pub"), fs::current_path()).string();
  ASSERT_FALSE(fs::path(key).is_absolute());
  std::vector<std::string> args = kSweep;
  args[1] = Path("mcm.bpl");
  args.insert(args.end(),
              {"--trust", key, "--emit-slurm", Path("array"), "--shards", "2"});
  run = RunBiimaps(args);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const std::string task = ReadFile(Path("array/task.sbatch"));
  EXPECT_THAT(task, HasSubstr(" --trust '" + Path("my key.pub") +
                              "' --jobs \"${SLURM_CPUS_PER_TASK:-1}\""));
  // What the task runs, run here: the signature checks out.
  run = RunBiimaps({"sweep", Path("mcm.bpl"), "--vehicles", "2", "--comm", "1",
                    "--trials", "1", "--trust", Path("my key.pub"), "--shard",
                    "0/2", "-o", Path("part.csv")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
}

TEST_F(SweepMergeTest, ModesAreUsageErrorsWhenMixed) {
  auto usage = [](const std::vector<std::string>& args,
                  const std::string& message) {
    const CliRun run = RunBiimaps(args);
    EXPECT_EQ(run.exit_code, 2) << message;
    EXPECT_EQ(run.err, "error: " + message + "\n");
  };
  usage({"sweep", "plans/mcm-4auv.xml", "--shards", "3"},
        "--shards N is the task count of --emit-slurm");
  usage({"sweep", "plans/mcm-4auv.xml", "--emit-slurm", "x"},
        "--emit-slurm DIR wants --shards N (the tasks), not --shard");
  usage({"sweep", "plans/mcm-4auv.xml", "--emit-slurm", "x", "--shards", "2",
         "--shard", "0/2"},
        "--emit-slurm DIR wants --shards N (the tasks), not --shard");
  usage({"sweep", "plans/mcm-4auv.xml", "--merge", "a.csv"},
        "--merge takes parts, not a PLAN or --shard");
  usage({"sweep", "--merge", "a.csv", "--from", "b.csv", "--plot", "c.svg"},
        "--from, --merge and --emit-slurm exclude each other");
  EXPECT_FALSE(fs::exists("x"));
}

}  // namespace
}  // namespace biimaps::cli
