// SPDX-License-Identifier: Apache-2.0
// LoadPlanFileThen's fast path builds the plan without the schema while
// another thread validates, and keeps that build, with what it reported,
// when the schema accepts the document. That is only right if, for every
// document the schema accepts, the build without the schema reports what
// the validating parse reports and builds the same plan. These tests hold
// the builder to it on every plan in the repository and on each of them
// with every attribute respelled the ways the schema normalizes (padding,
// character references, doubled spaces, tabs) or left to its default;
// the front-end fuzzer does the same on what it generates.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "compiler/binary_writer.h"
#include "compiler/input_screen.h"
#include "compiler/xerces_reader.h"
#include "compiler/xml_frontend.h"
#include "compiler/xml_writer.h"
#include "schema/plan_schema.h"
#include "tests/sanitizer/sanitized.h"
#include "tests/schema/schema_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

using ::biimaps::testing::ReadFile;
using ::biimaps::testing::RepositoryXmlFiles;
using ::biimaps::testing::SanitizedStride;
using ::biimaps::testing::SourcePath;
using ::biimaps::testing::Summary;

std::string Loc(SourceLoc loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.column) + " ";
}

// Everything a plan holds: its canonical XML (every name and value), its
// binary encoding and fingerprint, and every source location.
std::string Dump(const Plan& plan) {
  std::string out = WritePlanXml(plan);
  const BinaryWriteResult binary = WriteBinaryPlan(plan);
  out += (binary.ok() ? binary->bytes : binary.status().message()) + "\n" +
         Loc(plan.loc);
  for (const Definition& d : plan.definitions) out += Loc(d.loc);
  for (const WorldVariable& v : plan.variables) out += Loc(v.loc);
  for (const Vehicle& v : plan.fleet) out += Loc(v.loc);
  for (const Goal& g : plan.goals) {
    out += Loc(g.loc) + Loc(g.id_loc) + Loc(g.suppress_loc);
    if (g.operation) out += Loc(g.operation->loc);
  }
  for (const Expr& e : plan.exprs) out += Loc(e.loc);
  if (plan.targets) out += Loc(plan.targets->loc);
  return out;
}

struct Parsed {
  std::optional<Plan> plan;
  std::vector<Diagnostic> diagnostics;
};

Parsed Parse(const std::string& xml, const FrontEndOptions& options) {
  Parsed parsed;
  DiagnosticList list;
  parsed.plan = ParsePlan(xml, "plan.xml", options, list);
  parsed.diagnostics = list.Take();
  return parsed;
}

FrontEndOptions NoSchema() { return FrontEndOptions{}; }

// Every diagnostic with its notes and help.
std::string Report(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) {
    out +=
        Loc(d.loc) + CodeName(d.code) + " " + d.message + " | " + d.help + "\n";
    for (const Note& n : d.notes) out += "  " + Loc(n.loc) + n.message + "\n";
  }
  return out;
}

// The fast path's condition (the schema accepts the document), and what
// must follow from it: the build without the schema reports what the
// validating parse reports and builds the same plan. Returns whether the
// fast path's plan would have been kept (a clean build).
// Both builds are held to it: BuildAccepted (the fast path's, which
// reads with ScanXml) and xerces without the schema (what BuildAccepted
// falls back to).
bool ExpectFastPathAgrees(const std::string& xml, const std::string& what) {
  if (!SchemaAccepts(xml, schema::ValidatingOptions())) return false;
  const Parsed reference = Parse(xml, schema::ValidatingOptions());
  Parsed scanned;
  DiagnosticList list;
  scanned.plan = BuildAccepted(xml, "plan.xml", NoSchema(), list);
  scanned.diagnostics = list.Take();
  const Parsed built = Parse(xml, NoSchema());
  for (const auto& [how, result] :
       {std::pair<const char*, const Parsed*>{"BuildAccepted", &scanned},
        {"xerces without the schema", &built}}) {
    EXPECT_EQ(Report(result->diagnostics), Report(reference.diagnostics))
        << what << " (" << how << ")";
    EXPECT_EQ(result->plan.has_value(), reference.plan.has_value())
        << what << " (" << how << ")";
    if (reference.plan && result->plan) {
      EXPECT_TRUE(Dump(*reference.plan) == Dump(*result->plan))
          << what << ": the plan built by " << how << " differs";
    }
  }
  return scanned.plan.has_value() && scanned.diagnostics.empty();
}

class OverlappedLoadFileTest : public ::testing::TestWithParam<std::string> {};

TEST_P(OverlappedLoadFileTest, PlanBuiltWithoutTheSchemaIsTheValidatedPlan) {
  const std::string xml = ReadFile(SourcePath(GetParam()));
  const bool fast = ExpectFastPathAgrees(xml, GetParam());
  // A file the validating parse accepts without a word must take the
  // fast path, or the fast path is never taken.
  const Parsed reference = Parse(xml, schema::ValidatingOptions());
  if (reference.plan && reference.diagnostics.empty()) {
    EXPECT_TRUE(fast) << GetParam() << " is clean but would not go fast";
  }
}

// The attribute values of a document: where each value starts and ends.
struct AttributeSpan {
  size_t name_begin;  // the attribute's first byte
  size_t value_begin;
  size_t value_end;  // the closing quote
};

std::vector<AttributeSpan> Attributes(const std::string& xml) {
  std::vector<AttributeSpan> spans;
  size_t at = 0;
  while ((at = xml.find("=\"", at)) != std::string::npos) {
    size_t name = at;
    while (name > 0 &&
           (std::isalnum(static_cast<unsigned char>(xml[name - 1])) != 0 ||
            xml[name - 1] == '-')) {
      --name;
    }
    const size_t end = xml.find('"', at + 2);
    if (end == std::string::npos) break;
    // Inside the XML declaration or a comment is not an attribute.
    const size_t open = xml.rfind('<', at);
    if (open != std::string::npos && xml[open + 1] != '?' &&
        xml[open + 1] != '!') {
      spans.push_back({name, at + 2, end});
    }
    at = end + 1;
  }
  return spans;
}

// Spellings of one value that the schema may read as the same value.
std::vector<std::string> Respellings(const std::string& value) {
  std::string doubled;
  for (char c : value)
    doubled += c == ' ' ? std::string("  ") : std::string(1, c);
  std::string tabbed = value;
  std::replace(tabbed.begin(), tabbed.end(), ' ', '\t');
  return {" " + value + " ",
          "&#9;" + value + "&#10;&#13;",
          "\n" + value + "\n",
          "\r\n" + value + "\r",
          "&#x20;" + value + "&#xA;",
          doubled,
          tabbed,
          "&#32;" + value,
          "+" + value};
}

// The files whose attribute values are worth respelling: all but the
// hostile corpus, which is about the parser, not about values.
std::vector<std::string> ValueFiles() {
  std::vector<std::string> files = RepositoryXmlFiles();
  std::erase_if(files, [](const std::string& f) {
    return f.starts_with("tests/data/hostile/");
  });
  return files;
}

class RespelledAttributesTest : public ::testing::TestWithParam<std::string> {};

TEST_P(RespelledAttributesTest, BuildTheValidatedPlan) {
  const std::string xml = ReadFile(SourcePath(GetParam()));
  const bool clean = ExpectFastPathAgrees(xml, GetParam());
  size_t documents = 0;
  size_t fast = 0;
  const std::vector<AttributeSpan> spans = Attributes(xml);
  for (size_t i = 0; i < spans.size();
       i += static_cast<size_t>(SanitizedStride(7))) {
    const AttributeSpan& a = spans[i];
    const std::string value =
        xml.substr(a.value_begin, a.value_end - a.value_begin);
    const std::string what =
        GetParam() + " with '" +
        xml.substr(a.name_begin, a.value_end + 1 - a.name_begin) + "' changed";
    std::vector<std::string> variants;
    for (const std::string& spelling : Respellings(value)) {
      variants.push_back(xml.substr(0, a.value_begin) + spelling +
                         xml.substr(a.value_end));
    }
    // Left out: the schema's default, if it has one, or an error.
    variants.push_back(xml.substr(0, a.name_begin) +
                       xml.substr(a.value_end + 1));
    for (const std::string& doc : variants) {
      ++documents;
      if (ExpectFastPathAgrees(doc, what)) ++fast;
    }
  }
  // Of a clean plan, most respellings are valid too: the test means
  // nothing if none went fast.
  if (clean && documents > 0) {
    EXPECT_GT(fast, documents / 4) << GetParam();
  }
}

std::string ParamName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name;
  for (char c : info.param) {
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(Repository, OverlappedLoadFileTest,
                         ::testing::ValuesIn(RepositoryXmlFiles()), ParamName);
INSTANTIATE_TEST_SUITE_P(Repository, RespelledAttributesTest,
                         ::testing::ValuesIn(ValueFiles()), ParamName);

// LoadPlanFileThen itself: the fast path and the reference path give the
// same diagnostics, in the same order, and the same `then` results, on
// clean plans, plans with lint-style findings, and broken ones.
struct ThenRun {
  std::string report;     // diagnostics, in the order they arrived
  std::string plan;       // Dump of the plan, if any
  int calls = 0;          // how often `then` ran
  std::string then_seen;  // what the last `then` saw
  bool then_ran = false;
  bool given_back = false;  // LoadResult::bytes_given_back
  bool refused = false;     // LoadResult::validator_refused
};

// `between`: FrontEndOptions::between_reads.
ThenRun LoadThen(const std::string& path, uint64_t overlap_min_bytes,
                 std::function<void()> between = {},
                 uint64_t max_file_bytes = FrontEndLimits{}.max_file_bytes) {
  FrontEndOptions options = schema::ValidatingOptions();
  options.overlap_min_bytes = overlap_min_bytes;
  options.between_reads = std::move(between);
  options.limits.max_file_bytes = max_file_bytes;
  DiagnosticList list;
  ThenRun run;
  LoadResult loaded = LoadPlanFileThen(
      path, options, list, [&](const Plan& plan, DiagnosticSink& sink) {
        ++run.calls;
        run.then_seen = std::to_string(plan.goals.size()) + " goals";
        // A finding of `then`'s own, so its routing is checked too.
        sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
            plan.file, plan.loc, "then", run.then_seen));
      });
  run.report = Summary(list.Take());
  if (loaded.plan) run.plan = Dump(*loaded.plan);
  run.then_ran = loaded.then_ran;
  run.given_back = loaded.bytes_given_back;
  run.refused = loaded.validator_refused;
  if (!loaded.status.ok()) run.report += "io: " + loaded.status.message();
  return run;
}

TEST(OverlappedLoadTest, FastAndReferencePathsReportTheSame) {
  int fast_calls = 0;
  for (const std::string& file : RepositoryXmlFiles()) {
    const std::string path = SourcePath(file);
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    const ThenRun overlapped = LoadThen(path, 0);
    EXPECT_EQ(overlapped.report, reference.report) << file;
    EXPECT_TRUE(overlapped.plan == reference.plan) << file;
    EXPECT_EQ(overlapped.then_ran, reference.then_ran) << file;
    EXPECT_EQ(reference.calls, reference.then_ran ? 1 : 0) << file;
    if (overlapped.then_ran) {
      EXPECT_EQ(overlapped.then_seen, reference.then_seen);
    }
    fast_calls += overlapped.calls;
  }
  EXPECT_GT(fast_calls, 20);
}

// A plan of `leaves` waypoint leaves in groups of 50, each after the one
// before it in its group: big enough (about 230 bytes a leaf) for the
// validator to give back pages of the file behind it.
std::string ManyLeavesXml(int leaves) {
  std::string xml =
      "<plan name=\"big\" format=\"1\" id-bits=\"20\">\n  <fleet>\n"
      "    <vehicle name=\"V\" id=\"1\" speed=\"2\"/>\n  </fleet>\n"
      "  <goal name=\"Mission\">\n";
  for (int i = 0; i < leaves; ++i) {
    if (i % 50 == 0) {
      xml += "    <goal name=\"group-" + std::to_string(i / 50) + "\">\n";
    }
    xml += "      <goal name=\"leaf-" + std::to_string(i) + "\">\n";
    if (i % 50 != 0) {
      xml +=
          "        <dependency ref=\"leaf-" + std::to_string(i - 1) + "\"/>\n";
    }
    xml += "        <operation><waypoint><request><coordinate x=\"" +
           std::to_string(i % 97) + "\" y=\"" + std::to_string(i % 89) +
           "\" z=\"5\"/></request></waypoint></operation>\n      </goal>\n";
    if (i % 50 == 49) xml += "    </goal>\n";
  }
  return xml + "  </goal>\n</plan>\n";
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// A plan of megabytes whose build is clean, so the build gives back the
// file's bytes behind its scan while the validator reads its own copy;
// and the same plan with an element the schema rejects at its end: the
// reference must read the file again, not the pages given back (they
// read as zeros), and report what it reports alone. Clean, the kept
// result is the reference's.
TEST(OverlappedLoadTest, PagesGivenBackAreReadAgainWhenTheSchemaRejects) {
  const int leaves = ::biimaps::testing::kSanitized ? 24'000 : 30'000;
  const std::string clean = ManyLeavesXml(leaves);
  ASSERT_GT(clean.size(), size_t{4} << 20);
  std::string late = clean;
  late.insert(late.rfind("<operation>"), "<bogus/>");
  for (const auto& [name, xml] :
       {std::pair{"clean", clean}, std::pair{"late", late}}) {
    const std::string path =
        WriteTemp(std::string("given-back-") + name + ".xml", xml);
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    const ThenRun overlapped = LoadThen(path, 0);
    EXPECT_EQ(overlapped.report, reference.report) << name;
    EXPECT_TRUE(overlapped.plan == reference.plan) << name;
    EXPECT_EQ(overlapped.then_ran, reference.then_ran) << name;
    EXPECT_FALSE(reference.given_back) << name;
#if defined(__linux__)
    // A clean build scans to the end whatever the validator does, so it
    // has passed whole blocks of the file.
    if (std::string(name) == "clean") EXPECT_TRUE(overlapped.given_back);
#endif
  }
  EXPECT_THAT(LoadThen(WriteTemp("given-back-late.xml", late), 0).report,
              HasSubstr("BIM002"));
}

// A big document that the scanner stops reading (kNotRead, here a
// malformed reference) after it has given back blocks of the file: xerces
// cannot read it from the start in memory, so the build is abandoned and
// the reference reads the file again.
TEST(OverlappedLoadTest, ADocumentTheScanCannotReadIsReadAgain) {
  const std::string clean =
      ManyLeavesXml(::biimaps::testing::kSanitized ? 24'000 : 30'000);
  for (const char* broken : {"&bogus;", "&#0;"}) {
    std::string xml = clean;
    const size_t at = xml.rfind("y=\"") + 3;
    xml.insert(at, broken);
    const std::string path = WriteTemp("not-read.xml", xml);
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    const ThenRun overlapped = LoadThen(path, 0);
    EXPECT_EQ(overlapped.report, reference.report) << broken;
    EXPECT_THAT(overlapped.report, HasSubstr("BIM001")) << broken;
    EXPECT_FALSE(overlapped.then_ran);
  }
}

// The file changes between the two reads (written in
// FrontEndOptions::between_reads, after the first read and before the
// second; of these files, all at least overlap_min_bytes, the validator's
// read is the first): the build of the second bytes must never be kept on
// the strength of a verdict on the first. The load gives what the
// reference gives on the file as it is afterwards, from a new read.
TEST(OverlappedLoadTest, AFileChangedBetweenTheTwoReadsIsLoadedAgain) {
  const std::string clean =
      ManyLeavesXml(::biimaps::testing::kSanitized ? 24'000 : 30'000);
  ASSERT_GT(clean.size(), size_t{4} << 20);
  std::string rejected = clean;  // the schema rejects it at its end
  rejected.insert(rejected.rfind("<operation>"), "<bogus/>");
  std::string moved = clean;  // the same length, one coordinate moved
  const size_t digit = moved.rfind("z=\"5\"") + 3;
  moved[digit] = '6';
  std::string small = ManyLeavesXml(20);  // under the 2 MiB of a block
  std::string small_moved = small;
  small_moved[small_moved.rfind("z=\"5\"") + 3] = '7';
  // Well-formed and under one 2 MiB block, so the build is clean and
  // gives nothing back: only the validator's rejection of what it read
  // says the file must be read again.
  const std::string small_clean = ManyLeavesXml(50);
  std::string small_rejected = small_clean;
  small_rejected.insert(small_rejected.rfind("<operation>"), "<bogus/>");
  const struct {
    const char* what;
    const std::string& first;
    const std::string& second;
  } cases[] = {
      {"clean, then rejected", clean, rejected},
      {"rejected, then clean", rejected, clean},
      {"clean, then moved", clean, moved},
      {"moved, then clean", moved, clean},
      {"small, then moved", small, small_moved},
      {"small, then rejected", small_clean, small_rejected},
      {"clean, then cut short", clean, clean.substr(0, clean.size() / 2)},
  };
  for (const auto& c : cases) {
    const std::string path = WriteTemp("changed.xml", c.second);
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    WriteTemp("changed.xml", c.first);
    const ThenRun overlapped =
        LoadThen(path, 0, [&] { WriteTemp("changed.xml", c.second); });
    EXPECT_EQ(overlapped.report, reference.report) << c.what;
    EXPECT_TRUE(overlapped.plan == reference.plan) << c.what;
    EXPECT_EQ(overlapped.then_ran, reference.then_ran) << c.what;
    if (overlapped.then_ran) {
      EXPECT_EQ(overlapped.then_seen, reference.then_seen) << c.what;
    }
  }
  // Unchanged, the build is kept: `then` runs once.
  const std::string path = WriteTemp("changed.xml", moved);
  const ThenRun kept = LoadThen(path, 0, [] {});
  EXPECT_TRUE(kept.then_ran);
  EXPECT_EQ(kept.calls, 1);
  // Moved in place (same length): the first build's `then` ran and was
  // thrown away, and the reference's ran on the new bytes.
  const ThenRun again =
      LoadThen(path, 0, [&] { WriteTemp("changed.xml", clean); });
  EXPECT_EQ(again.calls, 2);
  EXPECT_TRUE(again.then_ran);
  EXPECT_TRUE(again.plan == LoadThen(path, UINT64_MAX).plan);
}

// The same through a pipe, which cannot be read twice: the validator reads
// the load's bytes, which are not given back, and the reference parses
// what was read (the schema error), not an empty second read.
TEST(OverlappedLoadTest, APipeIsReadOnceAndItsBytesKept) {
  std::string late =
      ManyLeavesXml(::biimaps::testing::kSanitized ? 20'000 : 30'000);
  late.insert(late.rfind("<operation>"), "<bogus/>");
  const std::string reference =
      LoadThen(WriteTemp("pipe-reference.xml", late), UINT64_MAX).report;
  const std::string fifo = ::testing::TempDir() + "/plan.fifo";
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { std::ofstream(fifo, std::ios::binary) << late; });
  const ThenRun piped = LoadThen(fifo, 0);
  writer.join();
  std::filesystem::remove(fifo);
  EXPECT_EQ(piped.report, reference);
  EXPECT_THAT(piped.report, HasSubstr("BIM002"));
  EXPECT_FALSE(piped.then_ran);
  EXPECT_FALSE(piped.given_back);
}

TEST(OverlappedLoadTest, UnreadableFileIsAnIoErrorOnBothPaths) {
  const std::string missing = SourcePath("tests/data/no-such-plan.xml");
  EXPECT_EQ(LoadThen(missing, 0).report, LoadThen(missing, UINT64_MAX).report);
  EXPECT_THAT(LoadThen(missing, 0).report, HasSubstr("io: cannot open"));
}

// The validating thread of a file at least overlap_min_bytes long starts
// before the load's read and screens its own first bytes (ValidateFile,
// ScreenHead): what follows holds it to refusing, before xerces reads a
// byte, everything the load's screen (ValidatorReads) refuses, and to the
// same results as the reference in every such case. Its refusal is
// observed by its verdict, kRefused, which only the screen gives: xerces
// itself would call a DOCTYPE kInvalid (startDTD).
TEST(ValidatorScreenTest, ScreenHeadReadsOnlyAByteOrientedPrologThatEnds) {
  const std::string decl = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  const std::string root = "<plan name=\"p\" format=\"1\"/>\n";
  EXPECT_EQ(ScreenHead(decl + "<!-- c -->\n<?pi x?>\n" + root, false),
            HeadScreen::kReads);
  EXPECT_EQ(ScreenHead("\xEF\xBB\xBF" + root, false), HeadScreen::kReads);
  EXPECT_EQ(ScreenHead(root, true), HeadScreen::kReads);
  EXPECT_EQ(
      ScreenHead("<?xml version=\"1.0\" encoding=\"utf-8\"?>" + root, false),
      HeadScreen::kReads);
  // Cut short: more is needed, and at the end of the file it is refused.
  for (const std::string& cut :
       {decl.substr(0, 20), decl + "<!-- c", decl + "  ", decl + "<!-",
        decl + "<", decl + "<pl", std::string("<?")}) {
    EXPECT_EQ(ScreenHead(cut, false), HeadScreen::kMore) << cut;
    EXPECT_EQ(ScreenHead(cut, true), HeadScreen::kRefuses) << cut;
  }
  const std::string refused[] = {
      decl + "<!DOCTYPE plan [<!ENTITY a \"b\">]>\n" + root,
      decl + "<!-- c -->\n<!DOCTYPE plan>\n" + root,
      decl + "<!doctype plan>\n" + root,
      decl + "<![CDATA[x]]>" + root,
      "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>" + root,
      "<?xml version=\"1.0\" encoding=\"UTF-16\"?>" + root,
      std::string("\xFF\xFE<\0?\0x\0m\0l\0", 12),
      std::string("\xFE\xFF\0<\0?\0x\0m\0l", 12),
      std::string("<\0?\0x\0m\0l\0 \0", 12),
      std::string("\0<\0?\0x\0m\0l\0 ", 12),
      std::string("<\0\0\0?\0\0\0x\0\0\0", 12),
      "\x4C\x6F\xA7\x94\x93\x40",  // "<?xml " in EBCDIC
      "plan",
  };
  for (const std::string& head : refused) {
    EXPECT_EQ(ScreenHead(head, false), HeadScreen::kRefuses) << head;
    EXPECT_EQ(ScreenHead(head, true), HeadScreen::kRefuses) << head;
  }
  EXPECT_EQ(ScreenHead(" \n\t ", true), HeadScreen::kRefuses);
  EXPECT_EQ(ScreenHead("", true), HeadScreen::kRefuses);
  EXPECT_EQ(ScreenHead("", false), HeadScreen::kMore);
}

// A DOCTYPE whose internal subset declares entities, before a plan of
// megabytes.
std::string DoctypePlan(int leaves) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!DOCTYPE plan [\n"
         "  <!ENTITY a \"aaaaaaaaaaaaaaaa\">\n"
         "  <!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">\n"
         "  <!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\">\n"
         "]>\n" +
         ManyLeavesXml(leaves);
}

// A plan after a comment of `comment_bytes` in its prolog.
std::string LongPrologPlan(size_t comment_bytes, int leaves) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--" +
         std::string(comment_bytes, 'x') + "-->\n" + ManyLeavesXml(leaves);
}

SchemaVerdict ValidateFileAt(const std::string& path) {
  ByteDigest fed;
  return ValidateFile(path, schema::PlanSchema(),
                      FrontEndLimits{}.max_file_bytes, nullptr, fed);
}

constexpr uint64_t kOverlap = uint64_t{1} << 20;

TEST(ValidatorScreenTest, ValidateFileRefusesADoctypeBeforeXercesReadsIt) {
  const std::string xml = DoctypePlan(6000);
  ASSERT_GE(xml.size(), kOverlap);
  const std::string path = WriteTemp("screen-doctype.xml", xml);
  EXPECT_EQ(ValidateFileAt(path), SchemaVerdict::kRefused);
  // After a prolog of more than the first piece, too.
  const std::string late_path = WriteTemp(
      "screen-late-doctype.xml",
      "<!--" + std::string(kScreenedHeadBytes, '-').replace(0, 1, " ") +
          " -->\n" + xml.substr(xml.find("<!DOCTYPE")));
  EXPECT_EQ(ValidateFileAt(late_path), SchemaVerdict::kRefused);
  // The same plan without it is read and valid.
  const std::string clean_path =
      WriteTemp("screen-clean.xml", ManyLeavesXml(6000));
  EXPECT_EQ(ValidateFileAt(clean_path), SchemaVerdict::kValid);
}

TEST(ValidatorScreenTest, APrologLongerThanTheFirstPieceIsRefused) {
  const std::string under =
      WriteTemp("prolog-under.xml", LongPrologPlan(kScreenedHeadBytes / 2, 50));
  EXPECT_EQ(ValidateFileAt(under), SchemaVerdict::kValid);
  const std::string over =
      WriteTemp("prolog-over.xml", LongPrologPlan(kScreenedHeadBytes, 50));
  EXPECT_EQ(ValidateFileAt(over), SchemaVerdict::kRefused);
}

TEST(ValidatorScreenTest, ADoctypeGetsTheReferenceDiagnostic) {
  const std::string path = WriteTemp("load-doctype.xml", DoctypePlan(6000));
  const ThenRun reference = LoadThen(path, UINT64_MAX);
  EXPECT_EQ(reference.report,
            "2:1: BIM003: a DOCTYPE declaration is not allowed in a plan\n");
  EXPECT_FALSE(reference.refused);
  // With between_reads set, the validator has ended before the load
  // reads: it refused the file itself.
  const ThenRun waited = LoadThen(path, kOverlap, [] {});
  EXPECT_EQ(waited.report, reference.report);
  EXPECT_TRUE(waited.refused);
  EXPECT_EQ(waited.calls, 0);
  // Without, the load's own screen may stop the validator first; the
  // result is the same.
  const ThenRun overlapped = LoadThen(path, kOverlap);
  EXPECT_EQ(overlapped.report, reference.report);
  EXPECT_EQ(overlapped.calls, 0);
}

TEST(ValidatorScreenTest, AFileThatLosesItsDoctypeBetweenTheReads) {
  // The validator reads first: it refuses the DOCTYPE, the load reads the
  // clean plan, and the reference runs on what the file now is.
  const std::string clean = ManyLeavesXml(6000);
  const std::string doctype = DoctypePlan(6000);
  const std::string path = WriteTemp("loses-doctype.xml", clean);
  const ThenRun reference = LoadThen(path, UINT64_MAX);
  WriteTemp("loses-doctype.xml", doctype);
  const ThenRun lost =
      LoadThen(path, kOverlap, [&] { WriteTemp("loses-doctype.xml", clean); });
  EXPECT_TRUE(lost.refused);
  EXPECT_EQ(lost.report, reference.report);
  EXPECT_TRUE(lost.plan == reference.plan);
  EXPECT_TRUE(lost.then_ran);
  // The other way: the validator accepts, the load's screen refuses.
  const ThenRun gained = LoadThen(
      path, kOverlap, [&] { WriteTemp("loses-doctype.xml", doctype); });
  EXPECT_FALSE(gained.refused);
  EXPECT_EQ(gained.report,
            "2:1: BIM003: a DOCTYPE declaration is not allowed in a plan\n");
  EXPECT_EQ(gained.calls, 0);
}

TEST(ValidatorScreenTest, APrologPastTheFirstPieceTakesTheReferencePath) {
  for (const bool waited : {false, true}) {
    const std::string path = WriteTemp("load-long-prolog.xml",
                                       LongPrologPlan(kScreenedHeadBytes, 50));
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    const ThenRun overlapped =
        waited ? LoadThen(path, kOverlap, [] {}) : LoadThen(path, kOverlap);
    EXPECT_EQ(overlapped.report, reference.report);
    EXPECT_TRUE(overlapped.plan == reference.plan);
    EXPECT_TRUE(overlapped.then_ran);
    // The validator refused it without xerces; nothing cancels it before
    // its verdict on a valid plan, so this holds without the wait too.
    EXPECT_TRUE(overlapped.refused);
  }
  // A prolog that ends within it is read, and the build is kept.
  const std::string path = WriteTemp(
      "load-long-prolog.xml", LongPrologPlan(kScreenedHeadBytes / 2, 50));
  const ThenRun kept = LoadThen(path, kOverlap, [] {});
  EXPECT_FALSE(kept.refused);
  EXPECT_TRUE(kept.then_ran);
  EXPECT_EQ(kept.calls, 1);
  EXPECT_EQ(kept.report, LoadThen(path, UINT64_MAX).report);
}

// UTF-16 with a byte order mark, which the load's screen refuses too, and
// without, which only the validator's (by its layout) refuses.
TEST(ValidatorScreenTest, Utf16GoesToTheReference) {
  const std::string utf8 =
      "<?xml version=\"1.0\" encoding=\"UTF-16\"?>\n" + ManyLeavesXml(4000);
  std::string le;
  for (char c : utf8) le += std::string{c, '\0'};
  for (const auto& [what, xml] :
       {std::pair{"with a BOM", "\xFF\xFE" + le}, std::pair{"without", le}}) {
    ASSERT_GE(xml.size(), kOverlap);
    const std::string path = WriteTemp("load-utf16.xml", xml);
    EXPECT_EQ(ValidateFileAt(path), SchemaVerdict::kRefused) << what;
    const ThenRun reference = LoadThen(path, UINT64_MAX);
    const ThenRun waited = LoadThen(path, kOverlap, [] {});
    EXPECT_TRUE(waited.refused) << what;
    EXPECT_EQ(waited.report, reference.report) << what;
    EXPECT_TRUE(waited.plan == reference.plan) << what;
    EXPECT_EQ(waited.then_ran, reference.then_ran) << what;
    const ThenRun overlapped = LoadThen(path, kOverlap);
    EXPECT_EQ(overlapped.report, reference.report) << what;
    EXPECT_TRUE(overlapped.plan == reference.plan) << what;
  }
}

// The validator has read the file (between_reads waits for it) when the
// load's read fails or finds the file too large: the load returns what
// the reference returns on the file as it then is.
TEST(ValidatorScreenTest, AReadThatFailsAfterTheValidatorsIsTheReference) {
  const std::string clean = ManyLeavesXml(6000);
  const std::string path = WriteTemp("vanishing.xml", clean);
  const ThenRun gone =
      LoadThen(path, kOverlap, [&] { std::filesystem::remove(path); });
  EXPECT_EQ(gone.report, LoadThen(path, UINT64_MAX).report);
  EXPECT_THAT(gone.report, HasSubstr("io: cannot open"));
  // Replaced by a directory.
  const std::string dir = WriteTemp("vanishing-dir.xml", clean);
  const ThenRun directory = LoadThen(dir, kOverlap, [&] {
    std::filesystem::remove(dir);
    std::filesystem::create_directory(dir);
  });
  EXPECT_EQ(directory.report, LoadThen(dir, UINT64_MAX).report);
  EXPECT_THAT(directory.report, HasSubstr("io: cannot"));
  std::filesystem::remove(dir);
}

TEST(ValidatorScreenTest, AFileThatGrowsPastTheLimitIsRefusedByTheLoad) {
  const std::string clean = ManyLeavesXml(6000);
  const uint64_t max = clean.size() + 10;
  const std::string grown = clean + std::string(100, '\n');
  const std::string path = WriteTemp("growing.xml", grown);
  const ThenRun reference = LoadThen(path, UINT64_MAX, {}, max);
  EXPECT_THAT(reference.report, HasSubstr("BIM004"));
  // Too large by stat: the validator does not start.
  EXPECT_EQ(LoadThen(path, kOverlap, {}, max).report, reference.report);
  // Within the limit when the validator starts, past it at the load's
  // read.
  WriteTemp("growing.xml", clean);
  const ThenRun grew = LoadThen(
      path, kOverlap, [&] { WriteTemp("growing.xml", grown); }, max);
  EXPECT_EQ(grew.report, reference.report);
  EXPECT_EQ(grew.calls, 0);
  EXPECT_FALSE(grew.then_ran);
}

TEST(OverlappedLoadTest, SchemaAcceptsOnlyWhatValidates) {
  const std::string clean = ReadFile(SourcePath("plans/loch-earn.xml"));
  EXPECT_TRUE(SchemaAccepts(clean, schema::ValidatingOptions()));
  EXPECT_FALSE(SchemaAccepts(clean, NoSchema()));
  std::string bad = clean;
  bad.insert(bad.find("<goal"), "<bogus/>");
  EXPECT_FALSE(SchemaAccepts(bad, schema::ValidatingOptions()));
  EXPECT_FALSE(SchemaAccepts("", schema::ValidatingOptions()));
  EXPECT_FALSE(
      SchemaAccepts("<!DOCTYPE plan>" + clean.substr(clean.find("<plan")),
                    schema::ValidatingOptions()));
  EXPECT_FALSE(SchemaAccepts(clean.substr(0, clean.size() / 2),
                             schema::ValidatingOptions()));
}

}  // namespace
}  // namespace biimaps
