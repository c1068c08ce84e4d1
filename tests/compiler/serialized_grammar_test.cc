// SPDX-License-Identifier: Apache-2.0
// The plan schema's grammar serialised at build time (schema::
// PlanGrammar, SerializeGrammar in compiler/xerces_reader.h): start-up
// reads it instead of parsing the XSD, and must report exactly what the
// parsed grammar reports; a blob made from another XSD text, or damaged,
// is never used, and the XSD is parsed instead.
//
// The grammar cache keeps one entry per schema text, made by the first
// parse that names it, so every test here names texts of its own: the
// embedded XSD followed by a different number of newlines (which XML
// allows after the root element, and which change nothing else).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/byte_hash.h"
#include "compiler/diagnostic.h"
#include "compiler/xerces_reader.h"
#include "compiler/xml_frontend.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

using Blob = std::vector<unsigned char>;
using ::biimaps::testing::ReadFile;
using ::biimaps::testing::RepositoryXmlFiles;
using ::biimaps::testing::SourcePath;

// The embedded XSD with `newlines` newlines after it: a schema text of its
// own for the grammar cache, with the same grammar.
const std::string& Variant(size_t newlines) {
  static auto* variants = new std::vector<std::string>();
  while (variants->size() <= newlines) {
    variants->push_back(std::string(schema::PlanSchema()) +
                        std::string(variants->size(), '\n'));
  }
  return (*variants)[newlines];
}

FrontEndOptions Options(std::string_view xsd,
                        std::span<const unsigned char> grammar) {
  FrontEndOptions options;
  options.schema_xsd = xsd;
  options.schema_grammar = grammar;
  return options;
}

// Everything a parse reported, notes and help included, and whether it
// built a plan.
std::string Report(std::string_view xml, const FrontEndOptions& options) {
  DiagnosticList list;
  const bool built = ParsePlan(xml, "plan.xml", options, list).has_value();
  std::string text = built ? "built\n" : "not built\n";
  for (const Diagnostic& d : list.items()) {
    text += fmt::format("{}:{}:{}: {}: {} [{}] help={}\n", d.file, d.loc.line,
                        d.loc.column, SeverityName(d.severity), d.message,
                        CodeName(d.code), d.help);
    for (const Note& n : d.notes) {
      text += fmt::format("  note {}:{}:{}: {}\n", n.file, n.loc.line,
                          n.loc.column, n.message);
    }
  }
  return text;
}

// A plan with schema errors of several kinds: what a fallback must still
// report exactly.
constexpr std::string_view kInvalidPlan =
    "<plan name=\"t\" format=\"1\">\n"
    "  <goal name=\"root\" priority=\"11\">\n"
    "    <goal name=\"a\"><operation><surface/></operation><bogus/></goal>\n"
    "    <goal name=\"b\" colour=\"red\"><operation><surface/></operation>"
    "</goal>\n"
    "  </goal>\n"
    "</plan>\n";

// What the parsed grammar (of a text no blob is given for) reports.
const std::string& ParsedReport(std::string_view xml) {
  static auto* reports = new std::vector<std::pair<std::string, std::string>>();
  for (const auto& [text, report] : *reports) {
    if (text == xml) return report;
  }
  EXPECT_EQ(CachedGrammarOrigin(Variant(1), {}), GrammarOrigin::kParsed);
  reports->emplace_back(std::string(xml), Report(xml, Options(Variant(1), {})));
  return reports->back().second;
}

// `blob` with its payload digest made again to fit the payload it now has:
// damage that only xerces-c itself can notice.
void Reseal(Blob& blob) {
  constexpr size_t kMagic = 8;
  constexpr size_t kHeader = kMagic + 4 * 8;
  ASSERT_GE(blob.size(), kHeader);
  ByteHasher hasher;
  hasher.Update(blob.data() + kHeader, blob.size() - kHeader);
  const ByteDigest digest = hasher.Digest();
  std::memcpy(blob.data() + kMagic + 16, &digest.length, 8);
  std::memcpy(blob.data() + kMagic + 24, &digest.hash, 8);
}

TEST(SerializedGrammarTest, EmbeddedGrammarIsWhatSerialisingGivesNow) {
  // Made by another process (the build's), so a grammar that depended on
  // where things lay in memory would differ here.
  const std::span<const unsigned char> embedded = schema::PlanGrammar();
  ASSERT_FALSE(embedded.empty());
  std::optional<Blob> now = SerializeGrammar(schema::PlanSchema());
  ASSERT_TRUE(now.has_value());
  EXPECT_TRUE(
      std::equal(embedded.begin(), embedded.end(), now->begin(), now->end()));
  std::optional<Blob> again = SerializeGrammar(schema::PlanSchema());
  ASSERT_TRUE(again.has_value());
  EXPECT_EQ(*again, *now);
}

TEST(SerializedGrammarTest, ValidatingOptionsReadTheEmbeddedGrammar) {
  const FrontEndOptions options = schema::ValidatingOptions();
  EXPECT_EQ(options.schema_grammar.data(), schema::PlanGrammar().data());
  EXPECT_EQ(CachedGrammarOrigin(options.schema_xsd, options.schema_grammar),
            GrammarOrigin::kDeserialized);
}

TEST(SerializedGrammarTest, SchemaThatDoesNotLoadHasNoGrammar) {
  EXPECT_FALSE(SerializeGrammar("<xs:schema").has_value());
}

// Every plan and every test document, through the reference parse and the
// validator alone: the same report and the same verdict from either
// grammar.
TEST(SerializedGrammarTest, BothGrammarsReportTheSameOnEveryDocument) {
  const FrontEndOptions read = schema::ValidatingOptions();
  const FrontEndOptions parsed = Options(Variant(1), {});
  ASSERT_EQ(CachedGrammarOrigin(read.schema_xsd, read.schema_grammar),
            GrammarOrigin::kDeserialized);
  ASSERT_EQ(CachedGrammarOrigin(parsed.schema_xsd, {}), GrammarOrigin::kParsed);
  size_t valid = 0;
  size_t invalid = 0;
  const std::vector<std::string> files = RepositoryXmlFiles();
  ASSERT_GT(files.size(), 100u);
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const std::string xml = ReadFile(SourcePath(file));
    EXPECT_EQ(Report(xml, read), Report(xml, parsed));
    const bool accepted = SchemaAccepts(xml, read);
    EXPECT_EQ(accepted, SchemaAccepts(xml, parsed));
    ++(accepted ? valid : invalid);
  }
  // Both verdicts were put to the test.
  EXPECT_GT(valid, 10u);
  EXPECT_GT(invalid, 10u);
}

TEST(SerializedGrammarTest, ValidatorBesideTheBuildReadsTheGrammarToo) {
  // LoadPlanFileThen's validating thread reads the file itself
  // (ValidateFile): valid and invalid plans, as the reference reports.
  FrontEndOptions read = schema::ValidatingOptions();
  read.overlap_min_bytes = 0;
  FrontEndOptions parsed = Options(Variant(1), {});
  parsed.overlap_min_bytes = 0;
  for (const char* file :
       {"plans/loch-earn.xml", "plans/mcm-4auv.xml",
        "tests/data/frontend/bim002-priority-out-of-range.xml"}) {
    SCOPED_TRACE(file);
    std::vector<std::string> reports;
    for (const FrontEndOptions* options : {&read, &parsed}) {
      DiagnosticList list;
      LoadResult result = LoadPlanFileThen(SourcePath(file), *options, list,
                                           [](const Plan&, DiagnosticSink&) {});
      std::string text = result.plan ? "built\n" : "not built\n";
      for (const Diagnostic& d : list.items()) {
        text += fmt::format("{}:{}: {}\n", d.loc.line, d.loc.column, d.message);
      }
      reports.push_back(text);
    }
    EXPECT_EQ(reports[0], reports[1]);
  }
}

TEST(SerializedGrammarTest, GrammarOfAnotherSchemaTextIsNotUsed) {
  // A schema whose root element is not <plan>: its grammar rejects every
  // plan, so a plan that validates shows it was not used.
  std::string other(schema::PlanSchema());
  const size_t at = other.find("<xs:element name=\"plan\">");
  ASSERT_NE(at, std::string::npos);
  other.replace(at, 24, "<xs:element name=\"nalp\">");
  std::optional<Blob> blob = SerializeGrammar(other);
  ASSERT_TRUE(blob.has_value());
  const std::string plan = ReadFile(SourcePath("plans/loch-earn.xml"));

  // Given with its own text it is read, and rejects the plan.
  EXPECT_EQ(CachedGrammarOrigin(other, *blob), GrammarOrigin::kDeserialized);
  EXPECT_FALSE(SchemaAccepts(plan, Options(other, *blob)));

  // Given with the plan schema's text, it is not.
  EXPECT_EQ(CachedGrammarOrigin(Variant(2), *blob), GrammarOrigin::kParsed);
  EXPECT_TRUE(SchemaAccepts(plan, Options(Variant(2), *blob)));
  EXPECT_EQ(Report(plan, Options(Variant(2), *blob)), ParsedReport(plan));
}

TEST(SerializedGrammarTest, DamagedGrammarFallsBackToParsing) {
  // One byte of the payload changed, or its end cut off, in the blob of
  // this very text: its digest no longer fits.
  for (size_t newlines : {3, 4}) {
    const std::string& xsd = Variant(newlines);
    std::optional<Blob> blob = SerializeGrammar(xsd);
    ASSERT_TRUE(blob.has_value());
    ASSERT_GT(blob->size(), 1000u);
    if (newlines == 3) {
      (*blob)[blob->size() / 2] ^= 0x40;
    } else {
      blob->resize(blob->size() - 100);
    }
    EXPECT_EQ(CachedGrammarOrigin(xsd, *blob), GrammarOrigin::kParsed);
    EXPECT_EQ(Report(kInvalidPlan, Options(xsd, *blob)),
              ParsedReport(kInvalidPlan));
  }
}

TEST(SerializedGrammarTest, PayloadThatXercesCannotReadFallsBackToParsing) {
  // A cut payload with a digest that fits it: xerces-c runs out of bytes
  // and throws, and the XSD is parsed.
  const std::string& xsd = Variant(5);
  std::optional<Blob> blob = SerializeGrammar(xsd);
  ASSERT_TRUE(blob.has_value());
  blob->resize(blob->size() / 2);
  Reseal(*blob);
  EXPECT_EQ(CachedGrammarOrigin(xsd, *blob), GrammarOrigin::kParsed);
  EXPECT_EQ(Report(kInvalidPlan, Options(xsd, *blob)),
            ParsedReport(kInvalidPlan));
}

TEST(SerializedGrammarTest, ResealedWholeBlobIsRead) {
  // Reseal's counterpart: on an undamaged blob it changes nothing, so the
  // test above fails for the cut alone.
  const std::string& xsd = Variant(6);
  std::optional<Blob> blob = SerializeGrammar(xsd);
  ASSERT_TRUE(blob.has_value());
  Reseal(*blob);
  EXPECT_EQ(CachedGrammarOrigin(xsd, *blob), GrammarOrigin::kDeserialized);
  EXPECT_EQ(Report(kInvalidPlan, Options(xsd, *blob)),
            ParsedReport(kInvalidPlan));
}

}  // namespace
}  // namespace biimaps
