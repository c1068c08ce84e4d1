// SPDX-License-Identifier: Apache-2.0
// Small value types that keep the plan IR (compiler/plan.h) lean, so a plan
// of a million goals costs little more than its file (docs/performance.md,
// "Memory"):
//  - HeapOptional<T>: an optional T kept on the heap, 8 bytes when empty.
//    It has std::optional's interface (has_value, *, ->, emplace, reset,
//    = value, = std::nullopt) and its value semantics (deep copy, compare
//    by value), so a field that is usually absent changes type and not its
//    readers.
//  - ShortString: a string of 16 bytes, its characters inline up to 15 and
//    on the heap past that, for the short, usually empty texts of
//    expressions and operations. It reads as a std::string_view and is
//    NUL-terminated (c_str).
#ifndef BIIMAPS_COMPILER_COMPACT_H_
#define BIIMAPS_COMPILER_COMPACT_H_

#include <compare>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>

namespace biimaps {

// The converting constructors of both types are implicit on purpose: they
// stand in for std::optional<T> and std::string fields, whose readers and
// writers assign and pass plain values.
template <class T>
class HeapOptional {
 public:
  HeapOptional() = default;
  HeapOptional(std::nullopt_t /*none*/) {}
  HeapOptional(const T& value) : p_(std::make_unique<T>(value)) {}
  HeapOptional(T&& value) : p_(std::make_unique<T>(std::move(value))) {}
  HeapOptional(const std::optional<T>& value)
      : p_(value ? std::make_unique<T>(*value) : nullptr) {}
  HeapOptional(const HeapOptional& other)
      : p_(other.p_ ? std::make_unique<T>(*other.p_) : nullptr) {}
  HeapOptional(HeapOptional&&) noexcept = default;
  ~HeapOptional() = default;

  HeapOptional& operator=(const HeapOptional& other) {
    if (this != &other)
      p_ = other.p_ ? std::make_unique<T>(*other.p_) : nullptr;
    return *this;
  }
  HeapOptional& operator=(HeapOptional&&) noexcept = default;
  HeapOptional& operator=(std::nullopt_t /*none*/) {
    p_.reset();
    return *this;
  }
  HeapOptional& operator=(const T& value) {
    emplace(value);
    return *this;
  }
  HeapOptional& operator=(T&& value) {
    emplace(std::move(value));
    return *this;
  }
  HeapOptional& operator=(const std::optional<T>& value) {
    if (value) {
      emplace(*value);
    } else {
      p_.reset();
    }
    return *this;
  }

  template <class... Args>
  T& emplace(Args&&... args) {
    p_ = std::make_unique<T>(T{std::forward<Args>(args)...});
    return *p_;
  }
  void reset() { p_.reset(); }

  [[nodiscard]] bool has_value() const { return p_ != nullptr; }
  explicit operator bool() const { return p_ != nullptr; }
  [[nodiscard]] T& operator*() { return *p_; }
  [[nodiscard]] const T& operator*() const { return *p_; }
  [[nodiscard]] T* operator->() { return p_.get(); }
  [[nodiscard]] const T* operator->() const { return p_.get(); }
  [[nodiscard]] T& value() { return *p_; }
  [[nodiscard]] const T& value() const { return *p_; }
  template <class U>
  [[nodiscard]] T value_or(U&& fallback) const {
    return p_ ? *p_ : static_cast<T>(std::forward<U>(fallback));
  }

  // Both empty, or both set to equal values (as std::optional compares).
  friend bool operator==(const HeapOptional& a, const HeapOptional& b) {
    if (!a.p_ || !b.p_) return !a.p_ && !b.p_;
    return *a.p_ == *b.p_;
  }
  friend bool operator==(const HeapOptional& a, std::nullopt_t /*none*/) {
    return !a.p_;
  }

 private:
  std::unique_ptr<T> p_;
};

class ShortString {
 public:
  static constexpr size_t kInline = 15;

  ShortString() { Clear(); }
  ShortString(std::string_view s) { Set(s); }
  ShortString(const char* s) : ShortString(std::string_view(s)) {}
  ShortString(const std::string& s) : ShortString(std::string_view(s)) {}
  ShortString(const ShortString& other) : ShortString(other.view()) {}
  ShortString(ShortString&& other) noexcept : u_(other.u_) { other.Clear(); }
  ~ShortString() { Free(); }

  ShortString& operator=(const ShortString& other) {
    if (this != &other) assign(other.view());
    return *this;
  }
  ShortString& operator=(ShortString&& other) noexcept {
    if (this != &other) {
      Free();
      u_ = other.u_;
      other.Clear();
    }
    return *this;
  }
  ShortString& operator=(std::string_view s) {
    assign(s);
    return *this;
  }
  ShortString& operator=(const char* s) {
    assign(std::string_view(s));
    return *this;
  }
  ShortString& operator=(const std::string& s) {
    assign(std::string_view(s));
    return *this;
  }

  void assign(std::string_view s) {
    // s may point into this string's own characters: copy first, then free.
    ShortString copy(s);
    *this = std::move(copy);
  }
  void clear() {
    Free();
    Clear();
  }

  [[nodiscard]] bool empty() const { return size() == 0; }
  [[nodiscard]] size_t size() const {
    return OnHeap() ? u_.heap.size
                    : kInline - static_cast<size_t>(u_.bytes[kInline]);
  }
  [[nodiscard]] size_t length() const { return size(); }
  [[nodiscard]] const char* data() const {
    return OnHeap() ? u_.heap.ptr : u_.bytes;
  }
  [[nodiscard]] const char* c_str() const { return data(); }
  [[nodiscard]] const char* begin() const { return data(); }
  [[nodiscard]] const char* end() const { return data() + size(); }
  [[nodiscard]] char operator[](size_t i) const { return data()[i]; }
  [[nodiscard]] std::string_view view() const { return {data(), size()}; }
  [[nodiscard]] std::string str() const { return std::string(view()); }
  operator std::string_view() const { return view(); }

  friend bool operator==(const ShortString& a, const ShortString& b) {
    return a.view() == b.view();
  }
  friend bool operator==(const ShortString& a, std::string_view b) {
    return a.view() == b;
  }
  friend bool operator==(const ShortString& a, const char* b) {
    return a.view() == std::string_view(b);
  }
  friend bool operator==(const ShortString& a, const std::string& b) {
    return a.view() == std::string_view(b);
  }
  friend std::strong_ordering operator<=>(const ShortString& a,
                                          const ShortString& b) {
    return a.view() <=> b.view();
  }
  friend std::ostream& operator<<(std::ostream& os, const ShortString& s) {
    return os << s.view();
  }

 private:
  // The last byte tells the two forms apart: 15 minus the inline size
  // (so a string of 15 ends in the NUL it needs), or kHeapTag with the
  // characters, NUL-terminated, behind heap.ptr.
  static constexpr unsigned char kHeapTag = 0xFF;
  struct Heap {
    char* ptr;
    uint32_t size;
  };
  union Rep {
    Heap heap;
    char bytes[16];
  };
  static_assert(sizeof(Rep) == 16);

  [[nodiscard]] bool OnHeap() const {
    return static_cast<unsigned char>(u_.bytes[kInline]) == kHeapTag;
  }
  void Clear() {
    std::memset(u_.bytes, 0, sizeof(u_.bytes));
    u_.bytes[kInline] = static_cast<char>(kInline);
  }
  void Free() {
    if (OnHeap()) delete[] u_.heap.ptr;
  }
  void Set(std::string_view s) {
    Clear();
    if (s.size() <= kInline) {
      if (!s.empty()) std::memcpy(u_.bytes, s.data(), s.size());
      u_.bytes[kInline] = static_cast<char>(kInline - s.size());
      return;
    }
    char* p = new char[s.size() + 1];
    std::memcpy(p, s.data(), s.size());
    p[s.size()] = '\0';
    u_.heap.ptr = p;
    u_.heap.size = static_cast<uint32_t>(s.size());
    u_.bytes[kInline] = static_cast<char>(kHeapTag);
  }

  Rep u_{};
};

inline std::string operator+(std::string a, const ShortString& b) {
  a.append(b.view());
  return a;
}

}  // namespace biimaps

template <>
struct std::hash<biimaps::ShortString> {
  size_t operator()(const biimaps::ShortString& s) const noexcept {
    return std::hash<std::string_view>{}(s.view());
  }
};

#endif  // BIIMAPS_COMPILER_COMPACT_H_
