// SPDX-License-Identifier: Apache-2.0
// The lean IR's value types (compiler/compact.h): ShortString keeps every
// length, inline and on the heap, NUL-terminated; HeapOptional behaves as
// std::optional (copies deeply, compares by value).
#include "compiler/compact.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>

namespace biimaps {
namespace {

TEST(ShortStringTest, EveryLengthRoundTrips) {
  for (size_t n = 0; n <= 40; ++n) {
    const std::string s(n, static_cast<char>('a' + n % 26));
    ShortString t(s);
    EXPECT_EQ(t.size(), n);
    EXPECT_EQ(t.empty(), n == 0);
    EXPECT_EQ(t.view(), s);
    EXPECT_EQ(std::string(t.c_str()), s);  // NUL-terminated at every length
    ShortString copy = t;
    EXPECT_EQ(copy, t);
    ShortString moved = std::move(copy);
    EXPECT_EQ(moved.view(), s);
    EXPECT_TRUE(copy.empty());  // NOLINT(bugprone-use-after-move)
  }
  EXPECT_EQ(sizeof(ShortString), 16u);
}

TEST(ShortStringTest, AssignsAndCompares) {
  ShortString s;
  EXPECT_TRUE(s.empty());
  s = "a longer text than fifteen characters";
  EXPECT_EQ(s, "a longer text than fifteen characters");
  s = std::string("short");
  EXPECT_EQ(s, "short");
  EXPECT_NE(s, "shorter");
  s.assign(s.view().substr(1));  // from its own characters
  EXPECT_EQ(s, "hort");
  EXPECT_LT(ShortString("abc"), ShortString("abd"));
  EXPECT_EQ("x" + ShortString("y"), "xy");
  s.clear();
  EXPECT_TRUE(s.empty());
}

struct Pair {
  int a = 0;
  int b = 0;
  friend bool operator==(const Pair&, const Pair&) = default;
};

TEST(HeapOptionalTest, BehavesAsOptional) {
  HeapOptional<Pair> p;
  EXPECT_FALSE(p.has_value());
  EXPECT_EQ(p, std::nullopt);
  p = Pair{1, 2};
  ASSERT_TRUE(p);
  EXPECT_EQ(p->b, 2);
  HeapOptional<Pair> q = p;  // deep copy
  q->a = 5;
  EXPECT_EQ(p->a, 1);
  EXPECT_FALSE(p == q);
  q->a = 1;
  EXPECT_TRUE(p == q);
  p.emplace().b = 7;
  EXPECT_EQ(*p, (Pair{0, 7}));
  p = std::nullopt;
  EXPECT_FALSE(p.has_value());
  EXPECT_EQ(p.value_or(Pair{3, 4}), (Pair{3, 4}));
  p = std::optional<Pair>(Pair{8, 9});
  EXPECT_EQ(p->a, 8);
  EXPECT_EQ(sizeof(p), sizeof(void*));
}

}  // namespace
}  // namespace biimaps
