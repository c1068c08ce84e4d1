// SPDX-License-Identifier: Apache-2.0
// The schema shortcut of edits (lsp/schema_shortcut.h, docs/editors.md
// "Edit speed"): its decisions agree with xerces, it applies only to an
// edit inside one decided attribute value, and the server publishes the
// same diagnostics with it as without it. (How fast it is is a benchmark's
// business: bench/lsp_bench.cc.)
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/xml_frontend.h"
#include "lsp/schema_shortcut.h"
#include "lsp/xml_outline.h"
#include "schema/plan_schema.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

using testing::Initialize;
using testing::Notification;
using testing::Open;
using testing::Request;
using testing::Serve;
using testing::Session;

// @P@ is the goal's priority, @T@ the template's, @F@ the goal's floating
// flag, @E@ and @C@ its locks.
constexpr const char* kTemplate = R"(<plan name="t" format="1">
  <world>
    <variable name="ready" type="bool"/>
  </world>
  <targets priority="@T@">
    <goal name="Inspect"><operation><surface/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Survey" priority="@P@" floating="@F@" execution-lock="@E@" completion-lock="@C@">
      <constraint><var name="ready" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
)";

std::string Fill(std::string text, const std::string& key,
                 const std::string& value) {
  const std::vector<std::pair<std::string, std::string>> defaults = {
      {"@P@", "5"},
      {"@T@", "10"},
      {"@F@", "true"},
      {"@E@", "false"},
      {"@C@", "false"}};
  for (const auto& [k, v] : defaults) {
    text.replace(text.find(k), k.size(), k == key ? value : v);
  }
  return text;
}

TEST(SchemaShortcutTest, DecidesEveryValueAsXercesDoes) {
  const FrontEndOptions options = schema::ValidatingOptions();
  ASSERT_TRUE(SchemaAccepts(Fill(kTemplate, "", ""), options));
  const std::vector<std::string> values = {"1",
                                           "10",
                                           "5",
                                           "0",
                                           "11",
                                           "-1",
                                           "-0",
                                           "+5",
                                           "+0",
                                           "05",
                                           "0010",
                                           " 7",
                                           "7 ",
                                           "  3  ",
                                           "7 7",
                                           "",
                                           " ",
                                           "5.0",
                                           "5e0",
                                           "x",
                                           "1O",
                                           "99999999999999999999",
                                           "\xEF\xBC\x95",  // a full-width 5
                                           "true",
                                           "false",
                                           "1 ",
                                           " 0",
                                           "TRUE",
                                           "True",
                                           "yes",
                                           "no",
                                           "t"};
  struct Attribute {
    std::string key, element, name;
  };
  const std::vector<Attribute> attributes = {
      {"@P@", "goal", "priority"},
      {"@T@", "targets", "priority"},
      {"@F@", "goal", "floating"},
      {"@E@", "goal", "execution-lock"},
      {"@C@", "goal", "completion-lock"}};
  for (const Attribute& a : attributes) {
    for (const std::string& v : values) {
      std::optional<bool> decided = DecideAttributeValue(a.element, a.name, v);
      ASSERT_TRUE(decided.has_value()) << a.name;
      EXPECT_EQ(*decided, SchemaAccepts(Fill(kTemplate, a.key, v), options))
          << a.element << "/@" << a.name << "=\"" << v << "\"";
    }
  }
  // Undecided: the schema runs.
  EXPECT_FALSE(DecideAttributeValue("goal", "id", "7").has_value());
  EXPECT_FALSE(DecideAttributeValue("vehicle", "priority", "5").has_value());
}

// The number attributes are decided where their form is plain and left to
// the schema otherwise; where decided, as xerces decides. Each is tried in
// a real plan that has it, its first occurrence replaced.
TEST(SchemaShortcutTest, DecidesPlainNumbersAsXercesDoes) {
  const FrontEndOptions options = schema::ValidatingOptions();
  const std::vector<std::pair<std::string, std::string>> where = {
      {"x", "figure2-waypoint.xml"},
      {"y", "figure2-waypoint.xml"},
      {"z", "figure2-waypoint.xml"},
      {"lat", "loch-earn-geo.xml"},
      {"lon", "loch-earn-geo.xml"},
      {"height", "loch-earn-geo.xml"},
      {"duration", "harbour-inspection.xml"},
      {"speed", "harbour-inspection.xml"},
      {"radius", "harbour-inspection.xml"},
      {"min", "harbour-inspection.xml"},
      {"max", "harbour-inspection.xml"},
      {"range", "figure2-waypoint.xml"},
      {"heading", "figure2-waypoint.xml"},
      {"leg-length", "figure2-waypoint.xml"},
      {"spacing", "figure2-waypoint.xml"}};
  ASSERT_EQ(where.size(), std::size(kDoubleAttributes));
  const std::vector<std::string> plain = {
      "12",  "-0.5", ".25", "3.",       "+7",
      " 4 ", "0",    "-0",  "00012.50", std::string(30, '9')};
  const std::vector<std::string> other = {"1e3",
                                          "1E-2",
                                          "INF",
                                          "-INF",
                                          "+INF",
                                          "NaN",
                                          "",
                                          " ",
                                          ".",
                                          "-",
                                          "+",
                                          "1.2.3",
                                          "1,5",
                                          "0x10",
                                          "12a",
                                          "- 1",
                                          "1 2",
                                          "\xEF\xBC\x91",
                                          std::string(31, '9')};
  for (const auto& [attribute, file] : where) {
    ASSERT_TRUE(IsDoubleAttribute(attribute)) << attribute;
    const std::string text = testing::ReadSourceFile("plans/" + file);
    const std::string key = " " + attribute + "=\"";
    const size_t begin = text.find(key);
    ASSERT_NE(begin, std::string::npos) << attribute << " in " << file;
    const size_t value_at = begin + key.size();
    const size_t end = text.find('"', value_at);
    ASSERT_TRUE(SchemaAccepts(text, options)) << file;
    auto with = [&](const std::string& v) {
      std::string edited = text;
      edited.replace(value_at, end - value_at, v);
      return edited;
    };
    for (const std::string& v : plain) {
      EXPECT_EQ(DecideAttributeValue("any", attribute, v), true)
          << attribute << "=\"" << v << "\"";
      EXPECT_TRUE(SchemaAccepts(with(v), options))
          << attribute << "=\"" << v << "\" in " << file;
    }
    for (const std::string& v : other) {
      const std::optional<bool> decided =
          DecideAttributeValue("any", attribute, v);
      EXPECT_FALSE(decided.has_value()) << attribute << "=\"" << v << "\"";
    }
  }
  EXPECT_FALSE(DecideAttributeValue("var", "value", "1").has_value());
}

// kDoubleAttributes holds only names that schema/biimaps.xsd declares as
// xs:double (or Latitude/Longitude, restrictions of it without facets)
// everywhere: a new declaration of one of them with another type fails
// here.
TEST(SchemaShortcutTest, TheNumberAttributesAreDoublesInTheSchema) {
  const std::string xsd(schema::PlanSchema());
  for (std::string_view name : kDoubleAttributes) {
    const std::string key = "<xs:attribute name=\"" + std::string(name) + "\"";
    size_t count = 0;
    for (size_t at = xsd.find(key); at != std::string::npos;
         at = xsd.find(key, at + 1)) {
      ++count;
      const std::string declaration = xsd.substr(at, xsd.find('>', at) - at);
      EXPECT_TRUE(declaration.find("type=\"xs:double\"") != std::string::npos ||
                  declaration.find("type=\"Latitude\"") != std::string::npos ||
                  declaration.find("type=\"Longitude\"") != std::string::npos)
          << declaration;
    }
    EXPECT_GT(count, 0u) << name;
  }
  for (const char* type : {"Latitude", "Longitude"}) {
    const size_t at =
        xsd.find("<xs:simpleType name=\"" + std::string(type) + "\">");
    ASSERT_NE(at, std::string::npos) << type;
    const size_t end = xsd.find("</xs:simpleType>", at);
    const std::string body = xsd.substr(at, end - at);
    EXPECT_NE(body.find("<xs:restriction base=\"xs:double\"/>"),
              std::string::npos)
        << body;
  }
}

TEST(SchemaShortcutTest, AppliesOnlyToAnEditInsideOneDecidedValue) {
  const std::string old_text = Fill(kTemplate, "", "");
  const XmlOutline outline = ScanOutline(old_text);
  auto known = [&](const std::string& from, const std::string& to) {
    std::string text = old_text;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return KnownSchemaValid(old_text, outline, text);
  };
  EXPECT_TRUE(KnownSchemaValid(old_text, outline, old_text));
  EXPECT_TRUE(known("priority=\"5\"", "priority=\"6\""));
  EXPECT_TRUE(known("priority=\"10\"", "priority=\"1\""));  // targets
  EXPECT_TRUE(known("priority=\"5\"", "priority=\" 7 \""));
  EXPECT_TRUE(known("floating=\"true\"", "floating=\"0\""));
  EXPECT_FALSE(known("priority=\"5\"", "priority=\"11\""));  // invalid
  EXPECT_FALSE(known("priority=\"5\"", "priority=\"\""));
  EXPECT_FALSE(known("priority=\"5\"", "priority=\"5&#10;\""));
  EXPECT_FALSE(known("priority=\"5\"", "priority=\"5\" x=\"1\""));
  EXPECT_FALSE(known("priority=\"5\"", "priority=\"<5\""));
  EXPECT_TRUE(known("name=\"Survey\"", "name=\"Surveys\""));  // a Name
  EXPECT_FALSE(known("name=\"ready\"", "name=\"readx\""));    // xs:unique
  EXPECT_FALSE(known("name=\"Survey\"", "name=\" \""));       // blank
  EXPECT_FALSE(known("<surface/>", "<surface/> "));           // outside a value
  // Two values at once.
  std::string two = old_text;
  two.replace(two.find("priority=\"5\""), 12, "priority=\"6\"");
  two.replace(two.find("floating=\"true\""), 15, "floating=\"false\"");
  EXPECT_FALSE(KnownSchemaValid(old_text, outline, two));
}

Json Edit(int version, const std::string& text) {
  return Notification(
      "textDocument/didChange",
      {{"textDocument", {{"uri", "file:///tmp/t.xml"}, {"version", version}}},
       {"contentChanges", Json::array({Json{{"text", text}}})}});
}

TEST(SchemaShortcutTest, TheServerPublishesWhatItWouldWithoutIt) {
  // Valid edits, an invalid value (the schema's error), back to valid, an
  // undecided attribute, and a change outside any value.
  const std::string uri = "file:///tmp/t.xml";
  std::vector<Json> script = {Initialize(), Open(uri, Fill(kTemplate, "", ""))};
  int version = 2;
  for (const char* p : {"6", "7", "11", "x", "8"}) {
    script.push_back(Edit(version++, Fill(kTemplate, "@P@", p)));
  }
  script.push_back(Edit(version++, Fill(kTemplate, "@F@", "1")));
  std::string renamed = Fill(kTemplate, "@F@", "1");
  renamed.replace(renamed.find("Survey"), 6, "Survey2");
  script.push_back(Edit(version++, renamed));
  script.push_back(Edit(version++, renamed + "<!-- more -->\n"));
  // A request after each version makes the server analyse every one, once.
  std::vector<Json> with_requests;
  int id = 2;
  for (const Json& m : script) {
    with_requests.push_back(m);
    const std::string method = m.value("method", "");
    if (method == "textDocument/didChange" ||
        method == "textDocument/didOpen") {
      with_requests.push_back(Request(id++, "textDocument/documentSymbol",
                                      {{"textDocument", {{"uri", uri}}}}));
    }
  }
  with_requests.push_back(Request(99, "shutdown"));
  with_requests.push_back(Notification("exit"));
  ServerOptions off;
  off.schema_shortcut = false;
  Session with = Serve(with_requests);
  Session without = Serve(with_requests, off);
  ASSERT_EQ(with.Published().size(), size_t(version - 1));
  EXPECT_EQ(with.Published(), without.Published());
  // The invalid value is the schema's finding, in both.
  EXPECT_NE(with.Published()[3].dump().find("BIM0"), std::string::npos)
      << with.Published()[3].dump();
}

}  // namespace
}  // namespace biimaps::lsp
