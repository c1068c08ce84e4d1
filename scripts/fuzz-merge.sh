#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Folds a fuzzing campaign's finds into the repository's corpora:
# for each target, libFuzzer's -merge=1 from tests/fuzz/corpus/TARGET/ and
# out/fuzz/TARGET/corpus (scripts/fuzz.sh) into a fresh directory, which
# then replaces tests/fuzz/corpus/TARGET/: only inputs that add coverage
# stay (docs/security.md, "Fuzzing that accumulates").
#   scripts/fuzz-merge.sh BUILD_DIR [TARGET...]
# BUILD_DIR must be configured with -DBIIMAPS_FUZZ=ON (clang).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:?usage: scripts/fuzz-merge.sh BUILD_DIR [TARGET...]}
shift
targets=("$@")
[ "${#targets[@]}" -gt 0 ] ||
  targets=(frontend_fuzz binary_plan_fuzz status_frame_fuzz blackboard_fuzz)
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizer/lsan.supp}
for t in "${targets[@]}"; do
  repo=tests/fuzz/corpus/$t
  fresh=$(mktemp -d)
  mkdir -p "$repo" "out/fuzz/$t/corpus"
  "$build/tests/fuzz/$t" -merge=1 -timeout=10 -rss_limit_mb=4096 \
    -max_len=65536 "$fresh" "$repo" "out/fuzz/$t/corpus" >"out/fuzz/$t/merge.txt" 2>&1
  before=$(find "$repo" -type f | wc -l)
  rm -f "$repo"/*
  cp "$fresh"/* "$repo"/
  rm -rf "$fresh"
  echo "fuzz-merge: $t: $before -> $(find "$repo" -type f | wc -l) inputs," \
    "$(du -sk "$repo" | cut -f1) KB"
done
