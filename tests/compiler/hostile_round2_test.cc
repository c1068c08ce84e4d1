// SPDX-License-Identifier: Apache-2.0
// The second round of hostile shapes (docs/security.md, "What hardening
// found"): behaviour only. Their cost is shown by bench/hostile_bench.cc
// (x1/x2/x4 of each shape), never by a timed assertion here.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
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
#include "tests/compiler/hostile_shapes.h"
#include "tests/test_files.h"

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
  // One below is accepted: tests/cli/hostile_cli_test.cc runs it.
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
