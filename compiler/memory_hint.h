// SPDX-License-Identifier: Apache-2.0
// Hints to the kernel for large buffers: about to be filled, or no longer
// needed in part.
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

// Gives the whole 2 MiB-aligned blocks inside [data, data + bytes) back to
// the system (madvise MADV_DONTNEED) and returns the offset from `data`
// just past the last block given back (0 when none was). The contents there are
// gone: the memory reads as zeros from then on, so only for a buffer whose
// owner will not read that part again. Elsewhere than Linux, gives nothing back
// and returns 0.
inline size_t ReleaseWholeBlocks(const void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_DONTNEED)
  constexpr size_t kBlock = size_t{2} << 20;
  if (data == nullptr) return 0;
  auto begin = reinterpret_cast<uintptr_t>(data);
  uintptr_t first = (begin + kBlock - 1) & ~(kBlock - 1);
  uintptr_t last = (begin + bytes) & ~(kBlock - 1);
  if (last <= first) return 0;
  // As in AdviseHugePages: a pointer from `data` by offset. The buffer is
  // the caller's own (see above), so casting away const is its promise.
  void* start =
      const_cast<char*>(static_cast<const char*>(data)) + (first - begin);
  if (madvise(start, last - first, MADV_DONTNEED) != 0) return 0;
  return last - begin;
#else
  (void)data;
  (void)bytes;
  return 0;
#endif
}

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_MEMORY_HINT_H_
