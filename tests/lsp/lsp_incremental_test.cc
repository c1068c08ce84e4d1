// SPDX-License-Identifier: Apache-2.0
// The edit path of the language server (lsp/incremental.h, Reanalyze in
// lsp/analysis.h) gives after every edit exactly what a from-scratch
// analysis of the same text gives: many seeded random edits to real
// plans, each compared field by field with Analyze. The edits are mostly
// inside attribute values (the carried-over path), some change
// priorities (the schema shortcut), some change the structure (quotes,
// '<', newlines: the paths that must scan again), and every so often the
// whole text is replaced.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "lsp/analysis.h"
#include "lsp/incremental.h"
#include "lsp/xml_outline.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::Render;

// Fails the test, naming `what`, where the two analyses differ.
void ExpectSame(const Analysis& incremental, const Analysis& fresh,
                const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(testing::RenderDiagnostics(incremental.diagnostics),
            testing::RenderDiagnostics(fresh.diagnostics));
  EXPECT_EQ(incremental.linted, fresh.linted);
  EXPECT_EQ(incremental.plan != nullptr, fresh.plan != nullptr);
  if (incremental.plan && fresh.plan) {
    EXPECT_EQ(incremental.plan->goals.size(), fresh.plan->goals.size());
  }
  EXPECT_EQ(Render(incremental.outline), Render(fresh.outline));
  EXPECT_EQ(Render(incremental.names), Render(fresh.names));
  EXPECT_EQ(incremental.goal_at, fresh.goal_at);
}

using testing::Draws;

// A few characters, some of which break the structure.
std::string Snippet(Draws& draws) {
  static constexpr std::string_view kAlphabet =
      "0123456789 abxz_-.:\"'<>&;/=\n";
  std::string out;
  for (size_t n = draws.Below(3); n > 0; --n) {
    out += kAlphabet[draws.Below(kAlphabet.size())];
  }
  return out;
}

// One random edit of `text` (see the top of the file).
std::string Edit(const std::string& text, const std::string& original,
                 Draws& draws) {
  const size_t kind = draws.Below(20);
  if (kind == 0) return original;
  std::string out = text;
  const XmlOutline outline = ScanOutline(text);
  std::vector<const XmlAttribute*> values;
  for (const XmlElement& e : outline.elements) {
    for (const XmlAttribute& a : e.attributes) {
      if (a.has_value && (kind > 3 || a.name == "priority")) {
        values.push_back(&a);
      }
    }
  }
  if (kind <= 1 || values.empty()) {  // anywhere
    const size_t at = draws.Below(text.size() + 1);
    const size_t erase = std::min(draws.Below(4), text.size() - at);
    return out.replace(at, erase, Snippet(draws));
  }
  const XmlAttribute& a = *values[draws.Below(values.size())];
  if (kind <= 3) {  // a priority, often a valid one
    return out.replace(a.value_begin, a.value_end - a.value_begin,
                       std::to_string(draws.Below(12)));
  }
  const size_t at =
      a.value_begin + draws.Below(a.value_end - a.value_begin + 1);
  const size_t erase = std::min(draws.Below(3), a.value_end - at);
  return out.replace(at, erase, Snippet(draws));
}

void RunEdits(const std::string& plan, uint64_t seed, int edits) {
  const std::string original = testing::ReadSourceFile("plans/" + plan);
  ASSERT_FALSE(original.empty()) << plan;
  Draws draws(seed);
  std::string text = original;
  Analysis analysis = Analyze(text, plan);
  int reused = 0;
  for (int k = 0; k < edits; ++k) {
    std::string next = Edit(text, original, draws);
    analysis = Reanalyze(std::move(analysis), text, next, plan, {});
    text = std::move(next);
    reused += analysis.outline_reused ? 1 : 0;
    ExpectSame(analysis, Analyze(text, plan),
               plan + " after edit " + std::to_string(k));
    if (::testing::Test::HasFailure()) return;
  }
  // The edits exercised the path that carries the outline over, not only
  // the fresh scans.
  EXPECT_GT(reused, edits / 3) << plan;
}

TEST(IncrementalAnalysisTest, RandomEditsMatchAFreshAnalysis) {
  RunEdits("mcm-4auv.xml", 1, 300);
  RunEdits("harbour-inspection.xml", 2, 300);
  RunEdits("loch-earn.xml", 3, 200);
}

TEST(IncrementalAnalysisTest, DifferenceIsTheOneChangedRegion) {
  TextEdit e = Difference("priority=\"5\"", "priority=\"10\"");
  EXPECT_EQ(e.begin, 10u);
  EXPECT_EQ(e.old_end, 11u);
  EXPECT_EQ(e.new_end, 12u);
  EXPECT_TRUE(Difference("same", "same").empty());
  e = Difference("aXa", "aa");
  EXPECT_EQ(e.begin, 1u);
  EXPECT_EQ(e.old_end, 2u);
  EXPECT_EQ(e.new_end, 1u);
}

// The outline is carried over only for an edit inside one closed value
// that stays free of its quote and '<'.
TEST(IncrementalAnalysisTest, FindsValueEditsOnly) {
  const std::string old_text = R"(<plan><goal name="a" priority="5"/></plan>)";
  const XmlOutline outline = ScanOutline(old_text);
  auto found = [&](const std::string& text) {
    return FindValueEdit(old_text, outline, text, Difference(old_text, text))
        .has_value();
  };
  EXPECT_TRUE(found(R"(<plan><goal name="a" priority="7"/></plan>)"));
  EXPECT_TRUE(found(R"(<plan><goal name="abc" priority="5"/></plan>)"));
  EXPECT_TRUE(found(R"(<plan><goal name="" priority="5"/></plan>)"));
  EXPECT_FALSE(found(R"(<plan><goal name="a"" priority="5"/></plan>)"));
  EXPECT_FALSE(found(R"(<plan><goal name="a<" priority="5"/></plan>)"));
  EXPECT_FALSE(found(R"(<plan><goal  name="a" priority="5"/></plan>)"));
  EXPECT_FALSE(found(old_text));  // no edit: nothing to find
}

}  // namespace
}  // namespace biimaps::lsp
