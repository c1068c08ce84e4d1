// SPDX-License-Identifier: Apache-2.0
// The server in-process, through streams: lifecycle, bad input, document
// sync, diagnostics and every feature.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "compiler/rule_help.h"
#include "lsp/features.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::At;
using testing::Framed;
using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::ServeRaw;
using testing::Session;

constexpr const char* kUri = "file:///tmp/plan%20one.xml";

// Lines are 0-based in the protocol: comments give them.
constexpr const char* kPlan = R"(<plan name="t" format="1">
  <definitions>
    <coordinate name="home" x="1" y="2" z="0"/>
    <number name="unused" value="3"/>
  </definitions>
  <world>
    <variable name="battery" type="number" min="0" max="100"/>
  </world>
  <goal name="Mission">
    <goal name="Survey" priority="7" execution-lock="true">
      <operation><surface/></operation>
    </goal>
    <goal name="Return">
      <dependency ref="Survey"/>
      <constraint><var name="battery" op="gt" value="10"/></constraint>
      <operation><waypoint><request><coordinate ref="home"/></request></waypoint></operation>
    </goal>
  </goal>
</plan>
)";

Json Doc() { return {{"textDocument", {{"uri", kUri}}}}; }

Json Shutdown(int id = 99) { return Request(id, "shutdown"); }
Json Exit() { return Notification("exit"); }

std::vector<std::string> Codes(const Json& published) {
  std::vector<std::string> out;
  for (const Json& d : published["diagnostics"]) out.push_back(d["code"]);
  return out;
}

TEST(LifecycleTest, InitializeShutdownExit) {
  Session s = Serve({Initialize(), Notification("initialized"), Shutdown(2),
                     Request(3, "textDocument/hover", Doc()), Exit()});
  EXPECT_EQ(s.exit_code, 0);
  Json caps = s.Response(1)["result"]["capabilities"];
  EXPECT_EQ(caps["positionEncoding"], "utf-16");
  EXPECT_EQ(caps["textDocumentSync"]["change"], 2);
  EXPECT_TRUE(caps["hoverProvider"].get<bool>());
  EXPECT_EQ(s.Response(1)["result"]["serverInfo"]["name"], "biimaps");
  EXPECT_TRUE(s.Response(2)["result"].is_null());
  EXPECT_EQ(s.Response(3)["error"]["code"], kInvalidRequest);  // after shutdown
}

TEST(LifecycleTest, ExitWithoutShutdownAndDisconnectGiveOne) {
  EXPECT_EQ(Serve({Initialize(), Exit()}).exit_code, 1);
  EXPECT_EQ(Serve({Initialize()}).exit_code, 1);  // the client went away
  EXPECT_EQ(Serve({Initialize(), Shutdown()}).exit_code, 0);
  EXPECT_EQ(ServeRaw("").exit_code, 1);
}

TEST(LifecycleTest, RequestsBeforeInitializeAreRefused) {
  Session s = Serve({Request(5, "textDocument/hover", Doc()),
                     Open(kUri, kPlan),  // dropped: not initialized
                     Initialize(6), Initialize(7),
                     Request(8, "textDocument/hover",
                             {{"textDocument", {{"uri", kUri}}},
                              {"position", {{"line", 0}, {"character", 0}}}}),
                     Shutdown(), Exit()});
  EXPECT_EQ(s.Response(5)["error"]["code"], kServerNotInitialized);
  EXPECT_EQ(s.Response(7)["error"]["code"], kInvalidRequest);
  EXPECT_EQ(s.Response(8)["error"]["code"], kInvalidParams);  // never opened
  EXPECT_TRUE(s.Published().empty());
}

TEST(LifecycleTest, NegotiatesUtf8WhenOffered) {
  Json caps = {{"general", {{"positionEncodings", {"utf-8", "utf-16"}}}}};
  Session s = Serve({Initialize(1, caps), Shutdown(), Exit()});
  EXPECT_EQ(s.Response(1)["result"]["capabilities"]["positionEncoding"],
            "utf-8");
  caps = {{"general", {{"positionEncodings", {"utf-32"}}}}};
  s = Serve({Initialize(1, caps), Shutdown(), Exit()});
  EXPECT_EQ(s.Response(1)["result"]["capabilities"]["positionEncoding"],
            "utf-16");
}

TEST(BadInputTest, ErrorsAndTheServerGoesOn) {
  std::string raw = Framed({Initialize()});
  raw += "Content-Length: 9\r\n\r\n{not json";
  raw += Framed({Json::array({1, 2}), Json{{"jsonrpc", "2.0"}, {"id", 4}},
                 Request(5, "no/such/method", Json::object()),
                 Request(6, "textDocument/definition", {{"textDocument", 3}}),
                 Json{{"jsonrpc", "2.0"}, {"id", {{"x", 1}}}, {"method", "m"}},
                 Json{{"jsonrpc", "2.0"}, {"id", 77}, {"result", nullptr}},
                 Notification("textDocument/didChange", {{"bogus", true}}),
                 Notification("textDocument/didChange",
                              {{"textDocument", {{"uri", "file:///nope"}}},
                               {"contentChanges", Json::array()}}),
                 Shutdown(8), Exit()});
  Session s = ServeRaw(raw);
  EXPECT_EQ(s.exit_code, 0);
  ASSERT_GE(s.messages.size(), 8u);
  EXPECT_EQ(s.messages[1]["error"]["code"], kParseError);
  EXPECT_TRUE(s.messages[1]["id"].is_null());
  EXPECT_EQ(s.messages[2]["error"]["code"], kInvalidRequest);  // a batch
  EXPECT_EQ(s.Response(4)["error"]["code"], kInvalidRequest);  // no method
  EXPECT_EQ(s.Response(5)["error"]["code"], kMethodNotFound);
  EXPECT_EQ(s.Response(6)["error"]["code"], kInvalidParams);
  EXPECT_EQ(s.messages[6]["error"]["code"], kInvalidRequest);  // object id
  EXPECT_TRUE(s.Response(8)["result"].is_null());
  // The bad notifications were logged, not answered.
  int logged = 0;
  for (const Json& m : s.messages) {
    if (m.value("method", "") == "window/logMessage") ++logged;
  }
  EXPECT_EQ(logged, 2);
}

TEST(BadInputTest, BrokenFrameEndsTheSessionCleanly) {
  Session s = ServeRaw(Framed({Initialize()}) + "Content-Length: zz\r\n\r\n");
  EXPECT_EQ(s.exit_code, 1);
  EXPECT_EQ(s.messages.size(), 1u);
  s = ServeRaw(Framed({Initialize()}) +
               "Content-Length: 50\r\n\r\n{\"jsonrpc\"");
  EXPECT_EQ(s.exit_code, 1);
}

TEST(CancelTest, AQueuedRequestCancelledIsAnsweredCancelled) {
  // A big document keeps the main thread busy while the reader queues the
  // request and its cancellation behind it.
  std::string big = "<plan name=\"b\" format=\"1\"><goal name=\"R\">\n";
  for (int i = 0; i < 3000; ++i) {
    big += "<goal name=\"G" + std::to_string(i) +
           "\"><operation><surface/></operation></goal>\n";
  }
  big += "</goal></plan>\n";
  Session s = Serve({Initialize(), Open(kUri, big),
                     Request(2, "textDocument/documentSymbol", Doc()),
                     Request(3, "textDocument/documentSymbol", Doc()),
                     Notification("$/cancelRequest", {{"id", 3}}),
                     Request(4, "textDocument/documentSymbol", Doc()),
                     Shutdown(), Exit()});
  EXPECT_TRUE(s.Response(2)["result"].is_array());
  EXPECT_EQ(s.Response(3)["error"]["code"], kRequestCancelled);
  EXPECT_TRUE(s.Response(4)["result"].is_array());
}

TEST(DiagnosticsTest, PublishedOnOpenWithRangesNotesAndLinks) {
  std::string text = kPlan;
  // A duplicate goal and an unknown reference.
  text.replace(text.find("Return\""), 6, "Survey");
  text.replace(text.find("ref=\"Survey\""), 12, "ref=\"Survy\"");
  ServerOptions options;
  options.diagnostics_doc_url = "https://example.org/diagnostics.md";
  Session s = Serve(
      {Initialize(), Open(kUri, text),
       Request(2, "textDocument/documentSymbol", Doc()), Shutdown(), Exit()},
      options);
  ASSERT_EQ(s.Published().size(), 1u);
  Json p = s.Published()[0];
  EXPECT_EQ(p["uri"], kUri);
  EXPECT_EQ(p["version"], 1);
  EXPECT_EQ(Codes(p), (std::vector<std::string>{"BIM107", "BIM101", "BIM103"}));
  Json dup = p["diagnostics"][1];
  EXPECT_EQ(dup["severity"], 1);
  EXPECT_EQ(dup["source"], "biimaps");
  // "<goal" on line 12, from column 4 to the end of the element name.
  EXPECT_EQ(dup["range"], RangeJson({{12, 4}, {12, 9}}));
  EXPECT_EQ(dup["codeDescription"]["href"],
            "https://example.org/diagnostics.md#bim101-duplicate-goal-name");
  ASSERT_EQ(dup["relatedInformation"].size(), 1u);
  EXPECT_EQ(dup["relatedInformation"][0]["location"]["range"],
            RangeJson({{9, 4}, {9, 9}}));
  EXPECT_EQ(dup["relatedInformation"][0]["location"]["uri"], kUri);
  EXPECT_NE(dup["message"].get<std::string>().find("help: "),
            std::string::npos);
  // The reference: the whole attribute ref="Survy".
  EXPECT_EQ(p["diagnostics"][2]["range"], RangeJson({{13, 18}, {13, 29}}));
  EXPECT_EQ(p["diagnostics"][0]["severity"], 2);
}

TEST(DiagnosticsTest, EveryAnchorIsAHeadingOfTheDiagnosticsPage) {
  std::ifstream in(std::string(BIIMAPS_SOURCE_DIR) + "/docs/diagnostics.md");
  std::stringstream page;
  page << in.rdbuf();
  for (const Rule& rule : AllRules()) {
    // GitHub's anchor of "### BIM101 duplicate-goal-name".
    std::string heading =
        "### " + CodeName(rule.code) + " " + std::string(rule.slug) + "\n";
    ASSERT_NE(page.str().find(heading), std::string::npos) << heading;
    std::string link = RuleLink(rule.code, "https://example.org/d.md");
    ASSERT_EQ(link.substr(0, 25), "https://example.org/d.md#") << link;
    std::string anchor = link.substr(25);
    EXPECT_EQ(anchor.find(' '), std::string::npos);
    EXPECT_EQ(anchor.substr(0, 3), "bim");
    // The same anchor as SARIF's helpUri.
    EXPECT_EQ(RuleLink(rule.code, ""), RuleDocsUri(rule.code));
  }
}

// The changes are a vector, not a Json: `Json x = {edit}` with one Json
// element is an array under GCC but a copy of `edit` under Clang (nlohmann's
// brace-initialisation differs between the two), and contentChanges must be
// an array whatever compiles the test.
Json Change(int version, const std::vector<Json>& changes) {
  return Notification("textDocument/didChange",
                      {{"textDocument", {{"uri", kUri}, {"version", version}}},
                       {"contentChanges", Json(changes)}});
}

// Messages the server logged (window/logMessage): a change it could not
// apply is logged and dropped, which would make the checks below read the
// diagnostics of the version before.
std::vector<std::string> Logged(const Session& s) {
  std::vector<std::string> out;
  for (const Json& m : s.messages) {
    if (m.value("method", "") == "window/logMessage") {
      out.push_back(m["params"]["message"]);
    }
  }
  return out;
}

Json Edit(uint32_t line, uint32_t from, uint32_t to, const std::string& text) {
  return {{"range",
           {{"start", {{"line", line}, {"character", from}}},
            {"end", {{"line", line}, {"character", to}}}}},
          {"text", text}};
}

TEST(SyncTest, IncrementalAndFullChangesAndSave) {
  // Line 13 is `      <dependency ref="Survey"/>`: the name is at 23..29.
  Session s = Serve(
      {Initialize(), Open(kUri, kPlan),
       Request(2, "textDocument/documentSymbol", Doc()),
       Change(2, {Edit(13, 23, 29, "Nope")}),
       Request(3, "textDocument/documentSymbol", Doc()),
       Change(3, {Edit(13, 23, 27, "Surv"), Edit(13, 27, 27, "ey")}),
       Request(4, "textDocument/documentSymbol", Doc()),
       Change(4, {Json{{"text", "<plan name=\"x\""}}}),
       Request(5, "textDocument/documentSymbol", Doc()),
       Notification("textDocument/didSave", Doc()),
       Request(6, "textDocument/documentSymbol", Doc()),
       Notification("textDocument/didClose", Doc()),
       Request(7, "textDocument/documentSymbol", Doc()), Shutdown(), Exit()});
  EXPECT_TRUE(Logged(s).empty()) << Logged(s)[0];
  EXPECT_EQ(s.PublishedBefore(2)["version"], 1);
  EXPECT_EQ(Codes(s.PublishedBefore(2)),
            (std::vector<std::string>{"BIM107", "BIM301"}));
  // BIM103 is a front-end error: the linter (BIM301) does not run.
  EXPECT_EQ(Codes(s.PublishedBefore(3)),
            (std::vector<std::string>{"BIM107", "BIM103"}));
  EXPECT_EQ(s.PublishedBefore(3)["version"], 2);
  EXPECT_EQ(Codes(s.PublishedBefore(4)),
            (std::vector<std::string>{"BIM107", "BIM301"}));
  EXPECT_EQ(s.PublishedBefore(4)["version"], 3);
  EXPECT_EQ(Codes(s.PublishedBefore(5)), (std::vector<std::string>{"BIM001"}));
  EXPECT_EQ(s.PublishedBefore(5)["version"], 4);
  EXPECT_EQ(Codes(s.PublishedBefore(6)), (std::vector<std::string>{"BIM001"}));
  EXPECT_EQ(s.PublishedBefore(6)["version"], 4);
  EXPECT_TRUE(s.PublishedBefore(7)["diagnostics"].empty());  // closed
  // Each version was analysed once, the saved one again.
  EXPECT_EQ(s.Published().size(), 6u);
  EXPECT_EQ(s.Response(7)["error"]["code"], kInvalidParams);
}

TEST(SyncTest, Utf16PositionsOnNonAsciiText) {
  std::string text = kPlan;
  // "Ünïcode 🐟" before the reference on the same line moves the columns:
  // the fish takes two UTF-16 units and four bytes.
  text.replace(text.find("<dependency"), 0, "<!--\xC3\x9C\xF0\x9F\x90\x9F-->");
  // Line 13: 6 spaces, "<!--" (4), Ü (1 unit), fish (2), "-->" (3).
  const uint32_t shift = 4 + 1 + 2 + 3;
  Session s = Serve({Initialize(), Open(kUri, text),
                     Change(2, {Edit(13, 23 + shift, 29 + shift, "Nope")}),
                     At(3, "textDocument/definition", kUri, 13, 24 + shift),
                     Shutdown(), Exit()});
  ASSERT_TRUE(Logged(s).empty()) << Logged(s)[0];
  ASSERT_EQ(s.PublishedBefore(3)["version"], 2);
  Json d = s.PublishedBefore(3)["diagnostics"][1];
  EXPECT_EQ(d["code"], "BIM103");
  EXPECT_EQ(d["range"], RangeJson({{13, 18 + shift}, {13, 28 + shift}}));
  EXPECT_TRUE(s.Response(3)["result"].is_null());  // Nope is declared nowhere
  // The same edit in UTF-8 bytes.
  const uint32_t bytes = 4 + 2 + 4 + 3;
  Json caps = {{"general", {{"positionEncodings", {"utf-8"}}}}};
  s = Serve({Initialize(1, caps), Open(kUri, text),
             Change(2, {Edit(13, 23 + bytes, 29 + bytes, "Nope")}),
             Request(3, "textDocument/documentSymbol", Doc()), Shutdown(),
             Exit()});
  ASSERT_TRUE(Logged(s).empty()) << Logged(s)[0];
  ASSERT_EQ(s.PublishedBefore(3)["version"], 2);
  EXPECT_EQ(s.PublishedBefore(3)["diagnostics"][1]["range"],
            RangeJson({{13, 18 + bytes}, {13, 28 + bytes}}));
}

TEST(MalformedTest, DiagnosticsAndSymbolsForWhatParses) {
  std::string text = kPlan;
  text.replace(text.find("<operation><surface/>"), 0, "<goal name=\"Half\" ");
  Session s = Serve({Initialize(), Open(kUri, text),
                     Request(2, "textDocument/documentSymbol", Doc()),
                     Shutdown(), Exit()});
  ASSERT_EQ(s.Published().size(), 1u);
  EXPECT_EQ(Codes(s.Published()[0]), (std::vector<std::string>{"BIM001"}));
  Json symbols = s.Response(2)["result"];
  ASSERT_EQ(symbols.size(), 1u);
  EXPECT_EQ(symbols[0]["name"], "t");
  std::string dump = symbols.dump();
  for (const char* name : {"\"Mission\"", "\"Survey\"", "\"Half\"",
                           "\"Return\"", "\"home\"", "\"battery\""}) {
    EXPECT_NE(dump.find(name), std::string::npos) << name;
  }
}

std::string HoverText(const Session& s, int id) {
  Json r = s.Response(id)["result"];
  return r.is_null() ? "" : r["contents"]["value"].get<std::string>();
}

TEST(HoverTest, GoalsReferencesSchemaAndDiagnostics) {
  Session s =
      Serve({Initialize(), Open(kUri, kPlan),
             At(2, "textDocument/hover", kUri, 9, 17),    // name="Survey"
             At(3, "textDocument/hover", kUri, 13, 25),   // ref="Survey"
             At(4, "textDocument/hover", kUri, 12, 6),    // <goal
             At(5, "textDocument/hover", kUri, 14, 39),   // op=
             At(6, "textDocument/hover", kUri, 3, 5),     // BIM107 on <number
             At(7, "textDocument/hover", kUri, 15, 54),   // ref="home"
             At(8, "textDocument/hover", kUri, 14, 30),   // var name="battery"
             At(9, "textDocument/hover", kUri, 18, 8),    // past everything
             At(10, "textDocument/hover", kUri, 12, 18),  // name="Return"
             At(11, "textDocument/hover", kUri, 9, 5),    // <goal name="Survey"
             Shutdown(), Exit()});
  std::string goal = HoverText(s, 2);
  EXPECT_NE(goal.find("**goal** `Survey`"), std::string::npos) << goal;
  EXPECT_NE(goal.find("priority: 7"), std::string::npos) << goal;
  EXPECT_NE(goal.find("effective priority: rank 0 of 2"), std::string::npos)
      << goal;
  EXPECT_NE(goal.find("locks: execution"), std::string::npos) << goal;
  EXPECT_NE(goal.find("parent: `Mission`"), std::string::npos) << goal;
  EXPECT_NE(HoverText(s, 3).find("reference to goal `Survey` (line 10)"),
            std::string::npos)
      << HoverText(s, 3);
  EXPECT_NE(HoverText(s, 4).find("A goal: children in the order"),
            std::string::npos);
  EXPECT_NE(HoverText(s, 5).find("one of eq, ne, lt, le, gt, ge"),
            std::string::npos)
      << HoverText(s, 5);
  std::string unused = HoverText(s, 6);
  EXPECT_NE(unused.find("**BIM107 unused-definition**"), std::string::npos);
  EXPECT_NE(unused.find("Fix: "), std::string::npos);
  EXPECT_NE(HoverText(s, 7).find("`home` = (1, 2, 0)"), std::string::npos)
      << HoverText(s, 7);
  EXPECT_NE(HoverText(s, 8).find("number, min 0, max 100"), std::string::npos)
      << HoverText(s, 8);
  EXPECT_TRUE(s.Response(9)["result"].is_null());
  std::string ret = HoverText(s, 10);
  EXPECT_NE(ret.find("waits on: `Survey`"), std::string::npos) << ret;
  EXPECT_NE(ret.find("constraints read: `battery`"), std::string::npos) << ret;
  // The element name: the XSD's documentation and the finding there.
  std::string element = HoverText(s, 11);
  EXPECT_NE(element.find("A goal: children"), std::string::npos) << element;
  EXPECT_NE(element.find("**BIM301 "), std::string::npos) << element;
}

TEST(NavigationTest, DefinitionReferencesRename) {
  Json no_decl = {{"context", {{"includeDeclaration", false}}}};
  Session s = Serve(
      {Initialize(), Open(kUri, kPlan),
       At(2, "textDocument/definition", kUri, 13, 26),
       At(3, "textDocument/definition", kUri, 15, 54),
       At(4, "textDocument/references", kUri, 9, 18),
       At(5, "textDocument/references", kUri, 9, 18, no_decl),
       At(6, "textDocument/rename", kUri, 13, 26,
          {{"newName", "Sweep & Map>"}}),
       At(7, "textDocument/rename", kUri, 13, 26, {{"newName", "Return"}}),
       At(8, "textDocument/prepareRename", kUri, 14, 30),
       At(9, "textDocument/prepareRename", kUri, 0, 1),
       At(10, "textDocument/rename", kUri, 6, 22, {{"newName", "power"}}),
       At(11, "textDocument/definition", kUri, 0, 1), Shutdown(), Exit()});
  EXPECT_EQ(s.Response(2)["result"]["range"], RangeJson({{9, 16}, {9, 22}}));
  EXPECT_EQ(s.Response(2)["result"]["uri"], kUri);
  EXPECT_EQ(s.Response(3)["result"]["range"], RangeJson({{2, 22}, {2, 26}}));
  EXPECT_EQ(s.Response(4)["result"].size(), 2u);
  ASSERT_EQ(s.Response(5)["result"].size(), 1u);
  EXPECT_EQ(s.Response(5)["result"][0]["range"],
            RangeJson({{13, 23}, {13, 29}}));
  Json edits = s.Response(6)["result"]["changes"][kUri];
  ASSERT_EQ(edits.size(), 2u);
  // Escaped as every writer escapes (compiler/xml_escape.h): '>' too.
  EXPECT_EQ(edits[0]["newText"], "Sweep &amp; Map&gt;");
  EXPECT_EQ(edits[0]["range"], RangeJson({{9, 16}, {9, 22}}));
  EXPECT_EQ(edits[1]["range"], RangeJson({{13, 23}, {13, 29}}));
  Json clash = s.Response(7)["error"];
  EXPECT_EQ(clash["code"], kRequestFailed);
  EXPECT_NE(clash["message"].get<std::string>().find("BIM101"),
            std::string::npos);
  EXPECT_EQ(s.Response(8)["result"]["placeholder"], "battery");
  EXPECT_TRUE(s.Response(9)["result"].is_null());
  EXPECT_EQ(s.Response(10)["result"]["changes"][kUri].size(), 2u);
  EXPECT_TRUE(s.Response(11)["result"].is_null());
}

std::vector<std::string> Labels(const Session& s, int id) {
  std::vector<std::string> out;
  const Json response = s.Response(id);
  for (const Json& item : response["result"]["items"]) {
    out.push_back(item["label"]);
  }
  return out;
}

TEST(CompletionTest, NamesValuesElementsAttributes) {
  std::string text = kPlan;
  // Line 13 gets an empty completed ref and an empty var op to complete.
  text.replace(text.find("<dependency ref=\"Survey\"/>"), 26,
               "<dependency><completed ref=\"\"/></dependency>");
  Session s = Serve(
      {Initialize(), Open(kUri, text),
       At(2, "textDocument/completion", kUri, 13, 34),  // ref="|"
       At(3, "textDocument/completion", kUri, 14, 30),  // var name="b|attery"
       At(4, "textDocument/completion", kUri, 14, 42),  // op="|gt"
       At(5, "textDocument/completion", kUri, 15, 54),  // coordinate ref
       At(6, "textDocument/completion", kUri, 12, 4),   // in Mission's content
       At(7, "textDocument/completion", kUri, 12, 10),  // <goal |name=
       Shutdown(), Exit()});
  EXPECT_EQ(Labels(s, 2),
            (std::vector<std::string>{"Mission", "Survey", "Return", "this"}));
  EXPECT_EQ(Labels(s, 3), (std::vector<std::string>{"battery"}));
  EXPECT_EQ(Labels(s, 4),
            (std::vector<std::string>{"eq", "ne", "lt", "le", "gt", "ge"}));
  EXPECT_EQ(Labels(s, 5),
            (std::vector<std::string>{"home", "unused", "target"}));
  EXPECT_EQ(Labels(s, 6),
            (std::vector<std::string>{"dependency", "constraint", "condition",
                                      "operation", "goal"}));
  std::vector<std::string> attributes = Labels(s, 7);
  EXPECT_EQ(std::count(attributes.begin(), attributes.end(), "name"), 0);
  EXPECT_EQ(std::count(attributes.begin(), attributes.end(), "priority"), 1);
  EXPECT_EQ(std::count(attributes.begin(), attributes.end(), "suppress"), 1);
}

Json RangeParams(uint32_t line0, uint32_t c0, uint32_t line1, uint32_t c1) {
  return {{"textDocument", {{"uri", kUri}}},
          {"range",
           {{"start", {{"line", line0}, {"character", c0}}},
            {"end", {{"line", line1}, {"character", c1}}}}},
          {"context", {{"diagnostics", Json::array()}}}};
}

TEST(CodeActionTest, QuickFixesWithOneObviousAnswer) {
  std::string text = kPlan;
  text.replace(text.find("ref=\"Survey\""), 12, "ref=\"Survy\"");
  Session s =
      Serve({Initialize(), Open(kUri, text),
             Request(2, "textDocument/codeAction", RangeParams(13, 20, 13, 20)),
             Request(3, "textDocument/codeAction", RangeParams(3, 5, 3, 5)),
             Request(4, "textDocument/codeAction", RangeParams(0, 0, 0, 3)),
             Shutdown(), Exit()});
  Json rename = s.Response(2)["result"];
  ASSERT_EQ(rename.size(), 1u) << rename.dump();
  EXPECT_EQ(rename[0]["title"], "Change to 'Survey'");
  EXPECT_EQ(rename[0]["kind"], "quickfix");
  Json edit = rename[0]["edit"]["changes"][kUri][0];
  EXPECT_EQ(edit["newText"], "Survey");
  EXPECT_EQ(edit["range"], RangeJson({{13, 23}, {13, 28}}));
  Json drop = s.Response(3)["result"];
  ASSERT_EQ(drop.size(), 1u) << drop.dump();
  EXPECT_EQ(drop[0]["title"], "Remove the unused definition 'unused'");
  EXPECT_EQ(drop[0]["edit"]["changes"][kUri][0]["range"],
            RangeJson({{3, 0}, {4, 0}}));  // the whole line
  EXPECT_TRUE(s.Response(4)["result"].empty());
}

TEST(CodeActionTest, ConstraintSkeletonForAFloatingGoal) {
  std::string text = kPlan;
  text.replace(text.find("<goal name=\"Survey\""), 19,
               "<goal name=\"Survey\" floating=\"true\"");
  Session s =
      Serve({Initialize(), Open(kUri, text),
             Request(2, "textDocument/codeAction", RangeParams(9, 5, 9, 5)),
             Shutdown(), Exit()});
  Json actions = s.Response(2)["result"];
  Json skeleton;
  for (const Json& a : actions) {
    if (a["title"] == "Add a <constraint> skeleton") skeleton = a;
  }
  ASSERT_FALSE(skeleton.is_null()) << actions.dump();
  Json edit = skeleton["edit"]["changes"][kUri][0];
  EXPECT_EQ(edit["newText"],
            "\n      <constraint><var name=\"battery\" op=\"eq\" "
            "value=\"true\"/></constraint>");
  // Just after the start tag of the goal on line 9.
  EXPECT_EQ(edit["range"]["start"]["line"], 9);
  EXPECT_EQ(edit["range"]["start"], edit["range"]["end"]);
}

TEST(CompletionTest, CapabilitiesInTheFleet) {
  const std::string text =
      "<plan name=\"c\" format=\"1\"><fleet>\n"
      "<vehicle name=\"a\" id=\"1\" speed=\"1\" capabilities=\"sonar \"/>\n"
      "</fleet></plan>\n";
  Session s = Serve({Initialize(), Open(kUri, text),
                     At(2, "textDocument/completion", kUri, 1, 55), Shutdown(),
                     Exit()});
  EXPECT_EQ(Labels(s, 2),
            (std::vector<std::string>{"sidescan", "camera", "hover", "sonar"}));
}

}  // namespace
}  // namespace biimaps::lsp
