// SPDX-License-Identifier: Apache-2.0
#include "compiler/binary_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <optional>
#include <string_view>
#include <system_error>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "compiler/binary_format.h"
#include "compiler/bit_stream.h"
#include "compiler/fingerprint.h"
#include "compiler/prefix_code.h"

namespace biimaps {
namespace {

using bpl::IndexBits;
using bpl::ValueBits;

// From this many goals on, the fingerprint is hashed on a second thread
// while the sections are encoded: FNV-1a goes a byte at a time, a fifth
// of the encoding time of a large plan, and starting a thread costs tens
// of microseconds.
constexpr size_t kParallelFingerprintGoals = 10'000;

// A double that survives the trip through float32 unchanged.
bool IsFloat32Exact(double d) {
  if (std::isnan(d)) return false;
  if (std::isfinite(d) && std::fabs(d) > FLT_MAX) return false;
  auto f = static_cast<float>(d);
  return std::bit_cast<uint64_t>(static_cast<double>(f)) ==
         std::bit_cast<uint64_t>(d);
}

// The distinct bit patterns of the plan's numbers, each with its index in
// the number pool: an open-addressing hash table, since a large plan holds
// hundreds of thousands of numbers and a tree of them was most of the
// encoder's time. A slot holds key, index and mark together: one cache
// line per probe.
class NumberTable {
 public:
  NumberTable() { Rehash(1024); }

  void Insert(uint64_t bits) {
    Slot* slot = &slots_[Find(bits)];
    if (slot->used) return;
    if (2 * (size_ + 1) > slots_.size()) {
      Rehash(2 * slots_.size());
      slot = &slots_[Find(bits)];
    }
    *slot = {bits, 0, 1};
    ++size_;
  }
  // REQUIRES: Insert(bits) was called.
  [[nodiscard]] uint32_t IndexOf(uint64_t bits) const {
    return slots_[Find(bits)].index;
  }
  void SetIndex(uint64_t bits, uint32_t index) {
    slots_[Find(bits)].index = index;
  }
  // Every pattern inserted, in no particular order.
  [[nodiscard]] std::vector<uint64_t> Keys() const {
    std::vector<uint64_t> keys;
    keys.reserve(size_);
    for (const Slot& s : slots_) {
      if (s.used) keys.push_back(s.key);
    }
    return keys;
  }

 private:
  struct Slot {
    uint64_t key;
    uint32_t index;
    uint32_t used;
  };
  // splitmix64's finaliser: the patterns of round numbers differ only in
  // their top bits.
  static uint64_t Mix(uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
  }
  [[nodiscard]] size_t Find(uint64_t bits) const {
    const size_t mask = slots_.size() - 1;
    size_t i = Mix(bits) & mask;
    while (slots_[i].used && slots_[i].key != bits) i = (i + 1) & mask;
    return i;
  }
  void Rehash(size_t capacity) {
    std::vector<uint64_t> keys = Keys();
    slots_.assign(capacity, Slot{0, 0, 0});
    for (uint64_t k : keys) slots_[Find(k)] = {k, 0, 1};
  }

  std::vector<Slot> slots_;
  size_t size_ = 0;
};

// Writes the sections twice: a first pass only collects the symbols,
// numbers and largest count that the second pass then indexes with widths
// sized to them. One code path for both, so the tables always match.
class Encoder {
 public:
  Encoder(const Plan& plan, const BinaryWriteOptions& options, uint16_t version)
      : plan_(plan),
        options_(options),
        v2_(version >= 2),
        v3_(version >= 3),
        version_(version) {}

  BinaryWriteResult Run();

 private:
  void Check();
  // Both passes; the bodies go to `body`, their tags and sizes to
  // `sections`.
  void Encode(BitWriter& body,
              std::vector<std::pair<bpl::Tag, uint64_t>>& sections);
  // The header, section table, bodies and checksum.
  BinaryWriteResult Assemble(
      uint64_t fingerprint, const BitWriter& body,
      const std::vector<std::pair<bpl::Tag, uint64_t>>& sections);
  void Finalise();
  void Section(bpl::Tag tag, BitWriter& w);
  void PlanSection(BitWriter& w);
  void NamesSection(BitWriter& w);
  void SymbolsSection(BitWriter& w);
  void NumbersSection(BitWriter& w);
  void DefinitionsSection(BitWriter& w);
  void WorldSection(BitWriter& w);
  void FleetSection(BitWriter& w);
  void TargetsSection(BitWriter& w);
  void GoalsSection(BitWriter& w);
  void ExpressionsSection(BitWriter& w);
  void OperationsSection(BitWriter& w);
  void GeoSection(BitWriter& w);
  void Dependency(BitWriter& w, ExprIndex root);
  void Tree(BitWriter& w, ExprIndex root);
  void Node(BitWriter& w, const Expr& e);
  void Operation(BitWriter& w, const biimaps::Operation& op);
  void OpField(BitWriter& w, const biimaps::Operation& op, bpl::OpField f);
  bool HasField(const biimaps::Operation& op, bpl::OpField f) const;
  void Coord(BitWriter& w, const Coordinate& c);
  void Num(BitWriter& w, const Number& n);

  // s must live in plan_ (symbols_ keeps a view of it).
  void WSym(BitWriter& w, std::string_view s);
  void WNum(BitWriter& w, double v);
  void WCount(BitWriter& w, uint64_t n);
  void WIndex(BitWriter& w, uint64_t i, uint64_t size, uint32_t bits,
              std::string_view what);
  void Fail(std::string message) {
    if (error_.empty()) error_ = std::move(message);
  }

  // Version 2's pieces (docs/binary-format.md,
  // "Version 2: what plans repeat").
  void NamesV2(BitWriter& w);
  template <typename Write>
  void EachName(BitWriter& w, Write write);
  void NumbersV2(BitWriter& w);
  void GoalRef(BitWriter& w, GoalIndex goal);
  struct OpShape {
    uint32_t allowed = 0;  // the fields the kind may hold
    uint32_t present = 0;  // the fields op holds
  };
  std::optional<OpShape> Shape(const biimaps::Operation& op);
  void OperationV2(BitWriter& w, GoalIndex g);
  bool SameField(const biimaps::Operation& a, const biimaps::Operation& b,
                 bpl::OpField f) const;
  void CoordV2(BitWriter& w, const Coordinate& c, bpl::OpField f);
  void NumberFieldV2(BitWriter& w, const biimaps::Operation& op,
                     bpl::OpField field);
  void GoalV2(BitWriter& w, GoalIndex i);
  void GoalTail(BitWriter& w, const Goal& g, bool explicit_condition);
  void CachedNum(BitWriter& w, size_t column, double v);

  // Version 3's pieces (docs/binary-format.md, "Version 3: joint records
  // under prefix codes").
  template <typename Records>
  void Modelled(BitWriter& w, bpl::PrefixCode& code, Records records);
  void GoalRecords(BitWriter& w, bool modelled);
  void GoalV3(BitWriter& w, GoalIndex i);
  void OperationRecords(BitWriter& w, bool modelled);
  void OperationV3(BitWriter& w, GoalIndex g);
  uint64_t CoordHead(const Coordinate& c, bpl::OpField f) const;
  void CoordValues(BitWriter& w, const Coordinate& c, bpl::OpField f);
  // A coordinate's definition index (versions 2 and 3); a number
  // definition there fails the encoding.
  void CoordDefinition(BitWriter& w, const Coordinate& c);
  void Put(BitWriter& w, bpl::PrefixCode& code, uint64_t key) {
    if (collecting_) return code.Count(key);
    code.Write(w, key);
  }

  const Plan& plan_;
  BinaryWriteOptions options_;
  bool v2_ = true;
  bool v3_ = true;
  uint16_t version_ = bpl::kVersion;
  // Version 3: the codes of goal heads and operation heads, counted in
  // the first pass and built by Finalise.
  bpl::PrefixCode goal_code_;
  bpl::PrefixCode op_code_;
  bool collecting_ = true;
  // Version 2: the goal whose expressions are being written (goal
  // references are deltas from it), the recent operation shapes (kind,
  // presence bits) with the goal of the last operation of each, most
  // recent first, and the last value of each coordinate column.
  GoalIndex owner_ = 0;
  bpl::ShapeList shapes_;
  std::array<uint64_t, 6> column_{};
  // Per number column, its recent distinct values (CachedNum).
  std::vector<bpl::NumberCache> caches_;
  // Symbols point into plan_'s strings. The first pass fills the map; the
  // second numbers them in sorted order.
  std::unordered_map<std::string_view, uint32_t> symbols_;
  std::vector<std::string_view> sorted_symbols_;
  NumberTable numbers_;
  uint64_t max_count_ = 0;
  std::vector<uint64_t> pool32_;
  std::vector<uint64_t> pool64_;
  bpl::Widths widths_;
  std::string error_;
  // Tree's stack, kept between calls: one allocation, not one per tree.
  std::vector<std::pair<ExprIndex, ExprIndex>> tree_stack_;
};

BinaryWriteResult Encoder::Run() {
  Check();
  if (!error_.empty()) return Status(StatusCode::kEncodeError, error_);
  // PlanFingerprint only reads the plan, as the encoder does. A jthread,
  // so that a throw (bad_alloc) while encoding joins it instead of
  // terminating; a throw on the hasher's side leaves `hashed` false and
  // the hash is redone (and may throw) here.
  uint64_t fingerprint = 0;
  bool hashed = false;
  std::jthread hasher;
  if (plan_.goals.size() >= kParallelFingerprintGoals) {
    try {
      hasher = std::jthread([&] {
        try {
          fingerprint = PlanFingerprint(plan_);
          hashed = true;
        } catch (const std::exception&) {
          // hashed stays false: redone below.
        }
      });
    } catch (const std::system_error&) {
      // No thread to be had: hashed on this one below.
    }
  }
  // All section bodies go into one stream, each starting on a byte
  // boundary, so the second pass reuses the first pass's buffer.
  BitWriter body;
  std::vector<std::pair<bpl::Tag, uint64_t>> sections;  // tag, body bytes
  Encode(body, sections);
  if (hasher.joinable()) hasher.join();
  if (!error_.empty()) return Status(StatusCode::kEncodeError, error_);
  if (!hashed) fingerprint = PlanFingerprint(plan_);
  return Assemble(fingerprint, body, sections);
}

void Encoder::Encode(BitWriter& body,
                     std::vector<std::pair<bpl::Tag, uint64_t>>& sections) {
  for (int pass = 0; pass < 2 && error_.empty(); ++pass) {
    if (pass == 1) Finalise();
    sections.clear();
    body.Clear();
    for (uint8_t t = bpl::kFirstTag; t <= bpl::kLastTag; ++t) {
      auto tag = static_cast<bpl::Tag>(t);
      if (tag == bpl::Tag::kNames && options_.strip_names) continue;
      if (tag == bpl::Tag::kWorld && !plan_.has_world) continue;
      if (tag == bpl::Tag::kFleet && !plan_.has_fleet) continue;
      if (tag == bpl::Tag::kTargets && !plan_.targets) continue;
      if (tag == bpl::Tag::kGeo && !plan_.geo_origin) continue;
      const size_t start = body.bytes().size();
      Section(tag, body);
      sections.emplace_back(tag, body.bytes().size() - start);
    }
  }
}

BinaryWriteResult Encoder::Assemble(
    uint64_t fingerprint, const BitWriter& body,
    const std::vector<std::pair<bpl::Tag, uint64_t>>& sections) {
  EncodedPlan result;
  result.fingerprint = fingerprint;
  BitWriter table;
  table.Write(sections.size(), 8);
  for (const auto& [tag, size] : sections) {
    table.Write(static_cast<uint8_t>(tag), 8);
    table.WriteVarint(size);
  }
  BitWriter fixed;
  fixed.WriteLittleEndian(version_, 2);
  fixed.WriteLittleEndian(options_.strip_names ? 0 : bpl::kFlagNames, 2);
  fixed.WriteLittleEndian(result.fingerprint, 8);
  const uint64_t length = bpl::kMagic.size() + 16 + table.bytes().size() +
                          body.bytes().size() + bpl::kChecksumSize;
  if (length > UINT32_MAX) {
    return Status(
        StatusCode::kEncodeError,
        fmt::format("the binary would be {} bytes, over 4 GiB", length));
  }
  fixed.WriteLittleEndian(length, 4);
  std::string& file = result.bytes;
  file.reserve(length);
  auto append = [&file](const BitWriter& w) {
    file.append(w.bytes().begin(), w.bytes().end());
  };
  file.append(bpl::kMagic.begin(), bpl::kMagic.end());
  append(fixed);
  append(table);
  append(body);
  BitWriter crc;
  crc.WriteLittleEndian(bpl::Crc32(file), 4);
  append(crc);
  return result;
}

// What the format cannot hold, checked once up front.
void Encoder::Check() {
  const uint64_t n = plan_.goals.size();
  if (n == 0 || plan_.static_goal_count == 0 || plan_.static_goal_count > n) {
    return Fail("the plan has no root goal");
  }
  const uint64_t template_goals = n - plan_.static_goal_count;
  if (plan_.targets.has_value() != (template_goals > 0) ||
      (plan_.targets && (plan_.targets->root != plan_.static_goal_count ||
                         plan_.targets->goal_count != template_goals))) {
    return Fail(
        "the target template does not match the goals after the static tree");
  }
  if (plan_.id_bits < 1 || plan_.id_bits > 32 || plan_.format == 0) {
    return Fail(fmt::format("id-bits {} is outside 1..32", plan_.id_bits));
  }
  if (plan_.targets &&
      (plan_.targets->priority < 1 || plan_.targets->priority > 10 ||
       plan_.targets->max_per_vehicle == 0)) {
    return Fail(
        "the target template's priority or max-per-vehicle is out of range");
  }
  // The id space in 64 bits: Plan::static_id_end saturates at 2^32-1.
  uint64_t id_end = 0;
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    id_end = std::max<uint64_t>(id_end, uint64_t{plan_.goals[i].id} + 1);
  }
  if (id_end + TargetIdCount(plan_) > (uint64_t{1} << plan_.id_bits)) {
    return Fail(fmt::format("the plan needs {} ids but id-bits={} allows {}",
                            id_end + TargetIdCount(plan_), plan_.id_bits,
                            uint64_t{1} << plan_.id_bits));
  }
  for (GoalIndex i = 0; i < n; ++i) {
    const Goal& g = plan_.goals[i];
    if (g.priority < 1 || g.priority > 10) {
      return Fail(fmt::format("goal '{}' has priority {} outside 1..10", g.name,
                              g.priority));
    }
    if (g.explicit_id &&
        (i >= plan_.static_goal_count ||
         (plan_.id_bits < 32 && (g.id >> plan_.id_bits) != 0))) {
      return Fail(fmt::format(
          "goal '{}' has an explicit id the format cannot hold", g.name));
    }
    if (g.condition != kNone && g.condition >= plan_.exprs.size()) {
      return Fail(
          fmt::format("goal '{}' has a condition out of range", g.name));
    }
  }
}

// The tables in their canonical order: symbols sorted bytewise, numbers
// by bit pattern, float32-exact ones first.
void Encoder::Finalise() {
  collecting_ = false;
  sorted_symbols_.reserve(symbols_.size());
  for (const auto& [s, index] : symbols_) sorted_symbols_.push_back(s);
  std::sort(sorted_symbols_.begin(), sorted_symbols_.end());
  uint32_t i = 0;
  for (std::string_view s : sorted_symbols_) symbols_[s] = i++;
  std::vector<uint64_t> numbers = numbers_.Keys();
  std::sort(numbers.begin(), numbers.end());
  for (uint64_t bits : numbers) {
    // Version 2 keeps one list (NumbersV2).
    (v2_ || IsFloat32Exact(std::bit_cast<double>(bits)) ? pool32_ : pool64_)
        .push_back(bits);
  }
  i = 0;
  for (uint64_t bits : pool32_) numbers_.SetIndex(bits, i++);
  for (uint64_t bits : pool64_) numbers_.SetIndex(bits, i++);
  goal_code_.Build();
  op_code_.Build();
  widths_.goal = IndexBits(plan_.goals.size());
  widths_.symbol = IndexBits(symbols_.size());
  widths_.number = IndexBits(numbers.size());
  widths_.definition = IndexBits(plan_.definitions.size());
  widths_.variable = IndexBits(plan_.variables.size());
  widths_.count = ValueBits(max_count_);
  uint32_t max_id = 0;
  for (const Vehicle& v : plan_.fleet) max_id = std::max(max_id, v.id);
  widths_.vehicle_id = ValueBits(max_id);
}

void Encoder::Section(bpl::Tag tag, BitWriter& w) {
  switch (tag) {
    case bpl::Tag::kPlan:
      PlanSection(w);
      break;
    case bpl::Tag::kNames:
      NamesSection(w);
      break;
    case bpl::Tag::kSymbols:
      SymbolsSection(w);
      break;
    case bpl::Tag::kNumbers:
      NumbersSection(w);
      break;
    case bpl::Tag::kDefinitions:
      DefinitionsSection(w);
      break;
    case bpl::Tag::kWorld:
      WorldSection(w);
      break;
    case bpl::Tag::kFleet:
      FleetSection(w);
      break;
    case bpl::Tag::kTargets:
      TargetsSection(w);
      break;
    case bpl::Tag::kGoals:
      GoalsSection(w);
      break;
    case bpl::Tag::kExpressions:
      ExpressionsSection(w);
      break;
    case bpl::Tag::kOperations:
      OperationsSection(w);
      break;
    case bpl::Tag::kGeo:
      GeoSection(w);
      break;
  }
  w.Align();
}

// ------------------------------------------------------------ helpers

void Encoder::WSym(BitWriter& w, std::string_view s) {
  if (collecting_) {
    // Checked when first seen: later uses of the same string would only
    // repeat the (first-wins) error.
    if (symbols_.emplace(s, 0).second && !bpl::IsCleanText(s, nullptr)) {
      Fail(fmt::format("'{}' holds a control character or invalid UTF-8", s));
    }
    return;
  }
  w.Write(symbols_.find(s)->second, widths_.symbol);
}

void Encoder::WNum(BitWriter& w, double v) {
  auto bits = std::bit_cast<uint64_t>(v);
  if (collecting_) return numbers_.Insert(bits);
  if (v3_) return w.WriteMinimal(numbers_.IndexOf(bits), pool32_.size());
  w.Write(numbers_.IndexOf(bits), widths_.number);
}

void Encoder::WCount(BitWriter& w, uint64_t n) {
  if (n > UINT32_MAX) return Fail("a list is longer than 2^32 entries");
  max_count_ = std::max(max_count_, n);
  if (collecting_) return;
  if (v2_) return w.WriteExpGolomb(n);
  w.Write(n, widths_.count);
}

// Version 2: a goal reference in an expression as the signed distance
// from the goal that owns the expression (most point at siblings and
// children, a few goals away).
void Encoder::GoalRef(BitWriter& w, GoalIndex goal) {
  if (!v2_) return WIndex(w, goal, plan_.goals.size(), widths_.goal, "goal");
  if (goal >= plan_.goals.size()) return Fail("unresolved reference to a goal");
  if (collecting_) return;
  // Zigzag, then Exp-Golomb of order 3: distances up to a few dozen goals
  // (siblings, a group's leaves) take 4 to 8 bits.
  const int64_t d = int64_t{goal} - int64_t{owner_};
  const uint64_t z = d < 0 ? (uint64_t(-(d + 1)) << 1) | 1 : uint64_t(d) << 1;
  w.WriteExpGolomb(z >> bpl::kGoalRefLowBits);
  w.Write(z, bpl::kGoalRefLowBits);
}

void Encoder::WIndex(BitWriter& w, uint64_t i, uint64_t size, uint32_t bits,
                     std::string_view what) {
  if (i >= size) return Fail(fmt::format("unresolved reference to a {}", what));
  if (!collecting_) w.Write(i, bits);
}

// ----------------------------------------------------------- sections

void Encoder::PlanSection(BitWriter& w) {
  w.WriteVarint(plan_.format);
  w.Write(plan_.id_bits - 1, bpl::kIdBitsFieldBits);
  for (uint32_t width :
       {widths_.goal, widths_.symbol, widths_.number, widths_.definition,
        widths_.variable, widths_.count, widths_.vehicle_id}) {
    w.Write(width - 1, bpl::kWidthFieldBits);
  }
  w.WriteVarint(plan_.static_goal_count);
  w.WriteVarint(plan_.goals.size() - plan_.static_goal_count);
}

// Every name in section order (the plan's, the definitions', the
// vehicles', the goals'), each checked, written by `write`.
template <typename Write>
void Encoder::EachName(BitWriter& w, Write write) {
  auto name = [&](const std::string& s) {
    if (!bpl::IsName(s)) {
      Fail(fmt::format(
          "the name '{}' is blank, too long, or holds a control character", s));
    }
    write(s);
  };
  w.WriteVarint(1 + plan_.definitions.size() + plan_.fleet.size() +
                plan_.goals.size());
  name(plan_.name);
  for (const Definition& d : plan_.definitions) name(d.name);
  for (const Vehicle& v : plan_.fleet) name(v.name);
  for (const Goal& g : plan_.goals) name(g.name);
}

void Encoder::NamesSection(BitWriter& w) {
  if (v2_) return NamesV2(w);
  EachName(w, [&](const std::string& s) {
    w.WriteVarint(s.size());
    w.WriteBytes(s);
  });
}

// Version 2: each name against the one before it. 1 and the difference
// of the numeric suffixes when the stems agree ("G4.17" after "G4.16":
// 2 bits); otherwise 0, the length of the prefix shared with the previous
// name, and the rest as a string.
void Encoder::NamesV2(BitWriter& w) {
  std::string_view prev;
  EachName(w, [&](const std::string& s) {
    const bpl::NameParts a = bpl::SplitName(prev);
    const bpl::NameParts b = bpl::SplitName(s);
    const bool numbered =
        !prev.empty() && a.has_number && b.has_number && a.stem == b.stem;
    w.WriteBool(numbered);
    if (numbered) {
      w.WriteSignedExpGolomb(int64_t{b.number} - int64_t{a.number} - 1);
    } else {
      size_t shared = 0;
      while (shared < prev.size() && shared < s.size() &&
             prev[shared] == s[shared]) {
        ++shared;
      }
      w.WriteExpGolomb(shared);
      w.WriteExpGolomb(s.size() - shared);
      w.WriteBytes(std::string_view(s).substr(shared));
    }
    prev = s;
  });
}

void Encoder::SymbolsSection(BitWriter& w) {
  w.WriteVarint(sorted_symbols_.size());
  for (std::string_view s : sorted_symbols_) {
    w.WriteVarint(s.size());
    w.WriteBytes(s);
  }
}

void Encoder::NumbersSection(BitWriter& w) {
  if (v2_) return NumbersV2(w);
  w.WriteVarint(pool32_.size());
  w.WriteVarint(pool64_.size());
  for (uint64_t bits : pool32_) {
    auto f = static_cast<float>(std::bit_cast<double>(bits));
    w.WriteLittleEndian(std::bit_cast<uint32_t>(f), 4);
  }
  for (uint64_t bits : pool64_) w.WriteLittleEndian(bits, 8);
}

// Version 2: one list in bit-pattern order. An entry whose shortest
// decimal is +-m*10^q continues the previous decimal entry when it has its
// sign and can be written at its scale Q: "1", then m*10^(q-Q) minus the
// previous mantissa minus 1 (values ascend, so mantissas do); or "01", the
// sign, q and m; or "00" and the 64 bits (NaN, the infinities, and values
// whose decimal is longer, such as metres converted from lat/lon). The
// writer takes the shortest, the earlier on a tie.
void Encoder::NumbersV2(BitWriter& w) {
  w.WriteVarint(pool32_.size());
  // Bits of an Exp-Golomb code, and of a zigzagged one.
  auto eg = [](uint64_t v) {
    return 2 * static_cast<uint64_t>(std::bit_width(v + 1)) - 1;
  };
  auto seg = [&](int64_t v) {
    return eg(v < 0 ? (uint64_t(-(v + 1)) << 1) | 1 : uint64_t(v) << 1);
  };
  std::optional<bpl::Decimal> prev;
  for (uint64_t bits : pool32_) {
    const auto value = std::bit_cast<double>(bits);
    std::optional<bpl::Decimal> d = bpl::ToDecimal(value);
    // The cheapest of the three spellings, in this order on a tie:
    // continuing, a new decimal, the raw bits.
    const uint64_t raw_cost = 2 + 64;
    const uint64_t new_cost =
        d ? 3 + seg(d->exponent) + eg(d->mantissa) : UINT64_MAX;
    uint64_t m = 0;
    uint64_t continue_cost = UINT64_MAX;
    if (d && prev && d->negative == prev->negative &&
        d->exponent >= prev->exponent && d->exponent - prev->exponent <= 17) {
      m = d->mantissa;
      for (int32_t k = prev->exponent; k < d->exponent && m < UINT64_MAX / 10;
           ++k) {
        m *= 10;
      }
      std::optional<double> back =
          bpl::FromDecimal({d->negative, m, prev->exponent});
      if (m < bpl::kMaxDecimalMantissa && m > prev->mantissa && back &&
          std::bit_cast<uint64_t>(*back) == bits) {
        continue_cost = 1 + eg(m - prev->mantissa - 1);
      }
    }
    if (continue_cost <= new_cost && continue_cost <= raw_cost) {
      w.Write(1, 1);
      w.WriteExpGolomb(m - prev->mantissa - 1);
      prev->mantissa = m;
    } else if (new_cost <= raw_cost) {
      w.Write(1, 2);
      w.WriteBool(d->negative);
      w.WriteSignedExpGolomb(d->exponent);
      w.WriteExpGolomb(d->mantissa);
      prev = d;
    } else {
      w.Write(0, 2);
      w.WriteLittleEndian(bits, 8);
      prev.reset();
    }
  }
}

void Encoder::DefinitionsSection(BitWriter& w) {
  w.WriteVarint(plan_.definitions.size());
  for (const Definition& d : plan_.definitions) {
    bool coordinate = d.kind == Definition::Kind::kCoordinate;
    w.WriteBool(coordinate);
    if (coordinate) {
      WNum(w, d.coordinate.x);
      WNum(w, d.coordinate.y);
      WNum(w, d.coordinate.z);
    } else {
      WNum(w, d.number);
    }
  }
}

void Encoder::WorldSection(BitWriter& w) {
  w.WriteVarint(plan_.variables.size());
  for (const WorldVariable& v : plan_.variables) {
    WSym(w, v.name);
    w.WriteBool(v.type == VarType::kBool);
    for (const std::optional<double>* o : {&v.min, &v.max, &v.initial}) {
      w.WriteBool(o->has_value());
      if (*o) WNum(w, **o);
    }
    w.WriteBool(!v.source.empty());
    if (!v.source.empty()) WSym(w, v.source);
  }
}

void Encoder::FleetSection(BitWriter& w) {
  w.WriteVarint(plan_.fleet.size());
  for (const Vehicle& v : plan_.fleet) {
    if (!collecting_) w.Write(v.id, widths_.vehicle_id);
    WNum(w, v.speed);
    WNum(w, v.start.x);
    WNum(w, v.start.y);
    WNum(w, v.start.z);
    WCount(w, v.capabilities.size());
    for (const std::string& c : v.capabilities) WSym(w, c);
  }
}

// The origin, then every point written as lat/lon, in owner then index
// order (docs/binary-format.md, "12: geo"). Doubles in full (64 bits, not
// from the number pool): the pool is what vehicles read, this section only
// what the author wrote.
void Encoder::GeoSection(BitWriter& w) {
  const GeoOrigin& o = *plan_.geo_origin;
  for (double d : {o.lat, o.lon, o.height})
    w.WriteLittleEndian(std::bit_cast<uint64_t>(d), 8);
  std::vector<std::tuple<bpl::GeoPointOwner, size_t, GeoPoint>> points;
  for (size_t i = 0; i < plan_.definitions.size(); ++i) {
    if (const auto& geo = plan_.definitions[i].geo)
      points.emplace_back(bpl::GeoPointOwner::kDefinition, i, *geo);
  }
  for (size_t i = 0; i < plan_.fleet.size(); ++i) {
    if (const auto& geo = plan_.fleet[i].start_geo)
      points.emplace_back(bpl::GeoPointOwner::kVehicle, i, *geo);
  }
  for (size_t i = 0; i < plan_.goals.size(); ++i) {
    const auto& op = plan_.goals[i].operation;
    if (op && op->position && op->position->geo)
      points.emplace_back(bpl::GeoPointOwner::kOperation, i,
                          *op->position->geo);
  }
  w.WriteVarint(points.size());
  for (const auto& [owner, index, p] : points) {
    w.Write(static_cast<uint32_t>(owner), bpl::kGeoOwnerBits);
    w.WriteVarint(index);
    w.WriteLittleEndian(std::bit_cast<uint64_t>(p.lat), 8);
    w.WriteLittleEndian(std::bit_cast<uint64_t>(p.lon), 8);
  }
}

void Encoder::TargetsSection(BitWriter& w) {
  w.WriteVarint(plan_.targets->max_per_vehicle);
  w.Write(static_cast<uint32_t>(plan_.targets->priority), bpl::kPriorityBits);
}

// Version 3: a section of records in two forms, the direct one (0, then
// the records as version 2 codes them) and the modelled one (1, the
// prefix code's table, then the records with their heads coded by it);
// the writer keeps the shorter, the direct one on a tie. The first pass
// runs both, to collect the tables and count the heads.
template <typename Records>
void Encoder::Modelled(BitWriter& w, bpl::PrefixCode& code, Records records) {
  if (collecting_) {
    records(w, false);
    records(w, true);
    return;
  }
  BitWriter direct;
  direct.WriteBool(false);
  records(direct, false);
  BitWriter modelled;
  modelled.WriteBool(true);
  code.WriteTable(modelled);
  records(modelled, true);
  w.Append(modelled.bit_count() < direct.bit_count() ? modelled : direct);
}

void Encoder::GoalsSection(BitWriter& w) {
  if (!v3_) return GoalRecords(w, false);
  Modelled(w, goal_code_, [this](BitWriter& out, bool modelled) {
    GoalRecords(out, modelled);
  });
}

void Encoder::GoalRecords(BitWriter& w, bool modelled) {
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    const Goal& g = plan_.goals[i];
    if (modelled) {
      GoalV3(w, i);
      continue;
    }
    WCount(w, g.children.size());
    w.Write(static_cast<uint32_t>(g.priority), bpl::kPriorityBits);
    if (v2_) {
      GoalV2(w, i);
      continue;
    }
    w.WriteBool(g.floating);
    w.WriteBool(g.execution_lock);
    w.WriteBool(g.completion_lock);
    w.WriteBool(g.explicit_id);
    if (g.explicit_id) w.Write(g.id, plan_.id_bits);
    WCount(w, g.dependencies.size());
    WCount(w, g.constraints.size());
    bpl::ConditionMode mode =
        HasDefaultCondition(g) ? bpl::ConditionMode::kDefault
        : g.condition == kNone ? bpl::ConditionMode::kNone
                               : bpl::ConditionMode::kExplicit;
    w.Write(static_cast<uint32_t>(mode), 2);
    w.WriteBool(g.operation.has_value());
    WCount(w, g.suppressed.size());
    for (Code c : g.suppressed) {
      if (static_cast<uint32_t>(c) > 999)
        Fail("a suppressed code is above 999");
      w.Write(static_cast<uint32_t>(c), bpl::kCodeBits);
    }
  }
}

// Version 2's goal record after the sub-goal count and priority: 1 for an
// ordinary goal -- no flag, no explicit id, nothing suppressed, the
// default condition (none for a floating goal), an operation exactly when
// it is a leaf -- then the dependency and constraint counts; otherwise 0,
// the counts, and each of those fields.
void Encoder::GoalV2(BitWriter& w, GoalIndex i) {
  const Goal& g = plan_.goals[i];
  const bool explicit_condition = g.condition != kNone;
  const bool ordinary = !g.floating && !g.execution_lock &&
                        !g.completion_lock && !g.explicit_id &&
                        g.suppressed.empty() && !explicit_condition &&
                        g.operation.has_value() == g.children.empty();
  w.WriteBool(ordinary);
  WCount(w, g.dependencies.size());
  WCount(w, g.constraints.size());
  if (!ordinary) GoalTail(w, g, explicit_condition);
}

// Version 3's goal record: the head under the goal-head code, the counts'
// excess over kHeadClip, then what an unordinary goal adds (as in
// version 2).
void Encoder::GoalV3(BitWriter& w, GoalIndex i) {
  const Goal& g = plan_.goals[i];
  const bool explicit_condition = g.condition != kNone;
  bpl::GoalHead head;
  head.ordinary = !g.floating && !g.execution_lock && !g.completion_lock &&
                  !g.explicit_id && g.suppressed.empty() &&
                  !explicit_condition &&
                  g.operation.has_value() == g.children.empty();
  const uint64_t counts[3] = {g.children.size(), g.dependencies.size(),
                              g.constraints.size()};
  uint32_t* clipped[3] = {&head.children, &head.dependencies,
                          &head.constraints};
  for (size_t k = 0; k < 3; ++k) {
    *clipped[k] =
        static_cast<uint32_t>(std::min<uint64_t>(counts[k], bpl::kHeadClip));
  }
  head.priority = static_cast<uint32_t>(g.priority);
  Put(w, goal_code_, bpl::GoalHeadKey(head));
  for (uint64_t n : counts) {
    if (n >= bpl::kHeadClip) WCount(w, n - bpl::kHeadClip);
  }
  if (!head.ordinary) GoalTail(w, g, explicit_condition);
}

// The fields of a goal that is not ordinary, after its head.
void Encoder::GoalTail(BitWriter& w, const Goal& g, bool explicit_condition) {
  w.WriteBool(g.floating);
  w.WriteBool(g.execution_lock);
  w.WriteBool(g.completion_lock);
  w.WriteBool(g.explicit_id);
  if (g.explicit_id) w.Write(g.id, plan_.id_bits);
  w.WriteBool(explicit_condition);
  w.WriteBool(g.operation.has_value());
  WCount(w, g.suppressed.size());
  for (Code c : g.suppressed) {
    if (static_cast<uint32_t>(c) > 999) Fail("a suppressed code is above 999");
    w.Write(static_cast<uint32_t>(c), bpl::kCodeBits);
  }
}

// Version 2: a number of a column (an operation field, or the values
// compared with one world variable) as 1 and its place among the column's
// kNumberCacheSize most recent distinct values, or 0 and its pool index.
void Encoder::CachedNum(BitWriter& w, size_t column, double v) {
  bpl::NumberCache& cache = caches_[column];
  const auto bits = std::bit_cast<uint64_t>(v);
  const size_t pos = cache.Find(bits);
  w.WriteBool(pos != cache.size());
  if (pos != cache.size()) {
    w.WriteExpGolomb(pos);
    cache.Use(pos);
    return;
  }
  WNum(w, v);
  cache.Add(bits);
}

void Encoder::ExpressionsSection(BitWriter& w) {
  caches_.assign(bpl::kOpFieldCount + plan_.variables.size(), {});
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    const Goal& g = plan_.goals[i];
    owner_ = i;
    for (ExprIndex e : g.dependencies) Dependency(w, e);
    for (ExprIndex e : g.constraints) Tree(w, e);
    if (g.condition != kNone) Tree(w, g.condition);
  }
}

void Encoder::OperationsSection(BitWriter& w) {
  if (!v3_) return OperationRecords(w, false);
  Modelled(w, op_code_, [this](BitWriter& out, bool modelled) {
    OperationRecords(out, modelled);
  });
}

void Encoder::OperationRecords(BitWriter& w, bool modelled) {
  caches_.assign(bpl::kOpFieldCount, {});
  shapes_ = {};
  column_.fill(0);
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    if (!plan_.goals[i].operation) continue;
    if (modelled) {
      OperationV3(w, i);
    } else if (v2_) {
      OperationV2(w, i);
    } else {
      Operation(w, *plan_.goals[i].operation);
    }
  }
}

// -------------------------------------------------------- expressions

// <dependency ref="X"/> is kept as such: 1, then X's index.
void Encoder::Dependency(BitWriter& w, ExprIndex root) {
  if (root >= plan_.exprs.size()) return Fail("a dependency is out of range");
  const Expr& e = plan_.exprs[root];
  bool shorthand = e.implicit && e.kind == ExprKind::kCompleted && !e.is_this &&
                   e.children.empty();
  w.WriteBool(shorthand);
  if (!shorthand) return Tree(w, root);
  GoalRef(w, e.goal);
}

// Pre-order, iteratively; children must come after their parent (plan.h).
void Encoder::Tree(BitWriter& w, ExprIndex root) {
  std::vector<std::pair<ExprIndex, ExprIndex>>& stack = tree_stack_;
  stack.assign(1, {root, kNone});
  while (!stack.empty() && error_.empty()) {
    auto [i, parent] = stack.back();
    stack.pop_back();
    if (i >= plan_.exprs.size() || (parent != kNone && i <= parent)) {
      return Fail("an expression breaks the children-after-parent invariant");
    }
    const Expr& e = plan_.exprs[i];
    Node(w, e);
    for (size_t k = e.children.size(); k > 0; --k) {
      stack.emplace_back(e.children[k - 1], i);
    }
  }
}

void Encoder::Node(BitWriter& w, const Expr& e) {
  w.Write(static_cast<uint32_t>(e.kind), bpl::kExprKindBits);
  size_t want_children = e.children.size();
  switch (e.kind) {
    case ExprKind::kCompleted:
      w.WriteBool(e.is_this);
      if (!e.is_this) GoalRef(w, e.goal);
      want_children = 0;
      break;
    case ExprKind::kMessage:
      WSym(w, e.text);
      w.WriteBool(!e.source.empty());
      if (!e.source.empty()) WSym(w, e.source);
      want_children = 0;
      break;
    case ExprKind::kAtLeast:
      WCount(w, e.n);
      [[fallthrough]];
    case ExprKind::kAnd:
    case ExprKind::kOr:
      WCount(w, e.children.size());
      break;
    case ExprKind::kNot:
      want_children = 1;
      break;
    case ExprKind::kVar:
      WIndex(w, e.variable, plan_.variables.size(), widths_.variable,
             "world variable");
      w.Write(static_cast<uint32_t>(e.op), bpl::kCompareOpBits);
      if (v2_ && e.variable < plan_.variables.size()) {
        CachedNum(w, bpl::kOpFieldCount + e.variable, e.value);
      } else {
        WNum(w, e.value);
      }
      want_children = 0;
      break;
  }
  if (e.children.size() != want_children) {
    Fail(fmt::format("a '{}' expression has {} children",
                     static_cast<int>(e.kind), e.children.size()));
  }
}

// --------------------------------------------------------- operations

bool Encoder::HasField(const biimaps::Operation& op, bpl::OpField f) const {
  const OperationExtra& x = op.extra();
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      return op.position.has_value();
    case F::kHeading:
      return op.heading.has_value();
    case F::kSpeed:
      return op.speed.has_value();
    case F::kPositionTolerance:
      return op.position_tolerance.has_value();
    case F::kHeadingTolerance:
      return x.heading_tolerance.has_value();
    case F::kEnable:
      return !x.enable.empty();
    case F::kAbsolute:
      return x.absolute.has_value();
    case F::kLocal:
      return x.local.has_value();
    case F::kMode:
      return x.mode.has_value();
    case F::kLegs:
      return op.legs != 0;
    case F::kLegLength:
      return std::bit_cast<uint64_t>(op.leg_length) != 0;
    case F::kSpacing:
      return std::bit_cast<uint64_t>(op.spacing) != 0;
    case F::kDuration:
      return op.duration.has_value();
    case F::kRadius:
      return op.radius.has_value();
    case F::kRange:
      return x.range.has_value();
    case F::kActionType:
      return !x.action_type.empty();
    case F::kCapability:
      return !x.capability.empty();
    case F::kParams:
      return !x.params.empty();
  }
  return false;
}

void Encoder::Operation(BitWriter& w, const biimaps::Operation& op) {
  auto kind = static_cast<uint32_t>(op.kind);
  if (kind >= bpl::kOpFieldsByKind.size())
    return Fail("unknown operation kind");
  w.Write(kind, bpl::kOpKindBits);
  const uint32_t allowed = bpl::kOpFieldsByKind[kind];
  uint32_t present = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (HasField(op, static_cast<bpl::OpField>(f))) present |= 1u << f;
  }
  // A presence bit per allowed field, in field order, in one write.
  uint64_t presence = 0;
  uint32_t presence_bits = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if ((allowed >> f) & 1) {
      presence = (presence << 1) | ((present >> f) & 1);
      ++presence_bits;
    }
  }
  w.Write(presence, presence_bits);
  if (uint32_t stray = present & ~allowed) {
    Fail(fmt::format("a {} operation cannot hold field {}", OpKindName(op.kind),
                     std::countr_zero(stray)));
  }
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((present & allowed) >> f) & 1)
      OpField(w, op, static_cast<bpl::OpField>(f));
  }
}

void Encoder::OpField(BitWriter& w, const biimaps::Operation& op,
                      bpl::OpField f) {
  const OperationExtra& x = op.extra();
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      return Coord(w, *op.position);
    case F::kHeading:
      return Num(w, *op.heading);
    case F::kSpeed:
      return Num(w, *op.speed);
    case F::kPositionTolerance:
      return Coord(w, *op.position_tolerance);
    case F::kHeadingTolerance:
      return Num(w, *x.heading_tolerance);
    case F::kEnable:
      if (x.enable.size() > 16 ||
          x.enable.view().find_first_not_of("01") != std::string::npos) {
        return Fail(fmt::format("enable '{}' is not 1 to 16 of '0' and '1'",
                                x.enable.view()));
      }
      w.Write(x.enable.size() - 1, bpl::kEnableLengthBits);
      for (char c : x.enable) w.WriteBool(c == '1');
      return;
    case F::kAbsolute:
      return w.WriteBool(*x.absolute);
    case F::kLocal:
      return w.WriteBool(*x.local);
    case F::kMode:
      return v2_ ? w.WriteExpGolomb(*x.mode) : w.WriteVarint(*x.mode);
    case F::kLegs:
      return v2_ ? w.WriteExpGolomb(op.legs) : w.WriteVarint(op.legs);
    case F::kLegLength:
      return WNum(w, op.leg_length);
    case F::kSpacing:
      return WNum(w, op.spacing);
    case F::kDuration:
      return WNum(w, *op.duration);
    case F::kRadius:
      return WNum(w, *op.radius);
    case F::kRange:
      return WNum(w, *x.range);
    case F::kActionType:
      return WSym(w, x.action_type);
    case F::kCapability:
      return WSym(w, x.capability);
    case F::kParams:
      WCount(w, x.params.size());
      for (const ActionParam& p : x.params) {
        WSym(w, p.name);
        WSym(w, p.value);
      }
      return;
  }
}

// The fields op's kind may hold and those it holds, as bits of
// bpl::OpField; nullopt, after Fail, for an unknown kind or a field the
// kind cannot hold. Both versions' operation records start from it.
std::optional<Encoder::OpShape> Encoder::Shape(const biimaps::Operation& op) {
  const auto kind = static_cast<uint32_t>(op.kind);
  if (kind >= bpl::kOpFieldsByKind.size()) {
    Fail("unknown operation kind");
    return std::nullopt;
  }
  OpShape shape{.allowed = bpl::kOpFieldsByKind[kind], .present = 0};
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (HasField(op, static_cast<bpl::OpField>(f))) shape.present |= 1u << f;
  }
  if (uint32_t stray = shape.present & ~shape.allowed) {
    Fail(fmt::format("a {} operation cannot hold field {}", OpKindName(op.kind),
                     std::countr_zero(stray)));
    return std::nullopt;
  }
  return shape;
}

// Version 2: the operation's shape (kind and presence bits) by its place
// in the list of recent shapes, or "new" (the list's size) and the shape;
// then per present field 1 when it equals that field of the last
// operation of the same shape (its template), else 0 and the value.
// Params are always written: a copied list would cost one bit for any
// number of entries.
void Encoder::OperationV2(BitWriter& w, GoalIndex g) {
  const biimaps::Operation& op = *plan_.goals[g].operation;
  const auto kind = static_cast<uint32_t>(op.kind);
  const std::optional<OpShape> shape = Shape(op);
  if (!shape) return;
  const auto [allowed, present] = *shape;
  const size_t pos = shapes_.Find(kind, present);
  w.WriteExpGolomb(pos);
  const biimaps::Operation* tmpl = nullptr;
  if (pos == shapes_.size()) {
    w.Write(kind, bpl::kOpKindBits);
    for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
      if ((allowed >> f) & 1) w.WriteBool((present >> f) & 1);
    }
    shapes_.Add(kind, present, g);
  } else {
    tmpl = &*plan_.goals[shapes_.Use(pos, g)].operation;
  }
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((present >> f) & 1) == 0) continue;
    const auto field = static_cast<bpl::OpField>(f);
    if (tmpl && field != bpl::OpField::kParams) {
      const bool same = SameField(op, *tmpl, field);
      w.WriteBool(same);
      if (same) continue;
    }
    NumberFieldV2(w, op, field);
  }
}

// Version 3: the operation's head (shape place, same-as-template bits,
// coordinate modes) as one key under the operation-head code; then a new
// shape's kind and presence bits; then the values of the fields not
// copied, as in version 2 less what the head already says.
void Encoder::OperationV3(BitWriter& w, GoalIndex g) {
  const biimaps::Operation& op = *plan_.goals[g].operation;
  const auto kind = static_cast<uint32_t>(op.kind);
  const std::optional<OpShape> shape = Shape(op);
  if (!shape) return;
  const auto [allowed, present] = *shape;
  bpl::OpHead head;
  head.place = shapes_.Find(kind, present);
  const bool fresh = head.place == shapes_.size();
  const biimaps::Operation* tmpl =
      fresh ? nullptr : &*plan_.goals[shapes_.Use(head.place, g)].operation;
  if (fresh) shapes_.Add(kind, present, g);
  uint32_t copied = 0;  // fields equal to the template's
  uint32_t j = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((present >> f) & 1) == 0) continue;
    const auto field = static_cast<bpl::OpField>(f);
    if (tmpl && field != bpl::OpField::kParams && SameField(op, *tmpl, field)) {
      copied |= 1u << f;
      head.same |= uint64_t{1} << j;
    }
    ++j;
  }
  const uint32_t written = present & ~copied;
  if (written & bpl::Bit(bpl::OpField::kPosition))
    head.position = CoordHead(*op.position, bpl::OpField::kPosition);
  if (written & bpl::Bit(bpl::OpField::kPositionTolerance)) {
    head.tolerance =
        CoordHead(*op.position_tolerance, bpl::OpField::kPositionTolerance);
  }
  Put(w, op_code_, bpl::OpHeadKey(head));
  if (fresh) {
    w.Write(kind, bpl::kOpKindBits);
    for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
      if ((allowed >> f) & 1) w.WriteBool((present >> f) & 1);
    }
  }
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((written >> f) & 1) == 0) continue;
    const auto field = static_cast<bpl::OpField>(f);
    if (field == bpl::OpField::kPosition) {
      CoordValues(w, *op.position, field);
    } else if (field == bpl::OpField::kPositionTolerance) {
      CoordValues(w, *op.position_tolerance, field);
    } else {
      NumberFieldV2(w, op, field);
    }
  }
}

// A written coordinate's mode in an operation head: definition, target,
// or a value with its x, y, z same-as-column bits (4, 2, 1).
uint64_t Encoder::CoordHead(const Coordinate& c, bpl::OpField f) const {
  if (c.target) return bpl::kCoordTarget;
  if (c.definition != kNone) return bpl::kCoordDefinition;
  const size_t base = f == bpl::OpField::kPosition ? 0 : 3;
  const double values[3] = {c.value.x, c.value.y, c.value.z};
  uint64_t same = 0;
  for (size_t k = 0; k < 3; ++k) {
    same = (same << 1) |
           (std::bit_cast<uint64_t>(values[k]) == column_[base + k] ? 1 : 0);
  }
  return bpl::kCoordValue + same;
}

// What a coordinate adds to its head: a definition's index, or the
// numbers of the components that differ from their columns.
void Encoder::CoordValues(BitWriter& w, const Coordinate& c, bpl::OpField f) {
  if (c.target) return;
  if (c.definition != kNone) {
    CoordDefinition(w, c);
    return;
  }
  const size_t base = f == bpl::OpField::kPosition ? 0 : 3;
  const double values[3] = {c.value.x, c.value.y, c.value.z};
  for (size_t k = 0; k < 3; ++k) {
    const auto bits = std::bit_cast<uint64_t>(values[k]);
    if (bits != column_[base + k]) WNum(w, values[k]);
    column_[base + k] = bits;
  }
}

void Encoder::CoordDefinition(BitWriter& w, const Coordinate& c) {
  WIndex(w, c.definition, plan_.definitions.size(), widths_.definition,
         "definition");
  if (c.definition < plan_.definitions.size() &&
      plan_.definitions[c.definition].kind != Definition::Kind::kCoordinate) {
    Fail("a coordinate refers to a number definition");
  }
}

// Version 2's field values: coordinates by column, numbers through the
// field's cache, the rest as in version 1.
void Encoder::NumberFieldV2(BitWriter& w, const biimaps::Operation& op,
                            bpl::OpField field) {
  using F = bpl::OpField;
  const auto column = static_cast<size_t>(field);
  auto operand = [&](const Number& n) {
    if (n.definition != kNone) return Num(w, n);
    w.WriteBool(false);
    CachedNum(w, column, n.value);
  };
  switch (field) {
    case F::kPosition:
      return CoordV2(w, *op.position, field);
    case F::kPositionTolerance:
      return CoordV2(w, *op.position_tolerance, field);
    case F::kHeading:
      return operand(*op.heading);
    case F::kSpeed:
      return operand(*op.speed);
    case F::kHeadingTolerance:
      return operand(*op.extra().heading_tolerance);
    case F::kLegLength:
      return CachedNum(w, column, op.leg_length);
    case F::kSpacing:
      return CachedNum(w, column, op.spacing);
    case F::kDuration:
      return CachedNum(w, column, *op.duration);
    case F::kRadius:
      return CachedNum(w, column, *op.radius);
    case F::kRange:
      return CachedNum(w, column, *op.extra().range);
    default:
      return OpField(w, op, field);
  }
}

// Field f of a and b encode alike (geo, in its own section, aside).
bool Encoder::SameField(const biimaps::Operation& a,
                        const biimaps::Operation& b, bpl::OpField f) const {
  using F = bpl::OpField;
  auto bits = [](double d) { return std::bit_cast<uint64_t>(d); };
  auto coord = [&](const Coordinate& x, const Coordinate& y) {
    return x.target == y.target && x.definition == y.definition &&
           (x.target || x.definition != kNone ||
            (bits(x.value.x) == bits(y.value.x) &&
             bits(x.value.y) == bits(y.value.y) &&
             bits(x.value.z) == bits(y.value.z)));
  };
  auto num = [&](const Number& x, const Number& y) {
    return x.definition == y.definition &&
           (x.definition != kNone || bits(x.value) == bits(y.value));
  };
  auto opt = [&](const std::optional<double>& x,
                 const std::optional<double>& y) {
    return bits(*x) == bits(*y);
  };
  switch (f) {
    case F::kPosition:
      return coord(*a.position, *b.position);
    case F::kHeading:
      return num(*a.heading, *b.heading);
    case F::kSpeed:
      return num(*a.speed, *b.speed);
    case F::kPositionTolerance:
      return coord(*a.position_tolerance, *b.position_tolerance);
    case F::kHeadingTolerance:
      return num(*a.extra().heading_tolerance, *b.extra().heading_tolerance);
    case F::kEnable:
      return a.extra().enable == b.extra().enable;
    case F::kAbsolute:
      return a.extra().absolute == b.extra().absolute;
    case F::kLocal:
      return a.extra().local == b.extra().local;
    case F::kMode:
      return a.extra().mode == b.extra().mode;
    case F::kLegs:
      return a.legs == b.legs;
    case F::kLegLength:
      return bits(a.leg_length) == bits(b.leg_length);
    case F::kSpacing:
      return bits(a.spacing) == bits(b.spacing);
    case F::kDuration:
      return opt(a.duration, b.duration);
    case F::kRadius:
      return opt(a.radius, b.radius);
    case F::kRange:
      return opt(a.extra().range, b.extra().range);
    case F::kActionType:
      return a.extra().action_type == b.extra().action_type;
    case F::kCapability:
      return a.extra().capability == b.extra().capability;
    case F::kParams:
      return false;
  }
  return false;
}

// Version 2: a coordinate's mode (value first); a value's components
// each 1 when equal to the last value written in that column (the
// position's or the tolerance's x, y or z), else 0 and the number.
void Encoder::CoordV2(BitWriter& w, const Coordinate& c, bpl::OpField f) {
  // 1 a value; 00 a definition, then its index; 01 the target.
  w.WriteBool(!c.target && c.definition == kNone);
  if (c.target || c.definition != kNone) {
    w.WriteBool(c.target);
    if (c.target) return;
    CoordDefinition(w, c);
    return;
  }
  const size_t base = f == bpl::OpField::kPosition ? 0 : 3;
  const double values[3] = {c.value.x, c.value.y, c.value.z};
  for (size_t k = 0; k < 3; ++k) {
    const auto bits = std::bit_cast<uint64_t>(values[k]);
    const bool same = bits == column_[base + k];
    w.WriteBool(same);
    if (!same) WNum(w, values[k]);
    column_[base + k] = bits;
  }
}

void Encoder::Coord(BitWriter& w, const Coordinate& c) {
  bpl::CoordMode mode = c.target                ? bpl::CoordMode::kTarget
                        : c.definition != kNone ? bpl::CoordMode::kDefinition
                                                : bpl::CoordMode::kValue;
  w.Write(static_cast<uint32_t>(mode), 2);
  if (mode == bpl::CoordMode::kDefinition) {
    WIndex(w, c.definition, plan_.definitions.size(), widths_.definition,
           "definition");
    if (c.definition < plan_.definitions.size() &&
        plan_.definitions[c.definition].kind != Definition::Kind::kCoordinate) {
      Fail("a coordinate refers to a number definition");
    }
  } else if (mode == bpl::CoordMode::kValue) {
    WNum(w, c.value.x);
    WNum(w, c.value.y);
    WNum(w, c.value.z);
  }
}

void Encoder::Num(BitWriter& w, const Number& n) {
  bool by_ref = n.definition != kNone;
  w.WriteBool(by_ref);
  if (!by_ref) return WNum(w, n.value);
  WIndex(w, n.definition, plan_.definitions.size(), widths_.definition,
         "definition");
  if (n.definition < plan_.definitions.size() &&
      plan_.definitions[n.definition].kind != Definition::Kind::kNumber) {
    Fail("a number refers to a coordinate definition");
  }
}

}  // namespace

BinaryWriteResult WriteBinaryPlan(const Plan& plan,
                                  const BinaryWriteOptions& options) {
  return Encoder(plan, options, bpl::kVersion).Run();
}

namespace internal {
BinaryWriteResult WriteBinaryPlanVersion(const Plan& plan,
                                         const BinaryWriteOptions& options,
                                         uint16_t version) {
  return Encoder(plan, options, version).Run();
}
}  // namespace internal

}  // namespace biimaps
