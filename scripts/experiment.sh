#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Reruns every result of docs/experiment.md and prints its tables.
#   bash scripts/experiment.sh [BIIMAPS] [OUT_DIR]
# BIIMAPS defaults to build/release/cli/biimaps (built by scripts/demo.sh),
# OUT_DIR to out/experiment. Everything is seeded: a rerun gives the same
# bytes. About a minute of CPU per 10,000 runs.
set -euo pipefail
cd "$(dirname "$0")/.."
biimaps=${1:-build/release/cli/biimaps}
out=${2:-out/experiment}
mkdir -p "$out"
tables() {
  for kind in efficiency composition totals; do
    python3 scripts/experiment_tables.py "$kind" "$1"
    echo
  done
}

set -x
"$biimaps" sweep plans/mcm-4auv.xml --trials 10 --seed 1 \
  -o "$out/mcm-10.csv" --plot "$out/mcm-10.svg"
"$biimaps" sweep plans/mcm-4auv.xml --trials 100 --seed 1 \
  -o "$out/mcm-100.csv" --plot "$out/mcm-100.svg"
"$biimaps" sweep tests/data/executor/mcm-4identical-8legs.xml --trials 100 \
  --seed 1 -o "$out/identical-100.csv" --plot "$out/identical-100.svg"
"$biimaps" study --plans 20 --family-seed 1 --trials 10 --seed 1 \
  -o "$out/family-20.csv" --runs-csv "$out/family-20-runs.csv" \
  --plot "$out/family-20.svg" > "$out/family-20.txt"
# mission-cost selection against greedy (docs/experiment.md, "Mission-cost
# selection"): 10 plans x 10 trials, 6,000 runs
"$biimaps" study --plans 10 --family-seed 1 --trials 10 --seed 1 \
  --systems biimaps,biimaps-opt -o "$out/opt-10.csv" \
  --runs-csv "$out/opt-10-runs.csv" > "$out/opt-10.txt"
set +x

for name in mcm-10 mcm-100 identical-100; do
  echo "## $name"
  tables "$out/$name.csv"
done
echo "## family-20"
cat "$out/family-20.txt"
echo "## opt-10"
cat "$out/opt-10.txt"
python3 scripts/paired_time.py "$out/opt-10-runs.csv"
