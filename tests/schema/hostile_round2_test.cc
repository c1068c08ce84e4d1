// SPDX-License-Identifier: Apache-2.0
// The second round of hostile shapes (docs/security.md, "What hardening
// found"): behaviour only. Their cost is shown by bench/hostile_bench.cc
// (x1/x2/x4 of each shape), never by a timed assertion here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/source_loc.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "report/terminal.h"
#include "schema/plan_schema.h"
#include "tests/cli/subprocess.h"
#include "tests/schema/hostile_shapes.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::SourcePath;

fs::path Scratch(const std::string& name) {
  fs::path dir = fs::temp_directory_path() /
                 ("biimaps-round2-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<Diagnostic> Parse(const std::string& xml) {
  DiagnosticList list;
  (void)ParsePlan(xml, "p.xml", schema::ValidatingOptions(), list);
  return list.Take();
}

TEST(ValidatorCancelTest, DeepDocumentStopsTheValidatingThread) {
  const std::string xml = testing::DeepPlan(100'000);
  ASSERT_GE(xml.size(), size_t{1} << 20);  // takes the overlapped path
  const fs::path path = Scratch("deep.xml");
  WriteText(path, xml);
  DiagnosticList list;
  bool then_ran = false;
  LoadResult result =
      LoadPlanFileThen(path.string(), schema::ValidatingOptions(), list,
                       [&](const Plan&, DiagnosticSink&) { then_ran = true; });
  EXPECT_TRUE(result.validator_cancelled);
  EXPECT_FALSE(then_ran);
  ASSERT_EQ(list.items().size(), 1u);
  EXPECT_EQ(list.items()[0].code, Code::kLimitExceeded);
  EXPECT_EQ(list.items()[0].message,
            "element nesting depth exceeds the limit of 256");
}

TEST(ValidatorCancelTest, ValidPlanIsNotCancelled) {
  const fs::path path = Scratch("fleet.xml");
  std::string xml = testing::FleetPlan(10000, 2);
  ASSERT_GE(xml.size(), size_t{1} << 20);
  WriteText(path, xml);
  DiagnosticList list;
  bool then_ran = false;
  LoadResult result =
      LoadPlanFileThen(path.string(), schema::ValidatingOptions(), list,
                       [&](const Plan&, DiagnosticSink&) { then_ran = true; });
  EXPECT_FALSE(result.validator_cancelled);
  EXPECT_TRUE(then_ran);
  EXPECT_FALSE(list.HasErrors());
}

TEST(DiagnosticCapTest, AtMostOneHundredWithANoteOfTheRest) {
  std::vector<Diagnostic> d = Parse(testing::ManyAttributesPlan(1000));
  ASSERT_EQ(d.size(), 100u);
  for (const Diagnostic& x : d) EXPECT_EQ(x.code, Code::kSchemaViolation);
  EXPECT_TRUE(d.front().notes.empty());
  ASSERT_EQ(d.back().notes.size(), 1u);
  EXPECT_EQ(d.back().notes[0].message,
            "900 more diagnostics in this file not shown (at most 100 are "
            "reported)");
  // One error under the cap: no note.
  EXPECT_TRUE(Parse(testing::ManyAttributesPlan(1)).back().notes.empty());
}

TEST(DiagnosticCapTest, TheFirstErrorIsNeverDropped) {
  DiagnosticList list;
  CappedSink capped(list, 2);
  for (int i = 0; i < 5; ++i) {
    capped.Report(
        MakeDiagnostic<Code::kUnusedDefinition>("p.xml", SourceLoc{1, 1}, "d"));
  }
  capped.Report(
      MakeDiagnostic<Code::kSchemaViolation>("p.xml", SourceLoc{2, 1}, "e"));
  capped.Finish();
  ASSERT_EQ(list.items().size(), 3u);
  EXPECT_TRUE(list.HasErrors());
  EXPECT_EQ(list.items().back().code, Code::kSchemaViolation);
  EXPECT_EQ(list.items().back().notes.size(), 1u);
  EXPECT_EQ(capped.dropped(), 3u);
}

// The walk LineMap replaces with checkpoints, for comparison.
SourceLoc NaiveLocOf(std::string_view text, size_t offset) {
  uint32_t line = 1;
  size_t start = 0;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') ++line, start = i + 1;
  }
  uint32_t column = 1;
  for (size_t i = start; i < offset;) {
    Utf8Step step = Utf8StepAt(text, i);
    column += step.units;
    i += step.bytes;
  }
  return {line, column};
}

TEST(LineMapTest, CheckpointsAgreeWithTheWalkOnALongMixedLine) {
  const std::string text = "short\n" + testing::OneLinePlan(2000) +
                           "\xF0\x9F\x90\x9F tail \xE2\x82\xAC\n";
  const LineMap lines(text);
  std::mt19937 random(7);  // test data only
  for (int i = 0; i < 2000; ++i) {
    size_t offset = random() % text.size();
    while (offset > 0 &&
           (static_cast<unsigned char>(text[offset]) & 0xC0) == 0x80) {
      --offset;
    }
    const SourceLoc loc = NaiveLocOf(text, offset);
    ASSERT_EQ(lines.LocOf(offset), loc) << offset;
    if (text[offset] != '\n') {
      ASSERT_EQ(lines.OffsetOf(loc), offset) << offset;
    }
  }
  // A column past the end of the line stops at its end.
  EXPECT_EQ(lines.OffsetOf({2, 1u << 30}), text.find('\n', 6));
}

TEST(EscapeTest, EveryControlCharacterIsEscaped) {
  EXPECT_EQ(report::EscapeControls("plain text \xC3\xA9"),
            "plain text \xC3\xA9");
  EXPECT_EQ(report::EscapeControls("a\x1B[31mb\x07\xC2\x9B"
                                   "c\td\x7F\xFF\\x"),
            "a\\x1B[31mb\\x07\\u009Bc\\x09d\\x7F\\xFF\\x");
  EXPECT_EQ(report::EscapeControls("\xC2\xA0ok"), "\xC2\xA0ok");  // U+00A0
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

TEST(EscapeTest, NoControlCharacterFromAPlanReachesTheTerminal) {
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

TEST(LintRuleTest, ControlCharacterInANameIsRefusedWhereItIs) {
  std::vector<Diagnostic> d = Parse(
      ReadFile(SourcePath("tests/data/hostile/control-character-in-name.xml")));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, Code::kSchemaViolation);
  EXPECT_EQ(d[0].loc, (SourceLoc{5, 9}));
  EXPECT_EQ(d[0].message,
            "the value of 'name' holds the character U+0009: a plan's text "
            "holds no control characters");
}

TEST(LintRuleTest, TheIdSpaceLintAcceptsIsTheOneFramesCanCount) {
  std::vector<Diagnostic> d =
      Parse(ReadFile(SourcePath("tests/data/hostile/id-space-32-bits.xml")));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].code, Code::kBadGoalId);
  // One below is accepted, and simulates (the frame layout takes it).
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

TEST(DoctypeTest, AfterAMegabyteOfProlog) {
  const std::string xml = "<!--" +
                          std::string(1 << 20, '-').replace(0, 1, " ") +
                          " -->\n<!DOCTYPE plan>\n<plan name=\"p\" "
                          "format=\"1\"><goal name=\"g\"/></plan>\n";
  std::vector<Diagnostic> d = Parse(xml);
  ASSERT_EQ(d.size(), 1u) << d[0].message;
  EXPECT_EQ(d[0].code, Code::kForbiddenConstruct);
  EXPECT_EQ(d[0].loc, (SourceLoc{2, 1}));
  EXPECT_FALSE(SchemaAccepts(xml, schema::ValidatingOptions()));
}

TEST(DoctypeTest, InUtf32WithoutAByteOrderMark) {
  for (const char* file : {"tests/data/hostile/doctype-utf32le-no-bom.xml",
                           "tests/data/hostile/doctype-utf32be-no-bom.xml"}) {
    std::vector<Diagnostic> d = Parse(ReadFile(SourcePath(file)));
    ASSERT_EQ(d.size(), 1u) << file;
    EXPECT_EQ(d[0].code, Code::kForbiddenConstruct) << file;
    EXPECT_EQ(d[0].loc, (SourceLoc{1, 1})) << file;
  }
}

TEST(OutputPathTest, AnInputOrAnEmptyPathIsRefused) {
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

TEST(OutputPathTest, DevicesAreWrittenThroughAndLinksKept) {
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

Plan FleetOf(size_t goals, size_t vehicles) {
  DiagnosticList list;
  std::optional<Plan> plan =
      ParsePlan(testing::FleetPlan(goals, vehicles), "fleet.xml",
                schema::ValidatingOptions(), list);
  EXPECT_FALSE(list.HasErrors());
  return std::move(*plan);
}

TEST(DeepCheckBudgetTest, IdenticalVehiclesAreTriedOncePerGoal) {
  const executor::ExploreResult few = executor::Explore(FleetOf(3, 4));
  const executor::ExploreResult many = executor::Explore(FleetOf(3, 100));
  ASSERT_TRUE(few.complete);
  ASSERT_TRUE(many.complete);
  // Only the idle vehicles' count tells the states apart, not who is idle.
  EXPECT_EQ(few.deadlocks.size(), 0u);
  EXPECT_EQ(many.deadlocks.size(), 0u);
  // Without the symmetry of moves, 100 idle vehicles x 3 goals would be
  // tried from every state: at least 300 moves per state.
  EXPECT_LT(many.transitions, 6 * many.states + 300);
}

TEST(DeepCheckBudgetTest, AHugeFleetIsNotExplored) {
  const Plan plan = FleetOf(3, 2000);
  EXPECT_EQ(executor::FleetSize(plan), 2000u * (4u + 2000u));  // root + 3
  EXPECT_TRUE(executor::Explore(plan).too_large);
}

}  // namespace
}  // namespace biimaps
