// SPDX-License-Identifier: Apache-2.0
// Formatting (lsp/format.h, docs/editors.md "Formatting"): the canonical
// layout with comments kept, idempotent, lint-identical on every plan in
// plans/, refused on documents the front end rejects; and the request's
// cancellation while it runs (lsp/cancel.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/xml_writer.h"
#include "lsp/analysis.h"
#include "lsp/format.h"
#include "tests/lsp/lsp_test_util.h"
#include "tests/test_plan_parse.h"

namespace biimaps::lsp {
namespace {

using ::testing::HasSubstr;
using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::Session;

constexpr const char* kCommented = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- before the root -->
<plan format="1"   name="t">
  <world>
    <!-- world's end: world is written empty -->
  </world>
  <goal name="Mission">
    <!-- before Survey -->
    <goal priority="7" name="Survey">
      <operation><surface/></operation>
      <!-- Survey's end -->
    </goal>
    <!-- one -->   <!-- two, on the same line -->
    <goal name="Return"><dependency ref="Survey"/>
      <operation><surface/></operation></goal>
    <!-- Mission's end,
         on two lines -->
  </goal>
</plan>
<!-- after the root -->
)";

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> Comments(const std::string& text) {
  std::vector<std::string> out;
  for (size_t i = text.find("<!--"); i != std::string::npos;
       i = text.find("<!--", i + 4)) {
    out.push_back(text.substr(i, text.find("-->", i) + 3 - i));
  }
  return out;
}

std::string Format(const std::string& text) {
  FormatResult r = FormatPlan(text, "t.xml");
  EXPECT_TRUE(r.text.has_value()) << r.error;
  return r.text.value_or("");
}

// What linting reports, without the lines and columns formatting moves.
std::vector<std::string> Findings(const std::string& text) {
  Analysis a = Analyze(text, "plan.xml");
  std::vector<std::string> out;
  auto add = [&](const Diagnostic& d) {
    std::string line = CodeName(d.code) + " " + d.message;
    for (const Note& n : d.notes) line += " | " + n.message;
    out.push_back(line);
  };
  for (const Diagnostic& d : a.diagnostics) add(d);
  if (WantsDeepCheck(a)) {
    for (const Diagnostic& d : DeepCheck(*a.plan).diagnostics) add(d);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::filesystem::path> Plans() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::string(BIIMAPS_SOURCE_DIR) + "/plans")) {
    if (entry.path().extension() == ".xml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(FormatTest, CommentsGoBeforeTheirElementOrAtTheirParentsEnd) {
  const std::string formatted = Format(kCommented);
  const std::string expected = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- before the root -->
<plan name="t" format="1" id-bits="16">
  <!-- world's end: world is written empty -->
  <world/>
  <goal name="Mission">
    <!-- before Survey -->
    <goal name="Survey" priority="7">
      <operation>
        <surface/>
      </operation>
      <!-- Survey's end -->
    </goal>
    <!-- one -->
    <!-- two, on the same line -->
    <goal name="Return">
      <dependency ref="Survey"/>
      <operation>
        <surface/>
      </operation>
    </goal>
    <!-- Mission's end,
         on two lines -->
  </goal>
</plan>
<!-- after the root -->
)";
  EXPECT_EQ(formatted, expected);
}

TEST(FormatTest, IsIdempotentAndKeepsEveryComment) {
  std::vector<std::pair<std::string, std::string>> inputs = {
      {"commented", kCommented}};
  for (const auto& path : Plans()) {
    inputs.emplace_back(path.filename().string(), Slurp(path));
  }
  for (const auto& [name, text] : inputs) {
    SCOPED_TRACE(name);
    const std::string once = Format(text);
    EXPECT_EQ(Format(once), once);
    EXPECT_EQ(Comments(once), Comments(text));
  }
}

TEST(FormatTest, FormattedPlansLintExactlyAsTheirOriginals) {
  for (const auto& path : Plans()) {
    SCOPED_TRACE(path.filename().string());
    const std::string text = Slurp(path);
    const std::string formatted = Format(text);
    EXPECT_NE(formatted, text);  // the layout did change something
    EXPECT_EQ(Findings(formatted), Findings(text));
  }
}

TEST(FormatTest, ACanonicalTextWithoutCommentsIsTheDecompiledLayout) {
  const std::string text =
      Slurp(std::string(BIIMAPS_SOURCE_DIR) + "/plans/minefield-crossing.xml");
  std::string bare = text;
  for (const std::string& c : Comments(text))
    bare.erase(bare.find(c), c.size());
  std::optional<Plan> plan = biimaps::testing::ParseOk(bare);
  ASSERT_TRUE(plan);
  EXPECT_EQ(Format(bare), WritePlanXml(*plan));
}

TEST(FormatTest, RefusesWhatItCannotFormatFaithfully) {
  struct Case {
    std::string text;
    std::string why;
  };
  std::string unknown_ref = kCommented;
  unknown_ref.replace(unknown_ref.find("ref=\"Survey\""), 12, "ref=\"Nope\"");
  std::string pi = kCommented;
  pi.replace(pi.find("<plan"), 0, "<?editor keep?>\n");
  const std::vector<Case> cases = {
      {"<plan name=\"x\"", "BIM001"},
      {unknown_ref, "BIM103"},
      {pi, "processing instruction"},
      {std::string(kCommented)
           .replace(std::string(kCommented).find("<goal"), 0, "<bogus/>"),
       "BIM0"},
  };
  for (const Case& c : cases) {
    FormatResult r = FormatPlan(c.text, "t.xml");
    EXPECT_FALSE(r.text.has_value()) << c.why;
    EXPECT_THAT(r.error, HasSubstr(c.why));
    EXPECT_THAT(r.error, HasSubstr("not formatted"));
  }
}

TEST(FormatTest, ACancelledTokenStopsIt) {
  std::atomic<bool> flag{true};
  EXPECT_THROW((void)FormatPlan(kCommented, "t.xml", CancelToken(&flag)),
               Cancelled);
  flag = false;
  EXPECT_TRUE(FormatPlan(kCommented, "t.xml", CancelToken(&flag)).text);
}

constexpr const char* kUri = "file:///tmp/t.xml";

Json Doc() { return {{"textDocument", {{"uri", kUri}}}}; }

TEST(FormattingRequestTest, OneWholeTextEditThenNone) {
  const std::string once = Format(kCommented);
  Session s = Serve(
      {Initialize(), Open(kUri, kCommented),
       Request(2, "textDocument/formatting", Doc()),
       Notification("textDocument/didChange",
                    {{"textDocument", {{"uri", kUri}, {"version", 2}}},
                     {"contentChanges", Json::array({Json{{"text", once}}})}}),
       Request(3, "textDocument/formatting", Doc()), Request(99, "shutdown"),
       Notification("exit")});
  EXPECT_TRUE(
      s.Response(1)["result"]["capabilities"]["documentFormattingProvider"]
          .get<bool>());
  Json edits = s.Response(2)["result"];
  ASSERT_EQ(edits.size(), 1u) << s.Response(2).dump();
  EXPECT_EQ(edits[0]["newText"], once);
  // From the start to the end of the text (after its last newline).
  const std::string text = kCommented;
  const auto lines =
      static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  EXPECT_EQ(edits[0]["range"]["start"], (Json{{"line", 0}, {"character", 0}}));
  EXPECT_EQ(edits[0]["range"]["end"],
            (Json{{"line", lines}, {"character", 0}}));
  EXPECT_EQ(s.Response(3)["result"], Json::array());
}

TEST(FormattingRequestTest, ADocumentThatDoesNotParseGetsAnErrorAndNoEdit) {
  Session s = Serve({Initialize(), Open(kUri, "<plan name=\"x\""),
                     Request(2, "textDocument/formatting", Doc()),
                     Request(99, "shutdown"), Notification("exit")});
  EXPECT_FALSE(s.Response(2).contains("result"));
  EXPECT_EQ(s.Response(2)["error"]["code"], kRequestFailed);
  EXPECT_THAT(s.Response(2)["error"]["message"].get<std::string>(),
              HasSubstr("BIM001"));
}

}  // namespace
}  // namespace biimaps::lsp
