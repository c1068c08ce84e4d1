#!/usr/bin/env bash
# Installs what is missing, builds everything and runs every test.
# This is the README's test command and what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

jobs=$(nproc)
build=${BIIMAPS_BUILD_DIR:-build/test}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBIIMAPS_BUILD_TESTS=ON
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"

# Every fuzz target for a bounded time, then the same suite under
# AddressSanitizer and UndefinedBehaviorSanitizer (clang). Opt-in with
# BIIMAPS_SANITIZE_STAGE=1 until the whole suite has been shown clean under
# the sanitizers (issue 8); it then becomes part of every run.
if [ "${BIIMAPS_SANITIZE_STAGE:-0}" = 1 ]; then
  san=${BIIMAPS_SANITIZE_BUILD_DIR:-build/sanitize}
  CC=clang CXX=clang++ cmake -S . -B "$san" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DBIIMAPS_BUILD_TESTS=ON -DBIIMAPS_SANITIZE=address,undefined -DBIIMAPS_FUZZ=ON
  cmake --build "$san" -j"$jobs"
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp
  bash scripts/fuzz.sh "$san" "${BIIMAPS_FUZZ_SECONDS:-60}"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir "$san" --output-on-failure -j"$jobs"
fi
