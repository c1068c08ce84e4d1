#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The figures of docs/performance.md, "Drawing big plans" and "Start-up":
#
#   bash scripts/render_startup_bench.sh [BUILD_DIR] [RUNS]
#
# BUILD_DIR (default build/test) holds cli/biimaps, its drawing module and
# tools/plangen. For each generated plan (1k, 10k, 100k goals, seed 1):
# `render -T svg` RUNS rounds (default 3) through scripts/pairing.py, the
# three sizes in alternating order: wall, CPU and peak RSS (GNU time) as
# median (min-max). Then `biimaps lint plans/loch-earn.xml` against `xmllint --noout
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
done
PYTHONPATH=scripts python3 - "$bin" "$out" "$runs" <<'PY'
import sys
from pairing import fmt, paired
bin_, out, runs = sys.argv[1], sys.argv[2], int(sys.argv[3])
r = paired([(n, [bin_, "render", f"{out}/plan-{n}.xml", "-T", "svg", "-o",
                 f"{out}/plan-{n}.svg"]) for n in ("1000", "10000", "100000")],
           runs, rss=True)
for n in r.order:
    print(f"render -T svg {n} goals, {runs} runs, median (min-max): "
          f"wall {fmt(r.values(n))} s, CPU {fmt(r.values(n, 'cpu'))} s, "
          f"peak RSS {fmt(r.values(n, 'rss'), 1, 2**-20)} MiB")
PY
echo "libraries loaded: biimaps $(ldd "$bin" | wc -l), xmllint $(ldd "$(command -v xmllint)" | wc -l)"
plan=plans/loch-earn.xml
python3 scripts/paired_commands.py 40 \
  "biimaps-version=$bin --version" \
  "biimaps-lint-no-deep=$bin lint --no-deep $plan" \
  "biimaps-lint=$bin lint $plan" \
  "xmllint=xmllint --noout --schema schema/biimaps.xsd $plan"
echo "load: $(cut -d' ' -f1-3 /proc/loadavg)"
