// SPDX-License-Identifier: Apache-2.0
// Version 3 of the binary plan (docs/binary-format.md, "Version 3: joint
// records under prefix codes"): the prefix codes on their own, generated
// plans that take the modelled form round-tripping, and each new table,
// code and count of the format refused with its located BIM603 message
// when it is truncated or out of range.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/bit_stream.h"
#include "compiler/prefix_code.h"
#include "compiler/xml_writer.h"
#include "tests/compiler/binary_test_util.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

using testing::ReadFile;

// ------------------------------------------------------ prefix codes

// Codes every key of `keys` (counted first) and reads them back.
void RoundTrip(const std::vector<uint64_t>& keys, uint64_t limit) {
  bpl::PrefixCode code;
  for (uint64_t k : keys) code.Count(k);
  code.Build();
  BitWriter w;
  code.WriteTable(w);
  for (uint64_t k : keys) code.Write(w, k);
  EXPECT_EQ(w.bit_count(), code.Cost());
  w.Align();
  BitReader r(std::span<const uint8_t>(w.bytes()));
  bpl::PrefixCode back;
  ASSERT_EQ(back.ReadTable(r, limit), "");
  for (uint64_t k : keys) {
    uint64_t got = 0;
    ASSERT_TRUE(back.Read(r, got));
    EXPECT_EQ(got, k);
  }
}

TEST(PrefixCode, KeysRoundTrip) {
  RoundTrip({7}, 8);              // one key: a one-bit code
  RoundTrip({0, 1, 1, 1, 5}, 6);  // skewed
  std::mt19937_64 rng(3);
  std::vector<uint64_t> keys;
  for (int i = 0; i < 5000; ++i) keys.push_back(rng() % 300 + 1000 * (i % 3));
  RoundTrip(keys, 3000);
}

TEST(PrefixCode, OneKeyTakesOneBitAndSkewedKeysFewer) {
  bpl::PrefixCode one;
  for (int i = 0; i < 10; ++i) one.Count(42);
  one.Build();
  BitWriter w;
  one.Write(w, 42);
  EXPECT_EQ(w.bit_count(), 1u);  // never zero bits: the count bound holds
  bpl::PrefixCode skewed;
  for (int i = 0; i < 90; ++i) skewed.Count(1);
  for (uint64_t k = 2; k < 12; ++k) skewed.Count(k);
  skewed.Build();
  BitWriter s;
  skewed.Write(s, 1);
  EXPECT_EQ(s.bit_count(), 1u);
}

// Fibonacci counts give a Huffman tree as deep as there are keys: the
// lengths are flattened to kMaxCodeLength and the code still decodes.
TEST(PrefixCode, LengthsAreLimited) {
  std::vector<uint64_t> keys;
  uint64_t a = 1;
  uint64_t b = 1;
  for (uint64_t k = 0; k < 40; ++k) {
    for (uint64_t i = 0; i < std::min<uint64_t>(a, 3000); ++i)
      keys.push_back(k);
    const uint64_t c = a + b;
    a = b;
    b = c;
  }
  RoundTrip(keys, 40);
}

TEST(PrefixCode, TheSameCountsGiveTheSameTable) {
  auto table = [](bool reversed) {
    bpl::PrefixCode code;
    std::vector<uint64_t> keys = {4, 4, 9, 9, 2, 7, 7, 7};
    if (reversed) std::reverse(keys.begin(), keys.end());
    for (uint64_t k : keys) code.Count(k);
    code.Build();
    BitWriter w;
    code.WriteTable(w);
    return w.bytes();
  };
  EXPECT_EQ(table(false), table(true));
}

// A table's bits, then what ReadTable says of it.
std::string TableProblem(const std::vector<std::pair<uint64_t, bool>>& codes,
                         uint64_t limit) {
  BitWriter w;
  for (const auto& [value, plain] : codes) {
    if (plain) {
      w.Write(value, 1);
    } else {
      w.WriteExpGolomb(value);
    }
  }
  w.Align();
  BitReader r(std::span<const uint8_t>(w.bytes()));
  bpl::PrefixCode code;
  return code.ReadTable(r, limit);
}

TEST(PrefixCode, BadTablesAreRefused) {
  // n, then per key: gap, length - 1 (all Exp-Golomb here).
  EXPECT_EQ(TableProblem({{1000, false}}, 10),
            "prefix-code table of 1000 keys exceeds the bits that remain");
  EXPECT_EQ(TableProblem({{1, false}, {12, false}, {0, false}}, 10),
            "prefix-code key out of range");
  EXPECT_EQ(TableProblem({{1, false}, {0, false}, {20, false}}, 10),
            "prefix-code length 21 is over 20");
  // Two keys of lengths 1 and 2: not complete.
  EXPECT_EQ(TableProblem({{2, false},
                          {0, false},
                          {0, false},
                          {0, false},
                          {1, false},
                          {0, false}},
                         10),
            "prefix-code lengths do not make a complete code");
  // One key must have length 1.
  EXPECT_EQ(TableProblem({{1, false}, {3, false}, {1, false}}, 10),
            "prefix-code lengths do not make a complete code");
  // Two keys promised, the second cut off by the end of the bits.
  EXPECT_EQ(TableProblem({{2, false}, {0, false}, {0, false}}, 10),
            "truncated prefix-code table");
}

// ------------------------------------------------------- whole files

// `bytes` with the body of section `tag` replaced (table, length and CRC
// made to agree), so that only the section's own decoder can object.
std::string WithSection(const std::string& bytes, bpl::Tag tag,
                        const std::string& body) {
  DiagnosticList list;
  std::optional<BinaryInfo> info = ReadBinaryInfo(bytes, "x.bpl", list);
  EXPECT_TRUE(info);
  BitWriter table;
  table.Write(info->sections.size(), 8);
  std::string bodies;
  for (const BinarySection& s : info->sections) {
    const std::string b = s.tag == static_cast<uint8_t>(tag)
                              ? body
                              : bytes.substr(s.offset, s.size);
    table.Write(s.tag, 8);
    table.WriteVarint(b.size());
    bodies += b;
  }
  std::string out =
      bytes.substr(0, bpl::kSectionCountOffset) + table.str() + bodies + "0000";
  for (int k = 0; k < 4; ++k)
    out[bpl::kLengthOffset + k] = static_cast<char>(out.size() >> (8 * k));
  const uint32_t crc =
      bpl::Crc32(std::string_view(out).substr(0, out.size() - 4));
  for (int k = 0; k < 4; ++k)
    out[out.size() - 4 + k] = static_cast<char>(crc >> (8 * k));
  return out;
}

// Reads `bytes`, which must be refused with one BIM603 whose message
// holds `message` and a byte offset.
void ExpectMalformed(const std::string& bytes, const std::string& message) {
  DiagnosticList list;
  EXPECT_FALSE(ReadBinaryPlan(bytes, "v3.bpl", list));
  ASSERT_EQ(list.items().size(), 1u) << message;
  EXPECT_EQ(list.items()[0].code, Code::kBinaryMalformed);
  EXPECT_THAT(list.items()[0].message, HasSubstr(message));
  EXPECT_THAT(list.items()[0].message, HasSubstr("at byte "));
}

// A section body: a form bit, a table, records, from fields of a BitWriter.
class Body {
 public:
  Body& Bits(uint64_t v, uint32_t n) {
    w_.Write(v, n);
    return *this;
  }
  Body& Eg(uint64_t v) {
    w_.WriteExpGolomb(v);
    return *this;
  }
  // A modelled section's form bit and a one-key table: `key` is then "0".
  Body& OneKeyTable(uint64_t key) { return Bits(1, 1).Eg(1).Eg(key).Eg(0); }
  std::string str() {
    w_.Align();
    return w_.str();
  }

 private:
  BitWriter w_;
};

const std::string& Small() {
  static const std::string bytes =
      ReadFile("tests/data/binary/small-named.bpl");
  return bytes;
}

TEST(BinaryV3Malformed, SectionFormAndTables) {
  ExpectMalformed(WithSection(Small(), bpl::Tag::kGoals, ""),
                  "truncated section form bit");
  ExpectMalformed(WithSection(Small(), bpl::Tag::kGoals,
                              Body().Bits(1, 1).Eg(100000).str()),
                  "prefix-code table of 100000 keys exceeds the bits");
  ExpectMalformed(
      WithSection(Small(), bpl::Tag::kGoals,
                  Body().Bits(1, 1).Eg(1).Eg(bpl::kGoalHeadKeys).Eg(0).str()),
      "prefix-code key out of range");
  ExpectMalformed(
      WithSection(Small(), bpl::Tag::kOperations,
                  Body().Bits(1, 1).Eg(1).Eg(bpl::kOpHeadKeys).Eg(0).str()),
      "prefix-code key out of range");
  ExpectMalformed(WithSection(Small(), bpl::Tag::kOperations,
                              Body().Bits(1, 1).Eg(1).Eg(0).Eg(25).str()),
                  "prefix-code length 26 is over 20");
}

TEST(BinaryV3Malformed, GoalHeads) {
  bpl::GoalHead leaf;
  leaf.priority = 5;
  leaf.ordinary = true;
  // A one-key table, then the one code that is not in it.
  ExpectMalformed(
      WithSection(Small(), bpl::Tag::kGoals,
                  Body().OneKeyTable(bpl::GoalHeadKey(leaf)).Bits(1, 1).str() +
                      std::string(1, '\0')),
      "truncated or unknown goal head code");
  // A head whose sub-goal count is clipped: its excess is cut off.
  bpl::GoalHead root = leaf;
  root.children = bpl::kHeadClip;
  ExpectMalformed(
      WithSection(Small(), bpl::Tag::kGoals,
                  Body().OneKeyTable(bpl::GoalHeadKey(root)).Bits(0, 1).str() +
                      std::string(1, '\0')),
      "truncated goal record");
  // A clipped dependency count whose excess takes it past 32 bits.
  bpl::GoalHead many = leaf;
  many.dependencies = bpl::kHeadClip;
  ExpectMalformed(WithSection(Small(), bpl::Tag::kGoals,
                              Body()
                                  .OneKeyTable(bpl::GoalHeadKey(many))
                                  .Bits(0, 1)
                                  .Eg(UINT32_MAX)
                                  .str()),
                  "a goal's count is over 2^32 - 1");
  // Five goals promised in one bit of records.
  ExpectMalformed(WithSection(Small(), bpl::Tag::kGoals,
                              Body().OneKeyTable(bpl::GoalHeadKey(leaf)).str()),
                  "goals cannot fit");
}

TEST(BinaryV3Malformed, OperationHeads) {
  auto ops = [](uint64_t key, const std::string& rest = {}) {
    return WithSection(Small(), bpl::Tag::kOperations,
                       Body().OneKeyTable(key).Bits(0, 1).str() + rest);
  };
  bpl::OpHead head;
  head.place = 3;  // the shape list is empty
  ExpectMalformed(ops(bpl::OpHeadKey(head)), "operation shape 3 is unknown");
  ExpectMalformed(
      WithSection(Small(), bpl::Tag::kOperations,
                  Body().OneKeyTable(bpl::OpHeadKey({})).Bits(1, 1).str()),
      "truncated or unknown operation head code");
  // A new shape (place 0 of an empty list) that claims a copied field.
  head = {};
  head.same = 1;
  ExpectMalformed(ops(bpl::OpHeadKey(head), std::string(4, '\0')),
                  "an operation head copies a field it cannot");
  // A surface (no fields) with a position mode.
  head = {};
  head.position = bpl::kCoordValue;
  std::string surface = Body()
                            .OneKeyTable(bpl::OpHeadKey(head))
                            .Bits(0, 1)
                            .Bits(7, bpl::kOpKindBits)
                            .str();
  ExpectMalformed(WithSection(Small(), bpl::Tag::kOperations, surface),
                  "an operation head gives a mode for no coordinate");
  // A waypoint with a position and no mode for it.
  head = {};
  std::string waypoint = Body()
                             .OneKeyTable(bpl::OpHeadKey(head))
                             .Bits(0, 1)
                             .Bits(0, bpl::kOpKindBits)
                             .Bits(1, 1)
                             .Bits(0, 8)
                             .str();
  ExpectMalformed(WithSection(Small(), bpl::Tag::kOperations, waypoint),
                  "an operation head gives no mode for a coordinate");
  // A waypoint with a position of three new numbers, cut off.
  head.position = bpl::kCoordValue;
  waypoint = Body()
                 .OneKeyTable(bpl::OpHeadKey(head))
                 .Bits(0, 1)
                 .Bits(0, bpl::kOpKindBits)
                 .Bits(1, 1)
                 .Bits(0, 8)
                 .str();
  ExpectMalformed(WithSection(Small(), bpl::Tag::kOperations, waypoint),
                  "truncated number reference");
}

// --------------------------------------------- generated plans, modelled

// A plan like tools/plangen's (groups of leaves with random priorities,
// dependencies on earlier leaves, battery constraints, waypoints,
// lawnmowers and loiters at random points), small enough for a unit test.
std::string GeneratedXml(uint64_t seed, int groups) {
  std::mt19937_64 rng(seed);
  auto draw = [&rng](uint64_t n) { return rng() % n; };
  std::string x =
      "<plan name=\"gen\" format=\"1\" id-bits=\"16\">\n"
      "<definitions><number name=\"cruise\" value=\"1.5\"/>"
      "<coordinate name=\"tol\" x=\"2\" y=\"2\" z=\"1\"/></definitions>\n"
      "<world><variable name=\"battery\" type=\"number\" min=\"0\" "
      "max=\"100\" initial=\"100\" source=\"power\"/></world>\n"
      "<goal name=\"Mission\">\n";
  for (int g = 0; g < groups; ++g) {
    x += "<goal name=\"Group " + std::to_string(g) + "\" priority=\"" +
         std::to_string(1 + draw(9)) + "\">\n";
    for (int i = 0; i < 12; ++i) {
      const std::string leaf =
          "G" + std::to_string(g) + "." + std::to_string(i);
      x += "<goal name=\"" + leaf + "\" priority=\"" +
           std::to_string(1 + draw(9)) + "\">\n";
      if (i > 0 && draw(3) == 0) {
        x += "<dependency ref=\"G" + std::to_string(g) + "." +
             std::to_string(draw(static_cast<uint64_t>(i))) + "\"/>\n";
      }
      if (draw(2) == 0) {
        x += "<constraint><var name=\"battery\" op=\"gt\" value=\"" +
             std::to_string(20 + draw(20)) + "\"/></constraint>\n";
      }
      const std::string at = "x=\"" + std::to_string(draw(2000)) + ".5\" y=\"" +
                             std::to_string(draw(2000)) + "\" z=\"5\"";
      switch (draw(3)) {
        case 0:
          x += "<operation><waypoint><request><coordinate " + at +
               "/><speed ref=\"cruise\"/></request><tolerance><coordinate "
               "ref=\"tol\"/></tolerance></waypoint></operation>\n";
          break;
        case 1:
          x += "<operation><lawnmower legs=\"1\" leg-length=\"200\" "
               "heading=\"" +
               std::string(i % 2 ? "180" : "0") + "\"><origin " + at +
               "/></lawnmower></operation>\n";
          break;
        default:
          x += "<operation><loiter duration=\"" +
               std::to_string(30 + 10 * draw(6)) +
               "\" radius=\"10\"><coordinate " + at +
               "/></loiter></operation>\n";
      }
      x += "</goal>\n";
    }
    x += "</goal>\n";
  }
  return x + "</goal>\n</plan>\n";
}

// A plan whose XML is several pieces long comes out of the streaming
// writer in pieces that are, joined, exactly the whole text.
TEST(XmlWriter, StreamedPiecesAreTheWholeText) {
  DiagnosticList list;
  std::optional<Plan> plan =
      testing::ParseCleanPlan(GeneratedXml(7, 150), list);
  ASSERT_TRUE(plan);
  const std::string whole = WritePlanXml(*plan, "a comment");
  ASSERT_GT(whole.size(), size_t{512} << 10);
  std::vector<std::string> pieces;
  WritePlanXml(*plan, "a comment", [&pieces](std::string_view piece) {
    pieces.emplace_back(piece);
  });
  ASSERT_GE(pieces.size(), 2U);
  std::string joined;
  for (const std::string& piece : pieces) {
    EXPECT_FALSE(piece.empty());
    joined += piece;
  }
  EXPECT_EQ(joined, whole);
}

// The form bit of section `tag` (1: modelled).
bool Modelled(const std::string& bytes, bpl::Tag tag) {
  DiagnosticList list;
  std::optional<BinaryInfo> info = ReadBinaryInfo(bytes, "x.bpl", list);
  for (const BinarySection& s : info->sections) {
    if (s.tag == static_cast<uint8_t>(tag))
      return (static_cast<uint8_t>(bytes[s.offset]) & 0x80) != 0;
  }
  return false;
}

TEST(BinaryV3, GeneratedPlansRoundTripInTheModelledForm) {
  for (uint64_t seed : {1, 2, 3}) {
    DiagnosticList list;
    std::optional<Plan> plan =
        testing::ParseCleanPlan(GeneratedXml(seed, 20), list);
    ASSERT_TRUE(plan) << seed;
    for (bool strip : {false, true}) {
      SCOPED_TRACE(::testing::Message()
                   << "seed " << seed << " strip " << strip);
      BinaryWriteResult v3 = WriteBinaryPlan(*plan, {.strip_names = strip});
      BinaryWriteResult v2 =
          internal::WriteBinaryPlanVersion(*plan, {.strip_names = strip}, 2);
      ASSERT_TRUE(v3.ok() && v2.ok());
      EXPECT_TRUE(Modelled(v3->bytes, bpl::Tag::kGoals));
      EXPECT_TRUE(Modelled(v3->bytes, bpl::Tag::kOperations));
      EXPECT_LT(v3->bytes.size(), v2->bytes.size());
      DiagnosticList read;
      BinaryInfo info;
      std::optional<Plan> back =
          ReadBinaryPlan(v3->bytes, "g.bpl", read, &info);
      ASSERT_TRUE(back) << (read.items().empty() ? ""
                                                 : read.items()[0].message);
      EXPECT_EQ(info.version, 3);
      EXPECT_EQ(info.fingerprint, v3->fingerprint);
      // decompile, compile again: the same bytes.
      DiagnosticList again_list;
      std::optional<Plan> again =
          testing::ParseCleanPlan(WritePlanXml(*back), again_list);
      ASSERT_TRUE(again);
      BinaryWriteResult v3b = WriteBinaryPlan(*again, {.strip_names = strip});
      ASSERT_TRUE(v3b.ok());
      EXPECT_EQ(v3b->bytes, v3->bytes);
    }
  }
}

// Every section of a modelled file cut short (with the section table,
// length and checksum made to agree, so the section's decoder meets the
// cut) is refused with one located code.
TEST(BinaryV3, EverySectionCutShortIsRefused) {
  DiagnosticList list;
  std::optional<Plan> plan = testing::ParseCleanPlan(GeneratedXml(4, 8), list);
  ASSERT_TRUE(plan);
  BinaryWriteResult v3 = WriteBinaryPlan(*plan, {.strip_names = true});
  ASSERT_TRUE(v3.ok());
  const std::string& bytes = v3->bytes;
  ASSERT_TRUE(Modelled(bytes, bpl::Tag::kGoals));
  ASSERT_TRUE(Modelled(bytes, bpl::Tag::kOperations));
  std::optional<BinaryInfo> info = ReadBinaryInfo(bytes, "m.bpl", list);
  ASSERT_TRUE(info);
  int cuts = 0;
  for (const BinarySection& s : info->sections) {
    for (size_t n = 0; n < s.size; ++n) {
      const std::string cut = WithSection(bytes, static_cast<bpl::Tag>(s.tag),
                                          bytes.substr(s.offset, n));
      DiagnosticList refused;
      EXPECT_FALSE(ReadBinaryPlan(cut, "cut.bpl", refused));
      ASSERT_EQ(refused.items().size(), 1u) << int(s.tag) << " " << n;
      EXPECT_THAT(refused.items()[0].message, HasSubstr("byte "));
      ++cuts;
    }
  }
  EXPECT_GT(cuts, 500);
}

}  // namespace
}  // namespace biimaps
