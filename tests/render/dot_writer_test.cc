// SPDX-License-Identifier: Apache-2.0
#include "render/dot_writer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "render/marks.h"
#include "tests/render/render_test_util.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::render {
namespace {

using testing::Dot;
using testing::ExpectGolden;
using testing::LoadOk;
using testing::ParseOk;

constexpr const char* kTinyPlan = R"(<plan name="Tiny" format="1">
  <goal name="Root"><goal name="Go"><operation>
    <waypoint><request><coordinate x="0" y="20" z="0"/></request></waypoint>
  </operation></goal></goal></plan>)";

TEST(DotWriterTest, TinyPlanExactText) {
  RenderOptions options;
  options.legend = false;
  EXPECT_EQ(Dot(ParseOk(kTinyPlan, "tiny.xml"), options),
            R"dot(digraph biimaps {
  graph [rankdir=TB, ordering=out, compound=true, nodesep=0.3, ranksep=0.45, fontname="Helvetica", labelloc=t, labeljust=l, label=<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="12" CELLPADDING="0"><TR><TD ALIGN="LEFT" BALIGN="LEFT" VALIGN="TOP"><FONT POINT-SIZE="16" COLOR="#2c3e50"><B>Tiny</B></FONT><BR ALIGN="LEFT"/><FONT POINT-SIZE="9" COLOR="#5d6d7e">tiny.xml · 2 goals drawn of 2</FONT></TD></TR></TABLE>>];
  node [shape=box, style="rounded,filled", fontname="Helvetica", fontsize=11, color="#2c3e50", fillcolor="#eaf1fb", margin="0.1,0.05"];
  edge [color="#7b8a8b", arrowhead=none, fontname="Helvetica", fontsize=9];
  g0 [label=<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1"><TR><TD><FONT POINT-SIZE="11" COLOR="#2c3e50"><B>Root</B></FONT></TD></TR><TR><TD><FONT POINT-SIZE="8" COLOR="#5d6d7e">id 0 · priority 5</FONT></TD></TR><TR><TD><FONT POINT-SIZE="9" COLOR="#2c3e50"><I>∧ and</I></FONT></TD></TR></TABLE>>, tooltip="Root\nid 0 · priority 5\ncompletes when: Go", fillcolor="#d4e3f5"];
  g1 [label=<<TABLE BORDER="0" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1"><TR><TD><FONT POINT-SIZE="11" COLOR="#2c3e50"><B>Go</B></FONT></TD></TR><TR><TD><FONT POINT-SIZE="8" COLOR="#5d6d7e">id 1 · priority 5</FONT></TD></TR><TR><TD><TABLE BORDER="1" STYLE="rounded" COLOR="#95a5a6" BGCOLOR="white" CELLBORDER="0" CELLSPACING="0" CELLPADDING="1"><TR><TD><FONT POINT-SIZE="10" COLOR="#2c3e50">waypoint (0, 20, 0)</FONT></TD></TR></TABLE></TD></TR></TABLE>>, tooltip="Go\nid 1 · priority 5\noperation: waypoint (0, 20, 0)"];
  g0 -> g1;
}
)dot");
}

TEST(DotWriterTest, FeatureTourGolden) {
  ExpectGolden("features.dot", Dot(LoadOk("tests/render/plans/features.xml")));
}

TEST(DotWriterTest, FocusGolden) {
  Plan plan = LoadOk("tests/render/plans/features.xml");
  RenderOptions options;
  options.focus = FindGoal(plan, "Return");
  ExpectGolden("features-focus-return.dot", Dot(plan, options));
}

TEST(DotWriterTest, DepthGolden) {
  Plan plan = LoadOk("tests/render/plans/features.xml");
  RenderOptions options;
  options.depth = 1;
  ExpectGolden("features-depth-1.dot", Dot(plan, options));
}

TEST(DotWriterTest, LintMarksGolden) {
  Plan plan = LoadOk("tests/render/plans/features.xml");
  const auto finding = [&](Code code, Severity severity, SourceLoc loc,
                           const char* message) {
    Diagnostic d;
    d.code = code;
    d.severity = severity;
    d.file = plan.file;
    d.loc = loc;
    d.message = message;
    return d;
  };
  Diagnostic on_leg =
      finding(Code::kLockOnLeaf, Severity::kWarning,
              plan.goals[FindGoal(plan, "Leg B")].loc, "lock on leaf 'Leg B'");
  Diagnostic in_winch = finding(
      Code::kMissingCapability, Severity::kError,
      plan.goals[FindGoal(plan, "Winch")].operation->loc, "'winch' needs <x>");
  Diagnostic on_plan = finding(Code::kUnusedDefinition, Severity::kWarning,
                               SourceLoc{5, 5}, "definition 'x' & \\N");
  std::vector<Diagnostic> diagnostics = {on_leg, in_winch, on_plan};
  RenderOptions options;
  options.marks = MarksFromDiagnostics(plan, diagnostics);
  ExpectGolden("features-lint.dot", Dot(plan, options));
  // Folded away, the findings mark the group node.
  options.depth = 1;
  const std::string folded = Dot(plan, options);
  EXPECT_THAT(folded, HasSubstr("c1 [label=<"));
  EXPECT_THAT(folded, HasSubstr("⚠ BIM301"));
}

TEST(DotWriterTest, EscapesHostileNamesGolden) {
  ExpectGolden("hostile-names.dot",
               Dot(LoadOk("tests/render/plans/hostile-names.xml")));
}

TEST(DotWriterTest, OptionsChangeTheOutput) {
  Plan plan = LoadOk("tests/render/plans/features.xml");
  const std::string plain = Dot(plan);
  RenderOptions options;
  options.rankdir = RankDir::kLeftToRight;
  EXPECT_THAT(Dot(plan, options), HasSubstr("graph [rankdir=LR,"));
  options = {};
  options.operations = false;
  const std::string bare = Dot(plan, options);
  EXPECT_THAT(plain, HasSubstr("lawnmower 4×200 m"));
  EXPECT_THAT(bare, Not(HasSubstr("lawnmower 4×200 m</FONT>")));
  EXPECT_THAT(bare, Not(HasSubstr(">operation<")));  // legend row
  EXPECT_THAT(bare, HasSubstr("operation: lawnmower 4×200 m"));
  options = {};
  options.legend = false;
  EXPECT_THAT(Dot(plan, options), Not(HasSubstr("legend")));
  EXPECT_THAT(plain, HasSubstr("legend"));
}

TEST(DotWriterTest, Deterministic) {
  Plan plan = LoadOk("tests/render/plans/features.xml");
  Plan copy = plan;
  IndexPlan(copy);
  EXPECT_EQ(Dot(plan), Dot(copy));
}

// Names the XML front end cannot produce (line breaks, control
// characters, invalid UTF-8) still give valid labels and tooltips.
TEST(DotWriterTest, HandBuiltPlanWithUnspeakableNames) {
  Plan plan;
  plan.name = "two\nlines \x01 \xff";
  plan.goals.resize(2);
  plan.goals[0].name = "root\r\nnext";
  plan.goals[0].children = {1};
  plan.goals[1].name = "tab\there \"q\" \\N \x80";
  plan.goals[1].parent = 0;
  plan.goals[1].id = 1;
  plan.static_goal_count = 2;
  IndexPlan(plan);
  const std::string dot = Dot(plan);
  EXPECT_THAT(dot, HasSubstr("<B>two<BR/>lines \uFFFD \uFFFD</B>"));
  EXPECT_THAT(dot, HasSubstr("<B>root<BR/>next</B>")) << dot;
  EXPECT_THAT(dot, HasSubstr("tooltip=\"root\\nnext\\n"));
  EXPECT_THAT(dot, HasSubstr("tab here &quot;q&quot; \\\\N \uFFFD</B>"));
  EXPECT_THAT(dot,
              HasSubstr("tooltip=\"tab here \\\"q\\\" \\\\\\\\N \uFFFD\\n"));
  EXPECT_THAT(dot, Not(HasSubstr("\r")));
  EXPECT_THAT(dot, Not(HasSubstr("\x01")));
}

TEST(DotWriterTest, EmptyPlanIsStillAGraph) {
  const std::string dot = Dot(Plan{});
  EXPECT_TRUE(dot.starts_with("digraph biimaps {\n"));
  EXPECT_TRUE(dot.ends_with("}\n"));
}

}  // namespace
}  // namespace biimaps::render
