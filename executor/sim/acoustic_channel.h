// SPDX-License-Identifier: Apache-2.0
// The simulated acoustic link. Every broadcast is a real status frame
// (compiler/status_frame.h), keyed when the fleet has a key
// (compiler/frame_auth.h): the sender's FrameSender packs its status into
// at most 32 bytes, rotating what does not fit, and each receiver
// independently gets the frame with the run's success probability and
// opens it with its own FrameGate, which drops (and counts) what it does
// not believe. An adversary in modem range may inject forged frames and
// replay recorded ones (docs/security.md). This file is the simulator's
// only contact with the codec.
#ifndef BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_
#define BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "compiler/frame_auth.h"
#include "compiler/plan.h"
#include "compiler/status.h"
#include "compiler/status_frame.h"
#include "executor/sim/random.h"

namespace biimaps::executor::sim {

struct ChannelStats {
  uint64_t frames_sent = 0;
  uint64_t frames_received = 0;  // frame deliveries, summed over receivers
  uint64_t bytes_sent = 0;
  size_t max_frame_bytes = 0;
  uint64_t decode_failures = 0;  // own frames the codec refused: a bug
  // What the receivers' gates made of every frame they heard, the
  // adversary's included, summed over receivers.
  FrameCounters gates;
  uint64_t spoofed_sent = 0;      // forged frames the adversary sent
  uint64_t replayed_sent = 0;     // recorded frames it sent again
  uint64_t adversary_merged = 0;  // its frames a receiver accepted
};

// The fleet key, and the adversary: per genuine frame, the chance that it
// also sends a forged frame (claiming, as a random vehicle of the fleet,
// the completion of random static goals, with a tag under a key of its
// own), and the chance that it replays a frame it recorded more than
// `max_age_s` earlier (later than the freshness window, so that a replay
// is never merely a late delivery of a frame a receiver missed).
struct ChannelSecurity {
  std::optional<FleetKey> key;
  double spoof = 0;
  double replay = 0;
  double max_age_s = 10;   // FreshnessOptions: the broadcast period
  double max_ahead_s = 1;  // ... and one step
};

class AcousticChannel {
 public:
  // FrameLayout::ForPlan's failure when no frame layout fits the plan.
  static StatusOr<AcousticChannel> Create(const Plan& plan, uint32_t vehicles,
                                          double success, uint64_t seed,
                                          const ChannelSecurity& security = {});

  // Positions as frames carry them: a sender names its own targets after
  // this so every receiver agrees on the name.
  [[nodiscard]] Vec3 Quantise(const Vec3& p) const {
    return layout_.Quantise(p);
  }

  struct Delivery {
    StatusReport report;              // as decoded by the receivers
    std::vector<uint32_t> receivers;  // ascending fleet index
    bool whole = false;  // the frame carried the sender's whole report
  };
  // Encodes `status` (the sender's whole story) into its next frame at
  // mission time `now`, draws, receiver by receiver in fleet order, who
  // hears it, and lets the adversary act after it. The first delivery is
  // the sender's frame, with the receivers that accepted it; the
  // adversary's frames follow, each with the receivers that accepted it.
  std::vector<Delivery> Broadcast(const StatusReport& status, double now);

  // The counts so far, the receivers' gates summed.
  [[nodiscard]] ChannelStats stats() const;
  [[nodiscard]] const FrameLayout& layout() const { return layout_; }
  // From now on each receiver hears each frame with this chance (comms
  // restored: 1). The draws stay one per receiver per frame.
  void set_success(double success) { success_ = success; }

  // Whether a decoded frame holds all its sender had to say: the encoder
  // packs items until none fits, so a frame with room left for one more
  // item of either kind (and below both count limits) left nothing out.
  static bool CarriesWholeReport(const StatusReport& decoded,
                                 const FrameLayout& layout);

 private:
  AcousticChannel(const Plan& plan, FrameLayout layout, uint32_t vehicles,
                  double success, uint64_t seed,
                  const ChannelSecurity& security);
  void Adversary(const std::vector<uint8_t>& genuine, double now,
                 std::vector<Delivery>& out);
  std::vector<uint8_t> Forge(double now);
  // Offers an adversary's frame to every vehicle; adds a delivery for
  // the receivers that accept it.
  void Inject(const std::vector<uint8_t>& frame, double now,
              std::vector<Delivery>& out);

  FrameLayout layout_;
  std::vector<FrameSender> senders_;
  std::vector<FrameGate> gates_;
  uint32_t vehicles_;
  double success_;
  Rng rng_;
  ChannelSecurity security_;
  Rng adversary_;
  std::vector<uint32_t> static_ids_;  // what forged frames claim
  std::deque<std::pair<double, std::vector<uint8_t>>> tape_;  // recorded
  ChannelStats stats_;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_
