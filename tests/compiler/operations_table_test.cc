// SPDX-License-Identifier: Apache-2.0
// compiler/operations.def is the one list of operation kinds. These tests
// hold the places that cannot be generated from it to the table: the XSD's
// Operation choice, the plan-language reference's operations table and
// the binary format's kind numbers.
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <string>
#include <vector>

#include "compiler/binary_format.h"
#include "compiler/plan.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

std::vector<std::string> TableNames() {
  std::vector<std::string> names;
  for (OpKind kind : kOpKinds) names.emplace_back(OpKindName(kind));
  return names;
}

// The element names of the complexType `type`'s content, in order.
std::vector<std::string> XsdElementsOf(std::string_view xsd,
                                       const std::string& type) {
  const std::string open = "<xs:complexType name=\"" + type + "\">";
  size_t begin = xsd.find(open);
  if (begin == std::string_view::npos) return {};
  size_t end = xsd.find("</xs:complexType>", begin);
  std::string body(xsd.substr(begin, end - begin));
  std::vector<std::string> names;
  static const std::regex kElement("<xs:element name=\"([^\"]+)\"");
  for (std::sregex_iterator it(body.begin(), body.end(), kElement), last;
       it != last; ++it) {
    names.push_back((*it)[1]);
  }
  return names;
}

TEST(OperationsTableTest, XsdOperationChoiceNamesTheTableInOrder) {
  EXPECT_EQ(XsdElementsOf(schema::PlanSchema(), "Operation"), TableNames());
}

TEST(OperationsTableTest, NumbersAreRowPositionsAndFitTheBinaryField) {
  for (size_t i = 0; i < kOpKindCount; ++i) {
    EXPECT_EQ(static_cast<size_t>(kOpKinds[i]), i) << OpKindName(kOpKinds[i]);
  }
  EXPECT_LE(kOpKindCount, size_t{1} << bpl::kOpKindBits);
  EXPECT_EQ(bpl::kOpFieldsByKind.size(), kOpKindCount);
}

TEST(OperationsTableTest, ElementNamesMapBackToTheirKinds) {
  for (OpKind kind : kOpKinds) {
    ASSERT_TRUE(OpKindFromName(OpKindName(kind)).has_value());
    EXPECT_EQ(*OpKindFromName(OpKindName(kind)), kind);
  }
  EXPECT_FALSE(OpKindFromName("dock").has_value());
  EXPECT_FALSE(OpKindFromName("").has_value());
}

// docs/binary-format.md spells the numbers out ("waypoint 0, lawnmower
// 1, ..."); they are on disk, so the text must be the table's.
TEST(OperationsTableTest, BinaryFormatDocListsTheNumbers) {
  std::string doc =
      testing::ReadFile(testing::SourcePath("docs/binary-format.md"));
  std::string expected;
  for (OpKind kind : kOpKinds) {
    if (!expected.empty()) expected += ", ";
    expected += std::string(OpKindName(kind)) + " " +
                std::to_string(static_cast<int>(kind));
  }
  // The doc wraps lines: compare with whitespace runs folded to one space.
  std::string folded = std::regex_replace(doc, std::regex("\\s+"), " ");
  EXPECT_NE(folded.find(expected), std::string::npos) << expected;
}

// docs/plan-language.md's operations table: one row per kind with its
// class and the capabilities it needs.
TEST(OperationsTableTest, PlanLanguageDocHasARowPerKind) {
  std::string doc =
      testing::ReadFile(testing::SourcePath("docs/plan-language.md"));
  std::map<std::string, std::pair<std::string, std::string>> rows;
  static const std::regex kRow(
      "\\n\\| `([a-z]+)` \\| ([a-z]+)[^|]* \\| ([^|\\n]+) \\|");
  for (std::sregex_iterator it(doc.begin(), doc.end(), kRow), last; it != last;
       ++it) {
    rows[(*it)[1]] = {(*it)[2], (*it)[3]};
  }
  for (OpKind kind : kOpKinds) {
    std::string name(OpKindName(kind));
    ASSERT_TRUE(rows.count(name)) << "no row for " << name;
    const auto& [op_class, needs] = rows[name];
    std::string want_class = IsMotion(kind)    ? "motion"
                             : IsPayload(kind) ? "payload"
                                               : "other";
    EXPECT_EQ(op_class, want_class) << name;
    Operation op;
    op.kind = kind;
    std::string want_needs;
    for (const std::string& cap : RequiredCapabilities(op)) {
      want_needs += (want_needs.empty() ? "`" : ", `") + cap + "`";
    }
    const bool has_capability =
        (bpl::kOpFieldsByKind[static_cast<size_t>(kind)] &
         bpl::Bit(bpl::OpField::kCapability)) != 0;
    if (has_capability) {
      want_needs += want_needs.empty() ? "its `capability`, if given"
                                       : ", and its `capability`, if given";
    } else if (want_needs.empty()) {
      want_needs = "nothing";
    }
    EXPECT_EQ(needs, want_needs) << name;
  }
}

// The capability column adds the operation's own capability for kinds
// with that field.
TEST(OperationsTableTest, ActionNeedsItsCapability) {
  Operation op;
  op.kind = OpKind::kAction;
  EXPECT_TRUE(RequiredCapabilities(op).empty());
  op.mutable_extra().capability = "winch";
  EXPECT_EQ(RequiredCapabilities(op), std::vector<std::string>{"winch"});
  op.kind = OpKind::kInspect;
  EXPECT_EQ(RequiredCapabilities(op),
            (std::vector<std::string>{"camera", "hover"}));
}

}  // namespace
}  // namespace biimaps
