// SPDX-License-Identifier: Apache-2.0
#include "compiler/binary_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "compiler/binary_format.h"
#include "compiler/binary_writer.h"
#include "compiler/bit_stream.h"
#include "compiler/fingerprint.h"
#include "compiler/memory_hint.h"
#include "compiler/prefix_code.h"
#include "compiler/xml_writer.h"

namespace biimaps {
namespace {

using bpl::Tag;

using bpl::LittleEndian;

// Which expression kinds a tree may hold (XSD groups).
enum class Logic : uint8_t { kDependency, kCondition, kConstraint };

bool KindAllowed(Logic logic, ExprKind kind) {
  switch (kind) {
    case ExprKind::kCompleted:
    case ExprKind::kAtLeast:
      return logic != Logic::kConstraint;
    case ExprKind::kMessage:
      return logic == Logic::kCondition;
    case ExprKind::kAnd:
    case ExprKind::kOr:
      return true;
    case ExprKind::kNot:
    case ExprKind::kVar:
      return logic == Logic::kConstraint;
  }
  return false;
}

// A set of the goals' names for the duplicate check, as goal indices in
// an open-addressing table: no allocation per name, which for a large
// plan cost as much as the rest of the names section.
class GoalNameSet {
 public:
  explicit GoalNameSet(const std::vector<Goal>& goals) : goals_(goals) {
    size_t capacity = 16;
    while (capacity < 2 * goals.size()) capacity *= 2;
    slots_.assign(capacity, kNone);
  }
  // Adds goals_[goal].name; false when an earlier goal has the same name.
  // REQUIRES: at most goals.size() insertions.
  bool Insert(GoalIndex goal) {
    const std::string& name = goals_[goal].name;
    const size_t mask = slots_.size() - 1;
    size_t i = std::hash<std::string_view>()(name) & mask;
    for (; slots_[i] != kNone; i = (i + 1) & mask) {
      if (goals_[slots_[i]].name == name) return false;
    }
    slots_[i] = goal;
    return true;
  }

 private:
  const std::vector<Goal>& goals_;
  std::vector<GoalIndex> slots_;
};

class Decoder {
 public:
  Decoder(std::string_view bytes, const std::string& file, DiagnosticSink& sink)
      : bytes_(bytes), file_(file), sink_(sink) {}

  std::optional<BinaryInfo> Info();
  std::optional<Plan> Body(const BinaryInfo& info);

 private:
  // One section's bit stream; errors point at file offsets.
  struct Cursor {
    BitReader in;
    uint32_t base = 0;  // file offset of the section body
    [[nodiscard]] uint64_t offset() const { return base + in.byte_position(); }
  };

  bool Malformed(uint64_t offset, std::string message);
  bool Malformed(const Cursor& c, std::string message) {
    return Malformed(c.offset(), std::move(message));
  }
  bool ChecksumAndFlags(BinaryInfo& info);
  bool TableEntries(BinaryInfo& info, size_t& pos);
  Cursor Open(Tag tag) const;
  bool Finish(Cursor& c, Tag tag);
  bool Count(Cursor& c, uint64_t& n, std::string_view what, uint32_t width = 0);
  bool Index(Cursor& c, uint32_t width, uint64_t size, uint32_t& out,
             std::string_view what);
  bool Number(Cursor& c, double& out);
  bool String(Cursor& c, std::string& out, bool name);

  bool PlanSection();
  bool SymbolsSection();
  bool NumbersSection();
  bool DefinitionsSection();
  bool WorldSection();
  bool Variable(Cursor& c, WorldVariable& v);
  bool FleetSection();
  bool TargetsSection();
  bool GoalsSection();
  bool GoalRecord(Cursor& c, GoalIndex i, std::vector<uint32_t>& counts);
  bool Shape(Cursor& c, const std::vector<uint32_t>& children);
  bool ExpressionsSection();
  bool Dependency(Cursor& c, GoalIndex owner, ExprIndex& root);
  bool Tree(Cursor& c, GoalIndex owner, Logic logic, ExprIndex& root);
  bool Node(Cursor& c, Expr& e, Logic logic, uint32_t& children);
  bool VarNode(Cursor& c, Expr& e, uint64_t at);
  bool OperationsSection();
  bool GeoSection();
  bool GeoPointEntry(Cursor& c);
  bool Operation(Cursor& c, biimaps::Operation& op);
  bool OpField(Cursor& c, biimaps::Operation& op, bpl::OpField f);
  // The value shapes of operation fields.
  bool OptionalNumber(Cursor& c, std::optional<double>& out);
  template <class Optional>  // std::optional or Box of a Number
  bool NumberOperand(Cursor& c, Optional& out);
  // Optional: std::optional or Box (compiler/compact.h) of a Coordinate.
  template <class Optional>
  bool OptionalCoord(Cursor& c, Optional& out);
  bool Symbol(Cursor& c, std::string& out);
  bool EnableBits(Cursor& c, HeapString& out);
  bool Symbol(Cursor& c, ShortString& out) {
    std::string s;
    if (!Symbol(c, s)) return false;
    out = s;
    return true;
  }
  bool Symbol(Cursor& c, HeapString& out) {
    std::string s;
    if (!Symbol(c, s)) return false;
    out = s;
    return true;
  }
  bool Params(Cursor& c, std::vector<ActionParam>& out);
  bool Coord(Cursor& c, Coordinate& out);
  bool CoordByMode(Cursor& c, bpl::CoordMode mode, uint64_t at,
                   Coordinate& out);
  bool Num(Cursor& c, biimaps::Number& out);
  bool NamesSection();
  void GenerateNames();
  bool AllocateIds();
  void RefNames();
  bool Canonical(const BinaryInfo& info);

  // Version 2's pieces (docs/binary-format.md,
  // "Version 2: what plans repeat").
  bool NumbersV2(Cursor& c);
  bool GoalV2(Cursor& c, Goal& g, bool leaf, uint64_t& deps,
              uint64_t& constraints, uint8_t& mode, bool& has_op);
  bool CachedNumber(Cursor& c, size_t column, double& out);
  bool FieldV2(Cursor& c, biimaps::Operation& op, bpl::OpField field);
  bool GoalRef(Cursor& c, GoalIndex owner, GoalIndex& out);
  bool OperationV2(Cursor& c, GoalIndex g);
  bool CoordV2(Cursor& c, Coordinate& out, bpl::OpField f);
  void CopyField(biimaps::Operation& op, const biimaps::Operation& from,
                 bpl::OpField f);
  bool NamesV2(Cursor& c, uint64_t n);

  // Version 3's pieces (docs/binary-format.md, "Version 3: joint records
  // under prefix codes").
  bool SectionForm(Cursor& c, bpl::PrefixCode& code, uint64_t key_limit,
                   bool& modelled);
  bool GoalV3(Cursor& c, Goal& g, uint64_t& children, uint64_t& priority,
              uint64_t& deps, uint64_t& constraints, uint8_t& mode,
              bool& has_op);
  bool GoalTail(Cursor& c, Goal& g, uint8_t& mode, bool& has_op);
  bool NewShape(Cursor& c, uint64_t at, GoalIndex g);
  bool OperationV3(Cursor& c, GoalIndex g);
  bool CoordV3(Cursor& c, Coordinate& out, bpl::OpField f, uint64_t mode);

  std::string_view bytes_;
  const std::string& file_;
  DiagnosticSink& sink_;
  bool failed_ = false;
  bool v2_ = true;
  bool v3_ = true;
  // Version 3: whether the goals and operations sections are in their
  // modelled form, and the codes of their heads.
  bool goals_modelled_ = false;
  bool ops_modelled_ = false;
  bpl::PrefixCode goal_code_;
  bpl::PrefixCode op_code_;
  // Version 2's operation shapes, most recent first, each with the goal
  // of its last operation, and the coordinate columns (the writer's).
  bpl::ShapeList shapes_;
  std::array<uint64_t, 6> column_{};
  // Per number column, its recent distinct values (the writer's).
  std::vector<bpl::NumberCache> caches_;
  bool ordinary_ = false;  // the goal record being read is ordinary
  const BinaryInfo* info_ = nullptr;
  Plan plan_;
  bpl::Widths widths_;
  uint64_t goal_count_ = 0;
  std::vector<std::string> symbols_;
  std::vector<double> numbers_;
  std::vector<uint8_t> condition_mode_;
  std::vector<bool> has_op_;
  // Tree's stack of expressions still waiting for children, kept between
  // calls: one allocation, not one per tree.
  struct OpenExpr {
    ExprIndex expr;
    uint32_t left;
  };
  std::vector<OpenExpr> tree_stack_;
};

bool Decoder::Malformed(uint64_t offset, std::string message) {
  if (!failed_) {
    sink_.Report(MakeDiagnostic<Code::kBinaryMalformed>(file_, SourceLoc{},
                                                        offset, message));
  }
  failed_ = true;
  return false;
}

// ------------------------------------------------------------- header

std::optional<BinaryInfo> Decoder::Info() {
  const size_t n = bytes_.size();
  const size_t magic = std::min(n, bpl::kMagic.size());
  if (std::memcmp(bytes_.data(), bpl::kMagic.data(), magic) != 0 || n == 0) {
    sink_.Report(MakeDiagnostic<Code::kNotABinaryPlan>(
        file_, SourceLoc{},
        "bad magic (a .bpl starts with 89 42 50 4c 0d 0a 1a 0a)", 0));
    return std::nullopt;
  }
  if (n < bpl::kFixedHeaderSize + bpl::kChecksumSize) {
    Malformed(
        n, fmt::format("truncated: {} bytes is shorter than the {}-byte header",
                       n, bpl::kFixedHeaderSize + bpl::kChecksumSize));
    return std::nullopt;
  }
  BinaryInfo info;
  info.version =
      static_cast<uint16_t>(LittleEndian(bytes_, bpl::kVersionOffset, 2));
  if (info.version < bpl::kOldestVersion || info.version > bpl::kVersion) {
    sink_.Report(MakeDiagnostic<Code::kNotABinaryPlan>(
        file_, SourceLoc{},
        fmt::format("unsupported binary version {} (this biimaps reads "
                    "versions {} to {})",
                    info.version, bpl::kOldestVersion, bpl::kVersion),
        bpl::kVersionOffset));
    return std::nullopt;
  }
  info.length =
      static_cast<uint32_t>(LittleEndian(bytes_, bpl::kLengthOffset, 4));
  if (info.length != n) {
    Malformed(bpl::kLengthOffset,
              fmt::format("{}: the header says {} bytes, the file has {}",
                          info.length > n ? "truncated" : "wrong length",
                          info.length, n));
    return std::nullopt;
  }
  if (!ChecksumAndFlags(info)) return std::nullopt;
  size_t pos = bpl::kSectionCountOffset;
  if (!TableEntries(info, pos)) return std::nullopt;
  return info;
}

bool Decoder::ChecksumAndFlags(BinaryInfo& info) {
  const size_t n = bytes_.size();
  info.checksum = static_cast<uint32_t>(LittleEndian(bytes_, n - 4, 4));
  uint32_t crc = bpl::Crc32(bytes_.substr(0, n - 4));
  if (crc != info.checksum) {
    sink_.Report(MakeDiagnostic<Code::kChecksumMismatch>(
        file_, SourceLoc{}, fmt::format("0x{:08x}", info.checksum),
        fmt::format("0x{:08x}", crc), n - 4));
    failed_ = true;
    return false;
  }
  info.flags =
      static_cast<uint16_t>(LittleEndian(bytes_, bpl::kFlagsOffset, 2));
  if ((info.flags & ~bpl::kKnownFlags) != 0) {
    return Malformed(bpl::kFlagsOffset,
                     fmt::format("unknown flags 0x{:04x}", info.flags));
  }
  info.has_names = (info.flags & bpl::kFlagNames) != 0;
  info.fingerprint = LittleEndian(bytes_, bpl::kFingerprintOffset, 8);
  return true;
}

// The section table: tags strictly ascending, required ones present,
// bodies exactly filling the file up to the checksum.
bool Decoder::TableEntries(BinaryInfo& info, size_t& pos) {
  const size_t end = bytes_.size() - bpl::kChecksumSize;
  BitReader in(bytes_.substr(0, end));
  for (size_t i = 0; i < pos; ++i) in.Read(8);
  uint64_t count = in.Read(8);
  uint64_t last_tag = 0;
  std::vector<std::pair<uint8_t, uint64_t>> entries;
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t at = in.byte_position();
    auto tag = static_cast<uint8_t>(in.Read(8));
    uint64_t size = in.ReadVarint(32);
    if (in.failed()) return Malformed(at, "truncated section table");
    if (tag < bpl::kFirstTag || tag > bpl::kLastTag || tag <= last_tag) {
      return Malformed(
          at, fmt::format("section tag {} is unknown or out of order", tag));
    }
    last_tag = tag;
    entries.emplace_back(tag, size);
  }
  if (in.failed()) return Malformed(pos, "truncated section table");
  uint64_t offset = in.byte_position();
  info.header_size = static_cast<uint32_t>(offset);
  for (auto [tag, size] : entries) {
    if (size > end - offset) {
      return Malformed(offset,
                       fmt::format("section '{}' of {} bytes runs past the end",
                                   bpl::TagName(tag), size));
    }
    info.sections.push_back(
        {tag, static_cast<uint32_t>(offset), static_cast<uint32_t>(size)});
    offset += size;
  }
  if (offset != end) {
    return Malformed(
        offset, fmt::format("{} bytes after the last section", end - offset));
  }
  for (Tag t : {Tag::kPlan, Tag::kSymbols, Tag::kNumbers, Tag::kDefinitions,
                Tag::kGoals, Tag::kExpressions, Tag::kOperations}) {
    bool found = std::any_of(
        info.sections.begin(), info.sections.end(),
        [&](const BinarySection& s) { return s.tag == uint8_t(t); });
    if (!found)
      return Malformed(
          pos, fmt::format("no '{}' section", bpl::TagName(uint8_t(t))));
  }
  bool names = std::any_of(
      info.sections.begin(), info.sections.end(),
      [](const BinarySection& s) { return s.tag == uint8_t(Tag::kNames); });
  if (names != info.has_names) {
    return Malformed(bpl::kFlagsOffset,
                     "the names flag and the names section disagree");
  }
  return true;
}

// ------------------------------------------------------------ helpers

Decoder::Cursor Decoder::Open(Tag tag) const {
  for (const BinarySection& s : info_->sections) {
    if (s.tag == static_cast<uint8_t>(tag)) {
      return Cursor{BitReader(bytes_.substr(s.offset, s.size)), s.offset};
    }
  }
  return Cursor{BitReader(std::string_view()), 0};
}

bool Decoder::Finish(Cursor& c, Tag tag) {
  if (c.in.failed())
    return Malformed(c, fmt::format("section '{}' is truncated",
                                    bpl::TagName(uint8_t(tag))));
  c.in.AlignZero();
  if (c.in.failed()) return Malformed(c, "non-zero padding bits");
  if (!c.in.at_end()) {
    return Malformed(
        c, fmt::format("{} unread bytes at the end of section '{}'",
                       c.in.remaining_bits() / 8, bpl::TagName(uint8_t(tag))));
  }
  return true;
}

// A count of things that each take at least one bit of what is left: the
// bound that keeps a hostile count from driving an allocation or a loop.
bool Decoder::Count(Cursor& c, uint64_t& n, std::string_view what,
                    uint32_t width) {
  uint64_t at = c.offset();
  n = width == 0 ? c.in.ReadVarint(32)
      : v2_      ? c.in.ReadExpGolomb(32)
                 : c.in.Read(width);
  if (c.in.failed())
    return Malformed(at, fmt::format("truncated {} count", what));
  if (n > c.in.remaining_bits()) {
    return Malformed(
        at, fmt::format("{} count {} exceeds the {} bits that remain", what, n,
                        c.in.remaining_bits()));
  }
  return true;
}

bool Decoder::Index(Cursor& c, uint32_t width, uint64_t size, uint32_t& out,
                    std::string_view what) {
  uint64_t at = c.offset();
  uint64_t v = c.in.Read(width);
  if (c.in.failed())
    return Malformed(at, fmt::format("truncated {} reference", what));
  if (v >= size) {
    return Malformed(
        at, fmt::format("{} {} is out of range ({} of them)", what, v, size));
  }
  out = static_cast<uint32_t>(v);
  return true;
}

bool Decoder::Number(Cursor& c, double& out) {
  if (v3_) {
    const uint64_t at = c.offset();
    if (numbers_.empty())
      return Malformed(at, "a number, but the pool is empty");
    const uint64_t i = c.in.ReadMinimal(numbers_.size());
    if (c.in.failed()) return Malformed(at, "truncated number reference");
    out = numbers_[i];
    return true;
  }
  uint32_t i = 0;
  if (!Index(c, widths_.number, numbers_.size(), i, "number")) return false;
  out = numbers_[i];
  return true;
}

bool Decoder::String(Cursor& c, std::string& out, bool name) {
  uint64_t at = c.offset();
  uint64_t length = c.in.ReadVarint(32);
  if (c.in.failed() || length > c.in.remaining_bits() / 8) {
    return Malformed(at, "string runs past the end of its section");
  }
  out = c.in.ReadBytes(length);
  if (name ? !bpl::IsName(out) : !bpl::IsCleanText(out, nullptr)) {
    return Malformed(
        at, name
                ? "a name is empty, blank, too long or not clean UTF-8"
                : "a string is not clean UTF-8 (or holds a control character)");
  }
  return true;
}

// ----------------------------------------------------------- sections

bool Decoder::PlanSection() {
  Cursor c = Open(Tag::kPlan);
  uint64_t at = c.offset();
  uint64_t format = c.in.ReadVarint(32);
  if (c.in.ok() && format != 1) {
    return Malformed(
        at, fmt::format("plan format {} is not supported (only 1)", format));
  }
  plan_.format = 1;
  plan_.id_bits = static_cast<uint32_t>(c.in.Read(bpl::kIdBitsFieldBits)) + 1;
  uint32_t* widths[bpl::kWidthCount] = {&widths_.goal,      &widths_.symbol,
                                        &widths_.number,    &widths_.definition,
                                        &widths_.variable,  &widths_.count,
                                        &widths_.vehicle_id};
  for (uint32_t* w : widths)
    *w = static_cast<uint32_t>(c.in.Read(bpl::kWidthFieldBits)) + 1;
  at = c.offset();
  uint64_t statics = c.in.ReadVarint(32);
  uint64_t templates = c.in.ReadVarint(32);
  if (!Finish(c, Tag::kPlan)) return false;
  if (statics == 0) return Malformed(at, "the plan has no root goal");
  goal_count_ = statics + templates;
  plan_.static_goal_count = static_cast<uint32_t>(statics);
  if ((templates > 0) != (Open(Tag::kTargets).in.remaining_bits() > 0)) {
    return Malformed(at, "template goals and the targets section disagree");
  }
  return true;
}

bool Decoder::SymbolsSection() {
  Cursor c = Open(Tag::kSymbols);
  uint64_t n = 0;
  if (!Count(c, n, "symbol")) return false;
  for (uint64_t i = 0; i < n; ++i) {
    std::string s;
    if (!String(c, s, false)) return false;
    symbols_.push_back(std::move(s));
  }
  return Finish(c, Tag::kSymbols);
}

bool Decoder::NumbersSection() {
  Cursor c = Open(Tag::kNumbers);
  if (v2_) return NumbersV2(c) && Finish(c, Tag::kNumbers);
  uint64_t at = c.offset();
  uint64_t n32 = c.in.ReadVarint(32);
  uint64_t n64 = c.in.ReadVarint(32);
  if (c.in.failed() || n32 * 4 + n64 * 8 > c.in.remaining_bits() / 8) {
    return Malformed(at, "number pool counts exceed the section");
  }
  for (uint64_t i = 0; i < n32; ++i) {
    auto bits = static_cast<uint32_t>(c.in.ReadLittleEndian(4));
    numbers_.push_back(static_cast<double>(std::bit_cast<float>(bits)));
  }
  for (uint64_t i = 0; i < n64; ++i) {
    numbers_.push_back(std::bit_cast<double>(c.in.ReadLittleEndian(8)));
  }
  return Finish(c, Tag::kNumbers);
}

// Version 2's pool (the writer's NumbersV2): each entry takes at least
// one bit, so the count is bounded by the bits that remain.
bool Decoder::NumbersV2(Cursor& c) {
  uint64_t n = 0;
  if (!Count(c, n, "number")) return false;
  numbers_.reserve(static_cast<size_t>(n));
  std::optional<bpl::Decimal> prev;
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t at = c.offset();
    std::optional<bpl::Decimal> d;
    if (c.in.ReadBool()) {
      if (!prev) return Malformed(at, "a number continues no decimal");
      const uint64_t delta = c.in.ReadExpGolomb(60);
      if (c.in.failed() ||
          delta >= bpl::kMaxDecimalMantissa - prev->mantissa - 1) {
        return Malformed(at, "a decimal number is out of range");
      }
      d = *prev;
      d->mantissa += delta + 1;
    } else if (c.in.ReadBool()) {
      d.emplace();
      d->negative = c.in.ReadBool();
      const int64_t q = c.in.ReadSignedExpGolomb(12);
      d->mantissa = c.in.ReadExpGolomb(60);
      if (c.in.failed()) return Malformed(at, "truncated number");
      d->exponent = static_cast<int32_t>(q);  // |q| < 2^12
    } else {
      numbers_.push_back(std::bit_cast<double>(c.in.ReadLittleEndian(8)));
      if (c.in.failed()) return Malformed(at, "truncated number");
      prev.reset();
      continue;
    }
    std::optional<double> v = bpl::FromDecimal(*d);
    if (!v) return Malformed(at, "a decimal number is out of range");
    numbers_.push_back(*v);
    prev = d;
  }
  return true;
}

bool Decoder::DefinitionsSection() {
  Cursor c = Open(Tag::kDefinitions);
  uint64_t n = 0;
  if (!Count(c, n, "definition")) return false;
  for (uint64_t i = 0; i < n; ++i) {
    Definition d;
    bool coordinate = c.in.ReadBool();
    d.kind =
        coordinate ? Definition::Kind::kCoordinate : Definition::Kind::kNumber;
    bool ok = coordinate
                  ? Number(c, d.coordinate.x) && Number(c, d.coordinate.y) &&
                        Number(c, d.coordinate.z)
                  : Number(c, d.number);
    if (!ok) return false;
    plan_.definitions.push_back(std::move(d));
  }
  return Finish(c, Tag::kDefinitions);
}

bool Decoder::Variable(Cursor& c, WorldVariable& v) {
  uint32_t name = 0;
  if (!Index(c, widths_.symbol, symbols_.size(), name, "symbol")) return false;
  v.name = symbols_[name];
  v.type = c.in.ReadBool() ? VarType::kBool : VarType::kNumber;
  for (std::optional<double>* o : {&v.min, &v.max, &v.initial}) {
    if (!c.in.ReadBool()) continue;
    double value = 0;
    if (!Number(c, value)) return false;
    *o = value;
  }
  if (v.type == VarType::kBool && v.initial && *v.initial != 0 &&
      *v.initial != 1) {
    return Malformed(
        c, fmt::format("bool variable '{}' starts at {}", v.name, *v.initial));
  }
  if (c.in.ReadBool()) {
    uint32_t source = 0;
    if (!Index(c, widths_.symbol, symbols_.size(), source, "symbol"))
      return false;
    v.source = symbols_[source];
  }
  return c.in.ok() || Malformed(c, "truncated world variable");
}

bool Decoder::WorldSection() {
  Cursor c = Open(Tag::kWorld);
  plan_.has_world = c.in.remaining_bits() > 0;
  if (!plan_.has_world) return true;
  uint64_t n = 0;
  if (!Count(c, n, "world variable")) return false;
  std::unordered_set<std::string> seen;
  for (uint64_t i = 0; i < n; ++i) {
    WorldVariable v;
    uint64_t at = c.offset();
    if (!Variable(c, v)) return false;
    if (!seen.insert(v.name).second) {
      return Malformed(
          at, fmt::format("world variable '{}' is declared twice", v.name));
    }
    plan_.variables.push_back(std::move(v));
  }
  return Finish(c, Tag::kWorld);
}

bool Decoder::FleetSection() {
  Cursor c = Open(Tag::kFleet);
  plan_.has_fleet = c.in.remaining_bits() > 0;
  if (!plan_.has_fleet) return true;
  uint64_t n = 0;
  if (!Count(c, n, "vehicle")) return false;
  std::unordered_set<uint32_t> ids;
  for (uint64_t i = 0; i < n; ++i) {
    Vehicle v;
    uint64_t at = c.offset();
    v.id = static_cast<uint32_t>(c.in.Read(widths_.vehicle_id));
    if (!Number(c, v.speed) || !Number(c, v.start.x) || !Number(c, v.start.y) ||
        !Number(c, v.start.z)) {
      return false;
    }
    uint64_t caps = 0;
    if (!Count(c, caps, "capability", widths_.count)) return false;
    for (uint64_t k = 0; k < caps; ++k) {
      uint32_t s = 0;
      if (!Index(c, widths_.symbol, symbols_.size(), s, "symbol")) return false;
      if (std::find(v.capabilities.begin(), v.capabilities.end(),
                    symbols_[s]) != v.capabilities.end()) {
        return Malformed(at, "a vehicle lists a capability twice");
      }
      v.capabilities.push_back(symbols_[s]);
    }
    if (!ids.insert(v.id).second) {
      return Malformed(at, fmt::format("two vehicles have id {}", v.id));
    }
    plan_.fleet.push_back(std::move(v));
  }
  return Finish(c, Tag::kFleet);
}

bool Decoder::TargetsSection() {
  Cursor c = Open(Tag::kTargets);
  if (c.in.remaining_bits() == 0) return true;
  TargetTemplate t;
  uint64_t at = c.offset();
  uint64_t m = c.in.ReadVarint(32);
  uint64_t priority = c.in.Read(bpl::kPriorityBits);
  if (!Finish(c, Tag::kTargets)) return false;
  if (m < 1 || m > 1'000'000 || priority < 1 || priority > 10) {
    return Malformed(
        at, "max-per-vehicle or priority of the targets is out of range");
  }
  t.max_per_vehicle = static_cast<uint32_t>(m);
  t.priority = static_cast<int>(priority);
  t.root = plan_.static_goal_count;
  t.goal_count = static_cast<uint32_t>(goal_count_ - plan_.static_goal_count);
  plan_.targets = t;
  return true;
}

// -------------------------------------------------------------- goals

bool IsCode(uint32_t number) {
  for (const Rule& r : AllRules()) {
    if (static_cast<uint32_t>(r.code) == number) return true;
  }
  return false;
}

// counts: per goal, its number of dependencies and constraints (read back
// when the expressions section is parsed).
bool Decoder::GoalRecord(Cursor& c, GoalIndex i,
                         std::vector<uint32_t>& counts) {
  // Built in place (a Goal is large); on failure the plan is dropped.
  Goal& g = plan_.goals.emplace_back();
  uint64_t at = c.offset();
  uint64_t children = 0;
  uint64_t priority = 0;
  uint64_t deps = 0;
  uint64_t constraints = 0;
  uint8_t mode = 0;
  bool has_op = false;
  if (goals_modelled_) {
    if (!GoalV3(c, g, children, priority, deps, constraints, mode, has_op))
      return false;
  } else if (v2_) {
    children = c.in.ReadExpGolomb(32);
    priority = c.in.Read(bpl::kPriorityBits);
    if (!GoalV2(c, g, children == 0, deps, constraints, mode, has_op))
      return false;
  } else {
    children = c.in.Read(widths_.count);
    priority = c.in.Read(bpl::kPriorityBits);
    g.floating = c.in.ReadBool();
    g.execution_lock = c.in.ReadBool();
    g.completion_lock = c.in.ReadBool();
    g.explicit_id = c.in.ReadBool();
    if (g.explicit_id) g.id = static_cast<uint32_t>(c.in.Read(plan_.id_bits));
    deps = c.in.Read(widths_.count);
    constraints = c.in.Read(widths_.count);
    mode = static_cast<uint8_t>(c.in.Read(2));
    has_op = c.in.ReadBool();
  }
  uint64_t suppressed = 0;
  if (!(v2_ && ordinary_) &&
      !Count(c, suppressed, "suppressed code", widths_.count)) {
    return false;
  }
  for (uint64_t k = 0; k < suppressed; ++k) {
    auto code = static_cast<uint32_t>(c.in.Read(bpl::kCodeBits));
    if (c.in.ok() && !IsCode(code)) {
      return Malformed(
          c, fmt::format("suppressed code {} is not a diagnostic code", code));
    }
    g.suppressed.push_back(static_cast<Code>(code));
  }
  if (c.in.failed()) return Malformed(at, "truncated goal record");
  if (children >= goal_count_)
    return Malformed(at, "a goal has more sub-goals than the plan has goals");
  if (priority < 1 || priority > 10) {
    return Malformed(
        at, fmt::format("goal priority {} is outside 1..10", priority));
  }
  if (g.explicit_id && i >= plan_.static_goal_count) {
    return Malformed(at, "a target template goal has an explicit id");
  }
  bool mode_ok = g.floating
                     ? mode == uint8_t(bpl::ConditionMode::kNone) ||
                           mode == uint8_t(bpl::ConditionMode::kExplicit)
                     : mode == uint8_t(bpl::ConditionMode::kDefault) ||
                           mode == uint8_t(bpl::ConditionMode::kExplicit);
  if (!mode_ok)
    return Malformed(
        at, fmt::format("condition mode {} is not allowed here", mode));
  g.priority = static_cast<int>(priority);
  g.in_template = i >= plan_.static_goal_count;
  g.children.resize(0);
  counts.push_back(static_cast<uint32_t>(children));
  counts.push_back(static_cast<uint32_t>(deps));
  counts.push_back(static_cast<uint32_t>(constraints));
  condition_mode_.push_back(mode);
  has_op_.push_back(has_op);
  return true;
}

// Version 2's record after the sub-goal count and priority (the
// writer's GoalV2); the suppressed codes follow unless it is ordinary.
bool Decoder::GoalV2(Cursor& c, Goal& g, bool leaf, uint64_t& deps,
                     uint64_t& constraints, uint8_t& mode, bool& has_op) {
  ordinary_ = c.in.ReadBool();
  deps = c.in.ReadExpGolomb(32);
  constraints = c.in.ReadExpGolomb(32);
  if (ordinary_) {
    mode = uint8_t(bpl::ConditionMode::kDefault);
    has_op = leaf;
    return true;
  }
  return GoalTail(c, g, mode, has_op);
}

// Version 3's goal record up to the suppressed codes (the writer's
// GoalV3): the head under the goal-head code, the counts' excess, and
// an unordinary goal's fields.
bool Decoder::GoalV3(Cursor& c, Goal& g, uint64_t& children, uint64_t& priority,
                     uint64_t& deps, uint64_t& constraints, uint8_t& mode,
                     bool& has_op) {
  const uint64_t at = c.offset();
  uint64_t key = 0;
  if (!goal_code_.Read(c.in, key))
    return Malformed(at, "truncated or unknown goal head code");
  const bpl::GoalHead head = bpl::SplitGoalHead(key);
  priority = head.priority;
  ordinary_ = head.ordinary;
  uint64_t* counts[3] = {&children, &deps, &constraints};
  const uint32_t clipped[3] = {head.children, head.dependencies,
                               head.constraints};
  for (size_t k = 0; k < 3; ++k) {
    *counts[k] = clipped[k];
    if (clipped[k] == bpl::kHeadClip) *counts[k] += c.in.ReadExpGolomb(32);
  }
  if (c.in.failed()) return Malformed(at, "truncated goal record");
  // The counts are kept in 32 bits (as version 2's Exp-Golomb counts).
  if (std::max({children, deps, constraints}) > UINT32_MAX)
    return Malformed(at, "a goal's count is over 2^32 - 1");
  if (ordinary_) {
    mode = uint8_t(bpl::ConditionMode::kDefault);
    has_op = children == 0;
    return true;
  }
  return GoalTail(c, g, mode, has_op);
}

// The fields of a goal that is not ordinary (the writer's GoalTail).
bool Decoder::GoalTail(Cursor& c, Goal& g, uint8_t& mode, bool& has_op) {
  g.floating = c.in.ReadBool();
  g.execution_lock = c.in.ReadBool();
  g.completion_lock = c.in.ReadBool();
  g.explicit_id = c.in.ReadBool();
  if (g.explicit_id) g.id = static_cast<uint32_t>(c.in.Read(plan_.id_bits));
  // The condition mode follows from `floating` and one bit.
  const bool explicit_condition = c.in.ReadBool();
  mode = uint8_t(explicit_condition ? bpl::ConditionMode::kExplicit
                 : g.floating       ? bpl::ConditionMode::kNone
                                    : bpl::ConditionMode::kDefault);
  has_op = c.in.ReadBool();
  return true;
}

// Version 2's cached number (the writer's CachedNum).
bool Decoder::CachedNumber(Cursor& c, size_t column, double& out) {
  bpl::NumberCache& cache = caches_[column];
  const uint64_t at = c.offset();
  if (c.in.ReadBool()) {
    const uint64_t pos = c.in.ReadExpGolomb(8);
    if (c.in.failed() || pos >= cache.size()) {
      return Malformed(at, fmt::format("cached number {} is not there", pos));
    }
    out = std::bit_cast<double>(cache.Use(pos));
    return true;
  }
  if (!Number(c, out)) return false;
  const auto bits = std::bit_cast<uint64_t>(out);
  if (cache.Find(bits) != cache.size())
    return Malformed(at, "a number is written out but was cached");
  cache.Add(bits);
  return true;
}

// Rebuilds parents and children from the pre-order child counts: the
// static tree, then the template tree, each exactly one tree.
bool Decoder::Shape(Cursor& c, const std::vector<uint32_t>& counts) {
  struct Open {
    GoalIndex goal;
    uint32_t left;
  };
  std::vector<Open> stack;
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    bool tree_start = i == 0 || i == plan_.static_goal_count;
    if (tree_start != stack.empty()) {
      return Malformed(
          c, tree_start ? "a goal tree has fewer goals than its counts say"
                        : "the goal records hold more than one tree");
    }
    Goal& g = plan_.goals[i];
    if (!stack.empty()) {
      Goal& parent = plan_.goals[stack.back().goal];
      g.parent = stack.back().goal;
      g.depth = parent.depth + 1;
      parent.children.push_back(i);
      if (--stack.back().left == 0) stack.pop_back();
    }
    if (counts[size_t{3} * i] > 0) stack.push_back({i, counts[size_t{3} * i]});
    while (!stack.empty() && stack.back().left == 0) stack.pop_back();
  }
  if (!stack.empty())
    return Malformed(c, "a goal tree has fewer goals than its counts say");
  return true;
}

// Version 3: the form bit of a section of records, and the table of the
// modelled form.
bool Decoder::SectionForm(Cursor& c, bpl::PrefixCode& code, uint64_t key_limit,
                          bool& modelled) {
  modelled = false;
  if (!v3_) return true;
  const uint64_t at = c.offset();
  modelled = c.in.ReadBool();
  if (c.in.failed()) return Malformed(at, "truncated section form bit");
  if (!modelled) return true;
  std::string problem = code.ReadTable(c.in, key_limit);
  return problem.empty() || Malformed(at, problem);
}

bool Decoder::GoalsSection() {
  Cursor c = Open(Tag::kGoals);
  if (!SectionForm(c, goal_code_, bpl::kGoalHeadKeys, goals_modelled_))
    return false;
  if (goal_count_ > c.in.remaining_bits()) {
    return Malformed(c, fmt::format("{} goals cannot fit in {} bytes",
                                    goal_count_, c.in.remaining_bits() / 8));
  }
  // Room for the goals the section can hold (a record takes at least
  // min_bits), so that a count the bytes cannot back reserves nothing
  // large, and a real plan's goals are never moved as the vector grows.
  const uint64_t min_bits =
      goals_modelled_ ? 1                       // a head code
      : v2_           ? bpl::kPriorityBits + 4  // three one-bit codes and a bit
                      : 4 * uint64_t{widths_.count} + bpl::kPriorityBits + 7;
  const auto room = static_cast<size_t>(
      std::min<uint64_t>(goal_count_, c.in.remaining_bits() / min_bits));
  plan_.goals.reserve(room);
  AdviseHugePages(plan_.goals.data(), plan_.goals.capacity() * sizeof(Goal));
  condition_mode_.reserve(room);
  has_op_.reserve(room);
  std::vector<uint32_t> counts;
  counts.reserve(3 * room);
  for (GoalIndex i = 0; i < goal_count_; ++i) {
    if (!GoalRecord(c, i, counts)) return false;
  }
  if (!Finish(c, Tag::kGoals) || !Shape(c, counts)) return false;
  Cursor e = Open(Tag::kExpressions);
  // The expressions: each takes at least kExprKindBits of their section
  // (room for up to four per goal is reserved; more grow the vector).
  // Default conditions add none (plan.h, HasDefaultCondition).
  const uint64_t goals = goal_count_;
  plan_.exprs.reserve(static_cast<size_t>(
      std::min(e.in.remaining_bits() / bpl::kExprKindBits, 4 * goals)));
  AdviseHugePages(plan_.exprs.data(), plan_.exprs.capacity() * sizeof(Expr));
  uint64_t roots = 0;  // each root takes at least one bit of the section
  for (GoalIndex i = 0; i < goal_count_; ++i) {
    roots += uint64_t{counts[3 * i + 1]} + counts[3 * i + 2];
    if (roots > e.in.remaining_bits()) {
      return Malformed(
          e, "dependency and constraint counts exceed the expressions section");
    }
    plan_.goals[i].dependencies.assign(counts[3 * i + 1], kNone);
    plan_.goals[i].constraints.assign(counts[3 * i + 2], kNone);
  }
  return true;
}

// -------------------------------------------------------- expressions

bool Decoder::ExpressionsSection() {
  Cursor c = Open(Tag::kExpressions);
  caches_.assign(bpl::kOpFieldCount + plan_.variables.size(), {});
  for (GoalIndex i = 0; i < goal_count_; ++i) {
    Goal& g = plan_.goals[i];
    for (ExprIndex& root : g.dependencies) {
      if (!Dependency(c, i, root)) return false;
    }
    for (ExprIndex& root : g.constraints) {
      if (!Tree(c, i, Logic::kConstraint, root)) return false;
    }
    if (condition_mode_[i] == uint8_t(bpl::ConditionMode::kExplicit) &&
        !Tree(c, i, Logic::kCondition, g.condition)) {
      return false;
    }
  }
  return Finish(c, Tag::kExpressions);
}

// <dependency ref="X"/>: 1 and X's index; otherwise 0 and a tree.
bool Decoder::Dependency(Cursor& c, GoalIndex owner, ExprIndex& root) {
  if (!c.in.ReadBool()) return Tree(c, owner, Logic::kDependency, root);
  Expr e;
  e.kind = ExprKind::kCompleted;
  e.owner = owner;
  e.implicit = true;
  if (!GoalRef(c, owner, e.goal)) return false;
  root = static_cast<ExprIndex>(plan_.exprs.size());
  plan_.exprs.push_back(std::move(e));
  return true;
}

// A goal reference: version 1 a Wg-bit index, version 2 the signed
// distance from the owner (the writer's GoalRef).
bool Decoder::GoalRef(Cursor& c, GoalIndex owner, GoalIndex& out) {
  if (!v2_) return Index(c, widths_.goal, goal_count_, out, "goal");
  const uint64_t at = c.offset();
  const uint64_t high = c.in.ReadExpGolomb(31);
  const uint64_t z =
      (high << bpl::kGoalRefLowBits) | c.in.Read(bpl::kGoalRefLowBits);
  if (c.in.failed()) return Malformed(at, "truncated goal reference");
  const int64_t delta = (z & 1) ? -static_cast<int64_t>(z >> 1) - 1
                                : static_cast<int64_t>(z >> 1);
  const int64_t goal = int64_t{owner} + delta;
  if (goal < 0 || static_cast<uint64_t>(goal) >= goal_count_) {
    return Malformed(at, fmt::format("goal {} is out of range ({} of them)",
                                     goal, goal_count_));
  }
  out = static_cast<GoalIndex>(goal);
  return true;
}

// A tree in pre-order with child counts, rebuilt with an explicit stack:
// no recursion, however deep the file says the tree is.
bool Decoder::Tree(Cursor& c, GoalIndex owner, Logic logic, ExprIndex& root) {
  std::vector<OpenExpr>& stack = tree_stack_;
  stack.clear();
  root = static_cast<ExprIndex>(plan_.exprs.size());
  do {
    // Built in place (an Expr is large); on failure the plan is dropped.
    auto index = static_cast<ExprIndex>(plan_.exprs.size());
    Expr& e = plan_.exprs.emplace_back();
    e.owner = owner;
    uint32_t children = 0;
    if (!Node(c, e, logic, children)) return false;
    if (!stack.empty()) {
      plan_.exprs[stack.back().expr].children.push_back(index);
      if (--stack.back().left == 0) stack.pop_back();
    }
    if (children > 0) stack.push_back({index, children});
  } while (!stack.empty());
  return true;
}

bool Decoder::Node(Cursor& c, Expr& e, Logic logic, uint32_t& children) {
  uint64_t at = c.offset();
  auto kind = c.in.Read(bpl::kExprKindBits);
  if (c.in.failed()) return Malformed(at, "truncated expression");
  e.kind = static_cast<ExprKind>(kind);
  static_assert(kExprKindCount <= (1u << bpl::kExprKindBits));
  if (kind >= kExprKindCount || !KindAllowed(logic, e.kind)) {
    return Malformed(
        at, fmt::format("expression kind {} is not allowed here", kind));
  }
  uint64_t n = 0;
  switch (e.kind) {
    case ExprKind::kCompleted:
      e.is_this = c.in.ReadBool();
      if (!e.is_this) return GoalRef(c, e.owner, e.goal);
      if (logic != Logic::kCondition || !IsLeaf(plan_.goals[e.owner])) {
        return Malformed(at,
                         "'completed this' outside a leaf goal's condition");
      }
      e.goal = e.owner;
      return c.in.ok() || Malformed(at, "truncated expression");
    case ExprKind::kMessage: {
      uint32_t s = 0;
      if (!Index(c, widths_.symbol, symbols_.size(), s, "symbol")) return false;
      e.text = symbols_[s];
      if (!c.in.ReadBool())
        return c.in.ok() || Malformed(at, "truncated expression");
      if (!Index(c, widths_.symbol, symbols_.size(), s, "symbol")) return false;
      e.source = symbols_[s];
      return true;
    }
    case ExprKind::kAtLeast:
      e.n = static_cast<uint32_t>(v2_ ? c.in.ReadExpGolomb(32)
                                      : c.in.Read(widths_.count));
      [[fallthrough]];
    case ExprKind::kAnd:
    case ExprKind::kOr:
      if (!Count(c, n, "child expression", widths_.count)) return false;
      children = static_cast<uint32_t>(n);
      return true;
    case ExprKind::kNot:
      children = 1;
      return true;
    case ExprKind::kVar:
      return VarNode(c, e, at);
  }
  return false;
}

// var: variable, comparison, value (0 or 1 for a bool variable).
bool Decoder::VarNode(Cursor& c, Expr& e, uint64_t at) {
  if (!Index(c, widths_.variable, plan_.variables.size(), e.variable,
             "world variable")) {
    return false;
  }
  uint64_t op = c.in.Read(bpl::kCompareOpBits);
  if (v2_ ? !CachedNumber(c, bpl::kOpFieldCount + e.variable, e.value)
          : !Number(c, e.value)) {
    return false;
  }
  if (op > static_cast<uint64_t>(CompareOp::kGe)) {
    return Malformed(at, fmt::format("comparison {} is unknown", op));
  }
  e.op = static_cast<CompareOp>(op);
  const WorldVariable& var = plan_.variables[e.variable];
  e.ref = var.name;
  if (var.type == VarType::kBool) {
    if (e.value != 0 && e.value != 1)
      return Malformed(at, "a bool is compared with a number");
    e.value_text = e.value != 0 ? "true" : "false";
  } else {
    e.value_text = XmlNumber(e.value);
  }
  return true;
}

// --------------------------------------------------------- operations

bool Decoder::OperationsSection() {
  Cursor c = Open(Tag::kOperations);
  if (!SectionForm(c, op_code_, bpl::kOpHeadKeys, ops_modelled_)) return false;
  caches_.assign(bpl::kOpFieldCount, {});
  for (GoalIndex i = 0; i < goal_count_; ++i) {
    if (!has_op_[i]) continue;
    if (ops_modelled_ ? !OperationV3(c, i)
        : v2_         ? !OperationV2(c, i)
                      : !Operation(c, plan_.goals[i].operation.emplace())) {
      return false;
    }
  }
  return Finish(c, Tag::kOperations);
}

// The origin and the lat/lon forms (docs/binary-format.md, "12: geo"). The
// metres are already in the other sections; this puts back what the author
// wrote. Order and duplicates are left to the canonical-form check.
bool Decoder::GeoSection() {
  const bool present = std::any_of(
      info_->sections.begin(), info_->sections.end(),
      [](const BinarySection& s) { return s.tag == uint8_t(Tag::kGeo); });
  if (!present) return true;
  Cursor c = Open(Tag::kGeo);
  const uint64_t at = c.offset();
  GeoOrigin& o = plan_.geo_origin.emplace();
  o.lat = std::bit_cast<double>(c.in.ReadLittleEndian(8));
  o.lon = std::bit_cast<double>(c.in.ReadLittleEndian(8));
  o.height = std::bit_cast<double>(c.in.ReadLittleEndian(8));
  if (c.in.failed()) return Malformed(at, "section 'geo' is truncated");
  if (!ValidLatitude(o.lat) || !ValidLongitude(o.lon) ||
      !std::isfinite(o.height)) {
    return Malformed(at, "the geo origin is not a valid WGS84 position");
  }
  uint64_t n = 0;
  if (!Count(c, n, "lat/lon point")) return false;
  for (uint64_t i = 0; i < n; ++i) {
    if (!GeoPointEntry(c)) return false;
  }
  return Finish(c, Tag::kGeo);
}

bool Decoder::GeoPointEntry(Cursor& c) {
  const uint64_t at = c.offset();
  const uint64_t owner = c.in.Read(bpl::kGeoOwnerBits);
  const uint64_t index = c.in.ReadVarint(32);
  GeoPoint p;
  p.lat = std::bit_cast<double>(c.in.ReadLittleEndian(8));
  p.lon = std::bit_cast<double>(c.in.ReadLittleEndian(8));
  if (c.in.failed()) return Malformed(at, "section 'geo' is truncated");
  if (!ValidLatitude(p.lat) || !ValidLongitude(p.lon)) {
    return Malformed(at, "a lat/lon point is not a valid WGS84 position");
  }
  HeapOptional<GeoPoint>* slot = nullptr;
  using Owner = bpl::GeoPointOwner;
  if (owner == uint64_t(Owner::kDefinition) &&
      index < plan_.definitions.size() &&
      plan_.definitions[index].kind == Definition::Kind::kCoordinate) {
    slot = &plan_.definitions[index].geo;
  } else if (owner == uint64_t(Owner::kVehicle) && index < plan_.fleet.size()) {
    slot = &plan_.fleet[index].start_geo;
  } else if (owner == uint64_t(Owner::kOperation) &&
             index < plan_.goals.size()) {
    auto& op = plan_.goals[index].operation;
    if (op && op->position && !op->position->target &&
        op->position->definition == kNone) {
      slot = &op->position->geo;
    }
  }
  if (slot == nullptr) {
    return Malformed(at, fmt::format("lat/lon point {} of owner kind {} has "
                                     "no coordinate to belong to",
                                     index, owner));
  }
  *slot = p;
  return true;
}

bool Decoder::Operation(Cursor& c, biimaps::Operation& op) {
  uint64_t at = c.offset();
  uint64_t kind = c.in.Read(bpl::kOpKindBits);
  if (c.in.failed() || kind >= bpl::kOpFieldsByKind.size()) {
    return Malformed(at, fmt::format("operation kind {} is unknown", kind));
  }
  op.kind = static_cast<OpKind>(kind);
  uint32_t allowed = bpl::kOpFieldsByKind[kind];
  uint32_t present = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    uint32_t bit = 1u << f;
    if ((allowed & bit) && c.in.ReadBool()) present |= bit;
  }
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if ((present & (1u << f)) &&
        !OpField(c, op, static_cast<bpl::OpField>(f))) {
      return false;
    }
  }
  return c.in.ok() || Malformed(at, "truncated operation");
}

// Version 2 (the writer's OperationV2): the shape by its place in the
// list of recent shapes, then per present field a copy of the template's
// or the value.
bool Decoder::OperationV2(Cursor& c, GoalIndex g) {
  const uint64_t at = c.offset();
  const uint64_t pos = c.in.ReadExpGolomb(8);
  if (c.in.failed() || pos > shapes_.size()) {
    return Malformed(at, fmt::format("operation shape {} is unknown", pos));
  }
  biimaps::Operation& op = plan_.goals[g].operation.emplace();
  const biimaps::Operation* tmpl = nullptr;
  if (pos == shapes_.size()) {
    if (!NewShape(c, at, g)) return false;
  } else {
    tmpl = &*plan_.goals[shapes_.Use(pos, g)].operation;
  }
  op.kind = static_cast<OpKind>(shapes_.front_kind());
  const uint32_t present = shapes_.front_present();
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((present >> f) & 1) == 0) continue;
    const auto field = static_cast<bpl::OpField>(f);
    if (tmpl && field != bpl::OpField::kParams && c.in.ReadBool()) {
      CopyField(op, *tmpl, field);
      continue;
    }
    if (!FieldV2(c, op, field)) return false;
  }
  return c.in.ok() || Malformed(at, "truncated operation");
}

// A new shape's kind and presence bits, put at the front of the list.
bool Decoder::NewShape(Cursor& c, uint64_t at, GoalIndex g) {
  const uint64_t kind = c.in.Read(bpl::kOpKindBits);
  if (c.in.failed() || kind >= bpl::kOpFieldsByKind.size()) {
    return Malformed(at, fmt::format("operation kind {} is unknown", kind));
  }
  const uint32_t allowed = bpl::kOpFieldsByKind[kind];
  uint32_t present = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((allowed >> f) & 1) && c.in.ReadBool()) present |= 1u << f;
  }
  if (c.in.failed()) return Malformed(at, "truncated operation shape");
  if (shapes_.Find(static_cast<uint32_t>(kind), present) != shapes_.size())
    return Malformed(at, "a new operation shape repeats a listed one");
  shapes_.Add(static_cast<uint32_t>(kind), present, g);
  return true;
}

// Version 3's operation (the writer's OperationV3): the head, a new
// shape's bits, the values of the fields not copied.
bool Decoder::OperationV3(Cursor& c, GoalIndex g) {
  const uint64_t at = c.offset();
  uint64_t key = 0;
  if (!op_code_.Read(c.in, key))
    return Malformed(at, "truncated or unknown operation head code");
  const bpl::OpHead head = bpl::SplitOpHead(key);
  if (head.place > shapes_.size()) {
    return Malformed(at,
                     fmt::format("operation shape {} is unknown", head.place));
  }
  const bool fresh = head.place == shapes_.size();
  biimaps::Operation& op = plan_.goals[g].operation.emplace();
  const biimaps::Operation* tmpl = nullptr;
  if (fresh) {
    if (!NewShape(c, at, g)) return false;
  } else {
    tmpl = &*plan_.goals[shapes_.Use(head.place, g)].operation;
  }
  op.kind = static_cast<OpKind>(shapes_.front_kind());
  const uint32_t present = shapes_.front_present();
  const auto fields = static_cast<uint32_t>(std::popcount(present));
  const auto params_place = static_cast<uint32_t>(
      std::popcount(present & (bpl::Bit(bpl::OpField::kParams) - 1)));
  if ((head.same >> fields) != 0 || (fresh && head.same != 0) ||
      ((present & bpl::Bit(bpl::OpField::kParams)) &&
       ((head.same >> params_place) & 1))) {
    return Malformed(at, "an operation head copies a field it cannot");
  }
  uint64_t modes[2] = {bpl::kCoordNone, bpl::kCoordNone};
  uint32_t j = 0;
  for (uint32_t f = 0; f < bpl::kOpFieldCount; ++f) {
    if (((present >> f) & 1) == 0) continue;
    const auto field = static_cast<bpl::OpField>(f);
    if ((head.same >> j++) & 1) {
      CopyField(op, *tmpl, field);
      continue;
    }
    bool ok = true;
    if (field == bpl::OpField::kPosition) {
      modes[0] = head.position;
      ok = CoordV3(c, op.position.emplace(), field, head.position);
    } else if (field == bpl::OpField::kPositionTolerance) {
      modes[1] = head.tolerance;
      ok = CoordV3(c, op.position_tolerance.emplace(), field, head.tolerance);
    } else {
      ok = FieldV2(c, op, field);
    }
    if (!ok) return false;
  }
  if (modes[0] != head.position || modes[1] != head.tolerance) {
    return Malformed(at, "an operation head gives a mode for no coordinate");
  }
  return c.in.ok() || Malformed(at, "truncated operation");
}

// Version 3's coordinate values under the head's mode (the writer's
// CoordValues).
bool Decoder::CoordV3(Cursor& c, Coordinate& out, bpl::OpField f,
                      uint64_t mode) {
  const uint64_t at = c.offset();
  if (mode == bpl::kCoordNone)
    return Malformed(at, "an operation head gives no mode for a coordinate");
  if (mode == bpl::kCoordTarget || mode == bpl::kCoordDefinition) {
    const auto m = mode == bpl::kCoordTarget ? bpl::CoordMode::kTarget
                                             : bpl::CoordMode::kDefinition;
    return CoordByMode(c, m, at, out);
  }
  const uint64_t same = mode - bpl::kCoordValue;
  const size_t base = f == bpl::OpField::kPosition ? 0 : 3;
  double* values[3] = {&out.value.x, &out.value.y, &out.value.z};
  for (size_t k = 0; k < 3; ++k) {
    if ((same >> (2 - k)) & 1) {
      *values[k] = std::bit_cast<double>(column_[base + k]);
    } else if (!Number(c, *values[k])) {
      return false;
    }
    column_[base + k] = std::bit_cast<uint64_t>(*values[k]);
  }
  return c.in.ok() || Malformed(at, "truncated coordinate");
}

// Version 2's field values (the writer's NumberFieldV2).
bool Decoder::FieldV2(Cursor& c, biimaps::Operation& op, bpl::OpField field) {
  using F = bpl::OpField;
  const auto column = static_cast<size_t>(field);
  auto operand = [&](auto& out) {  // std::optional or HeapOptional
    out.emplace();
    const uint64_t at = c.offset();
    if (!c.in.ReadBool()) return CachedNumber(c, column, out->value);
    if (!Index(c, widths_.definition, plan_.definitions.size(), out->definition,
               "definition")) {
      return false;
    }
    if (plan_.definitions[out->definition].kind != Definition::Kind::kNumber)
      return Malformed(at, "a number refers to a coordinate definition");
    out->value = plan_.definitions[out->definition].number;
    return true;
  };
  auto optional = [&](std::optional<double>& out) {
    return CachedNumber(c, column, out.emplace());
  };
  switch (field) {
    case F::kPosition:
      return CoordV2(c, op.position.emplace(), field);
    case F::kPositionTolerance:
      return CoordV2(c, op.position_tolerance.emplace(), field);
    case F::kHeading:
      return operand(op.heading);
    case F::kSpeed:
      return operand(op.speed);
    case F::kHeadingTolerance:
      return operand(op.mutable_extra().heading_tolerance);
    case F::kLegLength:
      return CachedNumber(c, column, op.leg_length);
    case F::kSpacing:
      return CachedNumber(c, column, op.spacing);
    case F::kDuration:
      return optional(op.duration);
    case F::kRadius:
      return optional(op.radius);
    case F::kRange:
      return optional(op.mutable_extra().range);
    default:
      return OpField(c, op, field);
  }
}

// Field f of `from` into `op` (a template's field: the shapes agree).
void Decoder::CopyField(biimaps::Operation& op, const biimaps::Operation& from,
                        bpl::OpField f) {
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      op.position = from.position;
      return;
    case F::kHeading:
      op.heading = from.heading;
      return;
    case F::kSpeed:
      op.speed = from.speed;
      return;
    case F::kPositionTolerance:
      op.position_tolerance = from.position_tolerance;
      return;
    case F::kHeadingTolerance:
      op.mutable_extra().heading_tolerance = from.extra().heading_tolerance;
      return;
    case F::kEnable:
      op.mutable_extra().enable = from.extra().enable;
      return;
    case F::kAbsolute:
      op.mutable_extra().absolute = from.extra().absolute;
      return;
    case F::kLocal:
      op.mutable_extra().local = from.extra().local;
      return;
    case F::kMode:
      op.mutable_extra().mode = from.extra().mode;
      return;
    case F::kLegs:
      op.legs = from.legs;
      return;
    case F::kLegLength:
      op.leg_length = from.leg_length;
      return;
    case F::kSpacing:
      op.spacing = from.spacing;
      return;
    case F::kDuration:
      op.duration = from.duration;
      return;
    case F::kRadius:
      op.radius = from.radius;
      return;
    case F::kRange:
      op.mutable_extra().range = from.extra().range;
      return;
    case F::kActionType:
      op.mutable_extra().action_type = from.extra().action_type;
      return;
    case F::kCapability:
      op.mutable_extra().capability = from.extra().capability;
      return;
    case F::kParams:
      return;  // never copied (the writer's OperationV2)
  }
}

// Version 2's coordinate (the writer's CoordV2).
bool Decoder::CoordV2(Cursor& c, Coordinate& out, bpl::OpField f) {
  const uint64_t at = c.offset();
  if (!c.in.ReadBool()) {  // 00 a definition, 01 the target
    const auto mode =
        c.in.ReadBool() ? bpl::CoordMode::kTarget : bpl::CoordMode::kDefinition;
    return CoordByMode(c, mode, at, out);
  }
  const size_t base = f == bpl::OpField::kPosition ? 0 : 3;
  double* values[3] = {&out.value.x, &out.value.y, &out.value.z};
  for (size_t k = 0; k < 3; ++k) {
    if (c.in.ReadBool()) {
      *values[k] = std::bit_cast<double>(column_[base + k]);
    } else if (!Number(c, *values[k])) {
      return false;
    }
    column_[base + k] = std::bit_cast<uint64_t>(*values[k]);
  }
  return c.in.ok() || Malformed(at, "truncated coordinate");
}

bool Decoder::OptionalNumber(Cursor& c, std::optional<double>& out) {
  double v = 0;
  if (!Number(c, v)) return false;
  out = v;
  return true;
}

template <class Optional>
bool Decoder::NumberOperand(Cursor& c, Optional& out) {
  out.emplace();
  return Num(c, *out);
}

template <class Optional>
bool Decoder::OptionalCoord(Cursor& c, Optional& out) {
  out.emplace();
  return Coord(c, *out);
}

bool Decoder::Symbol(Cursor& c, std::string& out) {
  uint32_t s = 0;
  if (!Index(c, widths_.symbol, symbols_.size(), s, "symbol")) return false;
  out = symbols_[s];
  return true;
}

bool Decoder::EnableBits(Cursor& c, HeapString& out) {
  uint64_t length = c.in.Read(bpl::kEnableLengthBits) + 1;
  std::string bits;
  for (uint64_t i = 0; i < length; ++i)
    bits.push_back(c.in.ReadBool() ? '1' : '0');
  out = bits;
  return c.in.ok() || Malformed(c, "truncated enable bits");
}

bool Decoder::Params(Cursor& c, std::vector<ActionParam>& out) {
  uint64_t n = 0;
  if (!Count(c, n, "param", widths_.count)) return false;
  for (uint64_t i = 0; i < n; ++i) {
    ActionParam p;
    if (!Symbol(c, p.name) || !Symbol(c, p.value)) return false;
    out.push_back(std::move(p));
  }
  return true;
}

bool Decoder::OpField(Cursor& c, biimaps::Operation& op, bpl::OpField f) {
  using F = bpl::OpField;
  switch (f) {
    case F::kPosition:
      return OptionalCoord(c, op.position);
    case F::kHeading:
      return NumberOperand(c, op.heading);
    case F::kSpeed:
      return NumberOperand(c, op.speed);
    case F::kPositionTolerance:
      return OptionalCoord(c, op.position_tolerance);
    case F::kHeadingTolerance:
      return NumberOperand(c, op.mutable_extra().heading_tolerance);
    case F::kEnable:
      return EnableBits(c, op.mutable_extra().enable);
    case F::kAbsolute:
      op.mutable_extra().absolute = c.in.ReadBool();
      return true;
    case F::kLocal:
      op.mutable_extra().local = c.in.ReadBool();
      return true;
    case F::kMode:
      op.mutable_extra().mode = static_cast<uint32_t>(
          v2_ ? c.in.ReadExpGolomb(32) : c.in.ReadVarint(32));
      return true;
    case F::kLegs:
      op.legs = static_cast<uint32_t>(v2_ ? c.in.ReadExpGolomb(32)
                                          : c.in.ReadVarint(32));
      return true;
    case F::kLegLength:
      return Number(c, op.leg_length);
    case F::kSpacing:
      return Number(c, op.spacing);
    case F::kDuration:
      return OptionalNumber(c, op.duration);
    case F::kRadius:
      return OptionalNumber(c, op.radius);
    case F::kRange:
      return OptionalNumber(c, op.mutable_extra().range);
    case F::kActionType:
      return Symbol(c, op.mutable_extra().action_type);
    case F::kCapability:
      return Symbol(c, op.mutable_extra().capability);
    case F::kParams:
      return Params(c, op.mutable_extra().params);
  }
  return false;
}

bool Decoder::Coord(Cursor& c, Coordinate& out) {
  uint64_t at = c.offset();
  auto mode = static_cast<bpl::CoordMode>(c.in.Read(2));
  return CoordByMode(c, mode, at, out);
}

bool Decoder::CoordByMode(Cursor& c, bpl::CoordMode mode, uint64_t at,
                          Coordinate& out) {
  switch (mode) {
    case bpl::CoordMode::kValue:
      return Number(c, out.value.x) && Number(c, out.value.y) &&
             Number(c, out.value.z);
    case bpl::CoordMode::kDefinition:
      if (!Index(c, widths_.definition, plan_.definitions.size(),
                 out.definition, "definition")) {
        return false;
      }
      if (plan_.definitions[out.definition].kind !=
          Definition::Kind::kCoordinate) {
        return Malformed(at, "a coordinate refers to a number definition");
      }
      out.value = plan_.definitions[out.definition].coordinate;
      return true;
    case bpl::CoordMode::kTarget:
      out.target = true;
      return true;
  }
  return Malformed(at, "coordinate mode 3 is unknown");
}

bool Decoder::Num(Cursor& c, biimaps::Number& out) {
  uint64_t at = c.offset();
  if (!c.in.ReadBool()) return Number(c, out.value);
  if (!Index(c, widths_.definition, plan_.definitions.size(), out.definition,
             "definition")) {
    return false;
  }
  if (plan_.definitions[out.definition].kind != Definition::Kind::kNumber) {
    return Malformed(at, "a number refers to a coordinate definition");
  }
  out.value = plan_.definitions[out.definition].number;
  return true;
}

// ------------------------------------------------ names, ids, defaults

bool Decoder::NamesSection() {
  Cursor c = Open(Tag::kNames);
  uint64_t n = 0;
  if (!Count(c, n, "name")) return false;
  uint64_t want =
      1 + plan_.definitions.size() + plan_.fleet.size() + goal_count_;
  if (n != want)
    return Malformed(c, fmt::format("{} names for {} named things", n, want));
  if (v2_) {
    if (!NamesV2(c, n)) return false;
  } else if (!String(c, plan_.name, true)) {
    return false;
  }
  for (Definition& d : plan_.definitions) {
    if (!v2_ && !String(c, d.name, true)) return false;
  }
  for (Vehicle& v : plan_.fleet) {
    if (!v2_ && !String(c, v.name, true)) return false;
  }
  GoalNameSet goal_names(plan_.goals);
  for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
    Goal& g = plan_.goals[i];
    uint64_t at = c.offset();
    if (!v2_ && !String(c, g.name, true)) return false;
    if (!goal_names.Insert(i)) {
      return Malformed(at, fmt::format("two goals are named '{}'", g.name));
    }
  }
  std::unordered_set<std::string_view> seen;
  for (const Definition& d : plan_.definitions) {
    if (!seen.insert(d.name).second) {
      return Malformed(c,
                       fmt::format("two definitions are named '{}'", d.name));
    }
  }
  seen.clear();
  for (const Vehicle& v : plan_.fleet) {
    if (!seen.insert(v.name).second) {
      return Malformed(c, fmt::format("two vehicles are named '{}'", v.name));
    }
  }
  return Finish(c, Tag::kNames);
}

// Version 2's names (the writer's NamesV2), all n of them, into the plan,
// its definitions, vehicles and goals. A name is built from the previous
// one and at most its own bytes, and is at most 1024 characters (IsName),
// so nothing grows beyond what the bits back.
bool Decoder::NamesV2(Cursor& c, uint64_t n) {
  std::string prev;
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t at = c.offset();
    std::string name;
    if (c.in.ReadBool()) {
      const bpl::NameParts parts = bpl::SplitName(prev);
      const int64_t delta = c.in.ReadSignedExpGolomb(32);
      const int64_t number = int64_t{parts.number} + delta + 1;
      if (c.in.failed() || i == 0 || !parts.has_number || number < 0 ||
          number >= 1'000'000'000) {
        return Malformed(at, "a numbered name continues no numbered name");
      }
      name = fmt::format("{}{}", parts.stem, number);
    } else {
      const uint64_t shared = c.in.ReadExpGolomb(32);
      const uint64_t rest = c.in.ReadExpGolomb(32);
      if (c.in.failed() || shared > prev.size() ||
          rest > c.in.remaining_bits() / 8) {
        return Malformed(at, "a name runs past the end of its section");
      }
      name = prev.substr(0, shared) + c.in.ReadBytes(rest);
    }
    if (!bpl::IsName(name)) {
      return Malformed(at,
                       "a name is empty, blank, too long or not clean UTF-8");
    }
    std::string* slot =
        i == 0                          ? &plan_.name
        : i <= plan_.definitions.size() ? &plan_.definitions[i - 1].name
        : i <= plan_.definitions.size() + plan_.fleet.size()
            ? &plan_.fleet[i - 1 - plan_.definitions.size()].name
            : &plan_
                   .goals[i - 1 - plan_.definitions.size() - plan_.fleet.size()]
                   .name;
    *slot = name;
    prev = std::move(name);
  }
  return true;
}

// Stable names for a stripped binary (binary_reader.h).
void Decoder::GenerateNames() {
  plan_.name = fmt::format("plan-{:016x}", info_->fingerprint);
  for (size_t i = 0; i < plan_.definitions.size(); ++i) {
    plan_.definitions[i].name = fmt::format("def-{}", i);
  }
  for (Vehicle& v : plan_.fleet) v.name = fmt::format("vehicle-{}", v.id);
  for (Goal& g : plan_.goals) {
    g.name = g.in_template ? fmt::format("target-{}", g.id)
                           : fmt::format("goal-{}", g.id);
  }
}

// The front end's allocation (docs/design.md, "Goal ids"): pre-order, skipping
// explicit ids.
bool Decoder::AllocateIds() {
  std::unordered_set<uint32_t> explicit_ids;
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    const Goal& g = plan_.goals[i];
    if (g.explicit_id && !explicit_ids.insert(g.id).second) {
      return Malformed(info_->header_size,
                       fmt::format("two goals have id {}", g.id));
    }
  }
  const uint64_t end = AllocateGoalIds(plan_, explicit_ids, UINT64_MAX);
  uint64_t needed = end + TargetIdCount(plan_);
  if (needed > (uint64_t{1} << plan_.id_bits)) {
    return Malformed(
        info_->header_size,
        fmt::format("the plan needs {} ids but id-bits={} allows {}", needed,
                    plan_.id_bits, uint64_t{1} << plan_.id_bits));
  }
  return true;
}

// The names the front end keeps on `completed` references. (A default
// condition, kDefault, is no expression: the goal's condition stays kNone,
// as the front end leaves it; plan.h, HasDefaultCondition.)
void Decoder::RefNames() {
  for (Expr& e : plan_.exprs) {
    if (e.kind == ExprKind::kCompleted)
      e.ref = e.is_this ? "this" : plan_.goals[e.goal].name;
  }
}

// Every accepted binary is the writer's own output for the plan it holds,
// so decompile and recompile give it back byte for byte.
bool Decoder::Canonical(const BinaryInfo& info) {
  BinaryWriteResult again = internal::WriteBinaryPlanVersion(
      plan_, {.strip_names = !info.has_names}, info.version);
  // The writer hashes the plan as it encodes it; only a plan it cannot
  // encode needs hashing here (the fingerprint is checked first).
  const uint64_t fingerprint =
      again.ok() ? again->fingerprint : PlanFingerprint(plan_);
  if (fingerprint != info.fingerprint) {
    sink_.Report(MakeDiagnostic<Code::kFingerprintMismatch>(
        file_, SourceLoc{}, FingerprintHex(info.fingerprint),
        FingerprintHex(fingerprint), bpl::kFingerprintOffset));
    failed_ = true;
    return false;
  }
  if (!again.ok()) return Malformed(info.header_size, again.status().message());
  const std::string& encoded = again->bytes;
  if (std::string_view(encoded) == bytes_) return true;
  const size_t common = std::min(bytes_.size(), encoded.size());
  const size_t at = static_cast<size_t>(
      std::mismatch(bytes_.begin(), bytes_.begin() + common, encoded.begin())
          .first -
      bytes_.begin());
  return Malformed(
      at,
      "not in canonical form (the writer encodes this plan differently "
      "from here on)");
}

std::optional<Plan> Decoder::Body(const BinaryInfo& info) {
  info_ = &info;
  v2_ = info.version >= 2;
  v3_ = info.version >= 3;
  bool ok = PlanSection() && SymbolsSection() && NumbersSection() &&
            DefinitionsSection() && WorldSection() && FleetSection() &&
            TargetsSection() && GoalsSection() && ExpressionsSection() &&
            OperationsSection() && GeoSection() && AllocateIds() &&
            (info.has_names ? NamesSection() : (GenerateNames(), true));
  if (!ok) return std::nullopt;
  RefNames();
  IndexPlan(plan_);
  if (!Canonical(info)) return std::nullopt;
  plan_.file = file_;
  return std::move(plan_);
}

}  // namespace

bool LooksLikeBinaryPlan(std::string_view bytes) {
  return bytes.size() >= bpl::kMagic.size() &&
         std::memcmp(bytes.data(), bpl::kMagic.data(), bpl::kMagic.size()) == 0;
}

std::optional<BinaryInfo> ReadBinaryInfo(std::string_view bytes,
                                         const std::string& file,
                                         DiagnosticSink& sink) {
  return Decoder(bytes, file, sink).Info();
}

std::optional<Plan> ReadBinaryPlan(std::string_view bytes,
                                   const std::string& file,
                                   DiagnosticSink& sink, BinaryInfo* info) {
  if (bytes.size() > kMaxBinaryPlanBytes) {
    sink.Report(MakeDiagnostic<Code::kBinaryMalformed>(
        file, SourceLoc{}, kMaxBinaryPlanBytes,
        fmt::format("the file is {} bytes, over the limit of {}", bytes.size(),
                    kMaxBinaryPlanBytes)));
    return std::nullopt;
  }
  Decoder decoder(bytes, file, sink);
  std::optional<BinaryInfo> header = decoder.Info();
  if (!header) return std::nullopt;
  std::optional<Plan> plan = decoder.Body(*header);
  if (plan && info) *info = *std::move(header);
  return plan;
}

}  // namespace biimaps
