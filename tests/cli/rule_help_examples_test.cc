// SPDX-License-Identifier: Apache-2.0
// Every row of compiler/rule_help.def, through the real pipeline (front
// end with the embedded schema, then the linter): the bad example must
// produce its code and the good one must lint clean. Rows whose code is
// pending (tests/data/pending-codes.txt) are skipped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/lint_pipeline.h"
#include "cli/stoplight_script_io.h"
#include "compiler/binary_reader.h"
#include "compiler/plan_signature.h"
#include "compiler/rule_help.h"
#include "compiler/xml_frontend.h"
#include "lint/config.h"
#include "render/plan_view.h"
#include "report/diagnostic_printer.h"
#include "schema/plan_schema.h"
#include "tests/cli/pending_codes.h"

namespace biimaps {
// For gtest's test names and messages.
void PrintTo(const RuleHelp& help, std::ostream* out) {
  *out << CodeName(help.code);
}
}  // namespace biimaps

namespace biimaps::cli {
namespace {

std::string Describe(const FileResult& result, const std::string& file,
                     std::string_view xml) {
  report::SourceCache sources;
  sources.Add(file, std::string(xml));
  std::ostringstream out;
  for (const Diagnostic& d : result.diagnostics) {
    report::PrintDiagnostic(d, sources, false, out);
  }
  return out.str();
}

bool Produces(const FileResult& result, Code code) {
  return std::any_of(result.diagnostics.begin(), result.diagnostics.end(),
                     [code](const Diagnostic& d) { return d.code == code; });
}

// BIM004's example can only sketch a plan nested 300 deep; this is the
// real thing.
std::string DeeplyNestedPlan(int depth) {
  std::string xml = "<plan name=\"Deep\" format=\"1\">\n";
  for (int i = 1; i <= depth; ++i) {
    xml += "<goal name=\"Level " + std::to_string(i) + "\">";
  }
  xml += "<operation><surface/></operation>";
  for (int i = 1; i <= depth; ++i) xml += "</goal>";
  return xml + "\n</plan>\n";
}

// Binary rules (phase "binary") give their bad example as the broken file in
// hex,
// `<!-- bpl: 42 50 ... -->`; nullopt for XML examples.
// The signature rules (BIM605-608) add the trusted public key after it,
// `<!-- trusted: 03 a1 ... -->`.
std::optional<std::string> BinaryExample(
    std::string_view example, std::string_view marker = "<!-- bpl:") {
  size_t head = example.find(marker);
  size_t tail = example.find("-->", head);
  if (head == std::string_view::npos || tail == std::string_view::npos)
    return std::nullopt;
  std::string bytes;
  int nibble = -1;
  for (char c :
       example.substr(head + marker.size(), tail - head - marker.size())) {
    int v = std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
            : (c >= 'a' && c <= 'f')                    ? c - 'a' + 10
            : (c >= 'A' && c <= 'F')                    ? c - 'A' + 10
                                                        : -1;
    if (v < 0) continue;
    if (nibble < 0) {
      nibble = v;
    } else {
      bytes.push_back(static_cast<char>(nibble << 4 | v));
      nibble = -1;
    }
  }
  return bytes;
}

// Stoplight script rules (phase "script") give a plan followed by a stoplight
// script for it (docs/stoplight.md): {plan, script}; nullopt for other
// examples.
std::optional<std::pair<std::string, std::string>> ScriptExample(
    std::string_view example) {
  const size_t at = example.find("<stoplight-script");
  if (at == std::string_view::npos) return std::nullopt;
  return std::make_pair(std::string(example.substr(0, at)),
                        std::string(example.substr(at)));
}

// The plan linted, then the script checked against it (as `biimaps sim
// --script` does): every diagnostic of both.
FileResult LintWithScript(const std::string& plan_xml,
                          const std::string& script_xml) {
  FileResult result = LintXml(plan_xml, "plan.xml", {});
  DiagnosticList list;
  std::optional<Plan> plan =
      ParsePlan(plan_xml, "plan.xml", schema::ValidatingOptions(), list);
  if (plan && !list.HasErrors()) {
    for (Diagnostic& d : CheckStoplightScript(*plan, script_xml, "script.xml"))
      result.diagnostics.push_back(std::move(d));
  }
  return result;
}

// Drawing rules (phase "render") name the options their example is drawn
// with in a first comment, `<!-- render: max-nodes 8, depth 1 -->` (an
// XML comment cannot hold "--"); this draws it as `biimaps render` does
// (FoldToBudget on the plan the front end built) and returns what that
// reported.
std::vector<Diagnostic> RenderExample(std::string_view example) {
  const std::string marker = "<!-- render:";
  const size_t head = example.find(marker);
  const size_t tail = example.find("-->", head);
  EXPECT_NE(head, std::string_view::npos) << "no " << marker << " comment";
  if (head == std::string_view::npos || tail == std::string_view::npos) {
    return {};
  }
  std::string options_text(
      example.substr(head + marker.size(), tail - head - marker.size()));
  std::replace(options_text.begin(), options_text.end(), ',', ' ');
  std::istringstream words(options_text);
  uint32_t max_nodes = render::kDefaultMaxNodes;
  render::RenderOptions options;
  for (std::string word; words >> word;) {
    uint32_t value = 0;
    EXPECT_TRUE(words >> value) << word << " needs a number";
    if (word == "max-nodes") {
      max_nodes = value;
    } else if (word == "depth") {
      options.depth = value;
    } else {
      ADD_FAILURE() << "unknown option in the example: " << word;
    }
  }
  DiagnosticList list;
  std::optional<Plan> plan =
      ParsePlan(example, "plan.xml", schema::ValidatingOptions(), list);
  EXPECT_TRUE(plan.has_value());
  if (plan) render::FoldToBudget(*plan, max_nodes, options, list);
  return list.Take();
}

bool HasCode(const std::vector<Diagnostic>& diagnostics, Code code) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [code](const Diagnostic& d) { return d.code == code; });
}

class RuleHelpExampleTest : public ::testing::TestWithParam<RuleHelp> {
 protected:
  void SetUp() override {
    if (LoadPendingCodes().codes.count(GetParam().code) > 0) {
      GTEST_SKIP() << CodeName(GetParam().code)
                   << " is pending (tests/data/pending-codes.txt)";
    }
  }
};

TEST_P(RuleHelpExampleTest, BadExampleProducesItsCode) {
  const RuleHelp& help = GetParam();
  std::string bad(help.bad_example);
  if (help.code == Code::kLimitExceeded) bad = DeeplyNestedPlan(300);
  // The phase of the code (diagnostics.def) says what reads the example.
  const Phase phase = RuleOf(help.code).phase;
  if (phase == Phase::kBinary) {
    std::optional<std::string> binary = BinaryExample(bad);
    ASSERT_TRUE(binary.has_value())
        << "the bad example of " << CodeName(help.code)
        << " is not a binary plan in hex (<!-- bpl: ... -->)";
    DiagnosticList list;
    std::vector<PublicKey> trusted;
    if (std::optional<std::string> key = BinaryExample(bad, "<!-- trusted:")) {
      ASSERT_EQ(key->size(), kPublicKeyBytes);
      trusted.emplace_back();
      std::copy(key->begin(), key->end(), trusted.back().begin());
    }
    EXPECT_FALSE(ReadTrustedBinaryPlan(*binary, "bad.bpl", trusted, list));
    EXPECT_TRUE(
        std::any_of(list.items().begin(), list.items().end(),
                    [&](const Diagnostic& d) { return d.code == help.code; }))
        << "the bad example of " << CodeName(help.code)
        << " does not produce it";
    return;
  }
  if (phase == Phase::kConfig) {
    DiagnosticList list;
    EXPECT_FALSE(lint::ParseConfig(bad, "biimaps.toml", list));
    EXPECT_TRUE(
        std::any_of(list.items().begin(), list.items().end(),
                    [&](const Diagnostic& d) { return d.code == help.code; }))
        << "the bad example of " << CodeName(help.code)
        << " (a biimaps.toml) does not produce it";
    return;
  }
  if (phase == Phase::kScript) {
    std::optional<std::pair<std::string, std::string>> script =
        ScriptExample(bad);
    ASSERT_TRUE(script.has_value())
        << "the bad example of " << CodeName(help.code)
        << " has no <stoplight-script> after its plan";
    FileResult result = LintWithScript(script->first, script->second);
    EXPECT_TRUE(Produces(result, help.code))
        << "the bad example of " << CodeName(help.code)
        << " in compiler/rule_help.def does not produce it; it gives:\n"
        << Describe(result, "script.xml", script->second);
    return;
  }
  if (phase == Phase::kRender) {
    EXPECT_TRUE(HasCode(RenderExample(bad), help.code))
        << "the bad example of " << CodeName(help.code)
        << " is drawn without it";
  }
  FileResult result = LintXml(bad, "bad.xml", {});
  if (phase == Phase::kRender) {
    EXPECT_TRUE(result.diagnostics.empty())
        << "the bad example of " << CodeName(help.code)
        << " should be a clean plan, drawn too big:\n"
        << Describe(result, "bad.xml", bad);
    return;
  }
  EXPECT_TRUE(Produces(result, help.code))
      << "the bad example of " << CodeName(help.code)
      << " in compiler/rule_help.def does not produce it; it gives:\n"
      << Describe(result, "bad.xml", bad);
}

TEST_P(RuleHelpExampleTest, GoodExampleLintsClean) {
  const RuleHelp& help = GetParam();
  if (RuleOf(help.code).phase == Phase::kConfig) {
    DiagnosticList list;
    EXPECT_TRUE(lint::ParseConfig(help.good_example, "biimaps.toml", list));
    EXPECT_TRUE(list.items().empty()) << CodeName(help.code);
    return;
  }
  if (RuleOf(help.code).phase == Phase::kScript) {
    std::optional<std::pair<std::string, std::string>> script =
        ScriptExample(help.good_example);
    ASSERT_TRUE(script.has_value()) << CodeName(help.code);
    FileResult result = LintWithScript(script->first, script->second);
    EXPECT_TRUE(result.linted);
    EXPECT_TRUE(result.diagnostics.empty())
        << "the good example of " << CodeName(help.code)
        << " in compiler/rule_help.def is not clean:\n"
        << Describe(result, "script.xml", script->second);
    return;
  }
  if (RuleOf(help.code).phase == Phase::kRender) {
    EXPECT_TRUE(RenderExample(help.good_example).empty())
        << "the good example of " << CodeName(help.code)
        << " reports something when drawn";
  }
  FileResult result = LintXml(help.good_example, "good.xml", {});
  EXPECT_TRUE(result.linted);
  EXPECT_TRUE(result.diagnostics.empty())
      << "the good example of " << CodeName(help.code)
      << " in compiler/rule_help.def does not lint clean:\n"
      << Describe(result, "good.xml", help.good_example);
}

INSTANTIATE_TEST_SUITE_P(Table, RuleHelpExampleTest,
                         ::testing::ValuesIn(AllRuleHelp()),
                         [](const ::testing::TestParamInfo<RuleHelp>& info) {
                           return CodeName(info.param.code);
                         });

TEST(RuleHelpTableTest, EveryCodeProducedHasHelp) {
  PendingCodes pending = LoadPendingCodes();
  for (const Rule& rule : AllRules()) {
    if (pending.codes.count(rule.code) > 0) continue;
    EXPECT_NE(FindRuleHelp(rule.code), nullptr)
        << CodeName(rule.code) << " is produced (not pending) but has no row "
        << "in compiler/rule_help.def, so `biimaps explain` and the SARIF "
        << "rule help have nothing to say about it";
  }
}

TEST(RuleHelpTableTest, RowsAreFilledIn) {
  for (const RuleHelp& help : AllRuleHelp()) {
    EXPECT_FALSE(help.explanation.empty()) << CodeName(help.code);
    EXPECT_FALSE(help.fix.empty()) << CodeName(help.code);
    // Configuration examples are biimaps.toml files, named in a comment.
    if (RuleOf(help.code).phase == Phase::kConfig) {
      EXPECT_EQ(help.bad_example.substr(0, 15), "# biimaps.toml\n");
      EXPECT_EQ(help.good_example.substr(0, 15), "# biimaps.toml\n");
      continue;
    }
    EXPECT_EQ(help.bad_example.substr(0, 1), "<") << CodeName(help.code);
    EXPECT_EQ(help.good_example.substr(0, 1), "<") << CodeName(help.code);
    EXPECT_EQ(help.bad_example.back(), '>') << CodeName(help.code);
    EXPECT_EQ(FindRuleHelp(help.code), &help);
  }
}

}  // namespace
}  // namespace biimaps::cli
