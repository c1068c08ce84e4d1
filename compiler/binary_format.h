// SPDX-License-Identifier: Apache-2.0
// The binary plan format (.bpl), version 3 (versions 1 and 2 are still
// read):
// constants and tags shared by
// the writer, the reader and `biimaps inspect`. The layout, byte by byte
// and bit by bit, is docs/binary-format.md. The numbers below are written
// to disk and must never change meaning; a retired tag stays as a comment.
//
// File:
//   magic[8] | version u16 | flags u16 | fingerprint u64 | length u32 |
//   section count u8 | (tag u8, size LEB128) * count | section bodies |
//   CRC-32 u32            (all integers little-endian)
// Section bodies are bit streams (MSB first), zero-padded to a byte.
#ifndef BIIMAPS_COMPILER_BINARY_FORMAT_H_
#define BIIMAPS_COMPILER_BINARY_FORMAT_H_

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <string_view>
#include <vector>

namespace biimaps::bpl {

// "\x89BPL\r\n\x1a\n": a non-ASCII first byte and the line-ending bytes
// catch text-mode transfers, as PNG's signature does.
inline constexpr std::array<uint8_t, 8> kMagic = {0x89, 'B',  'P',  'L',
                                                  '\r', '\n', 0x1A, '\n'};
// What the writer writes. The reader also reads every version from
// kOldestVersion on (docs/binary-format.md, "Versions"): vehicles in the
// field hold version-1 and version-2 uploads.
inline constexpr uint16_t kVersion = 3;
inline constexpr uint16_t kOldestVersion = 1;

// Byte offsets of the fixed header.
inline constexpr size_t kVersionOffset = 8;
inline constexpr size_t kFlagsOffset = 10;
inline constexpr size_t kFingerprintOffset = 12;
inline constexpr size_t kLengthOffset = 20;
inline constexpr size_t kSectionCountOffset = 24;
inline constexpr size_t kFixedHeaderSize = 25;
inline constexpr size_t kChecksumSize = 4;

// The n-byte little-endian integer at `offset` (the header's fields; the
// reader and the signature trailer's locator read them so).
// REQUIRES: offset + n <= bytes.size(), n <= 8.
inline uint64_t LittleEndian(std::string_view bytes, size_t offset, size_t n) {
  uint64_t v = 0;
  for (size_t i = 0; i < n; ++i) {
    v |= uint64_t{static_cast<uint8_t>(bytes[offset + i])} << (8 * i);
  }
  return v;
}

// Header flags.
inline constexpr uint16_t kFlagNames = 1u << 0;  // a names section is present
inline constexpr uint16_t kKnownFlags = kFlagNames;

// Section tags, in the order sections appear (strictly ascending):
// X(enumerator, number, name), what each holds as a comment. The numbers are on
// disk; a retired tag stays as a comment and its number is never reused. Tag,
// kLastTag and TagName come from this one list.
#define BIIMAPS_BPL_SECTIONS(X)                                                \
  /* required: format, id-bits, field widths, goal counts */                   \
  X(kPlan, 1, "plan")                                                          \
  X(kNames, 2, "names")             /* optional (absent with --strip-names) */ \
  X(kSymbols, 3, "symbols")         /* required: strings a vehicle reads */    \
  X(kNumbers, 4, "numbers")         /* required: the number pool */            \
  X(kDefinitions, 5, "definitions") /* required */                             \
  X(kWorld, 6, "world")             /* present iff the plan has <world> */     \
  X(kFleet, 7, "fleet")             /* present iff the plan has <fleet> */     \
  X(kTargets, 8, "targets")         /* present iff the plan has <targets> */   \
  X(kGoals, 9, "goals")             /* required */                             \
  X(kExpressions, 10, "expressions") /* required */                            \
  X(kOperations, 11, "operations")   /* required */                            \
  X(kGeo, 12, "geo")                 /* present iff the plan has <geo-origin> */

enum class Tag : uint8_t {
#define BIIMAPS_BPL_TAG_ENUM(tag, number, name) tag = (number),
  BIIMAPS_BPL_SECTIONS(BIIMAPS_BPL_TAG_ENUM)
#undef BIIMAPS_BPL_TAG_ENUM
};
inline constexpr uint8_t kFirstTag = 1;
inline constexpr uint8_t kLastTag = [] {
  uint8_t last = 0;
#define BIIMAPS_BPL_TAG_LAST(tag, number, name) last = (number);
  BIIMAPS_BPL_SECTIONS(BIIMAPS_BPL_TAG_LAST)
#undef BIIMAPS_BPL_TAG_LAST
  return last;
}();

// "plan", "names", ...; "?" for an unknown tag.
constexpr std::string_view TagName(uint8_t tag) {
  switch (tag) {
#define BIIMAPS_BPL_TAG_NAME(tag, number, name) \
  case number:                                  \
    return name;
    BIIMAPS_BPL_SECTIONS(BIIMAPS_BPL_TAG_NAME)
#undef BIIMAPS_BPL_TAG_NAME
  }
  return "?";
}

// Expression kinds in the expressions section (3 bits): biimaps::ExprKind's
// explicit values (compiler/plan.h).
inline constexpr uint32_t kExprKindBits = 3;
// Operation kinds (4 bits): the number column of compiler/operations.def,
// which is biimaps::OpKind's value.
inline constexpr uint32_t kOpKindBits = 4;
// A goal's condition (2 bits).
enum class ConditionMode : uint8_t {
  kNone = 0,      // floating goal without a condition
  kDefault = 1,   // the front end's default (no <condition> element)
  kExplicit = 2,  // a tree follows in the expressions section
};
// What a lat/lon point of the geo section belongs to (2 bits), by index:
// a coordinate definition, a vehicle's start, a goal's operation position.
enum class GeoPointOwner : uint8_t {
  kDefinition = 0,
  kVehicle = 1,
  kOperation = 2
};
inline constexpr uint32_t kGeoOwnerBits = 2;

// A coordinate operand (2 bits).
enum class CoordMode : uint8_t { kValue = 0, kDefinition = 1, kTarget = 2 };

// Operation fields, in the order they are written. Each kind writes a
// presence bit for each field it allows (kOpFieldsByKind), then the values
// of the present ones.
enum class OpField : uint8_t {
  kPosition = 0,
  kHeading,
  kSpeed,
  kPositionTolerance,
  kHeadingTolerance,
  kEnable,
  kAbsolute,
  kLocal,
  kMode,
  kLegs,
  kLegLength,
  kSpacing,
  kDuration,
  kRadius,
  kRange,
  kActionType,
  kCapability,
  kParams,
};
inline constexpr uint32_t kOpFieldCount = 18;
constexpr uint32_t Bit(OpField f) { return 1u << static_cast<uint32_t>(f); }
constexpr uint32_t FieldMask(std::initializer_list<OpField> fields) {
  uint32_t mask = 0;
  for (OpField f : fields) mask |= Bit(f);
  return mask;
}
// The fields column of compiler/operations.def; indexed by OpKind (whose
// values are the table's numbers, in row order).
#define BIIMAPS_UNPAREN_FIELDS(...) FieldMask({__VA_ARGS__})
inline constexpr auto kOpFieldsByKind = [] {
  using enum OpField;
  return std::array{
#define BIIMAPS_OPERATION(kind, element, number, op_class, caps, fields) \
  BIIMAPS_UNPAREN_FIELDS fields,
#include "compiler/operations.def"
#undef BIIMAPS_OPERATION
  };
}();
#undef BIIMAPS_UNPAREN_FIELDS
// Every kind number fits in kOpKindBits.
static_assert(kOpFieldsByKind.size() <= (size_t{1} << kOpKindBits));

// The widths, in bits, of the plan-sized fields; stored in the plan
// section in this order, each as w-1 in 5 bits (so 1..32).
struct Widths {
  uint32_t goal = 1;        // a goal index: IndexBits(goals)
  uint32_t symbol = 1;      // a symbol index: IndexBits(symbols)
  uint32_t number = 1;      // a number-pool index: IndexBits(pool)
  uint32_t definition = 1;  // a definition index
  uint32_t variable = 1;    // a world-variable index
  uint32_t count = 1;       // any list length inside a record: ValueBits(max)
  uint32_t vehicle_id = 1;  // a vehicle id: ValueBits(max id)
  friend bool operator==(const Widths&, const Widths&) = default;
};
inline constexpr uint32_t kWidthCount = 7;

// Version 2's model-based codes (docs/binary-format.md,
// "Version 2: what plans repeat").
// Operation shapes (kind and presence bits) are coded by their place in a
// move-to-front list of at most this many recent shapes.
inline constexpr uint32_t kShapeListSize = 8;
// Numbers of an operation field, or compared with a world variable, are
// coded by their place among that column's most recent distinct values.
inline constexpr size_t kNumberCacheSize = 16;
// A goal reference in an expression: the zigzag of its distance from the
// owning goal as Exp-Golomb of order 3 (these low bits written plainly).
inline constexpr uint32_t kGoalRefLowBits = 3;

// The move-to-front list of recent operation shapes, which the writer and
// the reader update in step: a shape is coded by its place in the list,
// and a listed shape's last operation is the template of the next.
class ShapeList {
 public:
  // The place of (kind, present); size() when it is not listed.
  [[nodiscard]] size_t Find(uint32_t kind, uint32_t present) const {
    size_t pos = 0;
    while (pos < shapes_.size() &&
           (shapes_[pos].kind != kind || shapes_[pos].present != present)) {
      ++pos;
    }
    return pos;
  }
  [[nodiscard]] size_t size() const { return shapes_.size(); }
  // A new shape at the front, with goal `g`'s operation as its last; the
  // oldest shape leaves a full list.
  void Add(uint32_t kind, uint32_t present, uint32_t g) {
    if (shapes_.size() == kShapeListSize) shapes_.pop_back();
    shapes_.insert(shapes_.begin(), Shape{kind, present, g});
  }
  // Moves the shape at `pos` (< size()) to the front with goal `g` as its
  // last operation; returns the goal of the operation that was its last.
  uint32_t Use(size_t pos, uint32_t g) {
    const uint32_t last = shapes_[pos].last;
    std::rotate(shapes_.begin(), shapes_.begin() + static_cast<long>(pos),
                shapes_.begin() + static_cast<long>(pos) + 1);
    shapes_.front().last = g;
    return last;
  }
  [[nodiscard]] uint32_t front_kind() const { return shapes_.front().kind; }
  [[nodiscard]] uint32_t front_present() const {
    return shapes_.front().present;
  }

 private:
  struct Shape {
    uint32_t kind = 0;
    uint32_t present = 0;
    uint32_t last = 0;  // the goal of its last operation
  };
  std::vector<Shape> shapes_;
};

// A column's most recent distinct numbers (bit patterns), most recent
// first, kept in step by the writer and the reader.
class NumberCache {
 public:
  // The place of `bits`; size() when it is not cached.
  [[nodiscard]] size_t Find(uint64_t bits) const {
    return static_cast<size_t>(std::find(values_.begin(), values_.end(), bits) -
                               values_.begin());
  }
  [[nodiscard]] size_t size() const { return values_.size(); }
  // Moves the number at `pos` (< size()) to the front and returns it.
  uint64_t Use(size_t pos) {
    std::rotate(values_.begin(), values_.begin() + static_cast<long>(pos),
                values_.begin() + static_cast<long>(pos) + 1);
    return values_.front();
  }
  // A number not cached, at the front; the oldest leaves a full cache.
  void Add(uint64_t bits) {
    if (values_.size() == kNumberCacheSize) values_.pop_back();
    values_.insert(values_.begin(), bits);
  }

 private:
  std::vector<uint64_t> values_;
};
// Version 3's joint records (docs/binary-format.md, "Version 3: joint
// records under prefix codes"). A goal's head: its sub-goal, dependency
// and constraint counts (each clipped at kHeadClip, the excess in
// Exp-Golomb after the head), its priority and whether it is ordinary, as
// one key below kGoalHeadKeys.
inline constexpr uint32_t kHeadClip = 3;
inline constexpr uint64_t kGoalHeadKeys = uint64_t{4} * 10 * 2 * 4 * 4;
struct GoalHead {
  uint32_t children = 0;  // each clipped at kHeadClip
  uint32_t priority = 1;  // 1..10
  bool ordinary = false;
  uint32_t dependencies = 0;
  uint32_t constraints = 0;
};
constexpr uint64_t GoalHeadKey(const GoalHead& h) {
  return ((((uint64_t{h.children} * 10 + (h.priority - 1)) * 2 +
            (h.ordinary ? 1 : 0)) *
               4 +
           h.dependencies) *
          4) +
         h.constraints;
}
// REQUIRES: key < kGoalHeadKeys.
constexpr GoalHead SplitGoalHead(uint64_t key) {
  GoalHead h;
  h.constraints = static_cast<uint32_t>(key % 4);
  h.dependencies = static_cast<uint32_t>(key / 4 % 4);
  h.ordinary = key / 16 % 2 != 0;
  h.priority = static_cast<uint32_t>(key / 32 % 10) + 1;
  h.children = static_cast<uint32_t>(key / 320);
  return h;
}
// An operation's head: its shape's place in the shape list (kShapeListSize
// for a new one), the same-as-template bits of its present fields (bit j
// for the j-th present field in field order), and the mode of its position
// and of its tolerance when written (kCoordNone when absent or copied,
// kCoordDefinition, kCoordTarget, or kCoordValue plus three bits: x, y, z
// each set when it equals its column's last value).
inline constexpr uint64_t kCoordNone = 0;
inline constexpr uint64_t kCoordDefinition = 1;
inline constexpr uint64_t kCoordTarget = 2;
inline constexpr uint64_t kCoordValue = 3;
inline constexpr uint64_t kCoordModes = 11;
inline constexpr uint64_t kShapePlaces = kShapeListSize + 1;
inline constexpr uint64_t kOpHeadKeys = kShapePlaces * kCoordModes * kCoordModes
                                        << kOpFieldCount;
struct OpHead {
  uint64_t place = 0;
  uint64_t position = kCoordNone;
  uint64_t tolerance = kCoordNone;
  uint64_t same = 0;  // below 2^(present fields)
};
constexpr uint64_t OpHeadKey(const OpHead& h) {
  return h.place +
         kShapePlaces *
             (h.position + kCoordModes * (h.tolerance + kCoordModes * h.same));
}
// REQUIRES: key < kOpHeadKeys.
constexpr OpHead SplitOpHead(uint64_t key) {
  OpHead h;
  h.place = key % kShapePlaces;
  key /= kShapePlaces;
  h.position = key % kCoordModes;
  key /= kCoordModes;
  h.tolerance = key % kCoordModes;
  h.same = key / kCoordModes;
  return h;
}
// A name's numeric suffix: at most this many trailing decimal digits.
inline constexpr uint32_t kNameNumberDigits = 9;
// Decimal pool entries: m * 10^q with m below 10^17 (the longest
// shortest-round-trip spelling of a double) and q in this range.
inline constexpr int32_t kMinDecimalExponent = -400;
inline constexpr int32_t kMaxDecimalExponent = 400;
inline constexpr uint64_t kMaxDecimalMantissa = 100'000'000'000'000'000ull;

// Widths fixed by the format.
inline constexpr uint32_t kWidthFieldBits = 5;   // a width w is stored as w-1
inline constexpr uint32_t kIdBitsFieldBits = 5;  // id-bits stored as n-1
inline constexpr uint32_t kPriorityBits = 4;
inline constexpr uint32_t kCodeBits = 10;  // suppressed codes, 0..999
inline constexpr uint32_t kEnableLengthBits = 5;
inline constexpr uint32_t kCompareOpBits = 3;

// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320, init and final
// xor 0xFFFFFFFF; "123456789" -> 0xCBF43926). Detects every error burst
// of up to 32 bits, so every single-byte change.
constexpr std::array<uint32_t, 256> MakeCrcTable() {
  std::array<uint32_t, 256> table{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    table[i] = c;
  }
  return table;
}
inline constexpr std::array<uint32_t, 256> kCrcTable = MakeCrcTable();

// Slicing-by-8 (Intel's, as zlib has it): kCrcTables[k][b] is the CRC of
// byte b followed by k zero bytes, so eight bytes take one step.
constexpr std::array<std::array<uint32_t, 256>, 8> MakeCrcTables() {
  std::array<std::array<uint32_t, 256>, 8> tables{};
  tables[0] = MakeCrcTable();
  for (size_t k = 1; k < 8; ++k) {
    for (size_t i = 0; i < 256; ++i) {
      uint32_t c = tables[k - 1][i];
      tables[k][i] = (c >> 8) ^ tables[0][c & 0xFF];
    }
  }
  return tables;
}
inline constexpr std::array<std::array<uint32_t, 256>, 8> kCrcTables =
    MakeCrcTables();

constexpr uint32_t Crc32(std::string_view bytes) {
  const auto& t = kCrcTables;
  auto at = [&](size_t i) -> uint32_t {
    return static_cast<uint8_t>(bytes[i]);
  };
  uint32_t c = 0xFFFFFFFFu;
  size_t i = 0;
  for (; bytes.size() - i >= 8; i += 8) {
    uint32_t lo =
        c ^ (at(i) | at(i + 1) << 8 | at(i + 2) << 16 | at(i + 3) << 24);
    uint32_t hi =
        at(i + 4) | at(i + 5) << 8 | at(i + 6) << 16 | at(i + 7) << 24;
    c = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^
        t[4][lo >> 24] ^ t[3][hi & 0xFF] ^ t[2][(hi >> 8) & 0xFF] ^
        t[1][(hi >> 16) & 0xFF] ^ t[0][hi >> 24];
  }
  for (; i < bytes.size(); ++i) {
    c = t[0][(c ^ at(i)) & 0xFF] ^ (c >> 8);
  }
  return c ^ 0xFFFFFFFFu;
}

// Valid UTF-8 of XML 1.0 characters, without control characters (tab and
// line breaks included: an XML attribute cannot carry them back).
inline bool IsCleanText(std::string_view s, size_t* chars) {
  size_t count = 0;
  for (size_t i = 0; i < s.size(); ++count) {
    auto c = static_cast<uint8_t>(s[i]);
    uint32_t cp = 0;
    size_t len = c < 0x80         ? 1
                 : (c >> 5) == 6  ? 2
                 : (c >> 4) == 14 ? 3
                 : (c >> 3) == 30 ? 4
                                  : 0;
    if (len == 0 || i + len > s.size()) return false;
    cp = len == 1 ? c : c & (0x7F >> len);
    for (size_t k = 1; k < len; ++k) {
      auto cc = static_cast<uint8_t>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    static constexpr uint32_t kMin[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < kMin[len] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) ||
        cp < 0x20 || cp == 0xFFFE || cp == 0xFFFF) {
      return false;
    }
    i += len;
  }
  if (chars) *chars = count;
  return true;
}

// The XSD's Name: 1 to 1024 characters, not all blank.
inline bool IsName(std::string_view s) {
  size_t chars = 0;
  return IsCleanText(s, &chars) && chars >= 1 && chars <= 1024 &&
         s.find_first_not_of(' ') != std::string_view::npos;
}

// Bits needed to tell n values apart, at least 1: the width of an index
// into a table of n entries.
constexpr uint32_t IndexBits(uint64_t n) {
  uint32_t bits = 1;
  while (bits < 64 && (uint64_t{1} << bits) < n) ++bits;
  return bits;
}
// Bits needed to write the value v, at least 1.
constexpr uint32_t ValueBits(uint64_t v) {
  uint32_t bits = 1;
  while (bits < 64 && (v >> bits) != 0) ++bits;
  return bits;
}

// A double as its shortest decimal spelling, +-mantissa * 10^exponent
// (std::to_chars, which round-trips), for version 2's number pool.
struct Decimal {
  bool negative = false;
  uint64_t mantissa = 0;
  int32_t exponent = 0;
};
// The value a decimal spells (correctly rounded, std::from_chars);
// nullopt when it is out of range or the mantissa or exponent is outside
// the format's limits.
inline std::optional<double> FromDecimal(const Decimal& d) {
  if (d.mantissa >= kMaxDecimalMantissa || d.exponent < kMinDecimalExponent ||
      d.exponent > kMaxDecimalExponent) {
    return std::nullopt;
  }
  char buf[48];
  char* const last = buf + sizeof buf;
  char* p = buf;
  if (d.negative) *p++ = '-';
  auto m = std::to_chars(p, last - 8, d.mantissa);  // 20 digits at most
  if (m.ec != std::errc()) return std::nullopt;
  p = m.ptr;
  *p++ = 'e';
  auto q = std::to_chars(p, last, d.exponent);  // 11 characters at most
  if (q.ec != std::errc()) return std::nullopt;
  p = q.ptr;
  double v = 0;
  auto [end, ec] = std::from_chars(buf, p, v, std::chars_format::scientific);
  if (ec != std::errc() || end != p) return std::nullopt;
  return v;
}
// The shortest decimal of `v`; nullopt for NaN and the infinities, and
// for any value whose decimal would not give its bits back.
inline std::optional<Decimal> ToDecimal(double v) {
  char buf[40];
  auto [end, ec] =
      std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  if (ec != std::errc()) return std::nullopt;
  Decimal d;
  const char* p = buf;
  if (p < end && *p == '-') {
    d.negative = true;
    ++p;
  }
  int digits = 0;
  for (; p < end && *p != 'e'; ++p) {
    if (*p == '.') continue;
    if (*p < '0' || *p > '9') return std::nullopt;  // inf, nan
    d.mantissa = d.mantissa * 10 + static_cast<uint64_t>(*p - '0');
    ++digits;
  }
  if (p == end || digits == 0 || digits > 17) return std::nullopt;
  int exponent = 0;
  const char* e = p + 1;
  if (e < end && *e == '+') ++e;
  if (std::from_chars(e, end, exponent).ec != std::errc()) return std::nullopt;
  d.exponent = exponent - (digits - 1);
  std::optional<double> back = FromDecimal(d);
  if (!back || std::bit_cast<uint64_t>(*back) != std::bit_cast<uint64_t>(v))
    return std::nullopt;
  return d;
}

// A name split for version 2's names section: the stem and the numeric
// suffix (at most kNameNumberDigits trailing digits, without leading
// zeros unless it is "0"); has_number false when the name ends in no digit.
struct NameParts {
  std::string_view stem;
  bool has_number = false;
  uint32_t number = 0;
};
constexpr NameParts SplitName(std::string_view s) {
  size_t j = s.size();
  while (j > 0 && s.size() - j < kNameNumberDigits && s[j - 1] >= '0' &&
         s[j - 1] <= '9') {
    --j;
  }
  if (j == s.size()) return {s, false, 0};
  while (j + 1 < s.size() && s[j] == '0') ++j;
  NameParts parts{s.substr(0, j), true, 0};
  for (size_t i = j; i < s.size(); ++i)
    parts.number = parts.number * 10 + static_cast<uint32_t>(s[i] - '0');
  return parts;
}

}  // namespace biimaps::bpl

#endif  // BIIMAPS_COMPILER_BINARY_FORMAT_H_
