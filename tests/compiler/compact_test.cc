// SPDX-License-Identifier: Apache-2.0
// The lean IR's value types (compiler/compact.h): ShortString keeps every
// length, inline and on the heap, NUL-terminated; HeapString keeps every
// length in 8 bytes; HeapOptional behaves as std::optional (copies deeply,
// compares by value); CompactVector behaves as std::vector in 8 bytes.
#include "compiler/compact.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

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

TEST(HeapStringTest, EveryLengthRoundTrips) {
  for (size_t n = 0; n <= 40; ++n) {
    const std::string s(n, static_cast<char>('a' + n % 26));
    HeapString t(s);
    EXPECT_EQ(t.view(), s);
    EXPECT_EQ(t.size(), n);
    EXPECT_EQ(t.c_str()[n], '\0');
    HeapString copy = t;
    EXPECT_EQ(copy, t);
    HeapString moved = std::move(copy);
    EXPECT_EQ(moved.view(), s);
    EXPECT_EQ(t.empty(), n == 0);
  }
  HeapString self("a text longer than fifteen");
  self = self.view().substr(2);  // from its own characters
  EXPECT_EQ(self, "text longer than fifteen");
  self.clear();
  EXPECT_TRUE(self.empty());
  EXPECT_STREQ(self.c_str(), "");
  EXPECT_EQ("x" + HeapString("y"), "xy");
  EXPECT_EQ(sizeof(HeapString), sizeof(void*));
}

TEST(CompactVectorTest, BehavesAsVector) {
  CompactVector<uint32_t> v;
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.begin(), v.end());
  std::vector<uint32_t> want;
  for (uint32_t i = 0; i < 100; ++i) {
    v.push_back(i * 3);
    want.push_back(i * 3);
  }
  EXPECT_EQ(v, want);
  v.push_back(v[5]);  // an element of its own, across a regrowth
  want.push_back(want[5]);
  EXPECT_EQ(v, want);
  CompactVector<uint32_t> copy = v;  // deep copy
  copy[0] = 77;
  EXPECT_EQ(v[0], 0u);
  EXPECT_FALSE(copy == v);
  const std::vector<uint32_t> tail = {1, 2, 3};
  v.insert(v.begin() + 1, tail.begin(), tail.end());
  want.insert(want.begin() + 1, tail.begin(), tail.end());
  EXPECT_EQ(v, want);
  v.erase(v.begin() + 2);
  want.erase(want.begin() + 2);
  EXPECT_EQ(v, want);
  EXPECT_EQ(std::vector<uint32_t>(v.rbegin(), v.rend()),
            std::vector<uint32_t>(want.rbegin(), want.rend()));
  v.assign(3, 9u);
  EXPECT_EQ(v, (std::vector<uint32_t>{9, 9, 9}));
  v = {4, 5};
  EXPECT_EQ(v.front(), 4u);
  EXPECT_EQ(v.back(), 5u);
  v.pop_back();
  EXPECT_EQ(v.size(), 1u);
  CompactVector<uint32_t> moved = std::move(v);
  EXPECT_EQ(moved, (std::vector<uint32_t>{4}));
  moved.clear();
  EXPECT_TRUE(moved.empty());
  EXPECT_EQ(sizeof(CompactVector<uint32_t>), sizeof(void*));
}

}  // namespace
}  // namespace biimaps
