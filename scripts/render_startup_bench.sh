#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The figures of docs/performance.md, "Drawing big plans" and "Start-up":
#
#   bash scripts/render_startup_bench.sh [BUILD_DIR] [RUNS]
#
# BUILD_DIR (default build/test) holds cli/biimaps, its drawing module and
# tools/plangen. For each generated plan (1k, 10k, 100k goals, seed 1):
# `render -T svg` RUNS times (default 3) under GNU time: wall, CPU, peak
# RSS. Then `biimaps lint plans/loch-earn.xml` against `xmllint --noout
# --schema` and the start-up floors, interleaved by
# scripts/paired_commands.py (40 rounds). Prints the load before and after.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/test}
runs=${2:-3}
bin=$build/cli/biimaps
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
for n in 1000 10000 100000; do
  "$build/tools/plangen" --goals "$n" --seed 1 -o "$out/plan-$n.xml"
  for _ in $(seq "$runs"); do
    /usr/bin/time -f "render -T svg $n goals: %e s wall, %U+%S s CPU, %M KB peak RSS" \
      "$bin" render "$out/plan-$n.xml" -T svg -o "$out/plan-$n.svg" 2>&1 | grep '^render'
  done
done
echo "libraries loaded: biimaps $(ldd "$bin" | wc -l), xmllint $(ldd "$(command -v xmllint)" | wc -l)"
plan=plans/loch-earn.xml
python3 scripts/paired_commands.py 40 \
  "biimaps-version=$bin --version" \
  "biimaps-lint-no-deep=$bin lint --no-deep $plan" \
  "biimaps-lint=$bin lint $plan" \
  "xmllint=xmllint --noout --schema schema/biimaps.xsd $plan"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
