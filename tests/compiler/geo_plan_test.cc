// SPDX-License-Identifier: Apache-2.0
// Georeferenced plans through the front end and the binary format
// (docs/plan-language.md, "Coordinates on the chart"; docs/binary-format.md,
// "12: geo"): plans/loch-earn-geo.xml is plans/loch-earn.xml in lat/lon, a
// compiled plan gives its lat/lon back, and a damaged geo section is
// refused, never misread.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/fingerprint.h"
#include "compiler/xml_writer.h"
#include "tests/compiler/binary_test_util.h"

namespace biimaps {
namespace {

using ::testing::HasSubstr;
using testing::LoadCleanPlan;

double Horizontal(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}

// The lat/lon of the georeferenced plan were written to 7 decimals (about
// 1 cm) from the local plan's metres: every point must come back within
// 1.5 cm, depths exactly.
TEST(GeoPlan, LochEarnGeoIsLochEarnOnTheChart) {
  std::optional<Plan> local = LoadCleanPlan("plans/loch-earn.xml");
  std::optional<Plan> geo = LoadCleanPlan("plans/loch-earn-geo.xml");
  ASSERT_TRUE(local && geo);
  ASSERT_TRUE(geo->geo_origin);
  EXPECT_FALSE(local->geo_origin);
  ASSERT_EQ(local->fleet.size(), geo->fleet.size());
  for (size_t v = 0; v < local->fleet.size(); ++v) {
    EXPECT_TRUE(geo->fleet[v].start_geo);
    EXPECT_LT(Horizontal(local->fleet[v].start, geo->fleet[v].start), 0.015);
    EXPECT_EQ(local->fleet[v].start.z, geo->fleet[v].start.z);
  }
  ASSERT_EQ(local->goals.size(), geo->goals.size());
  int positions = 0;
  for (size_t g = 0; g < local->goals.size(); ++g) {
    const auto& a = local->goals[g].operation;
    const auto& b = geo->goals[g].operation;
    ASSERT_EQ(a.has_value(), b.has_value());
    if (!a || !a->position) continue;
    ++positions;
    EXPECT_LT(Horizontal(a->position->value, b->position->value), 0.015)
        << local->goals[g].name;
    EXPECT_EQ(a->position->value.z, b->position->value.z);
  }
  EXPECT_EQ(positions, 5);  // four legs and the battery handler's waypoint
  EXPECT_LT(Horizontal(local->definitions[0].coordinate,
                       geo->definitions[0].coordinate),
            0.015);
}

TEST(GeoPlan, CompiledPlanGivesItsLatLonBack) {
  std::optional<Plan> geo = LoadCleanPlan("plans/loch-earn-geo.xml");
  ASSERT_TRUE(geo);
  BinaryWriteResult bpl = WriteBinaryPlan(*geo);
  ASSERT_TRUE(bpl.ok()) << bpl.status().message();
  DiagnosticList list;
  std::optional<Plan> read = ReadBinaryPlan(bpl->bytes, "geo.bpl", list);
  ASSERT_TRUE(read);
  ASSERT_TRUE(read->geo_origin);
  EXPECT_EQ(read->geo_origin->lat, 56.384);
  EXPECT_EQ(read->geo_origin->lon, -4.2);
  const std::string xml = WritePlanXml(*read);
  EXPECT_THAT(xml,
              HasSubstr(R"(<geo-origin lat="56.384" lon="-4.2" height="0"/>)"));
  EXPECT_THAT(
      xml, HasSubstr(R"(<origin lat="56.3857962" lon="-4.1995953" z="3"/>)"));
  EXPECT_THAT(xml, HasSubstr(R"(lat="56.3838204" lon="-4.2004856" z="0")"));
  EXPECT_THAT(xml,
              HasSubstr(R"(<coordinate name="homeTol" x="5" y="5" z="1"/>)"));
  // A plan without an origin has no geo section (its bytes are what they
  // were before the section existed).
  std::optional<Plan> local = LoadCleanPlan("plans/loch-earn.xml");
  ASSERT_TRUE(local);
  BinaryWriteResult plain = WriteBinaryPlan(*local);
  DiagnosticList info_list;
  auto info = ReadBinaryInfo(plain->bytes, "local.bpl", info_list);
  ASSERT_TRUE(info);
  for (const auto& s : info->sections)
    EXPECT_NE(s.tag, uint8_t(bpl::Tag::kGeo));
}

std::string FixCrc(std::string bytes) {
  const uint32_t crc =
      bpl::Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
  for (int i = 0; i < 4; ++i)
    bytes[bytes.size() - 4 + i] = static_cast<char>(crc >> (8 * i));
  return bytes;
}

// Every byte of the geo section changed behind a valid checksum: refused
// as malformed (BIM603), or read as a plan that encodes to exactly those
// bytes.
TEST(GeoPlan, DamagedGeoSectionIsRefusedOrExact) {
  std::optional<Plan> geo = LoadCleanPlan("plans/loch-earn-geo.xml");
  ASSERT_TRUE(geo);
  const std::string good = WriteBinaryPlan(*geo)->bytes;
  DiagnosticList info_list;
  auto info = ReadBinaryInfo(good, "geo.bpl", info_list);
  ASSERT_TRUE(info);
  const auto& last = info->sections.back();
  ASSERT_EQ(last.tag, uint8_t(bpl::Tag::kGeo));
  int refused = 0;
  for (uint32_t at = last.offset; at < last.offset + last.size; ++at) {
    for (int v : {0x00, 0x01, 0x40, 0x7f, 0x80, 0xff}) {
      std::string bytes = good;
      if (static_cast<char>(v) == bytes[at]) continue;
      bytes[at] = static_cast<char>(v);
      bytes = FixCrc(bytes);
      DiagnosticList list;
      std::optional<Plan> plan = ReadBinaryPlan(bytes, "hostile.bpl", list);
      if (!plan) {
        ++refused;
        ASSERT_FALSE(list.items().empty());
        EXPECT_EQ(list.items()[0].code, Code::kBinaryMalformed)
            << "byte " << at << ": " << list.items()[0].message;
        continue;
      }
      EXPECT_EQ(WriteBinaryPlan(*plan)->bytes, bytes) << "byte " << at;
    }
  }
  EXPECT_GT(refused, 0);
}

TEST(GeoPlan, OldReaderRuleUnknownTagIsRefused) {
  // A file with a tag after geo (13) is refused: there is no skipping of
  // unknown sections.
  std::optional<Plan> geo = LoadCleanPlan("plans/loch-earn-geo.xml");
  ASSERT_TRUE(geo);
  std::string bytes = WriteBinaryPlan(*geo)->bytes;
  DiagnosticList info_list;
  auto info = ReadBinaryInfo(bytes, "geo.bpl", info_list);
  ASSERT_TRUE(info);
  // The section table's last entry is (12, size): make its tag 13.
  const size_t table = bpl::kSectionCountOffset + 1;
  size_t pos = table;
  for (size_t i = 0; i + 1 < info->sections.size(); ++i) {
    pos += 1;
    while (static_cast<uint8_t>(bytes[pos]) & 0x80) ++pos;
    ++pos;
  }
  ASSERT_EQ(static_cast<uint8_t>(bytes[pos]), 12);
  bytes[pos] = 13;
  bytes = FixCrc(bytes);
  DiagnosticList list;
  EXPECT_FALSE(ReadBinaryPlan(bytes, "future.bpl", list));
  ASSERT_FALSE(list.items().empty());
  EXPECT_THAT(list.items()[0].message, HasSubstr("section tag 13 is unknown"));
}

}  // namespace
}  // namespace biimaps
