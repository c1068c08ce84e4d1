#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every libFuzzer target for a bounded time, seeded from plans/ and
# tests/data/, and saves what it finds under out/fuzz/<target>/.
#   scripts/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]
# BUILD_DIR must be configured with -DBIIMAPS_FUZZ=ON (clang). Every target
# runs even when another one fails; the script then exits 1 and names
# each crash, timeout or leak input (out/fuzz/<target>/crash-*, timeout-*,
# leak-*, oom-*). Reproduce one with: BUILD_DIR/tests/fuzz/TARGET FILE
# The targets run BIIMAPS_FUZZ_JOBS at a time (default: one per core), each
# a single process for SECONDS of wall time, so each still gets a core of
# its own; their summaries are printed in the order below once all end.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-60}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizer/lsan.supp}
jobs=${BIIMAPS_FUZZ_JOBS:-$(nproc)}
targets=()

# One target's run; its summary goes to standard output, and a file
# `failed` in its directory marks a finding.
run() {
  local target=$1; shift
  local dir=out/fuzz/$target
  local corpus=$dir/corpus log=$dir/log.txt
  mkdir -p "$corpus"
  # Seeds: copied afresh so the repository's files are never modified;
  # the repository's corpus of the target first (tests/fuzz/corpus/).
  for f in "$@"; do cp -f "$f" "$corpus/seed-$(echo "$f" | tr '/' '_')"; done
  if [ -d "tests/fuzz/corpus/$target" ]; then
    cp -f "tests/fuzz/corpus/$target"/* "$corpus/" 2>/dev/null || true
  fi
  echo "fuzz: $target for ${seconds}s"
  local status=0
  "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$dir/" \
    ${FUZZ_DICT:+-dict=$FUZZ_DICT} "$corpus" >"$log" 2>&1 || status=$?
  # The summary (execs, coverage) -- or, on a finding, the report.
  if [ "$status" -eq 0 ]; then
    grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb|#[0-9]+ +DONE)' "$log" || tail -n 5 "$log"
  else
    echo "fuzz: $target FAILED (exit $status); report from $log:"
    grep -n -m1 -E 'ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|deadly signal|timeout after' "$log" || true
    tail -n 40 "$log"
    : >"$dir/failed"
  fi
  # Every artifact ever found for this target stays listed until removed.
  find "$dir" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'timeout-*' \
    -o -name 'leak-*' -o -name 'oom-*' -o -name 'slow-unit-*' \) -printf 'fuzz: artifact %p\n'
}

# Starts `run` in the background once fewer than `jobs` runs are going.
start() {
  local dir=out/fuzz/$1
  mkdir -p "$dir"
  rm -f "$dir/failed" "$dir/status"
  targets+=("$1")
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  # The inner subshell runs under `set -e`; the outer one records how it
  # ended, so that a run stopped by an error counts as a failure too.
  ( set +e; (set -e; run "$@"); echo $? >"$dir/status" ) >"$dir/summary.txt" 2>&1 &
}

mapfile -t xml_seeds < <(find plans tests/data -name '*.xml' -size -64k | sort)
mapfile -t bpl_seeds < <(find tests/data -name '*.bpl' -size -64k | sort)
FUZZ_DICT=tests/fuzz/plan.dict start frontend_fuzz "${xml_seeds[@]}"
start binary_plan_fuzz "${bpl_seeds[@]}"
start status_frame_fuzz
start blackboard_fuzz
wait

failed=()
for target in "${targets[@]}"; do
  dir=out/fuzz/$target
  cat "$dir/summary.txt"
  if [ -e "$dir/failed" ] || [ "$(cat "$dir/status" 2>/dev/null)" != 0 ]; then
    failed+=("$target")
  fi
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz: all targets clean"
