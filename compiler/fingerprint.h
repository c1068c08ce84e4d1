// The plan fingerprint: a 64-bit hash of what a plan means to a vehicle,
// so that vehicles (and a named and a stripped binary, and the XML they
// came from) can tell they hold the same plan.
//
// It hashes, with 64-bit FNV-1a, a canonical serialisation of the IR
// (docs/binary-format.md, "Fingerprint"): goals in plan order with their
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

#include <cstdint>
#include <string>
#include <string_view>

#include "compiler/plan.h"

namespace biimaps {

inline constexpr uint64_t kFnvOffsetBasis = 0xcbf29ce484222325ull;
inline constexpr uint64_t kFnvPrime = 0x100000001b3ull;

// Incremental 64-bit FNV-1a over typed fields; every field is written in a
// fixed-width little-endian form or length-prefixed, so field boundaries
// cannot be confused.
class Fnv1a64 {
 public:
  void Bytes(std::string_view bytes);
  void U8(uint8_t v);
  void U32(uint32_t v);
  void U64(uint64_t v);
  void F64(double v);            // its IEEE-754 bit pattern
  void Str(std::string_view s);  // u32 length, then the bytes
  [[nodiscard]] uint64_t value() const { return hash_; }

 private:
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
