// Round trips over the whole corpus: every plan in plans/ and tests/data
// that lints clean compiles deterministically, reads back, decompiles to
// XML that lints clean, and recompiles to the same bytes, named and
// stripped alike.
#include <gtest/gtest.h>

#include <cstdio>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"
#include "tests/compiler/binary_test_util.h"

namespace biimaps {
namespace {

using testing::CorpusFiles;
using testing::LoadCleanPlan;
using testing::ParseCleanPlan;

// XML -> bpl -> XML -> bpl: identical bytes, and the XML is a fixed point.
void CheckRoundTrip(const Plan& plan, bool strip) {
  BinaryWriteResult first = WriteBinaryPlan(plan, {.strip_names = strip});
  ASSERT_TRUE(first.ok()) << first.error;
  EXPECT_EQ(first.fingerprint, PlanFingerprint(plan));

  DiagnosticList read_diags;
  std::optional<Plan> read = ReadBinaryPlan(first.bytes, "x.bpl", read_diags);
  ASSERT_TRUE(read) << (read_diags.items().empty() ? "" : read_diags.items()[0].message);
  EXPECT_TRUE(read_diags.items().empty());
  EXPECT_EQ(PlanFingerprint(*read), first.fingerprint);

  std::string xml = WritePlanXml(*read);
  DiagnosticList parse_diags;
  std::optional<Plan> reparsed = ParseCleanPlan(xml, parse_diags);
  ASSERT_TRUE(reparsed) << xml << "\n"
                        << (parse_diags.items().empty() ? "" : parse_diags.items()[0].message);
  BinaryWriteResult second = WriteBinaryPlan(*reparsed, {.strip_names = strip});
  ASSERT_TRUE(second.ok()) << second.error;
  EXPECT_EQ(second.bytes, first.bytes) << xml;
  EXPECT_EQ(WritePlanXml(*reparsed), xml);
}

TEST(BinaryRoundTrip, EveryCleanPlanInTheCorpus) {
  int clean = 0;
  for (const std::string& path : CorpusFiles()) {
    std::optional<Plan> plan = LoadCleanPlan(path);
    if (!plan) continue;
    // A plan whose explicit id saturates Plan::static_id_end can slip past
    // the front end's BIM105; the writer refuses it instead. Nothing else
    // that lints clean may fail to encode.
    if (BinaryWriteResult r = WriteBinaryPlan(*plan); !r.ok()) {
      EXPECT_TRUE(r.error.starts_with("the plan needs")) << path << ": " << r.error;
      continue;
    }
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
  for (const std::string& path : CorpusFiles()) {
    std::optional<Plan> a = LoadCleanPlan(path);
    std::optional<Plan> b = LoadCleanPlan(path);
    if (!a) continue;
    SCOPED_TRACE(path);
    EXPECT_EQ(WriteBinaryPlan(*a).bytes, WriteBinaryPlan(*b).bytes);
    EXPECT_EQ(WriteBinaryPlan(*a, {.strip_names = true}).bytes,
              WriteBinaryPlan(*b, {.strip_names = true}).bytes);
  }
}

TEST(BinaryRoundTrip, StrippedAndNamedCarryTheSameFingerprint) {
  for (const std::string& path : CorpusFiles()) {
    std::optional<Plan> plan = LoadCleanPlan(path);
    if (!plan || !WriteBinaryPlan(*plan).ok()) continue;
    SCOPED_TRACE(path);
    BinaryWriteResult named = WriteBinaryPlan(*plan);
    BinaryWriteResult stripped = WriteBinaryPlan(*plan, {.strip_names = true});
    EXPECT_EQ(named.fingerprint, stripped.fingerprint);
    EXPECT_LT(stripped.bytes.size(), named.bytes.size());
    DiagnosticList list;
    BinaryInfo a;
    BinaryInfo b;
    ASSERT_TRUE(ReadBinaryPlan(named.bytes, "n.bpl", list, &a));
    ASSERT_TRUE(ReadBinaryPlan(stripped.bytes, "s.bpl", list, &b));
    EXPECT_EQ(a.fingerprint, b.fingerprint);
    EXPECT_TRUE(a.has_names);
    EXPECT_FALSE(b.has_names);
  }
}

}  // namespace
}  // namespace biimaps
