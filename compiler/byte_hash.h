// SPDX-License-Identifier: Apache-2.0
// A fast 64-bit hash of a byte stream fed in pieces of any size, for
// telling whether two reads of one file got the same bytes: the load's
// read and the validator's own (compiler/xml_frontend.cc; why a hash that
// is not cryptographic suffices is in docs/performance.md, "The file's
// bytes"). The algorithm is XXH64 with seed 0, from Debian's libxxhash-dev
// (compiled in from its header, so no library is loaded at start-up):
// about as fast as memory delivers the bytes.
// The digest depends only on the bytes and their count, never on how they
// were cut into pieces (tests/compiler/byte_hash_test.cc), nor on the
// machine (XXH64 reads its words little-endian everywhere). Digests are
// compared within one process; the one that is stored is in the
// serialised schema grammar (SerializeGrammar, compiler/xerces_reader.h),
// which the build makes on the machine type it builds for (a cross build
// makes none).
#ifndef BIIMAPS_COMPILER_BYTE_HASH_H_
#define BIIMAPS_COMPILER_BYTE_HASH_H_

#include <array>
#include <cstddef>
#include <cstdint>

namespace biimaps {

// What a read got: how many bytes, and their hash.
struct ByteDigest {
  uint64_t length = 0;
  uint64_t hash = 0;
  friend bool operator==(const ByteDigest&, const ByteDigest&) = default;
};

class ByteHasher {
 public:
  ByteHasher();

  // Hashes [data, data + n) after everything fed before.
  void Update(const void* data, size_t n);

  // The digest of everything fed so far; feeding may go on after it.
  [[nodiscard]] ByteDigest Digest() const;

 private:
  // xxhash's streaming state (XXH64_state_t, 88 bytes in xxhash 0.8), held
  // in place so that only byte_hash.cc includes <xxhash.h>; it checks the
  // size at compile time.
  alignas(8) std::array<unsigned char, 96> state_{};
  uint64_t length_ = 0;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_BYTE_HASH_H_
