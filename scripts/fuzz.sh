#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time, seeded from plans/ and
# tests/data/, and saves what it finds under out/fuzz/<target>/.
#   scripts/fuzz.sh BUILD_DIR [SECONDS_PER_TARGET]
# BUILD_DIR must be configured with -DBIIMAPS_FUZZ=ON (clang).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz.sh BUILD_DIR [SECONDS]}
seconds=${2:-60}

run() {
  local target=$1; shift
  local corpus=out/fuzz/$target/corpus artifacts=out/fuzz/$target/
  mkdir -p "$corpus"
  # Seeds: copied afresh so the repository's files are never modified.
  for f in "$@"; do cp -f "$f" "$corpus/seed-$(echo "$f" | tr '/' '_')"; done
  echo "fuzz: $target for ${seconds}s"
  "$build/tests/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts" \
    ${FUZZ_DICT:+-dict=$FUZZ_DICT} "$corpus" 2>&1 | tail -n 12
}

mapfile -t xml_seeds < <(find plans tests/data -name '*.xml' -size -64k | sort)
mapfile -t bpl_seeds < <(find tests/data -name '*.bpl' -size -64k | sort)
FUZZ_DICT=tests/fuzz/plan.dict run frontend_fuzz "${xml_seeds[@]}"
run binary_plan_fuzz "${bpl_seeds[@]}"
run status_frame_fuzz
