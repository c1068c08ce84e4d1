#!/usr/bin/env bash
# Runs every benchmark and writes out/bench/: Google Benchmark JSON for the
# library stages, hyperfine JSON/markdown for whole commands (biimaps beside
# xmllint on the same files), and peak memory. One command:
#   bash scripts/bench.sh [SIZES]      SIZES default "1000 10000 100000 1000000"
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --bench

sizes=${1:-"1000 10000 100000 1000000"}
build=${BIIMAPS_BENCH_BUILD_DIR:-build/bench}
out=out/bench
mkdir -p "$out"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBIIMAPS_BUILD_TESTS=OFF \
  -DBIIMAPS_BUILD_BENCHMARKS=ON >/dev/null
cmake --build "$build" -j"$(nproc)" --target biimaps plangen pipeline_bench
bin=$build/cli/biimaps

plans=()
for n in $sizes; do
  f=$out/plan-$n.xml
  [ -f "$f" ] || "$build/tools/plangen" --goals "$n" --seed 1 -o "$f"
  plans+=("$f")
done

# Library stages.
BIIMAPS_BENCH_PLANS=$(IFS=:; echo "${plans[*]}") "$build/bench/pipeline_bench" \
  --benchmark_out="$out/pipeline.json" --benchmark_out_format=json \
  --benchmark_min_time=0.2 | tee "$out/pipeline.txt"

# Whole commands, biimaps beside xmllint on the same file.
: > "$out/memory.tsv"
for f in "${plans[@]}"; do
  n=$(basename "$f" .xml)
  "$bin" compile "$f" -o "$out/$n.bpl" >/dev/null
  runs=10; [ "$(stat -c %s "$f")" -gt 50000000 ] && runs=2
  hyperfine --warmup 1 --runs "$runs" --export-json "$out/$n-commands.json" \
    --export-markdown "$out/$n-commands.md" \
    -n "biimaps lint" "$bin lint $f" \
    -n "xmllint --schema" "xmllint --noout --schema schema/biimaps.xsd $f" \
    -n "biimaps compile" "$bin compile $f -o $out/$n.tmp.bpl" \
    -n "biimaps decompile" "$bin decompile $out/$n.bpl -o $out/$n.back.xml" \
    -n "biimaps render -T dot" "$bin render $f -T dot -o $out/$n.dot"
  for cmd in "lint $f" "compile $f -o $out/$n.tmp.bpl" "decompile $out/$n.bpl -o $out/$n.back.xml"; do
    kb=$(/usr/bin/time -f %M "$bin" $cmd 2>&1 >/dev/null | tail -1)
    printf '%s\t%s\t%s\t%s\n' "$n" "$(stat -c %s "$f")" "biimaps ${cmd%% *}" "$kb" >> "$out/memory.tsv"
  done
  kb=$(/usr/bin/time -f %M xmllint --noout --schema schema/biimaps.xsd "$f" 2>&1 >/dev/null | tail -1)
  printf '%s\t%s\t%s\t%s\n' "$n" "$(stat -c %s "$f")" "xmllint" "$kb" >> "$out/memory.tsv"
done

# The dry-run: one run, and the paper's 900-run sweep.
mcm=plans/mcm-4auv.xml
hyperfine --warmup 1 --runs 5 --export-json "$out/sim-commands.json" \
  --export-markdown "$out/sim-commands.md" \
  -n "sim (1 run)" "$bin sim $mcm --system biimaps --vehicles 4 --comm 0.5 --seed 1 --format json" \
  -n "sweep (900 runs)" "$bin sweep $mcm --systems biimaps,biimaps-2x,stoplight --vehicles 2,3,4 --comm 1.0,0.9,0.8,0.7,0.6,0.5,0.4,0.3,0.2,0.1 --trials 10 --seed 1 -o $out/sweep.csv --jobs $(nproc)"
echo "bench: results in $out/"
