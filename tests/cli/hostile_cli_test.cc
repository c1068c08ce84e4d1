// SPDX-License-Identifier: Apache-2.0
// The hostile corpus through the real `biimaps` executable (a child
// process, exit status checked; docs/security.md): the corpus files, damaged
// binaries, control characters that must not reach the terminal, an id at
// the edge of the id space, and output paths that are inputs, devices or
// links. What the front end reports on the same inputs is
// tests/compiler/hostile_corpus_test.cc and hostile_round2_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/cli/subprocess.h"
#include "tests/schema/schema_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::SourcePath;

class HostileCliTest : public cli::testing::ScratchDirTest {
 protected:
  HostileCliTest() : ScratchDirTest("hostile-cli") {}
  [[nodiscard]] fs::path Scratch(const std::string& name) const {
    return Path(name);
  }
  static void WriteText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
  }
};

// ------------------------------------------- through the executable

struct LintRun {
  std::string_view path;
  int exit_code;
  std::string_view code;  // expected in the output, e.g. "[BIM003]"
};

void PrintTo(const LintRun& r, std::ostream* out) { *out << r.path; }

const LintRun kLintRuns[] = {
    {"tests/data/hostile/billion-laughs.xml", 1, "[BIM003]"},
    {"tests/data/hostile/xxe-file.xml", 1, "[BIM003]"},
    {"tests/data/hostile/xxe-parameter-entity.xml", 1, "[BIM003]"},
    {"tests/data/frontend/bim003-external-dtd.xml", 1, "[BIM003]"},
    {"tests/data/hostile/schema-location-hint.xml", 0, ""},
    {"tests/data/hostile/random-bytes.xml", 1, "[BIM001]"},
    {"tests/data/hostile/nul-byte.xml", 1, "[BIM001]"},
    {"tests/data/frontend/bim001-empty-file.xml", 1, "[BIM001]"},
    {"tests/data/hostile/invalid-utf8.xml", 1, "[BIM001]"},
    {"tests/data/hostile/two-roots.xml", 1, "[BIM001]"},
    {"tests/data/hostile/nan-coordinate.xml", 1, "[BIM502]"},
    {"tests/data/hostile/integer-beyond-64-bits.xml", 1, "[BIM002]"},
    {"tests/data/hostile/format-beyond-64-bits.xml", 1, "[BIM005]"},
    {"tests/data/hostile/negative-ids.xml", 1, "[BIM002]"},
    {"tests/data/hostile/doctype-utf32le-no-bom.xml", 1, "[BIM003]"},
    {"tests/data/hostile/doctype-utf32be-no-bom.xml", 1, "[BIM003]"},
    {"tests/data/hostile/control-character-in-name.xml", 1, "[BIM002]"},
    {"tests/data/hostile/id-space-32-bits.xml", 1, "[BIM102]"},
    {"tests/data/hostile/terminal-escape-in-name.xml", 1, "[BIM101]"},
    {"tests/data/hostile/terminal-escape-in-value.xml", 1, "[BIM002]"},
};

class LintExecutableTest : public ::testing::TestWithParam<LintRun> {};

TEST_P(LintExecutableTest, ExitsWithItsCode) {
  const LintRun& r = GetParam();
  cli::testing::ChildResult child =
      cli::testing::RunChild({"lint", std::string(r.path)});
  ASSERT_TRUE(child.exited) << "signal " << child.signal << "\n" << child.out;
  EXPECT_FALSE(child.timed_out);
  EXPECT_EQ(child.exit_code, r.exit_code) << child.out;
  if (r.exit_code == 0) {
    EXPECT_EQ(child.out, "") << child.out;
    return;
  }
  EXPECT_THAT(child.out, HasSubstr(r.code)) << child.out;
  // Located: "PATH:LINE:COL: error: ..."
  EXPECT_TRUE(std::regex_search(
      child.out, std::regex(std::regex_replace(std::string(r.path),
                                               std::regex(R"([.])"), R"(\.)") +
                            R"(:[1-9][0-9]*:[1-9][0-9]*: error: )")))
      << child.out;
}

std::string RunName(const ::testing::TestParamInfo<LintRun>& info) {
  return testing::TestNameFromPath(info.param.path);
}

INSTANTIATE_TEST_SUITE_P(Corpus, LintExecutableTest,
                         ::testing::ValuesIn(kLintRuns), RunName);

// Binary plans through the executable: truncations, a flipped byte and
// random bytes are each one BIM60x and exit 1.
TEST(BinaryExecutableTest, DamagedBinariesExitOne) {
  const std::string good =
      ReadFile(SourcePath("tests/data/binary/small-named.bpl"));
  ASSERT_GT(good.size(), 40u);
  std::vector<std::pair<std::string, std::string>> cases;
  for (size_t n :
       {size_t{0}, size_t{3}, size_t{16}, good.size() / 2, good.size() - 1}) {
    cases.emplace_back("first " + std::to_string(n) + " bytes",
                       good.substr(0, n));
  }
  std::string flipped = good;
  flipped[good.size() / 3] = static_cast<char>(flipped[good.size() / 3] ^ 0x10);
  cases.emplace_back("one byte changed", flipped);
  std::mt19937 rng(8);
  std::string random = good.substr(0, 8);  // the magic, then noise
  while (random.size() < 512) random += static_cast<char>(rng() & 0xFF);
  cases.emplace_back("random bytes after the magic", random);

  const fs::path dir = fs::temp_directory_path() /
                       ("biimaps-hostile-bpl-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const auto& [what, bytes] : cases) {
    const std::string path = (dir / "damaged.bpl").string();
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << bytes;
    }
    for (const char* command : {"decompile", "inspect"}) {
      cli::testing::ChildResult child = cli::testing::RunChild({command, path});
      ASSERT_TRUE(child.exited) << what << ": signal " << child.signal;
      EXPECT_EQ(child.exit_code, 1) << command << " " << what << "\n"
                                    << child.out;
      EXPECT_TRUE(std::regex_search(child.out,
                                    std::regex(R"(error: .*\[BIM60[1-4]\])")))
          << command << " " << what << "\n"
          << child.out;
    }
  }
  fs::remove_all(dir);
}

bool HasRawControl(const std::string& out) {
  for (size_t i = 0; i < out.size(); ++i) {
    const auto b = static_cast<unsigned char>(out[i]);
    if ((b < 0x20 && b != '\n') || b == 0x7F) return true;
    if (b == 0xC2 && i + 1 < out.size() &&
        static_cast<unsigned char>(out[i + 1]) >= 0x80 &&
        static_cast<unsigned char>(out[i + 1]) <= 0x9F) {
      return true;
    }
  }
  return false;
}

// `biimaps lint` on `file` with --color never and always: our own colour
// codes removed, what is left.
std::vector<std::string> LintOutputs(const std::string& file) {
  std::vector<std::string> outputs;
  for (const char* color : {"never", "always"}) {
    cli::testing::ChildResult r =
        cli::testing::RunChild({"lint", "--color", color, SourcePath(file)});
    EXPECT_TRUE(r.exited);
    EXPECT_EQ(r.exit_code, 1);
    std::string text = r.out;
    for (std::string_view sgr : {"\x1b[1m", "\x1b[1;31m", "\x1b[1;35m",
                                 "\x1b[1;36m", "\x1b[1;32m", "\x1b[0m"}) {
      for (size_t at; (at = text.find(sgr)) != std::string::npos;) {
        text.erase(at, sgr.size());
      }
    }
    outputs.push_back(text);
  }
  return outputs;
}

TEST(HostileCliEscapeTest, NoControlCharacterFromAPlanReachesTheTerminal) {
  for (const std::string& text :
       LintOutputs("tests/data/hostile/terminal-escape-in-name.xml")) {
    EXPECT_FALSE(HasRawControl(text)) << text;
    EXPECT_THAT(text, HasSubstr("duplicate goal name 'x\\u009B31m'")) << text;
  }
  for (const std::string& text :
       LintOutputs("tests/data/hostile/terminal-escape-in-value.xml")) {
    EXPECT_FALSE(HasRawControl(text)) << text;
    EXPECT_THAT(text, HasSubstr("value '7\\x1B[2J' does not match")) << text;
  }
}

// The largest id the linter accepts with id-bits="32" lints, compiles and
// has a status-frame layout (the id space frames can count).
TEST_F(HostileCliTest, TheLastIdOfA32BitSpaceCompilesAndHasFrames) {
  const fs::path ok = Scratch("id-ok.xml");
  WriteText(ok,
            "<plan name=\"p\" format=\"1\" id-bits=\"32\"><fleet><vehicle "
            "name=\"v\" id=\"1\" speed=\"1\"/></fleet><goal name=\"g\" "
            "id=\"4294967294\"><operation><waypoint><request><coordinate "
            "x=\"0\" y=\"1\" z=\"0\"/></request></waypoint></operation>"
            "</goal></plan>\n");
  cli::testing::ChildResult lint = cli::testing::RunChild({"lint", ok});
  EXPECT_EQ(lint.exit_code, 0) << lint.out;
  const fs::path bpl = Scratch("id-ok.bpl");
  cli::testing::ChildResult compiled =
      cli::testing::RunChild({"compile", ok, "-o", bpl});
  EXPECT_EQ(compiled.exit_code, 0) << compiled.out;
  cli::testing::ChildResult frames =
      cli::testing::RunChild({"inspect", "--frames", bpl});
  EXPECT_EQ(frames.exit_code, 0) << frames.out;
}

TEST_F(HostileCliTest, AnOutputPathThatIsAnInputOrEmptyIsRefused) {
  const fs::path plan = Scratch("out-plan.xml");
  fs::copy_file(SourcePath("plans/figure2-waypoint.xml"), plan,
                fs::copy_options::overwrite_existing);
  const std::string before = ReadFile(plan);
  const fs::path link = Scratch("out-link.xml");
  fs::remove(link);
  fs::create_symlink(plan, link);
  const std::vector<std::vector<std::string>> refused = {
      {"compile", plan, "-o", plan},
      {"compile", plan, "-o", link},
      {"compile", plan, "-o", ""},
      {"render", plan, "-T", "dot", "-o", plan},
      {"sim", plan, "--log", plan},
      {"sweep", plan, "--trials", "1", "-o", plan},
  };
  for (const auto& args : refused) {
    cli::testing::ChildResult r = cli::testing::RunChild(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << " " << args.back() << r.out;
    EXPECT_THAT(r.out, HasSubstr("error: --")) << r.out;
  }
  EXPECT_EQ(ReadFile(plan), before);
  EXPECT_TRUE(fs::is_symlink(link));
}

TEST_F(HostileCliTest, OutputDevicesAreWrittenThroughAndLinksKept) {
  const std::string plan = SourcePath("plans/figure2-waypoint.xml");
  const fs::path link = Scratch("null-link");
  fs::remove(link);
  fs::create_symlink("/dev/null", link);
  for (const std::string out : {std::string("/dev/null"), link.string()}) {
    cli::testing::ChildResult r =
        cli::testing::RunChild({"compile", plan, "-o", out});
    EXPECT_EQ(r.exit_code, 0) << r.out;
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(fs::is_symlink(link));
  // A link to a regular file stays a link; its target gets the output.
  const fs::path target = Scratch("target.bpl");
  const fs::path file_link = Scratch("file-link.bpl");
  WriteText(target, "old");
  fs::remove(file_link);
  fs::create_symlink(target, file_link);
  cli::testing::ChildResult r =
      cli::testing::RunChild({"compile", plan, "-o", file_link});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_TRUE(fs::is_symlink(file_link));
  EXPECT_NE(ReadFile(target), "old");
}
}  // namespace
}  // namespace biimaps
