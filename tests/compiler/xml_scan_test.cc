// SPDX-License-Identifier: Apache-2.0
// ScanXml: what it reads (elements and attributes as SAX2 reports them
// without a schema), what it leaves to xerces, and that it survives any
// input. That BuildAccepted, which uses it, builds what the validating
// parse builds is held in overlapped_load_test.cc and the front-end
// fuzzer.
#include "compiler/xml_scan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

// Every event as text: "<name a=[v] b=[w]>@begin-end" and "</>".
class Recorder : public XmlScanHandler {
 public:
  explicit Recorder(size_t stop_after = SIZE_MAX) : stop_after_(stop_after) {}

  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes, size_t tag_begin,
                    size_t tag_end) override {
    ++starts_;
    events += "<" + std::string(name);
    for (const XmlAttribute& a : attributes) {
      events += " " + std::string(a.name) + "=[" + std::string(a.value) + "]";
    }
    events +=
        ">@" + std::to_string(tag_begin) + "-" + std::to_string(tag_end) + " ";
    return starts_ < stop_after_;
  }
  void EndElement() override {
    ++ends_;
    EXPECT_LE(ends_, starts_) << "more ends than starts";
    events += "</> ";
  }

  std::string events;

 private:
  size_t stop_after_;
  size_t starts_ = 0;
  size_t ends_ = 0;
};

std::string Scan(std::string_view xml,
                 ScanStatus expected = ScanStatus::kDone) {
  Recorder recorder;
  EXPECT_EQ(ScanXml(xml, recorder), expected) << xml;
  return recorder.events;
}

TEST(XmlScanTest, ReportsElementsAttributesAndWhereTagsAre) {
  const std::string xml =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<plan name='a'>\n  <goal name=\"g\" id = '3'/>\n</plan>\n";
  EXPECT_EQ(Scan(xml),
            "<plan name=[a]>@39-54 <goal name=[g] id=[3]>@57-82 </> </> ");
  EXPECT_EQ(xml.substr(57, 82 - 57), "<goal name=\"g\" id = '3'/>");
}

TEST(XmlScanTest, NormalizesAttributeValuesAsXmlDoes) {
  // Literal white space becomes spaces (CR LF as one); what references
  // stand for is kept as it is.
  EXPECT_EQ(Scan("<a v=\"x\ty\nz\r\nw\rq\"/>"), "<a v=[x y z w q]>@0-19 </> ");
  EXPECT_EQ(Scan("<a v='&#9;&#x0A;&#13;&lt;&gt;&amp;&apos;&quot;&#xe9;'/>"),
            "<a v=[\t\n\r<>&'\"\xC3\xA9]>@0-55 </> ");
  EXPECT_EQ(Scan("<a v='&#x1F600;' w=\"it's\" x='say \"hi\"'/>"),
            "<a v=[\xF0\x9F\x98\x80] w=[it's] x=[say \"hi\"]>@0-40 </> ");
  EXPECT_EQ(Scan("<a v='1 > 0'/>"), "<a v=[1 > 0]>@0-14 </> ");
}

TEST(XmlScanTest, LeavesOutNamespaceDeclarationsAndPrefixedAttributes) {
  EXPECT_EQ(Scan("<plan xmlns:xsi='urn:x' xsi:noNamespaceSchemaLocation='s' "
                 "xmlns='' xmlnsish='1'/>"),
            "<plan xmlnsish=[1]>@0-81 </> ");
}

TEST(XmlScanTest, SkipsTextCommentsInstructionsAndCdata) {
  EXPECT_EQ(Scan("<!-- c --><?pi x?>\n<a>text &amp; <!-- <b> --><?pi <c>?>"
                 "<![CDATA[<d>]]><e/></a><!-- end -->\n"),
            "<a>@19-22 <e>@70-74 </> </> ");
}

TEST(XmlScanTest, LeavesToXercesWhatItDoesNotRead) {
  for (const char* xml : {
           "\xEF\xBB\xBF<a/>",                             // byte order mark
           "<?xml version='1.0' encoding='latin1'?><a/>",  // another encoding
           "<?xml version='1.1'?><a/>",                    // XML 1.1
           "<!DOCTYPE a><a/>",                             // a DTD
           "<p:a xmlns:p='urn:p'/>",                       // a prefixed element
           "<![CDATA[x]]><a/>",                            // CDATA outside
       }) {
    Scan(xml, ScanStatus::kNotRead);
  }
}

TEST(XmlScanTest, NoticesWhatIsMalformed) {
  Scan(std::string_view(), ScanStatus::kNotRead);  // no data at all
  for (const char* xml : {
           "",                              // no root
           "  \n",                          // no root
           "<a>",                           // not closed
           "<a></b>",                       // mismatched
           "</a>",                          // end without start
           "<a/><b/>",                      // two roots
           "x<a/>",                         // text outside the root
           "<a/>x",                         // text outside the root
           "<a v='1'w='2'/>",               // no space between attributes
           "<a v=1/>",                      // unquoted
           "<a v='1/>",                     // unterminated value
           "<a v='<'/>",                    // '<' in a value
           "<a v='&bogus;'/>",              // an undeclared entity
           "<a v='&#0;'/>",                 // not a character
           "<a v='&#xD800;'/>",             // a surrogate
           "<a v='&#x110000;'/>",           // beyond Unicode
           "<a v='&#12'/>",                 // unterminated reference
           "<a><!-- x </a>",                // unterminated comment
           "<a><?pi x </a>",                // unterminated instruction
           "<a><?xml version='1.0'?></a>",  // a misplaced declaration
           "<?xml version='1.0'",           // unterminated declaration
           "< a/>",                         // no name
           "<a / >",                        // broken empty tag
           "<a",                            // cut short
       }) {
    Scan(xml, ScanStatus::kNotRead);
  }
}

TEST(XmlScanTest, StopsWhenTheHandlerSays) {
  Recorder recorder(/*stop_after=*/2);
  EXPECT_EQ(ScanXml("<a><b/><c/></a>", recorder), ScanStatus::kStopped);
  EXPECT_EQ(recorder.events, "<a>@0-3 <b>@3-7 ");
}

// Every prefix of a plan, and the plan with each byte replaced, ends
// without reading past its buffer (the sanitizer build checks) and
// without more ends than starts.
TEST(XmlScanTest, SurvivesEveryCutAndEveryByteChanged) {
  const std::string xml =
      "<?xml version='1.0'?><plan a='x&amp;y' b=\"&#x41;\">"
      "<!-- c --><g n='1'/><h>t<![CDATA[u]]></h></plan>";
  for (size_t n = 0; n <= xml.size(); ++n) {
    Recorder recorder;
    const ScanStatus status = ScanXml(xml.substr(0, n), recorder);
    EXPECT_EQ(status == ScanStatus::kDone, n == xml.size()) << n;
  }
  for (size_t i = 0; i < xml.size(); ++i) {
    for (char c : std::string("<>/&;'\"=! x")) {
      std::string changed = xml;
      changed[i] = c;
      Recorder recorder;
      (void)ScanXml(changed, recorder);
    }
  }
}

// The scanner must read what it is there for: every plan in the
// repository that the schema accepts, or the fast path would quietly be
// xerces again (and the agreement tests would not test the scanner).
TEST(XmlScanTest, ReadsEveryRepositoryDocumentTheSchemaAccepts) {
  size_t accepted = 0;
  for (const std::string& path : testing::RepositoryXmlFiles()) {
    const std::string xml = testing::ReadFile(testing::SourcePath(path));
    if (!SchemaAccepts(xml, schema::ValidatingOptions())) continue;
    ++accepted;
    Recorder recorder;
    EXPECT_EQ(ScanXml(xml, recorder), ScanStatus::kDone) << path;
  }
  EXPECT_GT(accepted, 50U);
}

// BuildAccepted takes the scanner's path on a plain plan, and the plan
// it builds is the validated one; a document the scanner does not read
// still builds, through xerces.
TEST(XmlScanTest, BuildAcceptedReadsWithTheScannerOrWithXerces) {
  const std::string plan =
      "<plan name=\"p\" format=\"1\">\n"
      "  <goal name=\"Mission\">\n"
      "    <goal name=\"Survey Area\">\n"
      "      <operation>\n"
      "        <lawnmower legs=\"4\" leg-length=\"200\" spacing=\"25\">\n"
      "          <origin x=\"0\" y=\"0\" z=\"3\"/>\n"
      "        </lawnmower>\n"
      "      </operation>\n"
      "    </goal>\n"
      "  </goal>\n"
      "</plan>\n";
  Recorder recorder;
  ASSERT_EQ(ScanXml(plan, recorder), ScanStatus::kDone);
  for (const std::string& xml :
       {plan, "<?xml version='1.0' encoding='ISO-8859-1'?>\n" + plan}) {
    DiagnosticList validated_report;
    DiagnosticList built_report;
    auto validated =
        ParsePlan(xml, "p.xml", schema::ValidatingOptions(), validated_report);
    auto built =
        BuildAccepted(xml, "p.xml", schema::ValidatingOptions(), built_report);
    ASSERT_TRUE(validated.has_value()) << xml;
    ASSERT_TRUE(built.has_value()) << xml;
    EXPECT_EQ(validated_report.items().size(), built_report.items().size());
    EXPECT_EQ(built->goals.size(), validated->goals.size());
    EXPECT_EQ(built->goals.back().loc, validated->goals.back().loc);
  }
}

// The build beside validation gives back the bytes before each start
// tag as the scan reports it (compiler/xml_frontend.cc): the scan must
// never read them again. Here they are overwritten with NULs before each
// event is recorded, and every document in the repository (and the
// attribute normalization cases) must scan as it does untouched.
class Overwriter : public Recorder {
 public:
  explicit Overwriter(std::string& text) : text_(text) {}
  bool StartElement(std::string_view name,
                    std::span<const XmlAttribute> attributes, size_t tag_begin,
                    size_t tag_end) override {
    std::fill(text_.begin() + static_cast<std::ptrdiff_t>(done_),
              text_.begin() + static_cast<std::ptrdiff_t>(tag_begin), '\0');
    done_ = std::max(done_, tag_begin);
    return Recorder::StartElement(name, attributes, tag_begin, tag_end);
  }

 private:
  std::string& text_;
  size_t done_ = 0;
};

TEST(XmlScanTest, NeverReadsBehindTheTagItReported) {
  std::vector<std::string> texts = {
      "<a v=' x&#10;y\r\nz '>\n <b w='&amp;'/><!-- c --><c>t</c>\n</a>\n",
      "<a>" + std::string(5000, ' ') + "<b/>\r\n<b/></a>"};
  for (const std::string& file : testing::RepositoryXmlFiles()) {
    texts.push_back(testing::ReadFile(testing::SourcePath(file)));
  }
  int read = 0;
  for (const std::string& xml : texts) {
    Recorder plain;
    const ScanStatus status = ScanXml(xml, plain);
    std::string overwritten = xml;
    Overwriter overwriter(overwritten);
    EXPECT_EQ(ScanXml(overwritten, overwriter), status) << xml.substr(0, 200);
    EXPECT_EQ(overwriter.events, plain.events) << xml.substr(0, 200);
    if (status == ScanStatus::kDone) ++read;
  }
  EXPECT_GT(read, 20);  // the repository's plans are read, not left
}

}  // namespace
}  // namespace biimaps
