// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/acoustic_channel.h"

#include <algorithm>

namespace biimaps::executor::sim {

std::optional<AcousticChannel> AcousticChannel::Create(const Plan& plan,
                                                       uint32_t vehicles,
                                                       double success,
                                                       uint64_t seed,
                                                       std::string* error) {
  std::optional<FrameLayout> layout = FrameLayout::ForPlan(plan, error);
  if (!layout) return std::nullopt;
  return AcousticChannel(std::move(*layout), vehicles, success, seed);
}

AcousticChannel::AcousticChannel(FrameLayout layout, uint32_t vehicles,
                                 double success, uint64_t seed)
    : layout_(std::move(layout)),
      vehicles_(vehicles),
      success_(success),
      rng_(seed, Stream::kChannel) {
  encoders_.reserve(vehicles);
  for (uint32_t v = 0; v < vehicles; ++v) encoders_.emplace_back(layout_);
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

AcousticChannel::Delivery AcousticChannel::Broadcast(
    const StatusReport& status) {
  Delivery delivery;
  const uint32_t sender = status.sender_index;
  if (sender >= vehicles_) return delivery;
  const std::vector<uint8_t> frame = encoders_[sender].Next(status);
  if (frame.empty()) return delivery;
  ++stats_.frames_sent;
  stats_.bytes_sent += frame.size();
  stats_.max_frame_bytes = std::max(stats_.max_frame_bytes, frame.size());
  for (uint32_t r = 0; r < vehicles_; ++r) {
    if (r == sender) continue;
    // One draw per receiver, whether or not it matters, so the channel's
    // stream does not depend on what earlier frames held.
    if (rng_.Chance(success_)) delivery.receivers.push_back(r);
  }
  if (delivery.receivers.empty()) return delivery;
  std::optional<StatusReport> decoded = DecodeFrame(frame, layout_);
  if (!decoded) {  // our own frame: a codec bug, not noise
    ++stats_.decode_failures;
    delivery.receivers.clear();
    return delivery;
  }
  delivery.whole = CarriesWholeReport(*decoded, layout_);
  delivery.report = std::move(*decoded);
  stats_.frames_received += delivery.receivers.size();
  return delivery;
}

}  // namespace biimaps::executor::sim
