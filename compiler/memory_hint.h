// SPDX-License-Identifier: Apache-2.0
// A hint to the kernel for large buffers that are about to be filled.
#ifndef BIIMAPS_COMPILER_MEMORY_HINT_H_
#define BIIMAPS_COMPILER_MEMORY_HINT_H_

#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace biimaps {

// Asks for transparent huge pages (2 MiB) for the whole pages inside
// [data, data + bytes), on Linux when the kernel offers them on request
// (transparent_hugepage=madvise, the common default). Filling a large
// buffer then takes one page fault per 2 MiB instead of one per 4 KiB,
// which is most of the cost of building a big plan on a virtual machine.
// Only a hint: it changes no contents and is ignored where unsupported.
// Small buffers (under 4 MiB) are left alone.
inline void AdviseHugePages(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr size_t kHuge = size_t{2} << 20;
  if (data == nullptr || bytes < 2 * kHuge) return;
  auto begin = reinterpret_cast<uintptr_t>(data);
  uintptr_t first = (begin + kHuge - 1) & ~(kHuge - 1);
  uintptr_t last = (begin + bytes) & ~(kHuge - 1);
  if (last <= first) return;
  // The first whole page as an offset from data, not a pointer made from
  // an integer, so the compiler keeps its provenance. madvise changes no
  // bytes, so casting away const is safe. The result is ignored on
  // purpose: without huge pages nothing changes.
  void* start =
      const_cast<char*>(static_cast<const char*>(data)) + (first - begin);
  (void)madvise(start, last - first, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_MEMORY_HINT_H_
