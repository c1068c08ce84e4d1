// SPDX-License-Identifier: Apache-2.0
// Seeded randomness for the simulator. Every run draws from its own
// std::mt19937_64 streams, explicitly seeded from the run's seed (never
// std::random_device), and converts raw 64-bit draws with the functions
// below rather than <random>'s distributions, whose algorithms the C++
// standard leaves to each library: the same seed gives the same run on
// every platform.
#ifndef BIIMAPS_EXECUTOR_SIM_RANDOM_H_
#define BIIMAPS_EXECUTOR_SIM_RANDOM_H_

#include <cstdint>
#include <random>

namespace biimaps::executor::sim {

// SplitMix64's finaliser: a bijective mix of 64 bits.
constexpr uint64_t Mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// Independent streams of one run: mines, channel, motion noise, sonar,
// the adversary in modem range (executor/sim/acoustic_channel.h); and the
// draws of a generated plan (executor/sim/mcm_family.h).
enum class Stream : uint64_t {
  kMines = 1,
  kChannel = 2,
  kMotion = 3,
  kSonar = 4,
  kPlanFamily = 5,
  kAdversary = 6
};

class Rng {
 public:
  Rng(uint64_t seed, Stream stream)
      : engine_(Mix64(seed ^ Mix64(static_cast<uint64_t>(stream)))) {}

  // Uniform in [0, 1): the top 53 bits of one draw.
  double Uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // True with probability p (p >= 1: always; p <= 0: never).
  bool Chance(double p) { return Uniform() < p; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_RANDOM_H_
