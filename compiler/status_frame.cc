// SPDX-License-Identifier: Apache-2.0
#include "compiler/status_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "compiler/binary_format.h"
#include "compiler/bit_stream.h"
#include "compiler/fingerprint.h"

namespace biimaps {
namespace {

using bpl::IndexBits;
using bpl::ValueBits;

// Coordinates beyond this (metres) are clamped before the box is built, so
// the grid arithmetic stays in int64 whatever a plan says.
constexpr double kCoordinateClamp = 1e9;
// An axis never takes more than this many bits; a wider box coarsens the
// step by powers of two instead.
constexpr uint32_t kMaxAxisBits = 24;
constexpr double kMaxRangeMargin = 10'000;

double Clamp(double v) {
  if (std::isnan(v)) return 0;
  return std::clamp(v, -kCoordinateClamp, kCoordinateClamp);
}

// The plan's extent: every coordinate it writes, grown by loiter radii and
// lawnmower patterns (on either side of the first leg, since the pattern's
// turn side is the executor's business).
struct Box {
  Vec3 lo{HUGE_VAL, HUGE_VAL, HUGE_VAL};
  Vec3 hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  double max_range = 0;

  void Add(const Vec3& p, double grow = 0) {
    double v[3] = {Clamp(p.x), Clamp(p.y), Clamp(p.z)};
    double* l[3] = {&lo.x, &lo.y, &lo.z};
    double* h[3] = {&hi.x, &hi.y, &hi.z};
    for (int a = 0; a < 3; ++a) {
      double g = a < 2 ? grow : 0;
      *l[a] = std::min(*l[a], v[a] - g);
      *h[a] = std::max(*h[a], v[a] + g);
    }
  }
  void AddLawnmower(const Operation& op, const Vec3& origin) {
    double h = (op.heading ? op.heading->value : 0) * std::numbers::pi / 180;
    if (!std::isfinite(h)) h = 0;
    double length = std::isfinite(op.leg_length) ? Clamp(op.leg_length) : 0;
    double spacing = std::isfinite(op.spacing) ? Clamp(op.spacing) : 0;
    double width = spacing * std::max<double>(op.legs, 1) - spacing;
    Vec3 along{std::sin(h) * length, std::cos(h) * length, 0};
    Vec3 across{std::cos(h) * width, -std::sin(h) * width, 0};
    for (int side = -1; side <= 1; ++side) {
      Vec3 a{origin.x + side * across.x, origin.y + side * across.y, origin.z};
      Add(a);
      Add({a.x + along.x, a.y + along.y, a.z});
    }
  }
  void AddOperation(const Operation& op) {
    if (op.extra().range && std::isfinite(*op.extra().range)) {
      max_range = std::clamp(*op.extra().range, max_range, kMaxRangeMargin);
    }
    if (!op.position || op.position->target) return;
    const Vec3& p = op.position->value;
    if (op.kind == OpKind::kLawnmower) return AddLawnmower(op, p);
    double r = op.kind == OpKind::kLoiter && op.radius ? *op.radius : 0;
    Add(p, std::isfinite(r) ? std::clamp(r, 0.0, kMaxRangeMargin) : 0);
  }
};

Box PlanBox(const Plan& plan) {
  Box box;
  for (const Definition& d : plan.definitions) {
    if (d.kind == Definition::Kind::kCoordinate) box.Add(d.coordinate);
  }
  for (const Vehicle& v : plan.fleet) box.Add(v.start);
  for (const Goal& g : plan.goals) {
    if (g.operation) box.AddOperation(*g.operation);
  }
  if (box.lo.x > box.hi.x) box.Add({0, 0, 0});
  return box;
}

int64_t FloorDiv(int64_t a, int64_t b) {
  return a / b - ((a % b != 0) && ((a < 0) != (b < 0)));
}
int64_t CeilDiv(int64_t a, int64_t b) { return -FloorDiv(-a, b); }

}  // namespace

// ------------------------------------------------------------- layout

namespace {

// One past the highest static id, in 64 bits (Plan::static_id_end
// saturates at 2^32-1).
uint64_t StaticIdEnd(const Plan& plan) {
  uint64_t id_end = 0;
  for (GoalIndex i = 0; i < plan.static_goal_count && i < plan.goals.size();
       ++i) {
    id_end = std::max<uint64_t>(id_end, uint64_t{plan.goals[i].id} + 1);
  }
  return id_end;
}

// The static goals' ids, sorted (shared by copies of a layout).
std::shared_ptr<std::vector<uint32_t>> SortedStaticIds(const Plan& plan) {
  auto ids = std::make_shared<std::vector<uint32_t>>();
  for (GoalIndex i = 0; i < plan.static_goal_count && i < plan.goals.size();
       ++i) {
    ids->push_back(plan.goals[i].id);
  }
  std::sort(ids->begin(), ids->end());
  return ids;
}

}  // namespace

StatusOr<FrameLayout> FrameLayout::ForPlan(const Plan& plan,
                                           uint32_t reserved_bytes) {
  FrameLayout l;
  l.reserved_bytes_ =
      std::min<uint32_t>(reserved_bytes, static_cast<uint32_t>(kMaxFrameBytes));
  l.vehicles_ = static_cast<uint32_t>(plan.fleet.size());
  if (plan.targets && l.vehicles_ > 0) {
    l.max_per_vehicle_ = plan.targets->max_per_vehicle;
    l.template_goals_ = plan.targets->goal_count;
  }
  const uint64_t id_end = StaticIdEnd(plan);
  l.id_space_ =
      id_end + uint64_t{l.vehicles_} * l.max_per_vehicle_ * l.template_goals_;
  if (l.id_space_ > UINT32_MAX) {
    return Status(
        StatusCode::kEncodeError,
        fmt::format("id space of {} ids exceeds 32 bits", l.id_space_));
  }
  l.static_id_end_ = static_cast<uint32_t>(id_end);
  l.static_ids_ = SortedStaticIds(plan);
  l.fingerprint_ = PlanFingerprint(plan);
  l.short_fp_ = ShortFingerprint(l.fingerprint_);
  l.sender_bits_ = IndexBits(std::max<uint32_t>(l.vehicles_, 1));
  l.id_bits_ = IndexBits(l.id_space_);
  l.k_bits_ = l.has_targets() ? IndexBits(l.max_per_vehicle_) : 0;
  Box box = PlanBox(plan);
  double margin = kFrameBoxMargin + box.max_range;
  double lo[3] = {box.lo.x, box.lo.y, box.lo.z};
  double hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  for (int a = 0; a < 3; ++a) {
    auto lo10 = static_cast<int64_t>(std::floor((lo[a] - margin) * 10));
    auto hi10 = static_cast<int64_t>(std::ceil((hi[a] + margin) * 10));
    Axis& axis = l.axis_[a];
    for (axis.shift = 0;; ++axis.shift) {
      int64_t step = int64_t{1} << axis.shift;
      axis.low = FloorDiv(lo10, step);
      axis.high = CeilDiv(hi10, step);
      axis.bits = IndexBits(static_cast<uint64_t>(axis.high - axis.low) + 1);
      if (axis.bits <= kMaxAxisBits) break;
    }
  }
  l.ComputeCounts();
  if (l.max_completed_ == 0 || (l.has_targets() && l.max_targets_ == 0)) {
    return Status(
        StatusCode::kEncodeError,
        fmt::format(
            "a status frame of {} bytes cannot hold one completion ({} bits) "
            "and one target ({} bits) beside its header",
            l.content_bytes(), l.id_bits_, l.target_bits()));
  }
  return l;
}

// The count fields must be able to say how many entries fit, and take
// room from them: size them for the budget without counts (an upper
// bound), then fit the entries in what is left.
void FrameLayout::ComputeCounts() {
  uint32_t fixed = kFrameFingerprintBits + sender_bits_ + 1 + id_bits_;
  uint32_t avail = fixed < content_bits() ? content_bits() - fixed : 0;
  uint64_t c = std::min<uint64_t>(avail / id_bits_, id_space_);
  uint64_t t = has_targets()
                   ? std::min<uint64_t>(avail / target_bits(), max_per_vehicle_)
                   : 0;
  ccount_bits_ = ValueBits(c);
  tcount_bits_ = has_targets() ? ValueBits(t) : 0;
  uint32_t budget = item_budget_bits();
  max_completed_ =
      static_cast<uint32_t>(std::min<uint64_t>(budget / id_bits_, id_space_));
  max_targets_ = has_targets() ? static_cast<uint32_t>(std::min<uint64_t>(
                                     budget / target_bits(), max_per_vehicle_))
                               : 0;
}

uint32_t FrameLayout::target_bits() const {
  return k_bits_ + axis_[0].bits + axis_[1].bits + axis_[2].bits;
}

uint32_t FrameLayout::header_bits_max() const {
  return kFrameFingerprintBits + sender_bits_ + 1 + id_bits_ + ccount_bits_ +
         tcount_bits_;
}

uint32_t FrameLayout::item_budget_bits() const {
  uint32_t header = header_bits_max();
  return header < content_bits() ? content_bits() - header : 0;
}

uint32_t FrameLayout::min_items_per_frame() const {
  uint32_t widest =
      has_targets() ? std::max(id_bits_, target_bits()) : id_bits_;
  uint32_t w = item_budget_bits() / widest;
  w = std::min(w, max_completed_);
  if (has_targets()) w = std::min(w, max_targets_);
  return w;
}

uint32_t FrameLayout::WorstCaseBits() const {
  uint32_t budget = item_budget_bits();
  uint32_t best = 0;
  for (uint32_t t = 0; t <= max_targets_; ++t) {
    uint32_t used = t * target_bits();
    if (used > budget) break;
    uint32_t c = std::min((budget - used) / id_bits_, max_completed_);
    best = std::max(best, used + c * id_bits_);
  }
  return header_bits_max() + best;
}

bool FrameLayout::IsGoalId(uint32_t id) const {
  if (id < static_id_end_) {
    return std::binary_search(static_ids_->begin(), static_ids_->end(), id);
  }
  return id < id_space_;
}

double FrameLayout::axis_step(int axis) const {
  return kFramePositionStep *
         static_cast<double>(int64_t{1} << axis_[axis].shift);
}

uint64_t FrameLayout::ToGrid(int axis, double v) const {
  const Axis& a = axis_[axis];
  double steps = Clamp(v) * 10 / static_cast<double>(int64_t{1} << a.shift);
  auto n = static_cast<int64_t>(std::llround(steps));
  n = std::clamp(n, a.low, a.high);
  return static_cast<uint64_t>(n - a.low);
}

double FrameLayout::FromGrid(int axis, uint64_t q) const {
  const Axis& a = axis_[axis];
  int64_t n = (a.low + static_cast<int64_t>(q)) * (int64_t{1} << a.shift);
  return static_cast<double>(n) / 10.0;
}

Vec3 FrameLayout::Quantise(const Vec3& p) const {
  return {FromGrid(0, ToGrid(0, p.x)), FromGrid(1, ToGrid(1, p.y)),
          FromGrid(2, ToGrid(2, p.z))};
}

uint32_t FrameLayout::BitsFor(const StatusReport& report) const {
  uint64_t bits =
      kFrameFingerprintBits + sender_bits_ + 1 + ccount_bits_ + tcount_bits_;
  if (report.current_goal_id) bits += id_bits_;
  bits += uint64_t{report.completed_ids.size()} * id_bits_;
  bits += uint64_t{report.targets.size()} * target_bits();
  return static_cast<uint32_t>(std::min<uint64_t>(bits, UINT32_MAX));
}

std::string FrameLayout::Validate(const StatusReport& r) const {
  if (r.sender_index >= std::max<uint32_t>(vehicles_, 1)) {
    return fmt::format(
        "sender index {} is not a vehicle of this plan ({} "
        "vehicles)",
        r.sender_index, vehicles_);
  }
  if (r.current_goal_id && !IsGoalId(*r.current_goal_id)) {
    return fmt::format("current goal id {} is not a goal of this plan",
                       *r.current_goal_id);
  }
  std::set<uint32_t> seen;
  for (uint32_t id : r.completed_ids) {
    if (!IsGoalId(id))
      return fmt::format("completed id {} is not a goal of this plan", id);
    if (!seen.insert(id).second)
      return fmt::format("completed id {} appears twice", id);
  }
  seen.clear();
  for (const ReportedTarget& t : r.targets) {
    if (t.k >= max_per_vehicle_) {
      return fmt::format("target k={} is outside max-per-vehicle={}", t.k,
                         max_per_vehicle_);
    }
    if (!seen.insert(t.k).second)
      return fmt::format("target k={} appears twice", t.k);
  }
  if (r.completed_ids.size() > max_completed_ ||
      r.targets.size() > max_targets_ || BitsFor(r) > content_bits()) {
    return fmt::format(
        "{} completions and {} targets need {} bits; a frame "
        "has {}",
        r.completed_ids.size(), r.targets.size(), BitsFor(r), content_bits());
  }
  return {};
}

std::vector<FrameField> FrameLayout::Fields() const {
  std::vector<FrameField> f;
  auto up_to = [](uint32_t n) { return fmt::format("0..{}", n); };
  f.push_back({"fingerprint", kFrameFingerprintBits, "1",
               fmt::format("top 16 bits of the plan fingerprint (0x{:04x})",
                           short_fp_)});
  f.push_back({"sender", sender_bits_, "1",
               fmt::format("sender's index in the fleet, 0..{}",
                           std::max<uint32_t>(vehicles_, 1) - 1)});
  f.push_back({"has_current", 1, "1", "1: a current goal follows"});
  f.push_back({"current", id_bits_, "0..1",
               fmt::format("current goal id, 0..{}", id_space_ - 1)});
  f.push_back(
      {"completed_count", ccount_bits_, "1",
       fmt::format("completions in this frame, 0..{}", max_completed_)});
  f.push_back({"completed[i]", id_bits_, up_to(max_completed_),
               "completed goal id, ascending"});
  if (has_targets()) {
    f.push_back({"target_count", tcount_bits_, "1",
                 fmt::format("targets in this frame, 0..{}", max_targets_)});
    f.push_back({"target[i].k", k_bits_, up_to(max_targets_),
                 fmt::format("sender's k-th target, 0..{}, ascending",
                             max_per_vehicle_ - 1)});
    const char* names[3] = {"target[i].x", "target[i].y", "target[i].z"};
    for (int a = 0; a < 3; ++a) {
      f.push_back({names[a], axis_[a].bits, up_to(max_targets_),
                   fmt::format("{} + q * {} m, q in 0..{}", FromGrid(a, 0),
                               axis_step(a), axis_[a].high - axis_[a].low)});
    }
  }
  f.push_back({"padding", 1, "0..7", "zero bits up to the byte boundary"});
  return f;
}

// -------------------------------------------------------------- codec

StatusOr<std::vector<uint8_t>> EncodeFrame(const StatusReport& report,
                                           const FrameLayout& layout) {
  StatusReport r = report;
  std::sort(r.completed_ids.begin(), r.completed_ids.end());
  std::sort(r.targets.begin(), r.targets.end(),
            [](const ReportedTarget& a, const ReportedTarget& b) {
              return a.k < b.k;
            });
  if (std::string why = layout.Validate(r); !why.empty()) {
    return Status(StatusCode::kEncodeError, std::move(why));
  }
  BitWriter w;
  w.Write(layout.short_fingerprint(), kFrameFingerprintBits);
  w.Write(r.sender_index, layout.sender_bits());
  w.WriteBool(r.current_goal_id.has_value());
  if (r.current_goal_id) w.Write(*r.current_goal_id, layout.id_bits());
  w.Write(r.completed_ids.size(), layout.completed_count_bits());
  for (uint32_t id : r.completed_ids) w.Write(id, layout.id_bits());
  if (layout.has_targets()) {
    w.Write(r.targets.size(), layout.target_count_bits());
    for (const ReportedTarget& t : r.targets) {
      w.Write(t.k, layout.k_bits());
      w.Write(layout.ToGrid(0, t.position.x), layout.axis_bits(0));
      w.Write(layout.ToGrid(1, t.position.y), layout.axis_bits(1));
      w.Write(layout.ToGrid(2, t.position.z), layout.axis_bits(2));
    }
  }
  w.Align();
  return w.bytes();
}

namespace {

// Reads the entries after the header; false (with `why` set) on any problem.
bool DecodeEntries(BitReader& in, const FrameLayout& layout, StatusReport& r,
                   std::string& why) {
  uint64_t count = in.Read(layout.completed_count_bits());
  if (in.failed() || count > layout.max_completed()) {
    why = fmt::format("completed count {} is over the limit of {}", count,
                      layout.max_completed());
    return false;
  }
  for (uint64_t i = 0; i < count; ++i) {
    auto id = static_cast<uint32_t>(in.Read(layout.id_bits()));
    if (in.failed()) return why = "frame ends inside a completed id", false;
    if (!layout.IsGoalId(id)) {
      return why =
                 fmt::format("completed id {} is not a goal of this plan", id),
             false;
    }
    if (!r.completed_ids.empty() && id <= r.completed_ids.back()) {
      return why = "completed ids are not strictly ascending", false;
    }
    r.completed_ids.push_back(id);
  }
  if (!layout.has_targets()) return true;
  count = in.Read(layout.target_count_bits());
  if (in.failed() || count > layout.max_targets()) {
    why = fmt::format("target count {} is over the limit of {}", count,
                      layout.max_targets());
    return false;
  }
  for (uint64_t i = 0; i < count; ++i) {
    ReportedTarget t;
    t.k = static_cast<uint32_t>(in.Read(layout.k_bits()));
    uint64_t q[3];
    for (int a = 0; a < 3; ++a) q[a] = in.Read(layout.axis_bits(a));
    if (in.failed()) return why = "frame ends inside a target", false;
    if (t.k >= layout.max_per_vehicle()) {
      return why = fmt::format("target k={} is outside max-per-vehicle={}", t.k,
                               layout.max_per_vehicle()),
             false;
    }
    if (!r.targets.empty() && t.k <= r.targets.back().k) {
      return why = "targets are not in strictly ascending k", false;
    }
    for (int a = 0; a < 3; ++a) {
      if (q[a] >
          static_cast<uint64_t>(layout.axis_high(a) - layout.axis_low(a))) {
        return why = fmt::format("target position is outside the plan's box"),
               false;
      }
    }
    t.position = {layout.FromGrid(0, q[0]), layout.FromGrid(1, q[1]),
                  layout.FromGrid(2, q[2])};
    r.targets.push_back(t);
  }
  return true;
}

bool DecodeHeader(BitReader& in, const FrameLayout& layout, StatusReport& r,
                  std::string& why) {
  auto fp = static_cast<uint16_t>(in.Read(kFrameFingerprintBits));
  if (in.failed()) return why = "frame is empty", false;
  if (fp != layout.short_fingerprint()) {
    why = fmt::format("frame is for plan 0x{:04x}, this plan is 0x{:04x}", fp,
                      layout.short_fingerprint());
    return false;
  }
  r.sender_index = static_cast<uint32_t>(in.Read(layout.sender_bits()));
  bool has_current = in.ReadBool();
  if (has_current)
    r.current_goal_id = static_cast<uint32_t>(in.Read(layout.id_bits()));
  if (in.failed()) return why = "frame ends inside its header", false;
  if (r.sender_index >= std::max<uint32_t>(layout.vehicle_count(), 1)) {
    why = fmt::format("sender index {} is not a vehicle of this plan",
                      r.sender_index);
    return false;
  }
  if (r.current_goal_id && !layout.IsGoalId(*r.current_goal_id)) {
    why = fmt::format("current goal id {} is not a goal of this plan",
                      *r.current_goal_id);
    return false;
  }
  return true;
}

}  // namespace

StatusOr<StatusReport> DecodeFrame(std::span<const uint8_t> frame,
                                   const FrameLayout& layout) {
  std::string why;
  StatusReport r;
  BitReader in(frame);
  bool ok = false;
  if (frame.size() > layout.content_bytes()) {
    why = fmt::format("frame of {} bytes is over the limit of {}", frame.size(),
                      layout.content_bytes());
  } else if (DecodeHeader(in, layout, r, why) &&
             DecodeEntries(in, layout, r, why)) {
    ok = true;
    while (ok && !in.at_end()) ok = in.Read(1) == 0;
    if (!ok) why = "non-zero bits after the frame's content";
  }
  if (!ok) return Status(StatusCode::kBadFormat, std::move(why));
  return r;
}

// ------------------------------------------------------------ encoder

void FrameEncoder::Sync(const StatusReport& full, std::vector<Key>& keys) {
  for (auto& [key, item] : items_) item.live = false;
  auto touch = [&](const Key& key) {
    auto [it, fresh] = items_.try_emplace(key);
    if (it->second.live) return;  // a duplicate in `full`
    if (fresh) it->second.seq = next_seq_++;
    it->second.live = true;
    keys.push_back(key);
  };
  for (uint32_t id : full.completed_ids) {
    if (layout_.IsGoalId(id)) touch(Key{0, id, 0, 0, 0});
  }
  std::set<uint32_t> ks;
  for (const ReportedTarget& t : full.targets) {
    if (t.k >= layout_.max_per_vehicle() || !ks.insert(t.k).second) continue;
    touch(Key{1, t.k, static_cast<int64_t>(layout_.ToGrid(0, t.position.x)),
              static_cast<int64_t>(layout_.ToGrid(1, t.position.y)),
              static_cast<int64_t>(layout_.ToGrid(2, t.position.z))});
  }
  std::erase_if(items_, [](const auto& entry) { return !entry.second.live; });
}

std::vector<uint8_t> FrameEncoder::Next(const StatusReport& full) {
  last_ = StatusReport{};
  if (!layout_.Validate({full.sender_index, full.current_goal_id, {}, {}})
           .empty()) {
    return {};
  }
  std::vector<Key> keys;
  Sync(full, keys);
  std::sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
    const Item& x = items_.at(a);
    const Item& y = items_.at(b);
    return std::tie(x.last_sent, x.seq) < std::tie(y.last_sent, y.seq);
  });
  StatusReport frame{full.sender_index, full.current_goal_id, {}, {}};
  uint32_t budget = layout_.item_budget_bits();
  for (const Key& key : keys) {
    bool target = std::get<0>(key) == 1;
    uint32_t bits = target ? layout_.target_bits() : layout_.id_bits();
    size_t count = target ? frame.targets.size() : frame.completed_ids.size();
    size_t limit = target ? layout_.max_targets() : layout_.max_completed();
    if (bits > budget || count >= limit) continue;
    budget -= bits;
    items_.at(key).last_sent = frame_;
    if (target) {
      Vec3 p{layout_.FromGrid(0, static_cast<uint64_t>(std::get<2>(key))),
             layout_.FromGrid(1, static_cast<uint64_t>(std::get<3>(key))),
             layout_.FromGrid(2, static_cast<uint64_t>(std::get<4>(key)))};
      frame.targets.push_back({std::get<1>(key), p});
    } else {
      frame.completed_ids.push_back(std::get<1>(key));
    }
  }
  ++frame_;
  StatusOr<std::vector<uint8_t>> bytes = EncodeFrame(frame, layout_);
  if (!bytes.ok()) return {};
  std::sort(frame.completed_ids.begin(), frame.completed_ids.end());
  std::sort(frame.targets.begin(), frame.targets.end(),
            [](const ReportedTarget& a, const ReportedTarget& b) {
              return a.k < b.k;
            });
  last_ = std::move(frame);
  return *std::move(bytes);
}

}  // namespace biimaps
