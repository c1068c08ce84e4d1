// SPDX-License-Identifier: Apache-2.0
// The operation's side record (compiler/plan.h, OperationExtra): every
// operation kind, with each of its optional fields set and unset, goes
// XML -> plan -> binary -> plan -> XML unchanged, and the side record is
// allocated exactly for the operations that set one of its fields (what
// the memory figures of docs/performance.md, "Memory", rely on).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/fingerprint.h"
#include "compiler/plan.h"
#include "compiler/xml_writer.h"
#include "tests/test_plan_parse.h"

namespace biimaps {
namespace {

struct Variant {
  std::string_view element;  // the operation's XML
  bool extra;                // sets a field of OperationExtra
};

// Each kind bare and with all its fields; the waypoint, whose fields are
// split between the record and the side record, with each one alone.
const Variant kVariants[] = {
    {R"(<waypoint><request/></waypoint>)", false},
    {R"(<waypoint><request><coordinate x="1" y="2" z="3"/>)"
     R"(<speed ref="n"/></request></waypoint>)",
     false},
    {R"(<waypoint enable="101" absolute="false" local="true" mode="3">)"
     R"(<request><coordinate ref="c"/><heading value="90"/>)"
     R"(<speed value="1.5"/></request><tolerance><coordinate x="2" y="2" )"
     R"(z="1"/><heading ref="n"/></tolerance></waypoint>)",
     true},
    {R"(<waypoint enable="0"><request/></waypoint>)", true},
    {R"(<waypoint absolute="true"><request/></waypoint>)", true},
    {R"(<waypoint local="false"><request/></waypoint>)", true},
    {R"(<waypoint mode="0"><request/></waypoint>)", true},
    {R"(<waypoint><request/><tolerance><coordinate ref="c"/>)"
     R"(</tolerance></waypoint>)",
     false},
    {R"(<waypoint><request/><tolerance><heading value="4"/>)"
     R"(</tolerance></waypoint>)",
     true},
    {R"(<lawnmower legs="1" leg-length="200"><origin x="0" y="0" z="3"/>)"
     R"(</lawnmower>)",
     false},
    {R"(<lawnmower legs="4" leg-length="150" spacing="25" heading="30">)"
     R"(<origin ref="c"/><speed ref="n"/></lawnmower>)",
     false},
    {R"(<loiter duration="70"/>)", false},
    {R"(<loiter duration="70" radius="10"><coordinate x="5" y="6" z="2"/>)"
     R"(</loiter>)",
     false},
    {R"(<inspect><coordinate x="1" y="1" z="1"/></inspect>)", false},
    {R"(<inspect duration="45"><coordinate ref="c"/></inspect>)", false},
    {R"(<sidescan/>)", false},
    {R"(<sidescan range="40"/>)", true},
    {R"(<camera/>)", false},
    {R"(<camera range="8"/>)", true},
    {R"(<video/>)", false},
    {R"(<video range="12.5"/>)", true},
    {R"(<surface/>)", false},
    {R"(<abort/>)", false},
    {R"(<action type="ping"/>)", true},
    {R"(<action type="water-sample" capability="sampler" duration="120">)"
     R"(<param name="bottle" value="1"/><param name="depth" value="6"/>)"
     R"(</action>)",
     true},
};

// One leaf goal per variant, each twice, so the binary writer's operation
// templates (the second of each pair copies the first's fields) are
// exercised for every variant too.
std::string PlanXml() {
  std::string goals;
  for (size_t i = 0; i < std::size(kVariants); ++i) {
    for (int copy = 0; copy < 2; ++copy) {
      goals += fmt::format(
          "    <goal name=\"G{}.{}\"><operation>{}</operation></goal>\n", i,
          copy, kVariants[i].element);
    }
  }
  return fmt::format(R"(<plan name="Operations" format="1">
  <definitions>
    <number name="n" value="2"/>
    <coordinate name="c" x="10" y="20" z="4"/>
  </definitions>
  <goal name="Mission">
{}  </goal>
</plan>
)",
                     goals);
}

// The goals' side records are allocated exactly where kVariants says.
void ExpectExtras(const Plan& plan) {
  ASSERT_EQ(plan.goals.size(), 1 + 2 * std::size(kVariants));
  for (size_t g = 1; g < plan.goals.size(); ++g) {
    const Variant& v = kVariants[(g - 1) / 2];
    SCOPED_TRACE(v.element);
    ASSERT_TRUE(plan.goals[g].operation);
    EXPECT_EQ(plan.goals[g].operation->has_extra(), v.extra);
  }
}

TEST(OperationExtra, EveryKindRoundTripsThroughTheBinary) {
  const std::string xml = PlanXml();
  const Plan parsed = testing::ParseOk(xml);
  ExpectExtras(parsed);
  const std::string written = WritePlanXml(parsed);

  for (bool strip : {false, true}) {
    SCOPED_TRACE(strip ? "stripped" : "named");
    BinaryWriteResult first = WriteBinaryPlan(parsed, {.strip_names = strip});
    ASSERT_TRUE(first.ok()) << first.status().message();
    DiagnosticList diags;
    std::optional<Plan> read = ReadBinaryPlan(first->bytes, "x.bpl", diags);
    ASSERT_TRUE(read);
    EXPECT_TRUE(diags.items().empty());
    ExpectExtras(*read);
    EXPECT_EQ(PlanFingerprint(*read), PlanFingerprint(parsed));
    BinaryWriteResult second = WriteBinaryPlan(*read, {.strip_names = strip});
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second->bytes, first->bytes);
    if (!strip) EXPECT_EQ(WritePlanXml(*read), written);
  }

  // The decompiled XML parses back to the same plan.
  const Plan again = testing::ParseOk(written);
  ExpectExtras(again);
  EXPECT_EQ(WritePlanXml(again), written);
  EXPECT_EQ(PlanFingerprint(again), PlanFingerprint(parsed));
}

TEST(OperationExtra, UnsetFieldsReadAsTheirDefaults) {
  const Operation op;
  EXPECT_FALSE(op.has_extra());
  const OperationExtra& extra = op.extra();
  EXPECT_FALSE(extra.heading_tolerance);
  EXPECT_TRUE(extra.enable.empty());
  EXPECT_FALSE(extra.absolute);
  EXPECT_FALSE(extra.local);
  EXPECT_FALSE(extra.mode);
  EXPECT_FALSE(extra.range);
  EXPECT_TRUE(extra.action_type.empty());
  EXPECT_TRUE(extra.capability.empty());
  EXPECT_TRUE(extra.params.empty());

  // A copy owns its side record: writing one leaves the other alone.
  Operation a;
  a.mutable_extra().range = 5.0;
  Operation b = a;
  b.mutable_extra().range = 7.0;
  EXPECT_EQ(a.extra().range, 5.0);
  EXPECT_EQ(b.extra().range, 7.0);
  EXPECT_FALSE(op.has_extra());
}

}  // namespace
}  // namespace biimaps
