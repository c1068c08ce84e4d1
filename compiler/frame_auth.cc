// SPDX-License-Identifier: Apache-2.0
#include "compiler/frame_auth.h"

#include <fmt/format.h>
#include <sodium.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

#include "compiler/key_file.h"

namespace biimaps {
namespace {

constexpr std::string_view kKeyHeader = "biimaps-fleet-key 1";
constexpr std::string_view kTagDomain = "biimaps-frame-1";
constexpr std::string_view kIdDomain = "biimaps-fleet-key-id";
// BLAKE2b's shortest output; the tag is its first kFrameTagBytes.
constexpr size_t kHashBytes = crypto_generichash_BYTES_MIN;
static_assert(kFleetKeyBytes == crypto_generichash_KEYBYTES);
static_assert(kFrameTagBytes <= kHashBytes);

// Thread-safe and idempotent; a failure means libsodium cannot pick its
// implementations or open the random source.
void EnsureSodium() {
  static const bool ok = sodium_init() >= 0;
  if (!ok) throw std::runtime_error("libsodium failed to initialise");
}

const unsigned char* Bytes(std::string_view s) {
  return reinterpret_cast<const unsigned char*>(s.data());
}

// The keyed BLAKE2b tag of a frame's stamp and content.
std::array<uint8_t, kHashBytes> Tag(std::span<const uint8_t> stamped,
                                    uint64_t fingerprint, const FleetKey& key) {
  EnsureSodium();
  crypto_generichash_state state;
  crypto_generichash_init(&state, key.bytes().data(), key.bytes().size(),
                          kHashBytes);
  crypto_generichash_update(&state, Bytes(kTagDomain), kTagDomain.size());
  std::array<uint8_t, 8> fp{};
  for (size_t i = 0; i < fp.size(); ++i) {
    fp[i] = static_cast<uint8_t>(fingerprint >> (8 * i));
  }
  crypto_generichash_update(&state, fp.data(), fp.size());
  crypto_generichash_update(&state, stamped.data(), stamped.size());
  std::array<uint8_t, kHashBytes> out{};
  crypto_generichash_final(&state, out.data(), out.size());
  sodium_memzero(&state, sizeof state);
  return out;
}

// Whether a refusal of the decoder means the content stopped part-way.
bool CutShort(const std::string& why) {
  return why.starts_with("frame ends") || why == "frame is empty";
}

}  // namespace

FleetKey::~FleetKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

FleetKey GenerateFleetKey() {
  EnsureSodium();
  std::array<uint8_t, kFleetKeyBytes> bytes{};
  randombytes_buf(bytes.data(), bytes.size());
  FleetKey key(bytes);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

std::string FleetKeyId(const FleetKey& key) {
  EnsureSodium();
  std::array<uint8_t, kHashBytes> h{};
  crypto_generichash(h.data(), h.size(), Bytes(kIdDomain), kIdDomain.size(),
                     key.bytes().data(), key.bytes().size());
  return HexEncode(std::span<const uint8_t>(h.data(), 8));
}

std::string FormatFleetKeyFile(const FleetKey& key) {
  return FormatKeyFile(kKeyHeader, key.bytes());
}

StatusOr<FleetKey> ParseFleetKeyFile(std::string_view text) {
  // Header first, then anything after the key, then the key itself: the
  // first problem a reader of the file would meet.
  const std::vector<std::string_view> lines = KeyFileLines(text);
  if (lines.empty() || lines[0] != kKeyHeader) {
    return BadKeyFile(fmt::format("line 1: expected '{}'", kKeyHeader));
  }
  if (lines.size() > 2) return BadKeyFile("line 3: nothing may follow the key");
  std::array<uint8_t, kFleetKeyBytes> bytes{};
  if (!HexDecode(lines.size() == 2 ? lines[1] : "", bytes)) {
    sodium_memzero(bytes.data(), bytes.size());
    return BadKeyFile(
        fmt::format("line 2: expected {} hex digits", 2 * kFleetKeyBytes));
  }
  FleetKey key(bytes);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

namespace {

// By FrameVerdict, in its order: the name and the counter.
struct VerdictRow {
  std::string_view name;
  uint64_t FrameCounters::*counter;
};
constexpr VerdictRow kVerdicts[] = {
    {"accepted", &FrameCounters::accepted},
    {"forged", &FrameCounters::forged},
    {"truncated", &FrameCounters::truncated},
    {"replayed", &FrameCounters::replayed},
    {"reordered", &FrameCounters::reordered},
    {"stale", &FrameCounters::stale},
    {"malformed", &FrameCounters::malformed},
};
static_assert(std::size(kVerdicts) ==
              static_cast<size_t>(FrameVerdict::kMalformed) + 1);

}  // namespace

std::string_view FrameVerdictName(FrameVerdict verdict) {
  return kVerdicts[static_cast<size_t>(verdict)].name;
}

void FrameCounters::Count(FrameVerdict verdict) {
  ++(this->*kVerdicts[static_cast<size_t>(verdict)].counter);
}

FrameCounters& FrameCounters::operator+=(const FrameCounters& other) {
  for (const VerdictRow& row : kVerdicts)
    this->*row.counter += other.*row.counter;
  return *this;
}

// ------------------------------------------------------------- sender

std::vector<uint8_t> SealFrame(std::span<const uint8_t> content, uint32_t stamp,
                               uint64_t plan_fingerprint, const FleetKey& key) {
  std::vector<uint8_t> frame(kFrameTagBytes);
  for (int shift = 16; shift >= 0; shift -= 8) {
    frame.push_back(static_cast<uint8_t>(stamp >> shift));
  }
  frame.insert(frame.end(), content.begin(), content.end());
  const auto tag =
      Tag(std::span(frame).subspan(kFrameTagBytes), plan_fingerprint, key);
  std::copy_n(tag.begin(), kFrameTagBytes, frame.begin());
  return frame;
}

FrameSender::FrameSender(FrameLayout layout, std::optional<FleetKey> key)
    : encoder_(std::move(layout)), key_(std::move(key)) {}

std::vector<uint8_t> FrameSender::Next(const StatusReport& full, double now_s) {
  if (!key_) return encoder_.Next(full);
  // Whole seconds of mission clock, one more than the last when the clock
  // has not moved on: no two frames of a sender share a stamp.
  const double clock = std::isfinite(now_s) && now_s > 0 ? now_s : 0;
  int64_t stamp = static_cast<int64_t>(std::min<double>(
      std::floor(clock), static_cast<double>(kMaxFrameStamp) + 1));
  stamp = std::max(stamp, last_stamp_ + 1);
  if (stamp > kMaxFrameStamp) return {};
  std::vector<uint8_t> content = encoder_.Next(full);
  if (content.empty()) return {};
  last_stamp_ = stamp;
  return SealFrame(content, static_cast<uint32_t>(stamp),
                   encoder_.layout().fingerprint(), *key_);
}

// ----------------------------------------------------------- receiver

FrameGate::FrameGate(FrameLayout layout, std::optional<FleetKey> key,
                     FreshnessOptions freshness)
    : layout_(std::move(layout)),
      key_(std::move(key)),
      freshness_(freshness),
      windows_(std::max<uint32_t>(layout_.vehicle_count(), 1)) {}

FrameVerdict FrameGate::Open(std::span<const uint8_t> frame, double now_s,
                             StatusReport* report, std::string* why) {
  std::string reason;
  FrameVerdict verdict = FrameVerdict::kAccepted;
  if (key_) {
    verdict = OpenKeyed(frame, now_s, report, reason);
  } else {
    StatusOr<StatusReport> decoded = DecodeFrame(frame, layout_);
    if (!decoded.ok()) {
      reason = decoded.status().message();
      verdict = CutShort(reason) ? FrameVerdict::kTruncated
                                 : FrameVerdict::kMalformed;
    } else if (report != nullptr) {
      *report = std::move(*decoded);
    }
  }
  counters_.Count(verdict);
  if (why != nullptr) *why = std::move(reason);
  return verdict;
}

FrameVerdict FrameGate::OpenKeyed(std::span<const uint8_t> frame, double now_s,
                                  StatusReport* report, std::string& why) {
  if (frame.size() <= kKeyedFrameOverheadBytes) {
    why = fmt::format("frame of {} bytes is too short for a tag and a stamp",
                      frame.size());
    return FrameVerdict::kTruncated;
  }
  if (frame.size() > kMaxFrameBytes) {
    why = fmt::format("frame of {} bytes is over the limit of {}", frame.size(),
                      kMaxFrameBytes);
    return FrameVerdict::kMalformed;
  }
  const std::span<const uint8_t> stamped = frame.subspan(kFrameTagBytes);
  const std::span<const uint8_t> content =
      frame.subspan(kKeyedFrameOverheadBytes);
  const auto tag = Tag(stamped, layout_.fingerprint(), *key_);
  if (sodium_memcmp(tag.data(), frame.data(), kFrameTagBytes) != 0) {
    // Nothing of the frame is believed; the content is read only to tell
    // a frame cut short from any other forgery, for the counters.
    const StatusOr<StatusReport> read = DecodeFrame(content, layout_);
    const bool short_frame = !read.ok() && CutShort(read.status().message());
    why = short_frame ? "the tag does not verify: the frame is cut short"
                      : "the tag does not verify (no fleet key, or another)";
    return short_frame ? FrameVerdict::kTruncated : FrameVerdict::kForged;
  }
  const uint32_t stamp = uint32_t{stamped[0]} << 16 |
                         uint32_t{stamped[1]} << 8 | uint32_t{stamped[2]};
  StatusOr<StatusReport> decoded = DecodeFrame(content, layout_);
  if (!decoded.ok()) {
    why = decoded.status().message();
    return FrameVerdict::kMalformed;
  }
  const double age = now_s - static_cast<double>(stamp);
  if (!(age <= freshness_.max_age_s && -age <= freshness_.max_ahead_s)) {
    why = fmt::format("stamp {} s is outside the window at {:.0f} s", stamp,
                      now_s);
    return FrameVerdict::kStale;
  }
  const FrameVerdict order = CheckOrder(decoded->sender_index, stamp, why);
  if (order == FrameVerdict::kAccepted && report != nullptr) {
    *report = std::move(*decoded);
  }
  return order;
}

// The anti-replay window of RFC 4303 (section 3.4.3), on stamps: newer
// than the newest is accepted and moves the window; an older stamp is
// never accepted (its content is older than what the receiver holds), but
// is told apart as a replay (accepted before) or a frame out of order.
FrameVerdict FrameGate::CheckOrder(uint32_t sender, uint32_t stamp,
                                   std::string& why) {
  Window& w = windows_[sender];
  if (!w.any || stamp > w.newest) {
    const uint32_t shift = w.any ? stamp - w.newest : 64;
    w.below = shift >= 64 ? 0 : (w.below << shift);
    if (w.any && shift <= 64) w.below |= uint64_t{1} << (shift - 1);
    w.newest = stamp;
    w.any = true;
    return FrameVerdict::kAccepted;
  }
  const uint32_t back = w.newest - stamp;
  const bool seen =
      back == 0 || (back <= 64 && ((w.below >> (back - 1)) & 1) != 0);
  why = fmt::format("stamp {} from sender {} is not newer than {}{}", stamp,
                    sender, w.newest, seen ? ", which was accepted" : "");
  return seen ? FrameVerdict::kReplayed : FrameVerdict::kReordered;
}

}  // namespace biimaps
