// SPDX-License-Identifier: Apache-2.0
#include "report/sarif_output.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "compiler/rule_help.h"
#include "report/rule_docs.h"

using ::testing::HasSubstr;

namespace biimaps::report {
namespace {

using Json = nlohmann::json;

Diagnostic Dup(std::string file, SourceLoc loc) {
  Diagnostic d;
  d.code = Code::kDuplicateGoalName;
  d.severity = Severity::kError;
  d.file = std::move(file);
  d.loc = loc;
  d.message = "duplicate goal name 'A'";
  return d;
}

std::string Write(const LintReport& report, SourceCache& sources) {
  std::ostringstream out;
  WriteSarifReport(report, sources, "9.8.7", out);
  return out.str();
}

TEST(SarifOutputTest, RunHeaderAndEveryRule) {
  SourceCache sources;
  Json log = Json::parse(Write(LintReport{}, sources));
  EXPECT_EQ(log["version"], "2.1.0");
  ASSERT_EQ(log["runs"].size(), 1u);
  const Json& run = log["runs"][0];
  EXPECT_EQ(run["columnKind"], "utf16CodeUnits");
  EXPECT_TRUE(run["originalUriBaseIds"].contains("SRCROOT"));
  EXPECT_EQ(run["invocations"][0]["executionSuccessful"], true);
  EXPECT_TRUE(run["results"].empty());
  const Json& driver = run["tool"]["driver"];
  EXPECT_EQ(driver["name"], "biimaps");
  EXPECT_EQ(driver["version"], "9.8.7");
  ASSERT_EQ(driver["rules"].size(), AllRules().size());
  for (size_t i = 0; i < AllRules().size(); ++i) {
    const Rule& rule = AllRules()[i];
    const Json& json = driver["rules"][i];
    EXPECT_EQ(json["id"], CodeName(rule.code));
    EXPECT_EQ(json["name"], rule.slug);
    EXPECT_EQ(json["shortDescription"]["text"], rule.summary);
    EXPECT_EQ(json["defaultConfiguration"]["level"],
              SeverityName(rule.severity));
    EXPECT_EQ(json["helpUri"], RuleDocsUri(rule.code));
    // Tags: the phase, then the family (the docs' section title).
    ASSERT_EQ(json["properties"]["tags"].size(), 2u);
    EXPECT_EQ(json["properties"]["tags"][0], PhaseName(rule.phase));
    EXPECT_NE(json["properties"]["tags"][1], "other") << CodeName(rule.code);
    EXPECT_FALSE(json["help"]["text"].get<std::string>().empty());
    EXPECT_FALSE(json["help"]["markdown"].get<std::string>().empty());
    if (const RuleHelp* help = FindRuleHelp(rule.code)) {
      EXPECT_EQ(json["fullDescription"]["text"], help->explanation);
      EXPECT_THAT(json["help"]["markdown"].get<std::string>(),
                  HasSubstr(help->bad_example));
    }
  }
}

TEST(SarifOutputTest, RuleTagsNameTheFamily) {
  EXPECT_EQ(RuleTags(RuleOf(Code{301})),
            (std::vector<std::string>{"lint", "locks"}));
  EXPECT_EQ(RuleTags(RuleOf(Code{605})),
            (std::vector<std::string>{"binary", "binary-plans"}));
  EXPECT_EQ(RuleTags(RuleOf(Code{501})),
            (std::vector<std::string>{"lint", "fleet-and-operations"}));
}

TEST(SarifOutputTest, ExactResult) {
  SourceCache sources;
  sources.Add("plans/a.xml",
              "<plan>\n  <goal name=\"A\"/>\n  <goal name=\"A\"/>\n");
  LintReport report;
  report.files = {{"./plans/a.xml", std::nullopt}};
  Diagnostic d = Dup("plans/a.xml", {3, 3});
  d.notes.push_back({"", {2, 3}, "first goal named 'A'"});
  d.help = "rename one";
  report.diagnostics = {d};
  Json run = Json::parse(Write(report, sources))["runs"][0];
  std::string hash = LineHash("BIM101", "plans/a.xml", "<goal name=\"A\"/>");
  Json expected = Json::parse(R"({
    "ruleId": "BIM101",
    "ruleIndex": 5,
    "level": "error",
    "message": {"text": "duplicate goal name 'A'"},
    "locations": [{"physicalLocation": {
      "artifactLocation": {"uri": "plans/a.xml", "uriBaseId": "SRCROOT"},
      "region": {"startLine": 3, "startColumn": 3}}}],
    "relatedLocations": [{"id": 1, "physicalLocation": {
      "artifactLocation": {"uri": "plans/a.xml", "uriBaseId": "SRCROOT"},
      "region": {"startLine": 2, "startColumn": 3}},
      "message": {"text": "first goal named 'A'"}}],
    "partialFingerprints": {"primaryLocationLineHash": "HASH:1"},
    "properties": {"help": "rename one"}
  })");
  expected["partialFingerprints"]["primaryLocationLineHash"] = hash + ":1";
  ASSERT_EQ(run["results"].size(), 1u);
  EXPECT_EQ(run["results"][0], expected);
  EXPECT_EQ(AllRules()[5].code, Code::kDuplicateGoalName);
}

TEST(SarifOutputTest, HelpUriIsTheRulesSectionOfTheDiagnosticsPage) {
  EXPECT_EQ(RuleDocsUri(Code::kDuplicateGoalName),
            std::string(BIIMAPS_DOCS_URL) +
                "/diagnostics.md#bim101-duplicate-goal-name");
}

// A cycle's notes are its path: SARIF gets them twice, as related
// locations (every viewer shows them) and as one thread flow in order.
TEST(SarifOutputTest, ACyclesPathIsACodeFlow) {
  SourceCache sources;
  LintReport report;
  Diagnostic d;
  d.code = Code::kDeadlockCycle;
  d.severity = Severity::kError;
  d.file = "a.xml";
  d.loc = {2, 3};
  d.message = "dependency cycle: A -> B -> A";
  d.notes.push_back({"", {2, 3}, "A waits on B"});
  d.notes.push_back({"", {5, 3}, "B waits on A"});
  report.diagnostics = {d};
  Json result = Json::parse(Write(report, sources))["runs"][0]["results"][0];
  ASSERT_TRUE(result.contains("codeFlows"));
  const Json& steps = result["codeFlows"][0]["threadFlows"][0]["locations"];
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0]["location"]["message"]["text"], "A waits on B");
  EXPECT_EQ(steps[1]["location"]["physicalLocation"]["region"]["startLine"], 5);
  EXPECT_EQ(result["codeFlows"][0]["message"]["text"], d.message);
  // Notes that are not a path stay related locations only.
  report.diagnostics[0].code = Code::kDuplicateGoalName;
  result = Json::parse(Write(report, sources))["runs"][0]["results"][0];
  EXPECT_FALSE(result.contains("codeFlows"));
  EXPECT_EQ(result["relatedLocations"].size(), 2u);
}

TEST(SarifOutputTest, FingerprintsFollowTheLineTextNotItsPosition) {
  SourceCache sources;
  sources.Add("a.xml", "<plan>\n  <goal name=\"A\"/>\n");
  sources.Add("b.xml", "<plan>\n\n\n\t<goal name=\"A\"/>  \n");
  LintReport report;
  report.diagnostics = {Dup("a.xml", {2, 3}), Dup("b.xml", {4, 2}),
                        Dup("b.xml", {4, 2})};
  Json results = Json::parse(Write(report, sources))["runs"][0]["results"];
  auto fp = [&](int i) {
    return results[i]["partialFingerprints"]["primaryLocationLineHash"]
        .get<std::string>();
  };
  // Same code and line text: the hash differs only by file; an identical
  // second finding gets the next occurrence number.
  EXPECT_EQ(fp(1), LineHash("BIM101", "b.xml", "<goal name=\"A\"/>") + ":1");
  EXPECT_EQ(fp(2), LineHash("BIM101", "b.xml", "<goal name=\"A\"/>") + ":2");
  EXPECT_NE(fp(0).substr(0, 16), fp(1).substr(0, 16));
}

TEST(SarifOutputTest, LineHashIsFnv1aOfTheFields) {
  // FNV-1a 64 of "BIM101\0a.xml\0x\0", computed independently.
  EXPECT_EQ(LineHash("BIM101", "a.xml", "x"), "eeaa0eff284e3be3");
  EXPECT_NE(LineHash("BIM10", "1a.xml", "x"), LineHash("BIM101", "a.xml", "x"));
}

TEST(SarifOutputTest, ArtifactUris) {
  bool relative = false;
  EXPECT_EQ(ArtifactUri("plans/loch earn.xml", relative),
            "plans/loch%20earn.xml");
  EXPECT_TRUE(relative);
  EXPECT_EQ(ArtifactUri("./././x.xml", relative), "x.xml");
  EXPECT_EQ(ArtifactUri("dir\\sub\\x.xml", relative), "dir/sub/x.xml");
  EXPECT_EQ(ArtifactUri("a:b#c.xml", relative), "a%3Ab%23c.xml");
  EXPECT_EQ(ArtifactUri("/tmp/x y.xml", relative), "file:///tmp/x%20y.xml");
  EXPECT_FALSE(relative);
  EXPECT_EQ(ArtifactUri("C:\\plans\\x.xml", relative),
            "file:///C:/plans/x.xml");
  EXPECT_FALSE(relative);
}

TEST(SarifOutputTest, AbsolutePathsHaveNoUriBase) {
  SourceCache sources;
  LintReport report;
  report.diagnostics = {Dup("/abs/a.xml", {})};
  Json location = Json::parse(Write(
      report,
      sources))["runs"][0]["results"][0]["locations"][0]["physicalLocation"];
  EXPECT_EQ(location, Json::parse(R"({"artifactLocation":
                                        {"uri": "file:///abs/a.xml"}})"));
}

TEST(SarifOutputTest, IoErrorsBecomeNotifications) {
  SourceCache sources;
  LintReport report;
  report.files = {{"gone.xml", "cannot open 'gone.xml'"}};
  Json invocation =
      Json::parse(Write(report, sources))["runs"][0]["invocations"][0];
  EXPECT_EQ(invocation, Json::parse(R"({
    "executionSuccessful": false,
    "toolExecutionNotifications": [{
      "level": "error",
      "message": {"text": "cannot open 'gone.xml'"},
      "locations": [{"physicalLocation": {"artifactLocation":
        {"uri": "gone.xml", "uriBaseId": "SRCROOT"}}}]}]})"));
}

TEST(SarifOutputTest, ByteDeterministic) {
  SourceCache sources;
  sources.Add("a.xml", "<a/>\n");
  LintReport report;
  report.diagnostics = {Dup("a.xml", {1, 1})};
  std::string first = Write(report, sources);
  EXPECT_EQ(first, Write(report, sources));
  EXPECT_EQ(first.substr(0, 4), "{\n  ");
  EXPECT_EQ(first.back(), '\n');
}

}  // namespace
}  // namespace biimaps::report
