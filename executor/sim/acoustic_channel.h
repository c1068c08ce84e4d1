// SPDX-License-Identifier: Apache-2.0
// The simulated acoustic link. Every broadcast is a real status frame
// (compiler/status_frame.h): the sender's FrameEncoder packs its status
// into at most 32 bytes, rotating what does not fit, and each receiver
// independently gets the frame with the run's success probability and
// decodes it. This file is the simulator's only contact with the codec.
#ifndef BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_
#define BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "compiler/status_frame.h"
#include "executor/sim/random.h"

namespace biimaps::executor::sim {

struct ChannelStats {
  uint64_t frames_sent = 0;
  uint64_t frames_received = 0;  // frame deliveries, summed over receivers
  uint64_t bytes_sent = 0;
  size_t max_frame_bytes = 0;
  uint64_t decode_failures = 0;  // own frames the codec refused: a bug
};

class AcousticChannel {
 public:
  // nullopt, with *error, when no frame layout fits the plan.
  static std::optional<AcousticChannel> Create(const Plan& plan,
                                               uint32_t vehicles,
                                               double success, uint64_t seed,
                                               std::string* error);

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
  // Encodes `status` (the sender's whole story) into its next frame and
  // draws, receiver by receiver in fleet order, who hears it.
  Delivery Broadcast(const StatusReport& status);

  [[nodiscard]] const ChannelStats& stats() const { return stats_; }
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
  AcousticChannel(FrameLayout layout, uint32_t vehicles, double success,
                  uint64_t seed);

  FrameLayout layout_;
  std::vector<FrameEncoder> encoders_;
  uint32_t vehicles_;
  double success_;
  Rng rng_;
  ChannelStats stats_;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_ACOUSTIC_CHANNEL_H_
