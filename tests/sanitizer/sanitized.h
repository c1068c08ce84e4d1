// SPDX-License-Identifier: Apache-2.0
// Whether this test binary is built with AddressSanitizer (the sanitizer
// build, -DBIIMAPS_SANITIZE=address,undefined). Exhaustive loops that cost
// minutes there (every byte of a file set to every value, say) take a
// sample instead, to fit CI's time budget; the normal build still runs
// them in full, and the fuzzers search the same space under the
// sanitizers. Nothing else may depend on this.
#ifndef BIIMAPS_TESTS_SANITIZER_SANITIZED_H_
#define BIIMAPS_TESTS_SANITIZER_SANITIZED_H_

namespace biimaps::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

// 1 in the normal build; `sanitized` under the sanitizers: loop steps.
constexpr int SanitizedStride(int sanitized) {
  return kSanitized ? sanitized : 1;
}

}  // namespace biimaps::testing

#endif  // BIIMAPS_TESTS_SANITIZER_SANITIZED_H_
