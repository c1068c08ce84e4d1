// SPDX-License-Identifier: Apache-2.0
// Golden bytes: tests/data/binary/small.xml compiles to exactly the bytes
// of small.bpl.hex (named) and small-stripped.bpl.hex. The hex files are
// annotated by section; BIIMAPS_UPDATE_GOLDEN=1 rewrites them (review the
// diff: a changed byte is a format change, see docs/binary-format.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/fingerprint.h"
#include "tests/compiler/binary_test_util.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

using testing::FromHex;
using testing::ReadFile;

std::string HexLine(std::string_view bytes) {
  std::string line;
  for (size_t i = 0; i < bytes.size(); ++i) {
    line += fmt::format("{}{:02x}", i % 16 == 0 ? (i == 0 ? "" : "\n") : " ",
                        static_cast<uint8_t>(bytes[i]));
  }
  return line + "\n";
}

// The file as hex, sixteen bytes a line, with a comment before each part.
std::string AnnotatedHex(const std::string& bytes, const BinaryInfo& info) {
  std::string out = "# " + std::to_string(bytes.size()) +
                    " bytes; format: docs/binary-format.md\n";
  auto part = [&](std::string_view title, size_t offset, size_t size) {
    out += fmt::format("# {} (offset {}, {} bytes)\n", title, offset, size);
    out += HexLine(std::string_view(bytes).substr(offset, size));
  };
  part("magic", 0, 8);
  part("version, flags", 8, 4);
  part("fingerprint", 12, 8);
  part("length", 20, 4);
  part("section count and table", 24, info.header_size - 24);
  for (const BinarySection& s : info.sections) {
    part(std::string("section ") + std::string(bpl::TagName(s.tag)), s.offset,
         s.size);
  }
  part("CRC-32", bytes.size() - 4, 4);
  return out;
}

void CheckGolden(bool strip, const std::string& hex_path,
                 const std::string& bpl_path,
                 const std::string& xml_path = "tests/data/binary/small.xml") {
  std::optional<Plan> plan = testing::LoadCleanPlan(xml_path);
  ASSERT_TRUE(plan);
  BinaryWriteResult written = WriteBinaryPlan(*plan, {.strip_names = strip});
  ASSERT_TRUE(written.ok()) << written.status().message();
  DiagnosticList list;
  BinaryInfo info;
  ASSERT_TRUE(ReadBinaryPlan(written->bytes, "small.bpl", list, &info));
  if (std::getenv("BIIMAPS_UPDATE_GOLDEN") != nullptr) {
    std::ofstream(hex_path, std::ios::binary)
        << AnnotatedHex(written->bytes, info);
  }
  EXPECT_EQ(written->bytes, FromHex(ReadFile(hex_path)))
      << "now:\n"
      << AnnotatedHex(written->bytes, info);
  // The .bpl beside it (used by the CLI goldens) holds the same bytes.
  EXPECT_EQ(written->bytes, ReadFile(bpl_path));
}

TEST(BinaryGolden, NamedSmallPlan) {
  CheckGolden(false, "tests/data/binary/small.bpl.hex",
              "tests/data/binary/small-named.bpl");
}

TEST(BinaryGolden, StrippedSmallPlan) {
  CheckGolden(true, "tests/data/binary/small-stripped.bpl.hex",
              "tests/data/binary/small-stripped.bpl");
}

// A version-3 golden in the modelled form: its goals and operations
// sections start with the form bit 1 and a prefix-code table.
TEST(BinaryGolden, ModelledPlan) {
  CheckGolden(true, "tests/data/binary/modelled-stripped.bpl.hex",
              "tests/data/binary/modelled-stripped.bpl",
              "tests/data/binary/modelled.xml");
  const std::string bytes = ReadFile("tests/data/binary/modelled-stripped.bpl");
  DiagnosticList list;
  std::optional<BinaryInfo> info = ReadBinaryInfo(bytes, "m.bpl", list);
  ASSERT_TRUE(info);
  int modelled = 0;
  for (const BinarySection& s : info->sections) {
    if (s.tag == uint8_t(bpl::Tag::kGoals) ||
        s.tag == uint8_t(bpl::Tag::kOperations)) {
      modelled += (static_cast<uint8_t>(bytes[s.offset]) >> 7) & 1;
    }
  }
  EXPECT_EQ(modelled, 2);
}

TEST(BinaryGolden, HeaderFieldsOfTheSmallPlan) {
  std::string bytes = ReadFile("tests/data/binary/small-named.bpl");
  DiagnosticList list;
  std::optional<BinaryInfo> info = ReadBinaryInfo(bytes, "small.bpl", list);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->version, 3);
  EXPECT_TRUE(info->has_names);
  EXPECT_EQ(info->length, bytes.size());
  EXPECT_EQ(FingerprintHex(info->fingerprint), "0x0eec1ea7b0c4e75a");
  std::string tags;
  for (const BinarySection& s : info->sections)
    tags += std::string(bpl::TagName(s.tag)) + " ";
  EXPECT_EQ(tags,
            "plan names symbols numbers definitions world fleet targets goals "
            "expressions operations ");
}

// Files of an older version, as biimaps wrote them before the current
// one, still read (vehicles in the field hold them): the same plan as the
// current golden, names and all, which re-encodes to the current bytes
// and is larger than them.
void CheckOldVersion(uint16_t version, const std::string& named,
                     const std::string& stripped) {
  for (bool strip : {false, true}) {
    SCOPED_TRACE(strip ? "stripped" : "named");
    const std::string old_bytes = ReadFile(strip ? stripped : named);
    const std::string now =
        ReadFile(strip ? "tests/data/binary/small-stripped.bpl"
                       : "tests/data/binary/small-named.bpl");
    DiagnosticList list;
    BinaryInfo info1;
    BinaryInfo info2;
    std::optional<Plan> old_plan =
        ReadBinaryPlan(old_bytes, "old.bpl", list, &info1);
    std::optional<Plan> new_plan = ReadBinaryPlan(now, "now.bpl", list, &info2);
    ASSERT_TRUE(old_plan && new_plan);
    EXPECT_TRUE(list.items().empty());
    EXPECT_EQ(info1.version, version);
    EXPECT_EQ(info2.version, bpl::kVersion);
    EXPECT_EQ(info1.fingerprint, info2.fingerprint);
    BinaryWriteResult again =
        WriteBinaryPlan(*old_plan, {.strip_names = strip});
    ASSERT_TRUE(again.ok());
    EXPECT_EQ(again->bytes, now);
    std::vector<std::string> names1;
    std::vector<std::string> names2;
    for (const Goal& g : old_plan->goals) names1.push_back(g.name);
    for (const Goal& g : new_plan->goals) names2.push_back(g.name);
    EXPECT_EQ(names1, names2);
    EXPECT_EQ(old_plan->name, new_plan->name);
    EXPECT_LT(now.size(), old_bytes.size());
  }
}

TEST(BinaryGolden, VersionOneFilesStillReadAsTheSamePlan) {
  CheckOldVersion(1, "tests/data/binary/small-v1-named.bpl",
                  "tests/data/binary/small-v1-stripped.bpl");
}

TEST(BinaryGolden, VersionTwoFilesStillReadAsTheSamePlan) {
  CheckOldVersion(2, "tests/data/binary/small-v2-named.bpl",
                  "tests/data/binary/small-v2-stripped.bpl");
}

TEST(BinaryGolden, Crc32OfTheCheckString) {
  EXPECT_EQ(bpl::Crc32("123456789"), 0xCBF43926u);
  EXPECT_EQ(bpl::Crc32(""), 0u);
}

}  // namespace
}  // namespace biimaps
