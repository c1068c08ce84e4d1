// SPDX-License-Identifier: Apache-2.0
// Round trips over the whole corpus: every plan in plans/ and tests/data
// that lints clean compiles deterministically, reads back, decompiles to
// XML that lints clean, and recompiles to the same bytes, named and
// stripped alike.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <random>
#include <set>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/bit_stream.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"
#include "tests/compiler/binary_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

using testing::LoadCleanPlan;
using testing::ParseCleanPlan;
using testing::RepositoryXmlFiles;

// XML -> bpl -> XML -> bpl: identical bytes, and the XML is a fixed point.
void CheckRoundTrip(const Plan& plan, bool strip) {
  BinaryWriteResult first = WriteBinaryPlan(plan, {.strip_names = strip});
  ASSERT_TRUE(first.ok()) << first.status().message();
  EXPECT_EQ(first->fingerprint, PlanFingerprint(plan));

  DiagnosticList read_diags;
  std::optional<Plan> read = ReadBinaryPlan(first->bytes, "x.bpl", read_diags);
  ASSERT_TRUE(read) << (read_diags.items().empty()
                            ? ""
                            : read_diags.items()[0].message);
  EXPECT_TRUE(read_diags.items().empty());
  EXPECT_EQ(PlanFingerprint(*read), first->fingerprint);

  std::string xml = WritePlanXml(*read);
  // Streamed, the same bytes (decompile writes them so).
  std::string streamed;
  WritePlanXml(*read, {}, [&streamed](std::string_view piece) {
    EXPECT_FALSE(piece.empty());
    streamed += piece;
  });
  EXPECT_EQ(streamed, xml);
  DiagnosticList parse_diags;
  std::optional<Plan> reparsed = ParseCleanPlan(xml, parse_diags);
  ASSERT_TRUE(reparsed) << xml << "\n"
                        << (parse_diags.items().empty()
                                ? ""
                                : parse_diags.items()[0].message);
  BinaryWriteResult second = WriteBinaryPlan(*reparsed, {.strip_names = strip});
  ASSERT_TRUE(second.ok()) << second.status().message();
  EXPECT_EQ(second->bytes, first->bytes) << xml;
  EXPECT_EQ(WritePlanXml(*reparsed), xml);
}

TEST(BinaryRoundTrip, EveryCleanPlanInTheCorpus) {
  int clean = 0;
  for (const std::string& path : RepositoryXmlFiles()) {
    std::optional<Plan> plan = LoadCleanPlan(path);
    if (!plan) continue;
    ++clean;
    SCOPED_TRACE(path);
    CheckRoundTrip(*plan, false);
    CheckRoundTrip(*plan, true);
  }
  // plans/ alone holds four example plans that lint clean.
  EXPECT_GE(clean, 4);
  std::printf("round-tripped %d clean plans\n", clean);
}

TEST(BinaryRoundTrip, CompilingTwiceGivesIdenticalBytes) {
  for (const std::string& path : RepositoryXmlFiles()) {
    std::optional<Plan> a = LoadCleanPlan(path);
    std::optional<Plan> b = LoadCleanPlan(path);
    if (!a) continue;
    SCOPED_TRACE(path);
    EXPECT_EQ(WriteBinaryPlan(*a)->bytes, WriteBinaryPlan(*b)->bytes);
    EXPECT_EQ(WriteBinaryPlan(*a, {.strip_names = true})->bytes,
              WriteBinaryPlan(*b, {.strip_names = true})->bytes);
  }
}

TEST(BinaryRoundTrip, StrippedAndNamedCarryTheSameFingerprint) {
  for (const std::string& path : RepositoryXmlFiles()) {
    std::optional<Plan> plan = LoadCleanPlan(path);
    if (!plan) continue;
    SCOPED_TRACE(path);
    BinaryWriteResult named = WriteBinaryPlan(*plan);
    BinaryWriteResult stripped = WriteBinaryPlan(*plan, {.strip_names = true});
    EXPECT_EQ(named->fingerprint, stripped->fingerprint);
    EXPECT_LT(stripped->bytes.size(), named->bytes.size());
    DiagnosticList list;
    BinaryInfo a;
    BinaryInfo b;
    ASSERT_TRUE(ReadBinaryPlan(named->bytes, "n.bpl", list, &a));
    ASSERT_TRUE(ReadBinaryPlan(stripped->bytes, "s.bpl", list, &b));
    EXPECT_EQ(a.fingerprint, b.fingerprint);
    EXPECT_TRUE(a.has_names);
    EXPECT_FALSE(b.has_names);
  }
}

// Names and strings with XML's special characters and non-ASCII text come
// back through decompile unchanged.
TEST(BinaryRoundTrip, MarkupCharactersAndUnicodeInStrings) {
  const std::string xml = R"(<plan name="A &amp; B &lt;test&gt;" format="1">
  <world><variable name="d&quot;epth" type="number" source="m&apos;s"/></world>
  <goal name="Mission &#233;t&#233;">
    <goal name="Leg &lt;1&gt;"><operation><action type="sample &amp; store" duration="5">
      <param name="n" value="  spaced  &amp; &#x263a;"/></action></operation></goal>
    <goal name="Back">
      <dependency ref="Leg &lt;1&gt;"/>
      <constraint><var name="d&quot;epth" op="lt" value="-1e-7"/></constraint>
      <condition><message type="ok &amp; done" source="cad"/></condition>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>
)";
  DiagnosticList list;
  std::optional<Plan> plan = ParseCleanPlan(xml, list);
  ASSERT_TRUE(plan) << (list.items().empty() ? "" : list.items()[0].message);
  EXPECT_EQ(plan->goals[0].name, "Mission \u00e9t\u00e9");
  CheckRoundTrip(*plan, false);
  CheckRoundTrip(*plan, true);
}

// The XML writer writes every kind of compiler/operations.def under its
// element name.
TEST(XmlWriter, OperationElementsMatchOpKindName) {
  std::optional<Plan> plan = LoadCleanPlan("tests/data/binary/small.xml");
  ASSERT_TRUE(plan);
  for (OpKind kind : kOpKinds) {
    Plan p = *plan;
    Operation op;
    op.kind = kind;
    p.goals[3].operation = op;
    std::string xml = WritePlanXml(p);
    EXPECT_THAT(xml, HasSubstr("<" + std::string(OpKindName(op.kind))))
        << OpKindName(kind);
  }
}

// Values the format cannot hold are refused with a reason, never
// written into a binary the reader would then refuse.
TEST(BinaryWriter, RefusesWhatTheFormatCannotHold) {
  std::optional<Plan> base = LoadCleanPlan("tests/data/binary/small.xml");
  ASSERT_TRUE(base);
  auto error_of = [&](auto edit) {
    Plan plan = *base;
    edit(plan);
    BinaryWriteResult r = WriteBinaryPlan(plan);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.status().code(), StatusCode::kEncodeError);
    return r.status().message();
  };
  EXPECT_EQ(
      error_of([](Plan& p) { p.goals[1].name = "Sur\tvey"; }),
      "the name 'Sur\tvey' is blank, too long, or holds a control character");
  EXPECT_EQ(error_of([](Plan& p) { p.variables[0].source = "leak\ndetector"; }),
            "'leak\ndetector' holds a control character or invalid UTF-8");
  EXPECT_EQ(error_of([](Plan& p) { p.goals[2].priority = 11; }),
            "goal 'Return' has priority 11 outside 1..10");
  EXPECT_EQ(error_of([](Plan& p) {
              p.goals[1].explicit_id = true;
              p.goals[1].id = 300;
            }),
            "the plan needs 309 ids but id-bits=8 allows 256");
  EXPECT_EQ(error_of([](Plan& p) {
              p.exprs[p.goals[2].dependencies[0]].goal = kNone;
            }),
            "unresolved reference to a goal");
  EXPECT_EQ(error_of([](Plan& p) {
              p.goals[1].operation->mutable_extra().enable = "012";
            }),
            "a lawnmower operation cannot hold field 5");
  EXPECT_EQ(error_of([](Plan& p) {
              p.goals[2].operation->mutable_extra().enable = "012";
            }),
            "enable '012' is not 1 to 16 of '0' and '1'");
}

// The number pool is canonical whatever order the numbers are used in:
// ascending bit-pattern order, no duplicates. Thousands of numbers, so the
// writer's table grows.
TEST(BinaryWriter, NumberPoolIsSortedAndDistinct) {
  std::optional<Plan> base = LoadCleanPlan("tests/data/binary/small.xml");
  ASSERT_TRUE(base);
  Plan plan = *base;
  std::mt19937 rng(11);
  std::set<uint64_t> used;
  for (int i = 0; i < 6000; ++i) {
    Definition d;
    d.name = "n" + std::to_string(i);
    const int k = static_cast<int>(rng() % 4000) - 2000;
    d.number = i % 3 == 0 ? k / 4.0 : k * 0.1;  // exact in float32, or not
    used.insert(std::bit_cast<uint64_t>(d.number));
    plan.definitions.push_back(d);
  }
  BinaryWriteResult r = WriteBinaryPlan(plan);
  ASSERT_TRUE(r.ok()) << r.status().message();
  DiagnosticList list;
  std::optional<BinaryInfo> info = ReadBinaryInfo(r->bytes, "n.bpl", list);
  ASSERT_TRUE(info);
  const BinarySection* numbers = nullptr;
  for (const BinarySection& s : info->sections) {
    if (s.tag == static_cast<uint8_t>(bpl::Tag::kNumbers)) numbers = &s;
  }
  ASSERT_NE(numbers, nullptr);
  // Version 2's pool (docs/binary-format.md, "4: numbers"): a count,
  // then entries that continue the previous decimal, start a decimal, or
  // hold 64 raw bits.
  BitReader in(
      std::string_view(r->bytes).substr(numbers->offset, numbers->size));
  const uint64_t n = in.ReadVarint();
  std::vector<uint64_t> pool;
  std::optional<bpl::Decimal> prev;
  int continued = 0;
  for (uint64_t i = 0; i < n && in.ok(); ++i) {
    if (in.ReadBool()) {
      ASSERT_TRUE(prev);
      prev->mantissa += in.ReadExpGolomb(60) + 1;
      ++continued;
    } else if (in.ReadBool()) {
      prev.emplace();
      prev->negative = in.ReadBool();
      prev->exponent = static_cast<int32_t>(in.ReadSignedExpGolomb(12));
      prev->mantissa = in.ReadExpGolomb(60);
    } else {
      pool.push_back(in.ReadLittleEndian(8));
      prev.reset();
      continue;
    }
    std::optional<double> v = bpl::FromDecimal(*prev);
    ASSERT_TRUE(v);
    pool.push_back(std::bit_cast<uint64_t>(*v));
  }
  in.AlignZero();
  ASSERT_TRUE(in.ok());
  EXPECT_TRUE(in.at_end());
  EXPECT_GT(n, 2000u);
  EXPECT_GT(continued, 1000);  // most entries cost a few bits
  for (size_t i = 1; i < pool.size(); ++i) {
    EXPECT_LT(pool[i - 1], pool[i]) << "at " << i;
  }
  std::set<uint64_t> in_pool(pool.begin(), pool.end());
  EXPECT_EQ(in_pool.size(), pool.size());
  for (uint64_t bits : used) EXPECT_TRUE(in_pool.count(bits)) << bits;
  std::optional<Plan> read = ReadBinaryPlan(r->bytes, "n.bpl", list);
  ASSERT_TRUE(read);
  ASSERT_EQ(read->definitions.size(), plan.definitions.size());
  for (size_t i = 0; i < plan.definitions.size(); ++i) {
    EXPECT_EQ(std::bit_cast<uint64_t>(read->definitions[i].number),
              std::bit_cast<uint64_t>(plan.definitions[i].number));
  }
}

// The size goal of docs/design.md, "Binary plans": the stripped binary of the
// Loch Earn plan is at most half its XML under gzip -9 (docs/binary-format.md
// lists every plan).
TEST(BinarySize, LochEarnStrippedIsAtMostHalfOfGzip9) {
  FILE* pipe = popen("gzip -9 -c plans/loch-earn.xml 2>/dev/null | wc -c", "r");
  ASSERT_NE(pipe, nullptr);
  long gzip_bytes = 0;
  if (std::fscanf(pipe, "%ld", &gzip_bytes) != 1) gzip_bytes = 0;
  pclose(pipe);
  if (gzip_bytes == 0) {
    GTEST_SKIP() << "gzip is not available";
  }
  std::optional<Plan> plan = LoadCleanPlan("plans/loch-earn.xml");
  ASSERT_TRUE(plan);
  BinaryWriteResult stripped = WriteBinaryPlan(*plan, {.strip_names = true});
  ASSERT_TRUE(stripped.ok());
  std::printf("loch-earn: stripped %zu bytes, gzip -9 %ld bytes, ratio %.2f\n",
              stripped->bytes.size(), gzip_bytes,
              static_cast<double>(stripped->bytes.size()) /
                  static_cast<double>(gzip_bytes));
  EXPECT_LE(2 * static_cast<long>(stripped->bytes.size()), gzip_bytes);
}

// Each version is never larger than the one before, named or stripped,
// for every example plan (the georeferenced one included: its metres
// converted from lat/lon have long decimals and go to the pool as raw
// bits), and every version reads back, as itself, to the same fingerprint.
TEST(BinarySize, EachVersionIsNoLargerThanTheOneBefore) {
  for (const char* path :
       {"plans/figure2-waypoint.xml", "plans/harbour-inspection.xml",
        "plans/loch-earn.xml", "plans/loch-earn-geo.xml", "plans/mcm-4auv.xml",
        "plans/minefield-crossing.xml", "tests/data/binary/small.xml",
        "tests/data/binary/modelled.xml"}) {
    std::optional<Plan> plan = LoadCleanPlan(path);
    ASSERT_TRUE(plan) << path;
    for (bool strip : {false, true}) {
      size_t previous = SIZE_MAX;
      uint64_t fingerprint = 0;
      for (uint16_t version = 1; version <= bpl::kVersion; ++version) {
        SCOPED_TRACE(fmt::format("{} v{} strip {}", path, version, strip));
        BinaryWriteResult w = internal::WriteBinaryPlanVersion(
            *plan, {.strip_names = strip}, version);
        ASSERT_TRUE(w.ok());
        EXPECT_LE(w->bytes.size(), previous);
        previous = w->bytes.size();
        DiagnosticList list;
        BinaryInfo info;
        ASSERT_TRUE(ReadBinaryPlan(w->bytes, "v.bpl", list, &info));
        EXPECT_EQ(info.version, version);
        if (version > 1) EXPECT_EQ(info.fingerprint, fingerprint);
        fingerprint = info.fingerprint;
      }
    }
  }
}

// A default condition is a flag, not an expression (compiler/plan.h,
// HasDefaultCondition): it stays one through the binary, is left out of
// the decompiled XML, and hashes as the condition written out.
TEST(BinaryRoundTrip, DefaultConditionsStayImplicit) {
  const std::string body =
      "<goal name=\"a\"><operation><surface/></operation></goal>"
      "<goal name=\"f\" floating=\"true\"><constraint><var "
      "name=\"leak\" op=\"eq\" value=\"true\"/></constraint><operation>"
      "<surface/></operation></goal>";
  const std::string world =
      "<world><variable name=\"leak\" type=\"bool\" initial=\"false\" "
      "source=\"sensors\"/></world>";
  DiagnosticList diags;
  std::optional<Plan> plan =
      ParseCleanPlan("<plan name=\"P\" format=\"1\">" + world +
                         "<goal name=\"r\">" + body + "</goal></plan>",
                     diags);
  ASSERT_TRUE(plan) << (diags.items().empty() ? "" : diags.items()[0].message);
  ASSERT_EQ(plan->exprs.size(), 1u);  // the constraint, no default
  BinaryWriteResult bpl = WriteBinaryPlan(*plan, {});
  ASSERT_TRUE(bpl.ok()) << bpl.status().message();
  DiagnosticList read_diags;
  std::optional<Plan> read = ReadBinaryPlan(bpl->bytes, "x.bpl", read_diags);
  ASSERT_TRUE(read);
  EXPECT_EQ(read->exprs.size(), 1u);
  EXPECT_TRUE(HasDefaultCondition(read->goals[0]));
  EXPECT_TRUE(HasDefaultCondition(read->goals[1]));
  EXPECT_FALSE(HasDefaultCondition(read->goals[2]));
  const std::string xml = WritePlanXml(*read);
  EXPECT_THAT(xml, ::testing::Not(HasSubstr("<condition")));

  // The same plan with the defaults written: another plan text, the same
  // plan (fingerprint), but written conditions, so other bytes.
  std::optional<Plan> written = ParseCleanPlan(
      "<plan name=\"P\" format=\"1\">" + world +
          "<goal name=\"r\"><condition><and><completed ref=\"a\"/></and>"
          "</condition><goal name=\"a\"><condition><completed "
          "ref=\"this\"/></condition><operation><surface/></operation>"
          "</goal>" +
          body.substr(body.find("<goal name=\"f\"")) + "</goal></plan>",
      diags);
  ASSERT_TRUE(written) << (diags.items().empty() ? ""
                                                 : diags.items()[0].message);
  EXPECT_EQ(PlanFingerprint(*written), PlanFingerprint(*plan));
  BinaryWriteResult written_bpl = WriteBinaryPlan(*written, {});
  ASSERT_TRUE(written_bpl.ok());
  EXPECT_NE(written_bpl->bytes, bpl->bytes);
  EXPECT_THAT(WritePlanXml(*written), HasSubstr("<condition"));
}

}  // namespace
}  // namespace biimaps
