// The explain rows of the binary codes (compiler/rule_help.def, 6xx): the
// bad example, a broken binary written as "<!-- bpl: HEX -->", gives its
// code when read; the good example lints clean and compiles.
#include <gtest/gtest.h>

#include "compiler/binary_reader.h"
#include "compiler/binary_writer.h"
#include "compiler/rule_help.h"
#include "tests/compiler/binary_test_util.h"

namespace biimaps {
namespace {

// The bytes of a "<!-- bpl: HEX -->" example.
std::string BinaryOfExample(std::string_view example) {
  constexpr std::string_view kOpen = "<!-- bpl:";
  constexpr std::string_view kClose = "-->";
  EXPECT_TRUE(example.starts_with(kOpen)) << example;
  EXPECT_TRUE(example.ends_with(kClose)) << example;
  example.remove_prefix(kOpen.size());
  example.remove_suffix(kClose.size());
  return testing::FromHex(std::string(example));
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
        ReadBinaryPlan(BinaryOfExample(help.bad_example), "bad.bpl", list));
    ASSERT_EQ(list.items().size(), 1u);
    EXPECT_EQ(list.items()[0].code, help.code) << list.items()[0].message;

    DiagnosticList good_list;
    std::optional<Plan> good =
        testing::ParseCleanPlan(std::string(help.good_example), good_list);
    ASSERT_TRUE(good);
    EXPECT_TRUE(good_list.items().empty());
    BinaryWriteResult written = WriteBinaryPlan(*good, {.strip_names = true});
    ASSERT_TRUE(written.ok());
    if (help.code == Code::kChecksumMismatch ||
        help.code == Code::kFingerprintMismatch) {
      // One byte apart from the real thing, besides a recomputed checksum.
      std::string bad = BinaryOfExample(help.bad_example);
      ASSERT_EQ(bad.size(), written.bytes.size());
      int differ = 0;
      for (size_t i = 0; i + 4 < bad.size(); ++i)
        differ += bad[i] != written.bytes[i];
      EXPECT_EQ(differ, 1);
    }
    if (help.code == Code::kBinaryMalformed) {
      EXPECT_EQ(BinaryOfExample(help.bad_example),
                written.bytes.substr(0, written.bytes.size() - 1));
    }
  }
  EXPECT_EQ(rows, 4);
}

}  // namespace
}  // namespace biimaps
