// SPDX-License-Identifier: Apache-2.0
// The reader as a wall: every truncation and every single-byte change of
// the small binaries, random bytes, and changes the checksum is made to
// agree with, are refused with a BIM6xx code and the byte offset -- never
// a crash, never a plan that is not the writer's own encoding.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "compiler/binary_format.h"
#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "tests/sanitizer/sanitized.h"
#include "tests/test_files.h"

using ::testing::HasSubstr;

namespace biimaps {
namespace {

using testing::ReadFile;

const std::string& Small(bool stripped) {
  static const std::string named =
      ReadFile("tests/data/binary/small-named.bpl");
  static const std::string bare =
      ReadFile("tests/data/binary/small-stripped.bpl");
  return stripped ? bare : named;
}

// The version-1 and version-2 goldens (the reader still reads them).
const std::string& SmallV1() {
  static const std::string named =
      ReadFile("tests/data/binary/small-v1-named.bpl");
  return named;
}
const std::string& SmallV2() {
  static const std::string named =
      ReadFile("tests/data/binary/small-v2-named.bpl");
  return named;
}
// A version-3 golden whose goals and operations sections are in the
// modelled form (prefix-code tables and coded heads), stripped.
const std::string& Modelled() {
  static const std::string bytes =
      ReadFile("tests/data/binary/modelled-stripped.bpl");
  return bytes;
}

// What the writer gives for `plan` in the version of `bytes` (the reader
// checks a file against the encoding of its own version).
std::string Reencoded(const Plan& plan, bool stripped,
                      const std::string& bytes) {
  const auto version =
      static_cast<uint16_t>(bpl::LittleEndian(bytes, bpl::kVersionOffset, 2));
  BinaryWriteResult r = internal::WriteBinaryPlanVersion(
      plan, {.strip_names = stripped}, version);
  return r.ok() ? r->bytes : r.status().message();
}

// Reads `bytes`; when refused, exactly one diagnostic of a binary code
// with "byte N" in its message. Returns whether a plan came back.
bool ReadChecked(const std::string& bytes, const std::string& what) {
  DiagnosticList list;
  std::optional<Plan> plan = ReadBinaryPlan(bytes, "hostile.bpl", list);
  if (plan) {
    EXPECT_TRUE(list.items().empty()) << what;
    return true;
  }
  EXPECT_EQ(list.items().size(), 1u) << what;
  if (list.items().empty()) return false;
  const Diagnostic& d = list.items()[0];
  auto code = static_cast<int>(d.code);
  EXPECT_TRUE(code >= 601 && code <= 604) << what << ": " << d.message;
  EXPECT_THAT(d.message, HasSubstr("byte ")) << what << ": " << d.message;
  EXPECT_EQ(d.severity, Severity::kError);
  return false;
}

std::string FixCrc(std::string bytes) {
  uint32_t crc =
      bpl::Crc32(std::string_view(bytes).substr(0, bytes.size() - 4));
  for (int i = 0; i < 4; ++i)
    bytes[bytes.size() - 4 + i] = static_cast<char>(crc >> (8 * i));
  return bytes;
}

// The goldens every sweep below runs over: version 3 named and stripped
// (direct form), version 3 in the modelled form (stripped), and the
// version-1 and version-2 named files.
struct Golden {
  const std::string* bytes;
  bool stripped;
};
std::vector<Golden> Goldens() {
  return {{&Small(false), false},
          {&Small(true), true},
          {&Modelled(), true},
          {&SmallV1(), false},
          {&SmallV2(), false}};
}

TEST(BinaryHostile, TheSmallBinariesRead) {
  EXPECT_TRUE(ReadChecked(Small(false), "named"));
  EXPECT_TRUE(ReadChecked(Small(true), "stripped"));
  EXPECT_TRUE(ReadChecked(SmallV1(), "version 1"));
  EXPECT_TRUE(ReadChecked(SmallV2(), "version 2"));
  EXPECT_TRUE(ReadChecked(Modelled(), "version 3, modelled"));
}

TEST(BinaryHostile, EveryTruncationIsRefused) {
  for (const Golden& golden : Goldens()) {
    const std::string& bytes = *golden.bytes;
    for (size_t n = 0; n < bytes.size(); ++n) {
      EXPECT_FALSE(
          ReadChecked(bytes.substr(0, n), fmt::format("first {} bytes", n)));
    }
  }
}

TEST(BinaryHostile, EverySingleByteChangeIsRefused) {
  for (const Golden& golden : Goldens()) {
    std::string bytes = *golden.bytes;
    for (size_t at = 0; at < bytes.size(); ++at) {
      const char original = bytes[at];
      for (int v = 0; v < 256; ++v) {
        if (static_cast<char>(v) == original) continue;
        bytes[at] = static_cast<char>(v);
        EXPECT_FALSE(
            ReadChecked(bytes, fmt::format("byte {} set to {:02x}", at, v)));
      }
      bytes[at] = original;
    }
  }
}

// With the checksum recomputed, the section parsers themselves must hold:
// a change is refused, or it reads back as a plan whose encoding is
// exactly the changed bytes.
TEST(BinaryHostile, ChangesBehindAValidChecksum) {
  int accepted = 0;
  int refused = 0;
  // Under the sanitizers (53 s in full) every position still gets 0x00,
  // 0xFF and each single-bit flip, plus every 16th value.
  const int stride = biimaps::testing::SanitizedStride(16);
  for (const Golden& golden : Goldens()) {
    const std::string& small = *golden.bytes;
    const bool stripped = golden.stripped;
    for (size_t at = bpl::kFixedHeaderSize; at + 4 < small.size(); ++at) {
      for (int v = 0; v < 256; ++v) {
        std::string bytes = small;
        if (static_cast<char>(v) == bytes[at]) continue;
        const auto flip = static_cast<unsigned>(
            static_cast<unsigned char>(bytes[at]) ^ static_cast<unsigned>(v));
        if (v % stride != 0 && v != 0xFF && (flip & (flip - 1)) != 0) continue;
        bytes[at] = static_cast<char>(v);
        bytes = FixCrc(bytes);
        std::string what =
            fmt::format("byte {} set to {:02x}, crc fixed", at, v);
        DiagnosticList list;
        std::optional<Plan> plan = ReadBinaryPlan(bytes, "hostile.bpl", list);
        if (!plan) {
          ++refused;
          ReadChecked(bytes, what);
          continue;
        }
        ++accepted;
        EXPECT_EQ(Reencoded(*plan, stripped, bytes), bytes) << what;
      }
    }
  }
  std::printf(
      "behind a valid CRC: %d changes refused, %d read as other valid plans\n",
      refused, accepted);
  EXPECT_GT(refused, 0);
}

TEST(BinaryHostile, RandomBytes) {
  std::mt19937_64 rng(20240605);
  for (int i = 0; i < 20000; ++i) {
    std::string bytes(rng() % 300, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    // Half the time, a plausible envelope around random content, so the
    // section parsers see the noise and not only the magic check.
    if (i % 2 == 0 && bytes.size() >= 29) {
      std::copy(bpl::kMagic.begin(), bpl::kMagic.end(), bytes.begin());
      bytes[8] = static_cast<char>(1 + (i / 2) % 3);  // every version
      bytes[9] = 0;
      for (int k = 0; k < 4; ++k)
        bytes[20 + k] = static_cast<char>(bytes.size() >> (8 * k));
      bytes[24] = static_cast<char>(rng() % 12);
      bytes = FixCrc(bytes);
    }
    EXPECT_FALSE(ReadChecked(bytes, fmt::format("random buffer {}", i)));
  }
}

// Counts that would allocate or loop forever if believed: the reader
// bounds each by the bits that remain.
TEST(BinaryHostile, HugeCountsAreBoundedByTheBytesThatRemain) {
  std::string bytes = Small(false);
  DiagnosticList probe;
  BinaryInfo info;
  ASSERT_TRUE(ReadBinaryPlan(bytes, "small.bpl", probe, &info));
  for (const BinarySection& s : info.sections) {
    std::string b = bytes;
    // The first field of most sections is a LEB128 count: make it 2^32-1.
    std::string huge = "\xff\xff\xff\xff\x0f";
    b.replace(s.offset, 1, huge);
    for (int k = 0; k < 4; ++k) {
      uint32_t len = static_cast<uint32_t>(b.size());
      b[20 + k] = static_cast<char>(len >> (8 * k));
    }
    EXPECT_FALSE(ReadChecked(FixCrc(b), std::string(bpl::TagName(s.tag))));
  }
}

TEST(BinaryHostile, ExactMessages) {
  DiagnosticList list;
  std::string bytes = Small(false);
  EXPECT_FALSE(ReadBinaryPlan("", "empty.bpl", list));
  EXPECT_FALSE(ReadBinaryPlan("<plan/>", "x.bpl", list));
  EXPECT_FALSE(ReadBinaryPlan(bytes.substr(0, 30), "short.bpl", list));
  bytes[100] ^= 1;
  EXPECT_FALSE(ReadBinaryPlan(bytes, "flip.bpl", list));
  ASSERT_EQ(list.items().size(), 4u);
  EXPECT_EQ(list.items()[0].message,
            "not a binary plan: bad magic (a .bpl starts with 89 42 50 4c 0d "
            "0a 1a 0a) at byte 0");
  EXPECT_EQ(list.items()[1].code, Code::kNotABinaryPlan);
  EXPECT_EQ(list.items()[2].message,
            "malformed binary plan at byte 20: truncated: the header says 200 "
            "bytes, the "
            "file has 30");
  EXPECT_EQ(
      list.items()[3].message,
      fmt::format("checksum mismatch: the file says 0xf932aa6a, its bytes give "
                  "0x{:08x} (checksum at byte 196)",
                  bpl::Crc32(std::string_view(bytes).substr(0, 196))));
}

}  // namespace
}  // namespace biimaps
