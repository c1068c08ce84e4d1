// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/acoustic_channel.h"

#include <algorithm>
#include <cmath>

namespace biimaps::executor::sim {
namespace {

// The adversary's recording: the latest frames it heard.
constexpr size_t kTapeFrames = 256;

}  // namespace

StatusOr<AcousticChannel> AcousticChannel::Create(
    const Plan& plan, uint32_t vehicles, double success, uint64_t seed,
    const ChannelSecurity& security) {
  StatusOr<FrameLayout> layout =
      FrameLayout::ForPlan(plan, security.key ? kKeyedFrameOverheadBytes : 0);
  if (!layout.ok()) return layout.status();
  return AcousticChannel(plan, std::move(*layout), vehicles, success, seed,
                         security);
}

AcousticChannel::AcousticChannel(const Plan& plan, FrameLayout layout,
                                 uint32_t vehicles, double success,
                                 uint64_t seed, const ChannelSecurity& security)
    : layout_(std::move(layout)),
      vehicles_(vehicles),
      success_(success),
      rng_(seed, Stream::kChannel),
      security_(security),
      adversary_(seed, Stream::kAdversary) {
  senders_.reserve(vehicles);
  gates_.reserve(vehicles);
  const FreshnessOptions freshness{security.max_age_s, security.max_ahead_s};
  for (uint32_t v = 0; v < vehicles; ++v) {
    senders_.emplace_back(layout_, security.key);
    gates_.emplace_back(layout_, security.key, freshness);
  }
  for (GoalIndex i = 0; i < plan.static_goal_count && i < plan.goals.size();
       ++i) {
    static_ids_.push_back(plan.goals[i].id);
  }
}

ChannelStats AcousticChannel::stats() const {
  ChannelStats stats = stats_;
  for (const FrameGate& gate : gates_) stats.gates += gate.counters();
  return stats;
}

bool AcousticChannel::CarriesWholeReport(const StatusReport& decoded,
                                         const FrameLayout& layout) {
  const uint64_t used =
      uint64_t{layout.id_bits()} * decoded.completed_ids.size() +
      uint64_t{layout.target_bits()} * decoded.targets.size();
  const uint64_t largest = std::max(layout.id_bits(), layout.target_bits());
  return used + largest <= layout.item_budget_bits() &&
         decoded.completed_ids.size() < layout.max_completed() &&
         decoded.targets.size() < layout.max_targets();
}

std::vector<AcousticChannel::Delivery> AcousticChannel::Broadcast(
    const StatusReport& status, double now) {
  std::vector<Delivery> out(1);
  Delivery& delivery = out[0];
  const uint32_t sender = status.sender_index;
  if (sender >= vehicles_) return out;
  const std::vector<uint8_t> frame = senders_[sender].Next(status, now);
  if (frame.empty()) return out;
  ++stats_.frames_sent;
  stats_.bytes_sent += frame.size();
  stats_.max_frame_bytes = std::max(stats_.max_frame_bytes, frame.size());
  std::vector<uint32_t> heard;
  for (uint32_t r = 0; r < vehicles_; ++r) {
    if (r == sender) continue;
    // One draw per receiver, whether or not it matters, so the channel's
    // stream does not depend on what earlier frames held.
    if (rng_.Chance(success_)) heard.push_back(r);
  }
  for (uint32_t r : heard) {
    StatusReport report;
    if (gates_[r].Open(frame, now, &report) != FrameVerdict::kAccepted) {
      ++stats_.decode_failures;  // our own frame: a codec bug, not noise
      continue;
    }
    if (delivery.receivers.empty()) {
      delivery.whole = CarriesWholeReport(report, layout_);
      delivery.report = std::move(report);
    }
    delivery.receivers.push_back(r);
  }
  stats_.frames_received += delivery.receivers.size();
  Adversary(frame, now, out);
  return out;
}

// After each genuine frame: perhaps a forgery, perhaps a replay, then the
// frame goes on the tape. The adversary draws from its own stream, so a
// run's other draws are the same with and without it.
void AcousticChannel::Adversary(const std::vector<uint8_t>& genuine, double now,
                                std::vector<Delivery>& out) {
  if (security_.spoof > 0 && adversary_.Chance(security_.spoof)) {
    ++stats_.spoofed_sent;
    Inject(Forge(now), now, out);
  }
  if (security_.replay > 0 && adversary_.Chance(security_.replay)) {
    size_t old = 0;  // the tape is in time order
    while (old < tape_.size() &&
           tape_[old].first < now - security_.max_age_s - 1) {
      ++old;
    }
    if (old > 0) {
      const auto pick = std::min<size_t>(
          old - 1,
          static_cast<size_t>(adversary_.Uniform() * static_cast<double>(old)));
      ++stats_.replayed_sent;
      Inject(tape_[pick].second, now, out);
    }
  }
  if (security_.spoof > 0 || security_.replay > 0) {
    tape_.emplace_back(now, genuine);
    if (tape_.size() > kTapeFrames) tape_.pop_front();
  }
}

// A frame as any vehicle of the fleet, claiming random static goals
// complete (as many as a frame holds), fresh; keyed, tagged under a key
// the adversary drew itself: it does not have the fleet's.
std::vector<uint8_t> AcousticChannel::Forge(double now) {
  StatusReport claim;
  claim.sender_index = std::min<uint32_t>(
      vehicles_ - 1, static_cast<uint32_t>(adversary_.Uniform() * vehicles_));
  std::vector<uint32_t> ids = static_ids_;
  const size_t take = std::min<size_t>(ids.size(), layout_.max_completed());
  for (size_t i = 0; i < take; ++i) {  // a partial Fisher-Yates shuffle
    const size_t j = std::min<size_t>(
        ids.size() - 1,
        i + static_cast<size_t>(adversary_.Uniform() *
                                static_cast<double>(ids.size() - i)));
    std::swap(ids[i], ids[j]);
  }
  claim.completed_ids.assign(ids.begin(), ids.begin() + take);
  std::vector<uint8_t> content =
      EncodeFrame(claim, layout_).value_or(std::vector<uint8_t>{});
  if (!security_.key) return content;
  std::array<uint8_t, kFleetKeyBytes> guess{};
  for (uint8_t& b : guess) {
    b = static_cast<uint8_t>(adversary_.Uniform() * 256);
  }
  const auto stamp = static_cast<uint32_t>(
      std::clamp(std::floor(now), 0.0, static_cast<double>(kMaxFrameStamp)));
  return SealFrame(content, stamp, layout_.fingerprint(), FleetKey(guess));
}

void AcousticChannel::Inject(const std::vector<uint8_t>& frame, double now,
                             std::vector<Delivery>& out) {
  Delivery delivery;
  for (uint32_t r = 0; r < vehicles_; ++r) {
    if (!adversary_.Chance(success_)) continue;
    StatusReport report;
    if (gates_[r].Open(frame, now, &report) != FrameVerdict::kAccepted ||
        report.sender_index == r) {  // a board ignores reports as itself
      continue;
    }
    if (delivery.receivers.empty()) {
      delivery.whole = CarriesWholeReport(report, layout_);
      delivery.report = std::move(report);
    }
    delivery.receivers.push_back(r);
  }
  stats_.adversary_merged += delivery.receivers.size();
  if (!delivery.receivers.empty()) out.push_back(std::move(delivery));
}

}  // namespace biimaps::executor::sim
