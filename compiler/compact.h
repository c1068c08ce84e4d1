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
//  - HeapString: the same interface in 8 bytes, every character on the
//    heap, for texts that almost every record leaves empty (a message's
//    text and source, an operation's enable, action type and capability).
//  - CompactVector<T>: a vector of a trivially copyable T in 8 bytes
//    (size, capacity and elements in one heap block, none when empty), for
//    the index lists of goals and expressions. It has the part of
//    std::vector's interface the IR's readers and writers use; its
//    iterators are pointers, so it converts to std::span.
#ifndef BIIMAPS_COMPILER_COMPACT_H_
#define BIIMAPS_COMPILER_COMPACT_H_

#include <algorithm>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <iterator>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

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

class HeapString {
 public:
  HeapString() = default;
  HeapString(std::string_view s) { Set(s); }
  HeapString(const char* s) : HeapString(std::string_view(s)) {}
  HeapString(const std::string& s) : HeapString(std::string_view(s)) {}
  HeapString(const HeapString& other) : HeapString(other.view()) {}
  HeapString(HeapString&& other) noexcept = default;
  ~HeapString() = default;

  HeapString& operator=(const HeapString& other) {
    if (this != &other) assign(other.view());
    return *this;
  }
  HeapString& operator=(HeapString&& other) noexcept = default;
  HeapString& operator=(std::string_view s) {
    assign(s);
    return *this;
  }
  HeapString& operator=(const char* s) {
    assign(std::string_view(s));
    return *this;
  }
  HeapString& operator=(const std::string& s) {
    assign(std::string_view(s));
    return *this;
  }
  void assign(std::string_view s) {
    // s may point into this string's own characters: copy first.
    HeapString copy(s);
    *this = std::move(copy);
  }
  void clear() { p_.reset(); }

  [[nodiscard]] bool empty() const { return !p_; }
  [[nodiscard]] size_t size() const { return p_ ? p_->size() : 0; }
  [[nodiscard]] size_t length() const { return size(); }
  [[nodiscard]] const char* data() const { return p_ ? p_->c_str() : ""; }
  [[nodiscard]] const char* c_str() const { return data(); }
  [[nodiscard]] const char* begin() const { return data(); }
  [[nodiscard]] const char* end() const { return data() + size(); }
  [[nodiscard]] char operator[](size_t i) const { return data()[i]; }
  [[nodiscard]] std::string_view view() const {
    return p_ ? std::string_view(*p_) : std::string_view();
  }
  [[nodiscard]] std::string str() const { return std::string(view()); }
  operator std::string_view() const { return view(); }

  friend bool operator==(const HeapString& a, const HeapString& b) {
    return a.view() == b.view();
  }
  friend bool operator==(const HeapString& a, std::string_view b) {
    return a.view() == b;
  }
  friend bool operator==(const HeapString& a, const char* b) {
    return a.view() == std::string_view(b);
  }
  friend bool operator==(const HeapString& a, const std::string& b) {
    return a.view() == std::string_view(b);
  }
  friend std::strong_ordering operator<=>(const HeapString& a,
                                          const HeapString& b) {
    return a.view() <=> b.view();
  }
  friend std::ostream& operator<<(std::ostream& os, const HeapString& s) {
    return os << s.view();
  }

 private:
  // Empty is no allocation, so a non-null p_ always holds characters.
  void Set(std::string_view s) {
    if (s.empty()) {
      p_.reset();
    } else {
      p_ = std::make_unique<std::string>(s);
    }
  }
  std::unique_ptr<std::string> p_;
};

inline std::string operator+(std::string a, const HeapString& b) {
  a.append(b.view());
  return a;
}

template <class T>
class CompactVector {
  static_assert(std::is_trivially_copyable_v<T>,
                "CompactVector copies its elements as bytes");

 public:
  using value_type = T;
  using size_type = size_t;
  using iterator = T*;
  using const_iterator = const T*;
  using reference = T&;
  using const_reference = const T&;

  CompactVector() = default;
  CompactVector(std::initializer_list<T> items) {
    assign(items.begin(), items.end());
  }
  CompactVector(const CompactVector& other) {
    assign(other.begin(), other.end());
  }
  CompactVector(CompactVector&& other) noexcept : b_(other.b_) {
    other.b_ = nullptr;
  }
  ~CompactVector() { ::operator delete(b_); }
  CompactVector& operator=(const CompactVector& other) {
    if (this != &other) assign(other.begin(), other.end());
    return *this;
  }
  CompactVector& operator=(CompactVector&& other) noexcept {
    if (this != &other) {
      ::operator delete(b_);
      b_ = other.b_;
      other.b_ = nullptr;
    }
    return *this;
  }
  CompactVector& operator=(std::initializer_list<T> items) {
    assign(items.begin(), items.end());
    return *this;
  }

  [[nodiscard]] size_t size() const { return b_ ? b_->size : 0; }
  [[nodiscard]] size_t capacity() const { return b_ ? b_->capacity : 0; }
  [[nodiscard]] bool empty() const { return size() == 0; }
  [[nodiscard]] T* data() { return b_ ? Items(b_) : nullptr; }
  [[nodiscard]] const T* data() const { return b_ ? Items(b_) : nullptr; }
  [[nodiscard]] T* begin() { return data(); }
  [[nodiscard]] T* end() { return data() + size(); }
  [[nodiscard]] const T* begin() const { return data(); }
  [[nodiscard]] const T* end() const { return data() + size(); }
  [[nodiscard]] const T* cbegin() const { return begin(); }
  [[nodiscard]] const T* cend() const { return end(); }
  [[nodiscard]] std::reverse_iterator<T*> rbegin() {
    return std::reverse_iterator<T*>(end());
  }
  [[nodiscard]] std::reverse_iterator<T*> rend() {
    return std::reverse_iterator<T*>(begin());
  }
  [[nodiscard]] std::reverse_iterator<const T*> rbegin() const {
    return std::reverse_iterator<const T*>(end());
  }
  [[nodiscard]] std::reverse_iterator<const T*> rend() const {
    return std::reverse_iterator<const T*>(begin());
  }
  [[nodiscard]] T& operator[](size_t i) { return data()[i]; }
  [[nodiscard]] const T& operator[](size_t i) const { return data()[i]; }
  [[nodiscard]] T& front() { return data()[0]; }
  [[nodiscard]] const T& front() const { return data()[0]; }
  [[nodiscard]] T& back() { return data()[size() - 1]; }
  [[nodiscard]] const T& back() const { return data()[size() - 1]; }

  void reserve(size_t n) {
    if (n > capacity()) Grow(n);
  }
  void push_back(const T& value) {
    const T copy = value;  // value may be one of this vector's elements
    if (size() == capacity()) Grow(std::max<size_t>(4, 2 * capacity()));
    Items(b_)[b_->size++] = copy;
  }
  template <class... Args>
  T& emplace_back(Args&&... args) {
    push_back(T{std::forward<Args>(args)...});
    return back();
  }
  void pop_back() { --b_->size; }
  void clear() {
    if (b_) b_->size = 0;
  }
  void resize(size_t n, const T& value = T{}) {
    reserve(n);
    for (size_t i = size(); i < n; ++i) Items(b_)[i] = value;
    if (b_) b_->size = static_cast<uint32_t>(n);
  }
  void assign(size_t n, const T& value) {
    clear();
    resize(n, value);
  }
  template <class It>
  requires(!std::is_integral_v<It>) void assign(It first, It last) {
    clear();
    insert(end(), first, last);
  }
  // Appends or inserts [first, last), which must not point into *this.
  template <class It>
  requires(!std::is_integral_v<It>) T* insert(const T* at, It first, It last) {
    const auto pos = static_cast<size_t>(at - begin());
    const auto n = static_cast<size_t>(std::distance(first, last));
    if (n == 0) return begin() + pos;
    if (size() + n > capacity()) Grow(std::max(size() + n, 2 * capacity()));
    T* items = Items(b_);
    std::memmove(items + pos + n, items + pos, (size() - pos) * sizeof(T));
    std::copy(first, last, items + pos);
    b_->size += static_cast<uint32_t>(n);
    return items + pos;
  }
  T* erase(const T* first, const T* last) {
    const auto pos = static_cast<size_t>(first - begin());
    const auto n = static_cast<size_t>(last - first);
    if (n == 0) return begin() + pos;
    T* items = Items(b_);
    std::memmove(items + pos, items + pos + n, (size() - pos - n) * sizeof(T));
    b_->size -= static_cast<uint32_t>(n);
    return items + pos;
  }
  T* erase(const T* at) { return erase(at, at + 1); }

  friend bool operator==(const CompactVector& a, const CompactVector& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  friend bool operator==(const CompactVector& a, const std::vector<T>& b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

 private:
  struct Block {
    uint32_t size;
    uint32_t capacity;
  };
  static_assert(alignof(T) <= alignof(std::max_align_t));
  static constexpr size_t kHeader =
      (sizeof(Block) + alignof(T) - 1) / alignof(T) * alignof(T);
  static T* Items(Block* b) {
    return reinterpret_cast<T*>(reinterpret_cast<char*>(b) + kHeader);
  }
  static const T* Items(const Block* b) {
    return reinterpret_cast<const T*>(reinterpret_cast<const char*>(b) +
                                      kHeader);
  }
  void Grow(size_t n) {
    auto* fresh = static_cast<Block*>(::operator new(kHeader + n * sizeof(T)));
    fresh->size = static_cast<uint32_t>(size());
    fresh->capacity = static_cast<uint32_t>(n);
    if (b_ != nullptr) {
      std::memcpy(Items(fresh), Items(b_), size() * sizeof(T));
      ::operator delete(b_);
    }
    b_ = fresh;
  }

  Block* b_ = nullptr;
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
