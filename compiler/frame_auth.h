// SPDX-License-Identifier: Apache-2.0
// Keyed status frames: a truncated MAC and a per-sender time stamp inside
// the 32-byte frame, so that a modem in range without the fleet key can
// neither forge a frame nor replay an old one (docs/binary-format.md,
// "Keyed frames"; the threat model: docs/security.md).
//
//   keyed frame = tag (4 bytes) | stamp (3 bytes, big-endian) |
//                 content (at most 25 bytes: an ordinary frame of the
//                 layout FrameLayout::ForPlan(plan,
//                 kKeyedFrameOverheadBytes) gives)
//   tag   = the first 4 bytes of keyed BLAKE2b-128 (libsodium's
//           crypto_generichash, the fleet key as its key) over
//           "biimaps-frame-1" | the 64-bit plan fingerprint (little
//           endian) | stamp | content
//   stamp = the sender's mission clock in whole seconds when it sent the
//           frame, strictly increasing per sender (a sender sending twice
//           in a second stamps the second frame one second later)
//
// A receiver (FrameGate) checks the tag before it decodes anything, then
// that the stamp is fresh (within [now - max_age, now + max_ahead]) and
// newer than every frame it accepted from that sender. Every frame it
// drops is counted by why (FrameCounters).
//
// Typical use (one per vehicle):
//   FrameLayout layout = FrameLayout::ForPlan(plan, key ? 7 : 0).value();
//   FrameSender sender(layout, key);
//   FrameGate gate(layout, key, {.max_age_s = period});
//   bytes = sender.Next(board.OwnStatus(), now);            // broadcast
//   if (gate.Open(received, now, &report) == FrameVerdict::kAccepted)
//     agent.Receive(report, now);
#ifndef BIIMAPS_COMPILER_FRAME_AUTH_H_
#define BIIMAPS_COMPILER_FRAME_AUTH_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/status.h"
#include "compiler/status_frame.h"

namespace biimaps {

inline constexpr size_t kFleetKeyBytes = 32;
inline constexpr uint32_t kFrameTagBytes = 4;
inline constexpr uint32_t kFrameStampBytes = 3;
inline constexpr uint32_t kKeyedFrameOverheadBytes =
    kFrameTagBytes + kFrameStampBytes;
// The largest stamp: 2^24 - 1 seconds, about 194 days of mission clock.
inline constexpr uint32_t kMaxFrameStamp = (1u << 24) - 1;

// The fleet's shared secret: 32 bytes from libsodium's randombytes. The
// destructor wipes it (sodium_memzero).
class FleetKey {
 public:
  explicit FleetKey(const std::array<uint8_t, kFleetKeyBytes>& bytes)
      : bytes_(bytes) {}
  FleetKey(const FleetKey&) = default;
  FleetKey& operator=(const FleetKey&) = default;
  ~FleetKey();
  [[nodiscard]] const std::array<uint8_t, kFleetKeyBytes>& bytes() const {
    return bytes_;
  }

 private:
  std::array<uint8_t, kFleetKeyBytes> bytes_{};
};

FleetKey GenerateFleetKey();

// A name for the key in messages: 16 hex digits of a BLAKE2b hash of it
// (one-way: the name tells nothing about the key).
std::string FleetKeyId(const FleetKey& key);

// The key file: two lines, "biimaps-fleet-key 1" and the key as 64
// lower-case hex digits, each ending with "\n" (docs/binary-format.md,
// "Keyed frames"; the format of compiler/key_file.h). kBadFormat, saying
// where ("line 2: expected 64 hex digits"), when `text` is not such a file.
std::string FormatFleetKeyFile(const FleetKey& key);
StatusOr<FleetKey> ParseFleetKeyFile(std::string_view text);

// Why a receiver dropped a frame, or that it accepted it.
enum class FrameVerdict : uint8_t {
  kAccepted,
  kForged,     // the tag does not verify
  kTruncated,  // too short for a tag and stamp, or (unkeyed, or the tag
               // failed) its content stops inside a field: cut short
  kReplayed,   // a stamp already accepted from that sender
  kReordered,  // authentic and fresh, but older than the newest accepted
               // from that sender
  kStale,      // authentic, but its stamp is outside the freshness window
  kMalformed,  // the content does not decode (unkeyed: any other refusal)
};
std::string_view FrameVerdictName(FrameVerdict verdict);

struct FrameCounters {
  uint64_t accepted = 0;
  uint64_t forged = 0;
  uint64_t truncated = 0;
  uint64_t replayed = 0;
  uint64_t reordered = 0;
  uint64_t stale = 0;
  uint64_t malformed = 0;
  [[nodiscard]] uint64_t dropped() const {
    return forged + truncated + replayed + reordered + stale + malformed;
  }
  void Count(FrameVerdict verdict);
  FrameCounters& operator+=(const FrameCounters& other);
};

// How old (or how far ahead of the receiver's clock) an authentic frame
// may be. A frame's age is the receiver's `now` minus its stamp.
struct FreshnessOptions {
  double max_age_s = 10;
  double max_ahead_s = 1;
};

// One sender: its FrameEncoder and, when keyed, the tag and stamp.
// REQUIRES: with a key, layout.reserved_bytes() == kKeyedFrameOverheadBytes.
class FrameSender {
 public:
  FrameSender(FrameLayout layout, std::optional<FleetKey> key);
  // The next frame for `full` at mission time `now_s`; empty when there is
  // nothing to send (FrameEncoder::Next), or, keyed, when the stamp would
  // pass kMaxFrameStamp (the key is used up: no frame is ever sent twice
  // with the same stamp).
  std::vector<uint8_t> Next(const StatusReport& full, double now_s);
  [[nodiscard]] const StatusReport& last() const { return encoder_.last(); }
  [[nodiscard]] const FrameLayout& layout() const { return encoder_.layout(); }

 private:
  FrameEncoder encoder_;
  std::optional<FleetKey> key_;
  int64_t last_stamp_ = -1;
};

// The tag and stamp around `content` (an encoded frame of a keyed layout).
std::vector<uint8_t> SealFrame(std::span<const uint8_t> content, uint32_t stamp,
                               uint64_t plan_fingerprint, const FleetKey& key);

// One receiver. Unkeyed it only decodes (every decodable frame is
// accepted: there is nothing to tell a forgery by); keyed it verifies,
// checks freshness and order per sender, then decodes.
class FrameGate {
 public:
  FrameGate(FrameLayout layout, std::optional<FleetKey> key,
            FreshnessOptions freshness = {});
  // `report` is set only on kAccepted; `why` (when not null) says why a
  // frame was dropped.
  FrameVerdict Open(std::span<const uint8_t> frame, double now_s,
                    StatusReport* report, std::string* why = nullptr);
  [[nodiscard]] const FrameCounters& counters() const { return counters_; }

 private:
  FrameVerdict OpenKeyed(std::span<const uint8_t> frame, double now_s,
                         StatusReport* report, std::string& why);
  FrameVerdict CheckOrder(uint32_t sender, uint32_t stamp, std::string& why);

  // Per sender: the newest stamp accepted and which of the 64 stamps
  // below it were accepted too (bit i: newest - 1 - i).
  struct Window {
    bool any = false;
    uint32_t newest = 0;
    uint64_t below = 0;
  };
  FrameLayout layout_;
  std::optional<FleetKey> key_;
  FreshnessOptions freshness_;
  std::vector<Window> windows_;
  FrameCounters counters_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_FRAME_AUTH_H_
