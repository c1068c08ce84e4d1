// SPDX-License-Identifier: Apache-2.0
// `biimaps compile`, `decompile` and `inspect`, run in-process: what they
// print, what they write, and what they refuse to write.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli/command.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/plan_signature.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;

struct CliRun {
  int exit_code;
  std::string out;
  std::string err;
};

CliRun Biimaps(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  cli::Io io{out, err, false, false};
  int code = cli::RunCli(args, io);
  return {code, out.str(), err.str()};
}

class BinaryCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("biimaps-binary-cli-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const {
    return (dir_ / name).string();
  }

  fs::path dir_;
};

TEST_F(BinaryCli, CompileWritesTheBinaryAndSaysWhat) {
  CliRun run =
      Biimaps({"compile", "tests/data/binary/small.xml", "-o", Path("s.bpl")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            Path("s.bpl") +
                ": 200 bytes, 5 goals (1 in the target template), fingerprint "
                "0x0eec1ea7b0c4e75a\n");
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(ReadFile(Path("s.bpl")),
            ReadFile("tests/data/binary/small-named.bpl"));

  run = Biimaps({"compile", "tests/data/binary/small.xml", "-o", Path("t.bpl"),
                 "--strip-names"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(
      run.out,
      Path("t.bpl") +
          ": 142 bytes, 5 goals (1 in the target template), names stripped, "
          "fingerprint 0x0eec1ea7b0c4e75a\n");
  EXPECT_EQ(ReadFile(Path("t.bpl")),
            ReadFile("tests/data/binary/small-stripped.bpl"));
}

TEST_F(BinaryCli, CompileDefaultsToThePlanPathWithBpl) {
  fs::copy_file("tests/data/binary/small.xml", Path("mission.xml"));
  CliRun run = Biimaps({"compile", Path("mission.xml")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(fs::exists(Path("mission.bpl")));
}

TEST_F(BinaryCli, CompileRefusesAPlanWithErrorsAndKeepsTheOldFile) {
  std::ofstream(Path("bad.xml")) << R"(<plan name="Bad" format="1">
  <goal name="Mission">
    <goal name="A"><dependency ref="Nowhere"/><operation><surface/></operation></goal>
  </goal>
</plan>
)";
  std::ofstream(Path("out.bpl")) << "earlier";
  CliRun run = Biimaps({"compile", Path("bad.xml"), "-o", Path("out.bpl")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(run.err,
              HasSubstr("reference to unknown goal 'Nowhere' [BIM103]"))
      << run.err;
  EXPECT_THAT(run.err, HasSubstr("error: '" + Path("bad.xml") +
                                 "' has errors; nothing written\n"))
      << run.err;
  EXPECT_EQ(ReadFile(Path("out.bpl")), "earlier");
  EXPECT_FALSE(fs::exists(Path("bad.bpl")));
}

TEST_F(BinaryCli, CompileFailuresOfTheEnvironmentExitTwo) {
  CliRun run = Biimaps({"compile", Path("missing.xml"), "-o", Path("x.bpl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_FALSE(fs::exists(Path("x.bpl")));
  run = Biimaps(
      {"compile", "tests/data/binary/small.xml", "-o", Path("no-dir/x.bpl")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("error: "));
}

TEST_F(BinaryCli, DecompileGivesXmlThatCompilesToTheSameBytes) {
  for (const char* input : {"small-named.bpl", "small-stripped.bpl"}) {
    std::string bpl = std::string("tests/data/binary/") + input;
    CliRun to_stdout = Biimaps({"decompile", bpl});
    ASSERT_EQ(to_stdout.exit_code, 0) << to_stdout.err;
    CliRun to_file = Biimaps({"decompile", bpl, "-o", Path("d.xml")});
    ASSERT_EQ(to_file.exit_code, 0);
    EXPECT_EQ(ReadFile(Path("d.xml")), to_stdout.out);
    CliRun lint = Biimaps({"lint", Path("d.xml")});
    EXPECT_EQ(lint.exit_code, 0) << lint.out << lint.err;
    std::vector<std::string> args = {"compile", Path("d.xml"), "-o",
                                     Path("d.bpl")};
    if (std::string(input) == "small-stripped.bpl")
      args.push_back("--strip-names");
    ASSERT_EQ(Biimaps(args).exit_code, 0);
    EXPECT_EQ(ReadFile(Path("d.bpl")), ReadFile(bpl)) << input;
  }
}

TEST_F(BinaryCli, DecompileAndInspectRefuseABrokenBinary) {
  CliRun run = Biimaps(
      {"decompile", "tests/data/binary/bad-checksum.bpl", "-o", Path("x.xml")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(run.err, HasSubstr("[BIM602]"));
  EXPECT_FALSE(fs::exists(Path("x.xml")));
  run = Biimaps({"inspect", "tests/data/binary/fingerprint-mismatch.bpl"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.out, HasSubstr("sections\n")) << "the header is still shown";
  EXPECT_THAT(run.err, HasSubstr("[BIM604]"));
  run = Biimaps({"inspect", Path("missing.bpl")});
  EXPECT_EQ(run.exit_code, 2);
}

TEST_F(BinaryCli, InspectFramesShowsTheWorstCase) {
  CliRun run =
      Biimaps({"inspect", "--frames", "tests/data/binary/small-named.bpl"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out,
              HasSubstr("Actual maximum size of frame: 28 bytes / 217 bits\n"))
      << run.out;
}

TEST_F(BinaryCli, KeygenWritesASecretOnlyTheOwnerReadsAndRefusesToReplaceIt) {
  CliRun run = Biimaps({"keygen", "-o", Path("fleet")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(fs::status(Path("fleet.key")).permissions(),
            fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(fs::status(Path("fleet.pub")).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write |
                fs::perms::group_read | fs::perms::others_read);
  std::string secret = ReadFile(Path("fleet.key"));
  StatusOr<PublicKey> pub = ParsePublicKeyFile(ReadFile(Path("fleet.pub")));
  ASSERT_TRUE(pub.ok());
  EXPECT_EQ(run.out, Path("fleet.key") + ", " + Path("fleet.pub") +
                         ": Ed25519 key " + KeyId(*pub) + "\n");

  run = Biimaps({"keygen", "-o", Path("fleet")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("exists; nothing written"), std::string::npos);
  EXPECT_EQ(ReadFile(Path("fleet.key")), secret);
  run = Biimaps({"keygen", "-o", Path("fleet"), "--force"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(ReadFile(Path("fleet.key")), secret);
  EXPECT_EQ(Biimaps({"keygen", "-o", ""}).exit_code, 2);
}

TEST_F(BinaryCli, CompileSignsAndInspectVerifies) {
  ASSERT_EQ(Biimaps({"keygen", "-o", Path("k")}).exit_code, 0);
  ASSERT_EQ(Biimaps({"keygen", "-o", Path("j")}).exit_code, 0);
  CliRun run = Biimaps({"compile", "tests/data/binary/small.xml", "-o",
                        Path("s.bpl"), "--sign", Path("k.key")});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find(": 280 bytes, 5 goals"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(", signed by key "), std::string::npos);
  EXPECT_EQ(ReadFile(Path("s.bpl")).substr(0, 200),
            ReadFile("tests/data/binary/small-named.bpl"));

  run = Biimaps({"inspect", Path("s.bpl"), "--verify", Path("j.pub"),
                 "--verify", Path("k.pub")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("verified (2 trusted keys)"), std::string::npos)
      << run.out;
  run = Biimaps({"inspect", Path("s.bpl"), "--verify", Path("j.pub")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("[BIM606]"), std::string::npos) << run.err;
  run = Biimaps({"decompile", Path("s.bpl")});
  EXPECT_EQ(run.exit_code, 0) << run.err;

  // A bad key file is a usage error, before anything is written.
  run = Biimaps({"compile", "tests/data/binary/small.xml", "-o", Path("t.bpl"),
                 "--sign", Path("k.pub")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("is not a secret key file: line 1"), std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(Path("t.bpl")));
  run = Biimaps({"inspect", Path("s.bpl"), "--verify", Path("k.key")});
  EXPECT_EQ(run.exit_code, 2);
  // The key file is an input: -o may not overwrite it.
  run = Biimaps({"compile", "tests/data/binary/small.xml", "-o", Path("k.key"),
                 "--sign", Path("k.key")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(ReadFile(Path("k.key")).substr(0, 28),
            "biimaps-ed25519-secret-key 1");
}

}  // namespace
}  // namespace biimaps
