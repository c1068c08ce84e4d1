// SPDX-License-Identifier: Apache-2.0
// Every command that writes a file replaces it atomically (docs/security.md,
// "Output files"; compiler/atomic_file.h): whatever goes wrong, an earlier file
// at the output path is left byte for byte as it was.
//   (a) the command fails on bad input;
//   (b) the write itself fails: the path's parent is a regular file (no
//       temporary file can be made), the target is a directory (the
//       rename fails), or the file size limit is hit part-way through the
//       temporary file (EFBIG, as on a full disk) -- and no temporary file
//       is left behind;
//   (c) the process is killed with SIGKILL after writing the temporary
//       file, before renaming it: the earlier file is intact and the one
//       stale temporary file (OUT.tmp-XXXXXX) is all that remains; nothing
//       cleans it up later (docs/security.md).
// The real executable runs as a child for (b)'s size limit and for (c).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/cli/subprocess.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;
using testing::RunBiimaps;

// Contents no command would write: binary, with a NUL and no newline at
// the end.
const std::string kEarlier = std::string("earlier output\0\xFF\x01 kept", 22);

void Spit(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << bytes;
}

// One command that writes a file: OUT in the arguments is the output
// path.
struct Writer {
  std::string name;
  std::vector<std::string> good;  // succeeds and writes OUT
  std::vector<std::string> bad;   // fails on its input
};

void PrintTo(const Writer& w, std::ostream* out) { *out << w.name; }

// A plan with lint errors (compile, render, sim, sweep and study refuse
// it), a corrupt binary (decompile refuses it) and a CSV that is not a
// sweep's.
constexpr const char* kBadPlan =
    "tests/data/lint/bim502-bad-operation-parameter.xml";
constexpr const char* kBadBinary = "tests/data/binary/bad-checksum.bpl";
constexpr const char* kGoodBinary = "tests/data/binary/small-named.bpl";
constexpr const char* kPlan = "plans/loch-earn.xml";
constexpr const char* kMcm = "plans/mcm-4auv.xml";

std::vector<std::string> Sweep(const char* plan) {
  return {"sweep",  plan,     "--trials", "1",         "--vehicles",
          "2",      "--comm", "1",        "--systems", "biimaps",
          "--jobs", "1",      "--seed",   "3"};
}

std::vector<std::string> Study(const char* plan) {
  std::vector<std::string> args = Sweep(plan);
  args[0] = "study";
  return args;
}

std::vector<std::string> With(std::vector<std::string> args,
                              std::initializer_list<std::string> more) {
  args.insert(args.end(), more);
  return args;
}

std::vector<Writer> Writers() {
  return {
      {"compile",
       {"compile", kPlan, "-o", "OUT"},
       {"compile", kBadPlan, "-o", "OUT"}},
      {"render_dot",
       {"render", kPlan, "-T", "dot", "-o", "OUT"},
       {"render", kBadPlan, "-T", "dot", "-o", "OUT"}},
      {"render_svg",
       {"render", kPlan, "-T", "svg", "-o", "OUT"},
       {"render", kBadPlan, "-T", "svg", "-o", "OUT"}},
      {"render_png",
       {"render", kPlan, "-T", "png", "-o", "OUT"},
       {"render", kBadPlan, "-T", "png", "-o", "OUT"}},
      {"decompile",
       {"decompile", kGoodBinary, "-o", "OUT"},
       {"decompile", kBadBinary, "-o", "OUT"}},
      {"sim_log",
       {"sim", kPlan, "--log", "OUT"},
       {"sim", kBadPlan, "--log", "OUT"}},
      {"sweep_csv", With(Sweep(kMcm), {"-o", "OUT"}),
       With(Sweep(kBadPlan), {"-o", "OUT"})},
      {"sweep_plot",
       {"sweep", "--from", "CSV", "--plot", "OUT"},
       {"sweep", "--from", "BADCSV", "--plot", "OUT"}},
      {"study_summary", With(Study(kMcm), {"-o", "OUT"}),
       With(Study(kBadPlan), {"-o", "OUT"})},
  };
}

class AtomicOutputTest : public ::testing::TestWithParam<Writer> {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/': keep one directory level.
    std::string name =
        ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() /
           ("biimaps-atomic-out-" + std::to_string(::getpid()) + "-" +
            GetParam().name + "-" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "in");
    // Inputs live in their own directory, so dir_/out holds only what
    // the command writes.
    fs::create_directories(dir_ / "out");
    csv_ = (dir_ / "in" / "sweep.csv").string();
    bad_csv_ = (dir_ / "in" / "bad.csv").string();
    Spit(bad_csv_, "not,a,sweep\n1,2\n");
    if (GetParam().name == "sweep_plot") {
      testing::CliRun run = RunBiimaps(With(Sweep(kMcm), {"-o", csv_}));
      ASSERT_EQ(run.exit_code, 0) << run.err;
    }
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The arguments with OUT, CSV and BADCSV filled in.
  std::vector<std::string> Args(std::vector<std::string> args,
                                const fs::path& out) const {
    for (std::string& a : args) {
      if (a == "OUT") a = out.string();
      if (a == "CSV") a = csv_;
      if (a == "BADCSV") a = bad_csv_;
    }
    return args;
  }

  // What the command writes when it succeeds.
  std::string GoodOutput() {
    fs::path scratch = dir_ / "in" / "good-output";
    testing::CliRun run = RunBiimaps(Args(GetParam().good, scratch));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    std::string bytes = ReadFile(scratch);
    fs::remove(scratch);
    return bytes;
  }

  [[nodiscard]] std::vector<std::string> OutDirectory() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_ / "out")) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path Out() const { return dir_ / "out" / "result"; }

  fs::path dir_;
  std::string csv_;
  std::string bad_csv_;
};

TEST_P(AtomicOutputTest, SuccessReplacesTheEarlierFile) {
  const std::string good = GoodOutput();
  ASSERT_FALSE(good.empty());
  Spit(Out(), kEarlier);
  testing::CliRun run = RunBiimaps(Args(GetParam().good, Out()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(ReadFile(Out()), good);
  EXPECT_EQ(OutDirectory(), std::vector<std::string>{"result"});
  // An ordinary file, not mkstemp's 0600.
  EXPECT_EQ(fs::status(Out()).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write |
                fs::perms::group_read | fs::perms::others_read);
}

TEST_P(AtomicOutputTest, BadInputLeavesTheEarlierFile) {
  Spit(Out(), kEarlier);
  testing::CliRun run = RunBiimaps(Args(GetParam().bad, Out()));
  EXPECT_EQ(run.exit_code, 1) << run.err;
  EXPECT_EQ(ReadFile(Out()), kEarlier);
  EXPECT_EQ(OutDirectory(), std::vector<std::string>{"result"});
}

TEST_P(AtomicOutputTest, ParentThatIsAFileIsAnError) {
  Spit(Out(), kEarlier);
  testing::CliRun run = RunBiimaps(Args(GetParam().good, Out() / "inside"));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err,
              HasSubstr("cannot write '" + (Out() / "inside").string() +
                        "': Not a directory"))
      << run.err;
  EXPECT_EQ(ReadFile(Out()), kEarlier);
  EXPECT_EQ(OutDirectory(), std::vector<std::string>{"result"});
}

TEST_P(AtomicOutputTest, FailedRenameLeavesNoTemporaryFile) {
  // A non-empty directory at the path: the temporary file is written in
  // full and only the rename fails (root may write anywhere, so
  // permissions cannot be used).
  fs::create_directories(Out() / "kept");
  testing::CliRun run = RunBiimaps(Args(GetParam().good, Out()));
  EXPECT_EQ(run.exit_code, 2) << run.err;
  EXPECT_THAT(run.err, HasSubstr("cannot write '" + Out().string() + "'"))
      << run.err;
  EXPECT_TRUE(fs::is_directory(Out() / "kept"));
  EXPECT_EQ(OutDirectory(), std::vector<std::string>{"result"});
}

TEST_P(AtomicOutputTest, FullDiskLeavesTheEarlierFileAndNoTemporaryFile) {
  const std::string good = GoodOutput();
  ASSERT_GT(good.size(), 64u);
  Spit(Out(), kEarlier);
  // The limit cuts the temporary file off part-way through.
  testing::ChildOptions options;
  options.max_file_bytes = good.size() / 2;
  testing::ChildResult child =
      testing::RunChild(Args(GetParam().good, Out()), options);
  ASSERT_TRUE(child.exited) << "signal " << child.signal << "\n" << child.out;
  EXPECT_EQ(child.exit_code, 2) << child.out;
  EXPECT_THAT(child.out, HasSubstr("File too large")) << child.out;
  EXPECT_EQ(ReadFile(Out()), kEarlier);
  EXPECT_EQ(OutDirectory(), std::vector<std::string>{"result"});
}

#if defined(BIIMAPS_CAN_TRACE_SYSCALLS)
TEST_P(AtomicOutputTest, KilledBeforeTheRenameLeavesTheEarlierFile) {
  // At fsync the temporary file holds every byte; at rename it is about
  // to replace the target. A kill at either leaves the earlier file.
  struct Point {
    const char* what;
    std::initializer_list<long> syscalls;
  };
  const Point points[] = {
      {"fsync", {SYS_fsync, SYS_fdatasync}},
      {"rename", {SYS_rename, SYS_renameat, SYS_renameat2}},
  };
  for (const Point& point : points) {
    SCOPED_TRACE(point.what);
    fs::remove_all(dir_ / "out");
    fs::create_directories(dir_ / "out");
    Spit(Out(), kEarlier);
    ASSERT_TRUE(
        testing::KillAtSyscall(Args(GetParam().good, Out()), point.syscalls))
        << "the command never called " << point.what;
    EXPECT_EQ(ReadFile(Out()), kEarlier);
    std::vector<std::string> names = OutDirectory();
    ASSERT_EQ(names.size(), 2u);
    EXPECT_EQ(names[0], "result");
    EXPECT_EQ(names[1].rfind("result.tmp-", 0), 0u) << names[1];
  }
  // The next run replaces the file; the stale temporary file stays.
  testing::CliRun run = RunBiimaps(Args(GetParam().good, Out()));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(ReadFile(Out()), kEarlier);
  EXPECT_EQ(OutDirectory().size(), 2u);
}
#endif

std::string WriterName(const ::testing::TestParamInfo<Writer>& info) {
  return info.param.name;
}

INSTANTIATE_TEST_SUITE_P(Commands, AtomicOutputTest,
                         ::testing::ValuesIn(Writers()), WriterName);

}  // namespace
}  // namespace biimaps::cli
