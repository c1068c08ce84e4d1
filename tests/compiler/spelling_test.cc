// SPDX-License-Identifier: Apache-2.0
// The one edit distance and suggestion rule (compiler/spelling.h), and the
// schema-name hints built on it (compiler/schema_hints.h).
#include "compiler/spelling.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "compiler/schema_hints.h"

namespace biimaps {
namespace {

TEST(SpellingTest, DamerauLevenshteinDistance) {
  EXPECT_EQ(EditDistance("lint", "lint", 3), 0u);
  EXPECT_EQ(EditDistance("lnit", "lint", 3), 1u);  // one swap, not two edits
  EXPECT_EQ(EditDistance("lin", "lint", 3), 1u);
  EXPECT_EQ(EditDistance("lent", "lint", 3), 1u);
  EXPECT_EQ(EditDistance("kitten", "sitting", 5), 3u);
  EXPECT_EQ(EditDistance("", "abc", 5), 3u);
  // Capped: anything past the cap is cap + 1.
  EXPECT_EQ(EditDistance("kitten", "sitting", 2), 3u);
  EXPECT_EQ(EditDistance("a", "abcdefgh", 2), 3u);
  // Optimal string alignment: "ca" -> "abc" is 3, not 2.
  EXPECT_EQ(EditDistance("ca", "abc", 5), 3u);
}

TEST(SpellingTest, ThresholdIsAThirdOfTheLength) {
  EXPECT_EQ(SuggestionThreshold(""), 1u);
  EXPECT_EQ(SuggestionThreshold("ab"), 1u);
  EXPECT_EQ(SuggestionThreshold("abcdef"), 2u);
  EXPECT_EQ(SuggestionThreshold("abcdefghi"), 3u);
}

TEST(SpellingTest, ClosestNameIsDeterministic) {
  ClosestName closest("lnit");
  for (const char* c : {"render", "lint", "list", "sim"}) closest.Consider(c);
  EXPECT_EQ(closest.best(), "lint");
  EXPECT_EQ(closest.close(), 1u);  // "list" is 2 edits away, past 1
  EXPECT_EQ(closest.DidYouMean(), "did you mean 'lint'?");

  // A tie goes to the candidate that sorts first, in either order.
  ClosestName forward("cat");
  forward.Consider("bat");
  forward.Consider("act");
  ClosestName backward("cat");
  backward.Consider("act");
  backward.Consider("bat");
  EXPECT_EQ(forward.best(), "act");
  EXPECT_EQ(backward.best(), "act");
  EXPECT_EQ(forward.close(), 2u);

  ClosestName none("frobnicate");
  none.Consider("lint");
  none.Consider("frobnicate");  // the word itself is no suggestion
  EXPECT_EQ(none.best(), "");
  EXPECT_EQ(none.close(), 0u);
  EXPECT_EQ(none.DidYouMean(), "");
}

TEST(SchemaHintTest, ContentModelAndAttributes) {
  EXPECT_EQ(SchemaNameHint("element 'opertion' is not allowed for content "
                           "model '(dependency*,constraint*,condition?,"
                           "operation?,goal*)'",
                           ""),
            "did you mean 'operation'?");
  const std::string xsd =
      "<xs:attribute name=\"name\" type=\"x\"/>"
      "<xs:attribute name=\"priority\"/><xs:attribute name=\"id\"/>";
  EXPECT_EQ(SchemaNameHint("attribute 'nmae' is not declared for element "
                           "'goal'",
                           xsd),
            "did you mean 'name'?");
  EXPECT_EQ(SchemaNameHint("attribute 'zzzzzz' is not declared for element "
                           "'goal'",
                           xsd),
            "");
  EXPECT_EQ(SchemaNameHint("missing required attribute 'name'", xsd), "");
}

Diagnostic Bim002(uint32_t line, std::string message) {
  return MakeDiagnostic<Code::kSchemaViolation>("p.xml", SourceLoc{line, 5},
                                                std::move(message));
}

std::vector<std::string> Messages(DiagnosticList& list) {
  std::vector<std::string> out;
  for (const Diagnostic& d : list.Take()) out.push_back(d.message);
  return out;
}

TEST(SchemaHintTest, OneFindingForOneMisplacedElement) {
  DiagnosticList list;
  {
    SchemaHintSink sink("", list);
    sink.Report(Bim002(3, "no declaration found for element 'message'"));
    sink.Report(Bim002(3,
                       "attribute 'type' is not declared for element "
                       "'message'"));
    sink.Report(Bim002(3,
                       "element 'message' is not allowed for content "
                       "model '(completed|and)'"));
    // An undeclared root: no content model follows, nothing is dropped.
    sink.Report(Bim002(9, "no declaration found for element 'project'"));
    sink.Report(Bim002(9,
                       "attribute 'xmlns' is not declared for element "
                       "'project'"));
  }  // destruction passes on what is held
  EXPECT_EQ(Messages(list),
            (std::vector<std::string>{
                "element 'message' is not allowed for content model "
                "'(completed|and)'",
                "no declaration found for element 'project'",
                "attribute 'xmlns' is not declared for element 'project'"}));

  // Another element's content model error, or another position: kept.
  {
    SchemaHintSink sink("", list);
    sink.Report(Bim002(3, "no declaration found for element 'a'"));
    sink.Report(Bim002(4, "attribute 'x' is not declared for element 'a'"));
    sink.Report(Bim002(3,
                       "element 'b' is not allowed for content model "
                       "'(c)'"));
    sink.Flush();
  }
  EXPECT_EQ(Messages(list).size(), 3u);
}

}  // namespace
}  // namespace biimaps
