// SPDX-License-Identifier: Apache-2.0
// The fingerprint hashes what a plan means, not how it is written.
#include "compiler/fingerprint.h"

#include <gtest/gtest.h>

#include <string>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "tests/compiler/test_plans.h"

namespace biimaps {
namespace {

// The reference plan, as written by an author.
constexpr std::string_view kBase = R"(<plan name="P" format="1">
  <definitions><number name="v" value="1.5"/></definitions>
  <world><variable name="battery" type="number" min="0" max="100" source="power"/></world>
  <fleet><vehicle name="A" id="1" speed="2" capabilities="sidescan camera"/></fleet>
  <goal name="Mission">
    <goal name="Leg"><operation><waypoint><request>
      <coordinate x="1" y="2" z="0"/><speed ref="v"/></request></waypoint></operation></goal>
    <goal name="Back"><dependency ref="Leg"/>
      <constraint><var name="battery" op="gt" value="20"/></constraint>
      <operation><surface/></operation></goal>
  </goal>
</plan>)";

uint64_t FingerprintOf(std::string_view xml) {
  testing::Parsed parsed = testing::ParseText(xml);
  EXPECT_TRUE(parsed.plan.has_value()) << xml;
  for (const Diagnostic& d : parsed.diagnostics) {
    EXPECT_NE(d.severity, Severity::kError) << d.message << "\n" << xml;
  }
  return parsed.plan ? PlanFingerprint(*parsed.plan) : 0;
}

std::string Replace(std::string_view text, std::string_view from,
                    std::string_view to) {
  std::string s(text);
  size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(Fnv1a64, PublishedTestVectors) {
  auto hash = [](std::string_view s) {
    Fnv1a64 h;
    h.Bytes(s);
    return h.value();
  };
  EXPECT_EQ(hash(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(hash("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(hash("foobar"), 0x85944171f73967e8ull);
}

TEST(Fingerprint, PinnedValueOfTheReferencePlan) {
  // A change here changes every vehicle's idea of "the same plan": only
  // with a new fingerprint scheme name (fingerprint.cc).
  EXPECT_EQ(FingerprintHex(FingerprintOf(kBase)), "0x2afef836c11fa673");
  EXPECT_EQ(FingerprintHex(0x0eec1ea7b0c4e75aull), "0x0eec1ea7b0c4e75a");
  EXPECT_EQ(ShortFingerprint(0x0eec1ea7b0c4e75aull), 0x0eec);
}

TEST(Fingerprint, IgnoresHowThePlanIsWritten) {
  const uint64_t base = FingerprintOf(kBase);
  std::string spaced =
      "<?xml version=\"1.0\"?>\n<!-- a comment -->\n" +
      Replace(kBase, R"(<goal name="Leg">)", "<goal\n   name = 'Leg' >");
  EXPECT_EQ(FingerprintOf(spaced), base) << "whitespace, comments, quotes";
  EXPECT_EQ(FingerprintOf(Replace(
                kBase, R"(type="number" min="0" max="100" source="power")",
                R"(source="power" max="100" type="number" min="0")")),
            base)
      << "attribute order";
  EXPECT_EQ(FingerprintOf(Replace(kBase, R"(<speed ref="v"/>)",
                                  R"(<speed value="1.50"/>)")),
            base)
      << "a definition ref against its value, written differently";
  EXPECT_EQ(FingerprintOf(
                Replace(kBase, R"(<dependency ref="Leg"/>)",
                        R"(<dependency><completed ref="Leg"/></dependency>)")),
            base)
      << "dependency shorthand";
  EXPECT_EQ(FingerprintOf(Replace(
                kBase, R"(<goal name="Mission">)",
                R"(<goal name="Mission"><condition><and><completed ref="Leg"/>)"
                R"(<completed ref="Back"/></and></condition>)")),
            base)
      << "the default condition written out";
  EXPECT_EQ(
      FingerprintOf(Replace(kBase, "sidescan camera", "camera  sidescan")),
      base)
      << "capability order";
  EXPECT_EQ(FingerprintOf(Replace(kBase, R"(value="20")", R"(value="2e1")")),
            base);
  EXPECT_EQ(FingerprintOf(Replace(kBase, R"(format="1">)",
                                  R"(format="1" id-bits="16">)")),
            base)
      << "a default written out";
}

TEST(Fingerprint, IgnoresNames) {
  std::string renamed(kBase);
  renamed = Replace(renamed, R"(<plan name="P")", R"(<plan name="Other")");
  renamed =
      Replace(renamed, R"(<goal name="Leg">)", R"(<goal name="First leg">)");
  renamed = Replace(renamed, R"(<dependency ref="Leg"/>)",
                    R"(<dependency ref="First leg"/>)");
  renamed = Replace(renamed, R"(<goal name="Mission">)", R"(<goal name="M">)");
  renamed =
      Replace(renamed, R"(<vehicle name="A")", R"(<vehicle name="REMUS")");
  renamed = Replace(renamed, R"(<number name="v")", R"(<number name="speed")");
  renamed = Replace(renamed, R"(<speed ref="v"/>)", R"(<speed ref="speed"/>)");
  EXPECT_EQ(FingerprintOf(renamed), FingerprintOf(kBase));
}

TEST(Fingerprint, ChangesWithTheMeaning) {
  const uint64_t base = FingerprintOf(kBase);
  const std::pair<std::string_view, std::string_view> edits[] = {
      {R"(value="1.5")", R"(value="1.6")"},
      {R"(x="1")", R"(x="1.1")"},
      {R"(<goal name="Leg">)", R"(<goal name="Leg" priority="6">)"},
      {R"(<goal name="Leg">)", R"(<goal name="Leg" id="7">)"},
      {R"(<goal name="Mission">)",
       R"(<goal name="Mission" execution-lock="true">)"},
      {R"(speed="2")", R"(speed="2.5")"},
      {R"(source="power")", R"(source="bms")"},
      {R"(op="gt")", R"(op="ge")"},
      {R"(format="1">)", R"(format="1" id-bits="12">)"},
      {"sidescan camera", "sidescan"},
      {R"(<operation><surface/></operation>)",
       R"(<operation><abort/></operation>)"},
      {R"(name="battery")", R"(name="charge")"},
  };
  for (const auto& [from, to] : edits) {
    std::string edited = Replace(kBase, from, to);
    if (from == R"(name="battery")")
      edited = Replace(edited, R"(name="battery")", R"(name="charge")");
    EXPECT_NE(FingerprintOf(edited), base) << from << " -> " << to;
  }
}

TEST(Fingerprint, BinaryReaderAgreesWithTheFrontEnd) {
  testing::Parsed parsed = testing::ParseText(kBase);
  ASSERT_TRUE(parsed.plan);
  for (bool strip : {false, true}) {
    BinaryWriteResult written =
        WriteBinaryPlan(*parsed.plan, {.strip_names = strip});
    ASSERT_TRUE(written.ok());
    DiagnosticList list;
    std::optional<Plan> read = ReadBinaryPlan(written->bytes, "p.bpl", list);
    ASSERT_TRUE(read);
    EXPECT_EQ(PlanFingerprint(*read), PlanFingerprint(*parsed.plan));
  }
}

}  // namespace
}  // namespace biimaps
