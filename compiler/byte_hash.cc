// SPDX-License-Identifier: Apache-2.0
#include "compiler/byte_hash.h"

#include <new>
#include <type_traits>

// Every xxhash function inline in this file: nothing to link or load.
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace biimaps {
namespace {

// The state lives in ByteHasher::state_, an array of bytes: XXH64_state_t
// is a plain struct, so its bytes are its value (copying a hasher copies
// them).
template <typename Bytes>
auto* State(Bytes& bytes) {
  using State = std::conditional_t<std::is_const_v<Bytes>, const XXH64_state_t,
                                   XXH64_state_t>;
  static_assert(sizeof(XXH64_state_t) <= sizeof(Bytes));
  static_assert(alignof(XXH64_state_t) <= 8);
  return std::launder(reinterpret_cast<State*>(bytes.data()));
}

}  // namespace

ByteHasher::ByteHasher() {
  new (state_.data()) XXH64_state_t{};
  (void)XXH64_reset(State(state_), 0);
}

void ByteHasher::Update(const void* data, size_t n) {
  if (n == 0) return;
  length_ += n;
  (void)XXH64_update(State(state_), data, n);
}

ByteDigest ByteHasher::Digest() const {
  return ByteDigest{length_, XXH64_digest(State(state_))};
}

}  // namespace biimaps
