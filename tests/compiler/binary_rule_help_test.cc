// SPDX-License-Identifier: Apache-2.0
// The explain rows of the binary codes (compiler/rule_help.def, 6xx): the
// bad example, a broken binary written as "<!-- bpl: HEX -->", gives its
// code when read; the good example lints clean and compiles.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/plan_signature.h"
#include "compiler/rule_help.h"
#include "tests/compiler/binary_test_util.h"

namespace biimaps {
namespace {

// The bytes of the "<!-- bpl: HEX -->" comment an example starts with.
std::string BinaryOfExample(std::string_view example) {
  constexpr std::string_view kOpen = "<!-- bpl:";
  EXPECT_TRUE(example.starts_with(kOpen)) << example;
  example.remove_prefix(kOpen.size());
  return testing::FromHex(std::string(example.substr(0, example.find("-->"))));
}

// The keys of a "<!-- trusted: HEX -->" comment after it (the signature
// rows, BIM605-608), or none.
std::vector<PublicKey> TrustedOfExample(std::string_view example) {
  constexpr std::string_view kOpen = "<!-- trusted:";
  size_t at = example.find(kOpen);
  if (at == std::string_view::npos) return {};
  example.remove_prefix(at + kOpen.size());
  std::string bytes =
      testing::FromHex(std::string(example.substr(0, example.find("-->"))));
  EXPECT_EQ(bytes.size(), kPublicKeyBytes);
  PublicKey key{};
  std::copy_n(bytes.begin(), std::min(bytes.size(), key.size()), key.begin());
  return {key};
}

TEST(BinaryRuleHelp, BadExamplesGiveTheirCodeAndGoodOnesCompile) {
  int rows = 0;
  for (const RuleHelp& help : AllRuleHelp()) {
    auto number = static_cast<int>(help.code);
    if (number < 600 || number > 699) continue;
    ++rows;
    SCOPED_TRACE(CodeName(help.code));
    DiagnosticList list;
    EXPECT_FALSE(
        ReadTrustedBinaryPlan(BinaryOfExample(help.bad_example), "bad.bpl",
                              TrustedOfExample(help.bad_example), list));
    ASSERT_EQ(list.items().size(), 1u);
    EXPECT_EQ(list.items()[0].code, help.code) << list.items()[0].message;

    DiagnosticList good_list;
    std::optional<Plan> good =
        testing::ParseCleanPlan(std::string(help.good_example), good_list);
    ASSERT_TRUE(good);
    EXPECT_TRUE(good_list.items().empty());
    // The examples are version-1 files (compiled before version 2): the
    // reader still reads them and gives each its code, so they are compared
    // with the version-1 encoding of the good example.
    BinaryWriteResult written =
        internal::WriteBinaryPlanVersion(*good, {.strip_names = true}, 1);
    ASSERT_TRUE(written.ok());
    if (help.code == Code::kChecksumMismatch ||
        help.code == Code::kFingerprintMismatch) {
      // One byte apart from the real thing, besides a recomputed checksum.
      std::string bad = BinaryOfExample(help.bad_example);
      ASSERT_EQ(bad.size(), written->bytes.size());
      int differ = 0;
      for (size_t i = 0; i + 4 < bad.size(); ++i)
        differ += bad[i] != written->bytes[i];
      EXPECT_EQ(differ, 1);
    }
    if (help.code == Code::kPlanUnsigned) {
      EXPECT_EQ(BinaryOfExample(help.bad_example), written->bytes);
    }
    if (help.code == Code::kMalformedSignature) {
      // The good example signed with the trusted key, one byte short.
      std::string bad = BinaryOfExample(help.bad_example);
      ASSERT_EQ(bad.size(), written->bytes.size() + kSignatureTrailerBytes - 1);
      EXPECT_EQ(bad.substr(0, written->bytes.size()), written->bytes);
      // The missing byte (the signature's last, 01) makes it whole again.
      DiagnosticList whole;
      EXPECT_TRUE(ReadTrustedBinaryPlan(
          bad + '\x01', "bad.bpl", TrustedOfExample(help.bad_example), whole));
      EXPECT_TRUE(whole.items().empty());
      EXPECT_FALSE(ReadTrustedBinaryPlan(
          bad + '\x02', "bad.bpl", TrustedOfExample(help.bad_example), whole));
      ASSERT_EQ(whole.items().size(), 1u);
      EXPECT_EQ(whole.items()[0].code, Code::kBadSignature);
    }
    if (help.code == Code::kBinaryMalformed) {
      EXPECT_EQ(BinaryOfExample(help.bad_example),
                written->bytes.substr(0, written->bytes.size() - 1));
    }
  }
  EXPECT_EQ(rows, 8);
}

}  // namespace
}  // namespace biimaps
