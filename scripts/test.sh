#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs what is missing, builds everything and runs every test.
# This is the README's test command and what CI runs (.ci/run).
#
# Three stages, each timed:
#   1. the normal build (gcc, -O2, no debug information) and the whole suite;
#   2. a clang build with AddressSanitizer, UndefinedBehaviorSanitizer and
#      libFuzzer coverage; every fuzz target for a bounded time
#      (BIIMAPS_FUZZ_SECONDS, default 30);
#   3. the whole suite again in the sanitizer build.
# Both builds compile biimaps' own code with -Werror (BIIMAPS_WERROR);
# third-party headers come from system include directories, where neither
# compiler warns.
# clang-tidy (scripts/tidy.sh) runs beside the stages, at the lowest CPU
# priority, so it takes only the cores the stages leave idle; its findings
# fail the run at the end. It checks only the files whose content key
# (scripts/tidy_keys.py: the file, every repository header it includes,
# .clang-tidy, the flags) is not in scripts/tidy-verified.txt, the keys of
# a run that found them clean: on a change, the changed files and every
# file that includes a changed header (each costs about 20 s of CPU;
# docs/design.md, "Static checks"). BIIMAPS_TIDY=0 skips it.
# BIIMAPS_SANITIZE_STAGE=0 skips stages 2 and 3 (for a quick local run).
set -euo pipefail
cd "$(dirname "$0")/.."

stage() { echo; echo "== $1 ($(date -u +%H:%M:%S))"; }
SECONDS=0

stage "install"
bash scripts/install-deps.sh

jobs=$(nproc)
build=${BIIMAPS_BUILD_DIR:-build/test}

tidy_log=$(mktemp)
if [ "${BIIMAPS_TIDY:-1}" = 1 ]; then
  stage "clang-tidy, in the background (nice 19)"
  # Its own session, so that an early exit stops it and every clang-tidy
  # it started (by process group, below). With kernel autogroup scheduling
  # (/proc/sys/kernel/sched_autogroup_enabled) a new session is a new
  # scheduling group, which the kernel weighs against this one by the
  # group's own nice value, not its processes': nice 19 alone would still
  # take half the cores from the builds. So the new group's nice is set to
  # 19 first (a no-op where /proc/self/autogroup is absent).
  setsid bash -c 'echo 19 2>/dev/null >/proc/self/autogroup || true
    exec nice -n 19 bash scripts/tidy.sh "$@"' tidy \
    "${BIIMAPS_TIDY_BUILD_DIR:-build/tidy}" "$jobs" >"$tidy_log" 2>&1 &
  tidy_pid=$!
  trap 'kill -- -"$tidy_pid" 2>/dev/null || true' EXIT
else
  echo "clang-tidy: not run (BIIMAPS_TIDY=0)" >"$tidy_log"
  tidy_pid=
fi

stage "normal build: $build"
# -O2 without debug information: the suite needs no debugger here, and
# leaving out -g makes compiling and linking the tests much cheaper. The
# tests' own sources are compiled at -O0 (BIIMAPS_UNOPTIMIZED_TESTS, in
# both builds): they are most of the build, and cost about half as much
# unoptimised; the libraries they test keep the build's flags.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS_RELEASE="-O2 -DNDEBUG" -DBIIMAPS_BUILD_TESTS=ON \
  -DBIIMAPS_WERROR=ON -DBIIMAPS_UNOPTIMIZED_TESTS=ON
cmake --build "$build" -j"$jobs"
stage "normal suite"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
echo "normal build and suite: ${SECONDS}s"

if [ "${BIIMAPS_SANITIZE_STAGE:-1}" = 1 ]; then
  san=${BIIMAPS_SANITIZE_BUILD_DIR:-build/sanitize}
  stage "sanitizer build: $san (clang, address+undefined, fuzzer-no-link)"
  # -O1 and line tables only: what the sanitizers need for useful reports,
  # and cheaper to compile and link than -O2 -g. Debug keeps assertions on.
  CC=clang CXX=clang++ cmake -S . -B "$san" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
    -DBIIMAPS_BUILD_TESTS=ON -DBIIMAPS_SANITIZE=address,undefined -DBIIMAPS_FUZZ=ON \
    -DBIIMAPS_WERROR=ON -DBIIMAPS_UNOPTIMIZED_TESTS=ON
  cmake --build "$san" -j"$jobs"
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp
  export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:suppressions=$PWD/tests/sanitizer/asan.supp
  export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
  stage "fuzzing"
  bash scripts/fuzz.sh "$san" "${BIIMAPS_FUZZ_SECONDS:-30}"
  stage "sanitizer suite"
  ctest --test-dir "$san" --output-on-failure -j"$jobs"
fi
stage "clang-tidy result"
tidy_status=0
if [ -n "$tidy_pid" ]; then
  wait "$tidy_pid" || tidy_status=$?
  trap - EXIT
fi
cat "$tidy_log"
rm -f "$tidy_log"
echo "all stages: ${SECONDS}s"
exit "$tidy_status"
