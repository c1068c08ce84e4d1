#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The GNU parallel recipe of docs/experiment.md ("With GNU parallel"): the
# shards of a small sweep as parallel jobs with a job log, one of them
# failing (a wrapper fails shard 2), the merge refusing the incomplete
# set by naming the missing shard, `--resume-failed` rerunning that shard
# alone, and the merged CSV byte-identical to the one-process sweep.
#
# Usage: parallel_test.sh BIIMAPS_BINARY SOURCE_DIR. Skips (exit 77) only
# when GNU parallel is absent.
set -euo pipefail

biimaps=$(readlink -f "$1")
plan="$(readlink -f "$2")/plans/mcm-4auv.xml"
if ! command -v parallel >/dev/null 2>&1; then
  echo "SKIP: GNU parallel is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
tmp=$(mktemp -d /tmp/biimaps-parallel.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$tmp"

sweep=(--systems biimaps,stoplight --vehicles 2,3 --comm 1.0,0.3 --trials 2 --seed 5)
"$biimaps" sweep "$plan" "${sweep[@]}" --jobs 1 -o whole.csv

cat >failing-biimaps <<EOF2
#!/bin/bash
for arg in "\$@"; do [ "\$arg" = 2/4 ] && exit 3; done
exec "$biimaps" "\$@"
EOF2
chmod +x failing-biimaps

# The recipe, as documented, with the binary through a wrapper that fails
# shard 2.
mkdir -p parts
if timeout 60 parallel --will-cite --jobs 2 --joblog parts/jobs.log \
  ./failing-biimaps sweep "$plan" "${sweep[@]}" --jobs 1 \
  --shard {}/4 -o parts/part-{}.csv ::: 0 1 2 3; then
  fail "parallel did not report the failed shard"
fi
[ ! -e parts/part-2.csv ] || fail "the failed shard left a part"
if "$biimaps" sweep --merge parts/part-*.csv -o results.csv 2>merge.err; then
  fail "the merge accepted three of four shards"
fi
grep -q '^error: shard 2/4 (rows 8-12 of 16) is missing; nothing written$' merge.err ||
  fail "merge: $(cat merge.err)"
[ ! -e results.csv ] || fail "a results.csv without every shard"
before=$(stat -c '%i %Y' parts/part-{0,1,3}.csv)

# Rerun: --resume-failed runs only the failed shard.
timeout 60 parallel --will-cite --jobs 2 --joblog parts/jobs.log --resume-failed \
  "$biimaps" sweep "$plan" "${sweep[@]}" --jobs 1 \
  --shard {}/4 -o parts/part-{}.csv ::: 0 1 2 3
[ "$(stat -c '%i %Y' parts/part-{0,1,3}.csv)" = "$before" ] ||
  fail "the complete parts were rewritten"
[ "$(grep -c -- '--shard 2/4' parts/jobs.log)" = 2 ] || fail "shard 2 did not run twice"
[ "$(wc -l <parts/jobs.log)" = 6 ] || fail "more than shard 2 reran: $(cat parts/jobs.log)"
"$biimaps" sweep --merge parts/part-*.csv -o results.csv --plot chart.svg
cmp whole.csv results.csv || fail "the merged CSV differs from the one-process sweep"
grep -q '<svg' chart.svg || fail "no chart"
# The study recipe: shards of generated plans, merged into the files and
# table of the one-process study.
study=(--plans 3 --family-seed 2 --systems biimaps,stoplight --vehicles 2 --comm 1.0,0.5 --trials 2)
"$biimaps" study "${study[@]}" --jobs 1 -o summary.csv --plot study.svg >table.txt
mkdir -p study-parts
timeout 60 parallel --will-cite --jobs 2 --joblog study-parts/jobs.log \
  "$biimaps" study "${study[@]}" --jobs 1 --shard {}/2 -o study-parts/part-{}.csv ::: 0 1
"$biimaps" study --merge study-parts/part-*.csv -o m-summary.csv --plot m-study.svg >m-table.txt
cmp summary.csv m-summary.csv || fail "the merged study summary differs"
cmp study.svg m-study.svg || fail "the merged study chart differs"
cmp table.txt m-table.txt || fail "the merged study table differs"
echo "parallel_test: OK (4 sweep shards, a failed one rerun alone, merged CSV byte-identical; 2 study shards, merged files byte-identical)"
