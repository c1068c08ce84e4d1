// SPDX-License-Identifier: Apache-2.0
// The status frame: what a vehicle broadcasts over the acoustic link, at
// most 32 bytes (docs/design.md, "Status frames"). Layout, bit by bit, and the
// rotation policy: docs/binary-format.md, "Status frame".
//
// Every field width comes from the plan (FrameLayout::ForPlan), so every
// vehicle holding the same plan agrees on the layout without sending it.
// A frame carries:
//   short fingerprint (16 bits) | sender index | current goal (optional) |
//   completed goal ids | new targets (k, quantised position)
// packed MSB-first, zero-padded to a whole byte.
//
// Typical use (executor):
//   StatusOr<FrameLayout> layout = FrameLayout::ForPlan(plan);  // once per
//   plan FrameEncoder encoder(*layout);                      // one per sender
//   std::vector<uint8_t> frame = encoder.Next(full);    // every broadcast
//   StatusOr<StatusReport> got = DecodeFrame(frame, *layout);
#ifndef BIIMAPS_COMPILER_STATUS_FRAME_H_
#define BIIMAPS_COMPILER_STATUS_FRAME_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "compiler/plan.h"
#include "compiler/status.h"

namespace biimaps {

inline constexpr size_t kMaxFrameBytes = 32;
inline constexpr uint32_t kMaxFrameBits = kMaxFrameBytes * 8;
// The frame carries the top 16 bits of the plan fingerprint.
inline constexpr uint32_t kFrameFingerprintBits = 16;
// Positions: fixed point, 0.1 m steps (coarser only when a plan's box is
// wider than 2^24 steps on an axis; see FrameLayout::axis_step).
inline constexpr double kFramePositionStep = 0.1;
// The box that positions are quantised in: the plan's coordinates grown by
// this margin (plus the largest payload range) on every side.
inline constexpr double kFrameBoxMargin = 50.0;

// A target the sender discovered: its k-th (0 <= k < max-per-vehicle), so
// its goals take the id block S + (sender*M + k)*T (docs/design.md, "Goal
// ids").
struct ReportedTarget {
  uint32_t k = 0;
  Vec3 position;  // decoded frames: always FrameLayout::Quantise'd
  friend bool operator==(const ReportedTarget&,
                         const ReportedTarget&) = default;
};

// What one vehicle has to tell the others. As an encoder input it is the
// *whole* story so far (every completion and target the sender reports);
// a decoded frame holds the part that frame carried.
struct StatusReport {
  uint32_t sender_index = 0;  // fleet order, from 0
  std::optional<uint32_t> current_goal_id;
  std::vector<uint32_t> completed_ids;  // decoded: ascending, no duplicates
  std::vector<ReportedTarget> targets;  // decoded: ascending k, unique k
  friend bool operator==(const StatusReport&, const StatusReport&) = default;
};

// One row of the layout table (`biimaps inspect --frames`).
struct FrameField {
  std::string name;     // "fingerprint", "completed[i].id", ...
  uint32_t bits = 0;    // width of one occurrence
  std::string occurs;   // "1", "0..1", "0..13", ...
  std::string meaning;  // one line
};

// The bit widths of every field for one plan. Cheap to copy.
class FrameLayout {
 public:
  // Fails (kEncodeError, its message saying why) only when even one
  // completion or one target cannot fit in a frame beside the header,
  // which needs an absurd plan (ids of ~200 bits); callers report it.
  // `reserved_bytes` are kept out of the frame for a wrapper around it:
  // keyed frames (compiler/frame_auth.h) reserve their tag and sequence
  // number, so the content gets 32 - reserved_bytes bytes.
  static StatusOr<FrameLayout> ForPlan(const Plan& plan,
                                       uint32_t reserved_bytes = 0);

  // Field widths, in bits.
  [[nodiscard]] uint32_t sender_bits() const { return sender_bits_; }
  [[nodiscard]] uint32_t id_bits() const { return id_bits_; }
  [[nodiscard]] uint32_t completed_count_bits() const { return ccount_bits_; }
  [[nodiscard]] uint32_t target_count_bits() const { return tcount_bits_; }
  [[nodiscard]] uint32_t k_bits() const { return k_bits_; }
  [[nodiscard]] uint32_t axis_bits(int axis) const { return axis_[axis].bits; }
  // Bits of one target entry: k + x + y + z.
  [[nodiscard]] uint32_t target_bits() const;
  // Fingerprint, sender, current-present flag and current id, counts.
  [[nodiscard]] uint32_t header_bits_max() const;
  // Most completions / targets one frame can carry.
  [[nodiscard]] uint32_t max_completed() const { return max_completed_; }
  [[nodiscard]] uint32_t max_targets() const { return max_targets_; }
  // Bits left for completion and target entries after the header.
  [[nodiscard]] uint32_t item_budget_bits() const;
  // Items (completions or targets, any mix) every frame has room for: w.
  [[nodiscard]] uint32_t min_items_per_frame() const;
  // The largest frame this layout can produce, in bits before padding and
  // in bytes (<= 32).
  [[nodiscard]] uint32_t WorstCaseBits() const;
  [[nodiscard]] size_t WorstCaseBytes() const {
    return (WorstCaseBits() + 7) / 8;
  }

  [[nodiscard]] uint32_t vehicle_count() const { return vehicles_; }
  [[nodiscard]] uint32_t max_per_vehicle() const { return max_per_vehicle_; }
  [[nodiscard]] bool has_targets() const { return template_goals_ > 0; }
  // Ids 0 .. id_space()-1 can be sent: static ids and every target block.
  [[nodiscard]] uint64_t id_space() const { return id_space_; }
  // True for a static goal's id or an id inside some target block.
  [[nodiscard]] bool IsGoalId(uint32_t id) const;
  [[nodiscard]] uint16_t short_fingerprint() const { return short_fp_; }
  // The whole plan fingerprint (keyed frames authenticate it).
  [[nodiscard]] uint64_t fingerprint() const { return fingerprint_; }
  // What ForPlan reserved, and the bytes and bits left for the content.
  [[nodiscard]] uint32_t reserved_bytes() const { return reserved_bytes_; }
  [[nodiscard]] uint32_t content_bytes() const {
    return static_cast<uint32_t>(kMaxFrameBytes) - reserved_bytes_;
  }
  [[nodiscard]] uint32_t content_bits() const { return content_bytes() * 8; }

  // The position grid: axis 0, 1, 2 = x, y, z. Step in metres and the
  // box's lowest grid point, in steps.
  [[nodiscard]] double axis_step(int axis) const;
  [[nodiscard]] int64_t axis_low(int axis) const { return axis_[axis].low; }
  [[nodiscard]] int64_t axis_high(int axis) const { return axis_[axis].high; }
  // Clamps `p` into the box and rounds it to the grid. Frames carry only
  // quantised positions, so a sender must name its own targets after
  // Quantise(p) to agree with every receiver.
  [[nodiscard]] Vec3 Quantise(const Vec3& p) const;

  // Bits needed to carry all of `report` (valid or not, unclamped).
  [[nodiscard]] uint32_t BitsFor(const StatusReport& report) const;
  // Empty when `report` fits one frame and every value is valid for this
  // plan (sender, ids, k, no duplicates); else why not.
  [[nodiscard]] std::string Validate(const StatusReport& report) const;
  // The table for `inspect --frames`.
  [[nodiscard]] std::vector<FrameField> Fields() const;

  // Grid coordinate <-> position, for the codec.
  [[nodiscard]] uint64_t ToGrid(int axis, double v) const;
  [[nodiscard]] double FromGrid(int axis, uint64_t q) const;

 private:
  struct Axis {
    int64_t low = 0;     // in steps
    int64_t high = 0;    // in steps, inclusive
    uint32_t shift = 0;  // step = 0.1 m * 2^shift
    uint32_t bits = 0;
  };
  FrameLayout() = default;
  void ComputeCounts();

  uint32_t vehicles_ = 0;
  uint32_t max_per_vehicle_ = 0;
  uint32_t template_goals_ = 0;
  uint64_t id_space_ = 0;
  uint32_t static_id_end_ = 0;
  std::shared_ptr<const std::vector<uint32_t>> static_ids_;  // sorted
  uint16_t short_fp_ = 0;
  uint64_t fingerprint_ = 0;
  uint32_t reserved_bytes_ = 0;
  uint32_t sender_bits_ = 0;
  uint32_t id_bits_ = 1;
  uint32_t k_bits_ = 0;
  Axis axis_[3];
  uint32_t ccount_bits_ = 0;
  uint32_t tcount_bits_ = 0;
  uint32_t max_completed_ = 0;
  uint32_t max_targets_ = 0;
};

// Encodes exactly `report` (positions are quantised). kEncodeError, with
// FrameLayout::Validate's reason as its message, when Validate refuses it.
StatusOr<std::vector<uint8_t>> EncodeFrame(const StatusReport& report,
                                           const FrameLayout& layout);

// Decodes a received frame. The input is hostile: every count, id, k and
// grid value is checked; padding bits and any bytes after the content must
// be zero; frames over layout.content_bytes() (32 unless reserved) are
// refused. kBadFormat, its message saying what is wrong (e.g.
// "frame is for plan 0x1a2b, this plan is 0x9c0d"), on any problem.
StatusOr<StatusReport> DecodeFrame(std::span<const uint8_t> frame,
                                   const FrameLayout& layout);

// One sender's encoder. When the whole report does not fit in a frame it
// rotates, least recently sent first: an item (a completion or a target)
// never sent goes before all others (oldest first), then the item sent
// longest ago. Each frame carries at least w = min_items_per_frame()
// items when that many are pending, so with L items every one is carried
// in every ceil(L / w) consecutive frames (docs/binary-format.md derives
// the delivery bound under loss). Items that leave the full report are
// forgotten.
class FrameEncoder {
 public:
  explicit FrameEncoder(FrameLayout layout) : layout_(std::move(layout)) {}

  // The next frame for `full`, the sender's whole report. Invalid items
  // (unknown ids, k out of range, duplicates) are skipped; an invalid
  // sender index or current goal gives an empty vector (nothing to send).
  std::vector<uint8_t> Next(const StatusReport& full);
  // What the last Next() carried (as DecodeFrame will return it).
  [[nodiscard]] const StatusReport& last() const { return last_; }
  [[nodiscard]] const FrameLayout& layout() const { return layout_; }

 private:
  // (kind 0 = completion / 1 = target, id or k, quantised x, y, z bits)
  using Key = std::tuple<int, uint32_t, int64_t, int64_t, int64_t>;
  struct Item {
    int64_t last_sent = -1;  // frame number; -1: never sent
    uint64_t seq = 0;        // arrival order
    bool live = false;
  };
  void Sync(const StatusReport& full, std::vector<Key>& keys);

  FrameLayout layout_;
  std::map<Key, Item> items_;
  uint64_t next_seq_ = 0;
  int64_t frame_ = 0;
  StatusReport last_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_STATUS_FRAME_H_
