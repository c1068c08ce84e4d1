// SPDX-License-Identifier: Apache-2.0
// The plan fingerprint: a 64-bit hash of what a plan means to a vehicle,
// so that vehicles (and a named and a stripped binary, and the XML they
// came from) can tell they hold the same plan.
//
// It hashes, with 64-bit FNV-1a, a canonical serialisation of the IR
// (docs/binary-format.md, "The fingerprint"): goals in plan order with their
// ids, priority, flags, tree shape, dependencies, constraints, conditions
// and operations with every definition resolved to its value; world
// variables; the fleet (ids, speeds, starts, capabilities sorted); the
// target template. It leaves out everything that does not change what a
// vehicle does: whitespace, comments, attribute order (never in the IR),
// goal / definition / vehicle / plan names, how a value was written (by
// ref or inline, "1.50" or "1.5"), default conditions written out or left
// implicit, `suppress` lists and source locations.
//
// FNV-1a is not cryptographic: it tells honest copies apart, it does not
// resist someone forging a plan with a chosen fingerprint.
#ifndef BIIMAPS_COMPILER_FINGERPRINT_H_
#define BIIMAPS_COMPILER_FINGERPRINT_H_

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>

#include "compiler/plan.h"

namespace biimaps {

inline constexpr uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
inline constexpr uint64_t kFnvPrime = 0x100000001b3ull;

// Incremental 64-bit FNV-1a over typed fields; every field is written in a
// fixed-width little-endian form or length-prefixed, so field boundaries
// cannot be confused. Inline: hashing a large plan is tens of millions of
// these calls.
class Fnv1a64 {
 public:
  void Bytes(std::string_view bytes) {
    uint64_t h = hash_;
    for (char c : bytes) h = (h ^ static_cast<uint8_t>(c)) * kFnvPrime;
    hash_ = h;
  }
  void U8(uint8_t v) { hash_ = (hash_ ^ v) * kFnvPrime; }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void F64(double v) { U64(std::bit_cast<uint64_t>(v)); }  // IEEE-754 bits
  void Str(std::string_view s) {  // u32 length, then the bytes
    U32(static_cast<uint32_t>(s.size()));
    Bytes(s);
  }
  [[nodiscard]] uint64_t value() const { return hash_; }

 private:
  // The low `bytes` bytes of v, least significant first.
  void Le(uint64_t v, int bytes) {
    uint64_t h = hash_;
    for (int i = 0; i < bytes; ++i) {
      h = (h ^ static_cast<uint8_t>(v >> (8 * i))) * kFnvPrime;
    }
    hash_ = h;
  }

  uint64_t hash_ = kFnvOffsetBasis;
};

// REQUIRES: `plan` satisfies the invariants of compiler/plan.h (any plan
// the front end or the binary reader returned; references may be kNone,
// which hashes as such).
uint64_t PlanFingerprint(const Plan& plan);

// "0x" and 16 lower-case hex digits.
std::string FingerprintHex(uint64_t fingerprint);

// The top 16 bits: what every status frame carries.
constexpr uint16_t ShortFingerprint(uint64_t fingerprint) {
  return static_cast<uint16_t>(fingerprint >> 48);
}

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_FINGERPRINT_H_
