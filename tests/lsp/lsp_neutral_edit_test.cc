// SPDX-License-Identifier: Apache-2.0
// The schema shortcut for names, whitespace and comments
// (lsp/schema_shortcut.h, docs/editors.md "Edit speed"): each decision
// agrees with xerces on values and edits of every class, the XSD still
// declares what the proofs rely on, and after many seeded one-character
// edits of those kinds (and of a '>' deleted and typed again, which
// starts from the version before the deletion: SchemaBase) the
// incremental analysis equals a from-scratch one, diagnostics byte for
// byte, plan, outline and names alike (lsp/incremental.h's ShiftOutline
// carries the outline over such an edit), and the server publishes what
// a from-scratch server publishes.
#include <gtest/gtest.h>

#include <algorithm>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/fingerprint.h"
#include "compiler/xml_frontend.h"
#include "compiler/xml_writer.h"
#include "lsp/analysis.h"
#include "lsp/incremental.h"
#include "lsp/schema_shortcut.h"
#include "lsp/server.h"
#include "lsp/xml_outline.h"
#include "schema/plan_schema.h"
#include "tests/lsp/lsp_test_util.h"

namespace biimaps::lsp {
namespace {

const char* const kPlans[] = {
    "plans/figure2-waypoint.xml", "plans/harbour-inspection.xml",
    "plans/loch-earn-geo.xml",    "plans/loch-earn.xml",
    "plans/mcm-4auv.xml",         "plans/minefield-crossing.xml"};

using testing::Draws;

// `text` with the value of the first `attribute` on an `element` replaced
// by `value`; empty when there is none.
std::string WithValue(const std::string& text, const std::string& element,
                      const std::string& attribute, const std::string& value) {
  const XmlOutline outline = ScanOutline(text);
  for (const XmlElement& e : outline.elements) {
    if (e.name != element) continue;
    const XmlAttribute* a = e.Find(attribute);
    if (a == nullptr || !a->has_value) continue;
    std::string out = text;
    out.replace(a->value_begin, a->value_end - a->value_begin, value);
    return out;
  }
  return {};
}

TEST(NameShortcutTest, DecidesNamesAsXercesDoes) {
  const FrontEndOptions options = schema::ValidatingOptions();
  const std::string text =
      testing::ReadSourceFile("plans/harbour-inspection.xml");
  ASSERT_TRUE(SchemaAccepts(text, options));
  const std::vector<std::string> values = {
      "x",    "Survey 2", " a", "a ",  "  a  ", "",      " ",   "   ",
      "G0.1", "-",        "~",  "a>b", "1",     "a  b ", "\x7E"};
  struct Where {
    std::string element, attribute;
  };
  const std::vector<Where> where = {
      {"goal", "name"},      {"plan", "name"},     {"vehicle", "name"},
      {"var", "name"},       {"completed", "ref"}, {"dependency", "ref"},
      {"coordinate", "ref"}, {"speed", "ref"}};
  for (const Where& w : where) {
    ASSERT_TRUE(IsNameAttribute(w.element, w.attribute)) << w.element;
    for (const std::string& v : values) {
      const std::string edited = WithValue(text, w.element, w.attribute, v);
      ASSERT_FALSE(edited.empty()) << w.element << "/@" << w.attribute;
      const std::optional<bool> decided =
          DecideAttributeValue(w.element, w.attribute, v);
      ASSERT_TRUE(decided.has_value()) << v;
      EXPECT_EQ(*decided, SchemaAccepts(edited, options))
          << w.element << "/@" << w.attribute << "=\"" << v << "\"";
    }
  }
  // A byte past ASCII or a control character: the schema decides.
  EXPECT_FALSE(DecideAttributeValue("goal", "name", "\xC3\xA9").has_value());
  EXPECT_FALSE(DecideAttributeValue("goal", "name", "a\tb").has_value());
  // The names an identity constraint reads are left to the schema, which
  // does read them: a definition named like another is rejected.
  for (std::string_view element : kUniqueNameElements) {
    EXPECT_FALSE(IsNameAttribute(element, "name")) << element;
    EXPECT_FALSE(DecideAttributeValue(element, "name", "x").has_value());
  }
  const std::string plan = testing::ReadSourceFile("plans/mcm-4auv.xml");
  const XmlOutline outline = ScanOutline(plan);
  std::vector<const XmlAttribute*> definitions;
  for (const XmlElement& e : outline.elements) {
    if (e.parent != kNoElement &&
        outline.elements[e.parent].name == "definitions") {
      definitions.push_back(e.Find("name"));
    }
  }
  ASSERT_GE(definitions.size(), 2u);
  std::string duplicated = plan;
  duplicated.replace(definitions[1]->value_begin,
                     definitions[1]->value_end - definitions[1]->value_begin,
                     definitions[0]->value);
  EXPECT_FALSE(SchemaAccepts(duplicated, options))
      << "a duplicate definition name";
}

// What the proofs of lsp/schema_shortcut.h read in schema/biimaps.xsd:
// every `name` and `ref` is a Name; Name is a non-blank string; the
// identity constraints are the two xs:unique the header names, selecting
// what kUniqueNameElements holds; no content is mixed or simple (so
// whitespace text matters only as "there or not").
TEST(NameShortcutTest, TheSchemaStillDeclaresWhatTheShortcutReads) {
  const std::string xsd(schema::PlanSchema());
  for (const char* attribute : {"name", "ref"}) {
    const std::string key =
        "<xs:attribute name=\"" + std::string(attribute) + "\"";
    size_t count = 0;
    for (size_t at = xsd.find(key); at != std::string::npos;
         at = xsd.find(key, at + 1)) {
      ++count;
      const std::string declaration = xsd.substr(at, xsd.find('>', at) - at);
      EXPECT_NE(declaration.find("type=\"Name\""), std::string::npos)
          << declaration;
    }
    EXPECT_GT(count, 2u) << attribute;
  }
  const size_t name_at = xsd.find("<xs:simpleType name=\"Name\">");
  ASSERT_NE(name_at, std::string::npos);
  const std::string name_type =
      xsd.substr(name_at, xsd.find("</xs:simpleType>", name_at) - name_at);
  const std::string restriction =
      name_type.substr(name_type.find("<xs:restriction"));
  EXPECT_EQ(restriction,
            "<xs:restriction base=\"xs:string\">\n"
            "      <xs:minLength value=\"1\"/>\n"
            "      <xs:pattern value=\".*\\S.*\"/>\n"
            "    </xs:restriction>\n  ");
  // The identity constraints, all of them.
  EXPECT_EQ(xsd.find("<xs:key"), std::string::npos);
  EXPECT_EQ(xsd.find("<xs:keyref"), std::string::npos);
  std::vector<std::string> selectors;
  for (size_t at = xsd.find("<xs:unique"); at != std::string::npos;
       at = xsd.find("<xs:unique", at + 1)) {
    const std::string body = xsd.substr(at, xsd.find("</xs:unique>", at) - at);
    const size_t s = body.find("<xs:selector xpath=\"");
    ASSERT_NE(s, std::string::npos) << body;
    selectors.push_back(body.substr(s + 20, body.find('"', s + 20) - s - 20));
    EXPECT_NE(body.find("<xs:field xpath=\"@name\"/>"), std::string::npos)
        << body;
  }
  EXPECT_EQ(selectors,
            (std::vector<std::string>{"definitions/*", "world/variable"}));
  // definitions/* is number and coordinate.
  const size_t d = xsd.find("<xs:complexType name=\"Definitions\">");
  ASSERT_NE(d, std::string::npos);
  const std::string definitions =
      xsd.substr(d, xsd.find("</xs:choice>", d) - d);
  std::set<std::string> children;
  for (size_t at = definitions.find("<xs:element name=\"");
       at != std::string::npos;
       at = definitions.find("<xs:element name=\"", at + 1)) {
    children.insert(
        definitions.substr(at + 18, definitions.find('"', at + 18) - at - 18));
  }
  EXPECT_EQ(children, (std::set<std::string>{"number", "coordinate"}));
  for (const std::string& element : children) {
    EXPECT_NE(std::find(std::begin(kUniqueNameElements),
                        std::end(kUniqueNameElements), element),
              std::end(kUniqueNameElements))
        << element;
  }
  EXPECT_NE(std::find(std::begin(kUniqueNameElements),
                      std::end(kUniqueNameElements), "variable"),
            std::end(kUniqueNameElements));
  // Every attribute in a valid plan is declared (no wildcard), so one
  // named `name` or `ref` is one of the declarations above.
  EXPECT_EQ(xsd.find("<xs:any"), std::string::npos);
  EXPECT_EQ(xsd.find("mixed="), std::string::npos);
  EXPECT_EQ(xsd.find("simpleContent"), std::string::npos);
}

// Where whitespace and comment edits can go: every whitespace byte, every
// byte of a comment, and the places right after a closing quote.
struct Spots {
  std::vector<size_t> space;
  std::vector<size_t> comment;
};
Spots FindSpots(const std::string& text) {
  Spots spots;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == ' ' || c == '\n' || c == '\t' ||
        (c == '"' && i + 1 < text.size())) {
      spots.space.push_back(c == '"' ? i + 1 : i);
    }
  }
  for (size_t at = text.find("<!--"); at != std::string::npos;
       at = text.find("<!--", at + 1)) {
    const size_t close = text.find("-->", at + 4);
    for (size_t i = at + 4; i <= close; ++i) spots.comment.push_back(i);
  }
  return spots;
}

// A one-character edit of `text` near whitespace or in a comment: a
// character inserted, replaced or deleted.
std::string NeutralishEdit(const std::string& text, const Spots& spots,
                           Draws& draws) {
  std::string out = text;
  const bool comment = !spots.comment.empty() && draws.Below(2) == 0;
  const std::vector<size_t>& where = comment ? spots.comment : spots.space;
  const size_t at = where[draws.Below(where.size())];
  const char* alphabet = comment ? " a-\n>!<&" : " \n\t a\"";
  const char c = alphabet[draws.Below(comment ? 8 : 6)];
  switch (draws.Below(3)) {
    case 0:
      return out.insert(at, 1, c);
    case 1:
      return out.replace(at, 1, 1, c);
    default:
      return out.erase(at, 1);
  }
}

// Whenever the shortcut calls a whitespace or comment edit valid, xerces
// agrees; and it does so often (the edits are not all refused).
TEST(NeutralEditTest, WhitespaceAndCommentEditsAsXercesDecides) {
  const FrontEndOptions options = schema::ValidatingOptions();
  int known = 0;
  int tried = 0;
  uint64_t seed = 31;
  for (const char* path : kPlans) {
    const std::string text = testing::ReadSourceFile(path);
    ASSERT_TRUE(SchemaAccepts(text, options)) << path;
    const XmlOutline outline = ScanOutline(text);
    const Spots spots = FindSpots(text);
    Draws draws(seed++);
    for (int k = 0; k < 120; ++k) {
      const std::string next = NeutralishEdit(text, spots, draws);
      const TextEdit edit = Difference(text, next);
      if (FindValueEdit(text, outline, next, edit)) continue;
      ++tried;
      if (!KnownNeutral(text, outline, next, edit)) continue;
      ++known;
      EXPECT_TRUE(SchemaAccepts(next, options))
          << path << " at " << edit.begin << ": \""
          << next.substr(edit.begin > 20 ? edit.begin - 20 : 0, 40) << "\"";
    }
  }
  EXPECT_GT(known, tried / 4) << known << " of " << tried;
}

TEST(NeutralEditTest, RefusesWhatCouldChangeTheVerdict) {
  const FrontEndOptions options = schema::ValidatingOptions();
  const std::string text = R"(<?xml version="1.0"?>
<!-- a comment -->
<plan name="t" format="1">
  <goal name="Mission"> <!-- inside -->
    <goal name="A" priority="5"><operation><surface/></operation></goal>
    <goal name="B" priority="5">
      <operation><surface></surface></operation>
    </goal>
  </goal>
</plan>
)";
  ASSERT_TRUE(SchemaAccepts(text, options));
  const XmlOutline outline = ScanOutline(text);
  struct Case {
    std::string from, to;
    bool known;  // what the shortcut must say
    bool valid;  // what xerces says
  };
  const std::vector<Case> cases = {
      {"name=\"A\" priority", "name=\"A\"  priority", true, true},
      {"name=\"A\" priority", "name=\"A\"\npriority", true, true},
      {"name=\"A\" priority", "name=\"A\"priority", false, false},
      {"<goal name=\"B\"", "<goal  name=\"B\"", true, true},
      {"<goal name=\"B\"", "<goalname=\"B\"", false, false},
      {"<surface/>", "<surface />", true, true},
      {"<surface></surface>", "<surface> </surface>", false, false},
      {"\n    <goal name=\"B\"", "\n\n    <goal name=\"B\"", true, true},
      {"\n    <goal name=\"B\"", "<goal name=\"B\"", true, true},
      {"<?xml version=\"1.0\"?>\n", "<?xml version=\"1.0\"?>\n\n", true, true},
      {"a comment", "a commentX", true, true},
      {"comment -->", "comment--->", false, false},  // '-' last
      {"a comment", "a -- comment", false, false},
      {"a comment", "a - comment", true, true},
      {"inside", "ins ide", true, true},
      {"inside", "ins\x01ide", false, false},
      {"<!-- a", "<!--- a", true, true},
      {"<!-- a", "<!-a", false, false},
  };
  for (const Case& c : cases) {
    std::string next = text;
    const size_t at = next.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    next.replace(at, c.from.size(), c.to);
    EXPECT_EQ(KnownSchemaValid(text, outline, next), c.known)
        << c.from << " -> " << c.to;
    EXPECT_EQ(SchemaAccepts(next, options), c.valid)
        << c.from << " -> " << c.to;
  }
  // Leading whitespace before the XML declaration is malformed.
  EXPECT_FALSE(KnownSchemaValid(text, outline, " " + text));
}

std::string Render(const std::shared_ptr<const Plan>& plan) {
  if (!plan) return "no plan";
  return WritePlanXml(*plan) + FingerprintHex(PlanFingerprint(*plan));
}

// Seeded one-character edits of the kinds the shortcut takes: a character
// of a goal name or a reference typed over, inserted or deleted; one near
// whitespace or in a comment; and a '>' deleted, which the next edit
// types again.
class Editor {
 public:
  Editor(std::string text, uint64_t seed)
      : text_(std::move(text)), draws_(seed) {}
  std::string Next() {
    if (!broken_.empty()) {
      text_ = std::move(broken_);
      broken_.clear();
      return text_;
    }
    const size_t kind = draws_.Below(10);
    if (kind < 4) {
      text_ = NameEdit();
    } else if (kind < 9) {
      text_ = NeutralishEdit(text_, FindSpots(text_), draws_);
    } else {
      const size_t at = text_.find('>', draws_.Below(text_.size()));
      if (at == std::string::npos) return text_;
      broken_ = text_;
      text_.erase(at, 1);
    }
    return text_;
  }

 private:
  std::string NameEdit() {
    const XmlOutline outline = ScanOutline(text_);
    std::vector<const XmlAttribute*> names;
    for (const XmlElement& e : outline.elements) {
      for (const XmlAttribute& a : e.attributes) {
        if (a.has_value && (a.name == "name" || a.name == "ref")) {
          names.push_back(&a);
        }
      }
    }
    std::string out = text_;
    if (names.empty()) return out;
    const XmlAttribute& a = *names[draws_.Below(names.size())];
    const size_t at =
        a.value_begin + draws_.Below(a.value_end - a.value_begin + 1);
    const char c = "aZ1 .-"[draws_.Below(6)];
    switch (draws_.Below(3)) {
      case 0:
        return out.insert(at, 1, c);
      case 1:
        return at < a.value_end ? out.replace(at, 1, 1, c) : out;
      default:
        return at < a.value_end ? out.erase(at, 1) : out;
    }
  }

  std::string text_;
  std::string broken_;  // the text to go back to after a deleted '>'
  Draws draws_;
};

void RunEdits(const std::string& path, uint64_t seed, int edits, int& shortcut,
              int& shifted, int& restored) {
  std::string text = testing::ReadSourceFile(path);
  Editor editor(text, seed);
  Analysis analysis = Analyze(text, path);
  SchemaBase base;
  for (int k = 0; k < edits; ++k) {
    std::string next = editor.Next();
    if (analysis.schema_valid &&
        KnownSchemaValid(text, analysis.outline, next) && next != text) {
      ++shortcut;
    }
    const TextEdit edit = Difference(text, next);
    const bool in_value =
        FindValueEdit(text, analysis.outline, next, edit).has_value();
    const bool was_valid = analysis.schema_valid;
    analysis =
        Reanalyze(std::move(analysis), text, next, path, {}, true, &base);
    text = std::move(next);
    if (analysis.outline_reused && !in_value && !edit.empty()) ++shifted;
    if (analysis.outline_reused && !was_valid) ++restored;
    const Analysis fresh = Analyze(text, path);
    SCOPED_TRACE(path + " after edit " + std::to_string(k));
    EXPECT_EQ(testing::RenderDiagnostics(analysis.diagnostics),
              testing::RenderDiagnostics(fresh.diagnostics));
    EXPECT_EQ(Render(analysis.plan), Render(fresh.plan));
    EXPECT_EQ(analysis.linted, fresh.linted);
    EXPECT_EQ(analysis.schema_valid, fresh.schema_valid);
    EXPECT_EQ(analysis.schema_valid,
              SchemaAccepts(text, schema::ValidatingOptions()));
    EXPECT_EQ(analysis.goal_at, fresh.goal_at);
    EXPECT_EQ(testing::Render(analysis.outline),
              testing::Render(fresh.outline));
    EXPECT_EQ(testing::Render(analysis.names), testing::Render(fresh.names));
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(NeutralEditTest, RandomEditsMatchAFreshAnalysis) {
  int shortcut = 0;
  int shifted = 0;
  int restored = 0;
  uint64_t seed = 41;
  for (const char* path : kPlans) {
    RunEdits(path, seed++, 120, shortcut, shifted, restored);
  }
  // The edits took the shortcut, not only the schema, and the outline
  // was carried over whitespace and comment edits.
  EXPECT_GT(shortcut, 100);
  EXPECT_GT(shifted, 50);
  // A deleted '>' typed again started from the version before it
  // (SchemaBase), not from the malformed one.
  EXPECT_GT(restored, 20);
}

TEST(NeutralEditTest, PublishesWhatAFromScratchServerPublishes) {
  const std::string text =
      testing::ReadSourceFile("plans/harbour-inspection.xml");
  Editor editor(text, 51);
  constexpr int kEdits = 80;
  std::vector<std::string> versions;
  for (int k = 0; k < kEdits; ++k) versions.push_back(editor.Next());
  ServerOptions incremental;
  incremental.project_config = false;
  ServerOptions scratch = incremental;
  scratch.incremental = false;
  scratch.schema_shortcut = false;
  testing::ExpectSamePublished(
      testing::EditScript("file:///neutral-edit-test/harbour.xml", text,
                          versions),
      kEdits, incremental, scratch);
}

}  // namespace
}  // namespace biimaps::lsp
