#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every benchmark and writes out/bench/ (docs/performance.md explains
# the numbers). One command:
#
#   bash scripts/bench.sh [--targets] [--rounds K] [--big-rounds K]
#                         [--startup-rounds K] [--no-1m] [--quick]
#                         [--sizes "1000 10000 100000 1000000"] [--runs N]
#                         [--no-build]
#
#   --targets   only the targets table (docs/performance.md, "Against the
#               targets"): scripts/bench_targets.py, written to
#               out/bench/targets.md
#   --rounds    paired rounds of the targets rows at 100k goals and below
#               (default 5; --pairs is the same)
#   --big-rounds  paired rounds of the 1M rows (default 3: each 1M run is
#               about 20 s of CPU)
#   --startup-rounds  rounds of the start-up row (default 30)
#   --no-1m     leave out 1M goals (the peak RSS and growth rows, and the
#               1M plan of the whole-commands tables)
#   --quick     sizes 1000 10000, 3 runs and rounds, the targets table one
#               size down: a smoke test of the script
#   --sizes     goal counts of the whole-commands tables (tools/plangen,
#               seed 1)
#   --runs      hyperfine runs per command there (default 5; 2 for files
#               > 50 MB)
#   --no-build  use the binaries already in the build directory
# Environment: BIIMAPS_BENCH_BUILD_DIR (default build/bench), a Release
# build with BIIMAPS_BUILD_BENCHMARKS=ON.
#
# What it measures, all in one run so that the numbers share a machine
# state:
#  1. library stages with Google Benchmark (bench/pipeline_bench.cc):
#     parse+validate, validation alone and the build beside it (the two
#     halves of lint's and compile's front end on big plans), lint and
#     each lint check, compile, decompile (read and print), render DOT,
#     on plans up to 100k goals and a hand-written one
#     (plans/loch-earn.xml, where the cached XSD grammar shows);
#     and the hostile shapes at x1/x2/x4 (bench/hostile_bench.cc);
#  2. whole commands with hyperfine, `xmllint --noout --schema` beside
#     `biimaps lint` on the same files: lint, compile, decompile,
#     render -T dot at every size; one sim run and the 900-run sweep on
#     plans/mcm-4auv.xml (median wall with min-max);
#  3. peak memory of each command with GNU time (/usr/bin/time);
#  4. the targets table: every comparison as per-round ratios of commands
#     run in the same rounds, the order alternating (scripts/pairing.py,
#     used by scripts/bench_targets.py), with the load before and after.
# out/bench/results.md collects them in tables (the targets table first);
# the raw JSON sits beside it.
set -euo pipefail
cd "$(dirname "$0")/.."

sizes="1000 10000 100000 1000000"
runs=5
target_opts=()
no_1m=0
quick=""
targets_only=0
build_it=1
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --rounds|--pairs) target_opts+=(--rounds "$2"); shift 2 ;;
    --big-rounds) target_opts+=(--big-rounds "$2"); shift 2 ;;
    --startup-rounds) target_opts+=(--startup-rounds "$2"); shift 2 ;;
    --no-1m) no_1m=1; target_opts+=(--no-1m); shift ;;
    --quick) sizes="1000 10000"; runs=3; quick="--quick"; target_opts+=(--quick); shift ;;
    --targets) targets_only=1; shift ;;
    --no-build) build_it=0; shift ;;
    *) echo "bench: unknown option $1 (see the head of scripts/bench.sh)" >&2; exit 2 ;;
  esac
done

bash scripts/install-deps.sh --bench
build=${BIIMAPS_BENCH_BUILD_DIR:-build/bench}
out=out/bench
mkdir -p "$out/plans"
if [ "$build_it" = 1 ]; then
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBIIMAPS_BUILD_TESTS=OFF \
    -DBIIMAPS_BUILD_BENCHMARKS=ON "${launcher[@]}" >/dev/null
  cmake --build "$build" -j"$(nproc)" --target biimaps plangen xsdcheck pipeline_bench hostile_bench
fi
bin=$build/cli/biimaps
xsd=schema/biimaps.xsd
mcm=plans/mcm-4auv.xml

{
  echo "date: $(date -u +%Y-%m-%dT%H:%M:%SZ)"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  echo "cpu: $(awk -F': ' '/model name/ {print $2; exit}' /proc/cpuinfo)"
  echo "load at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "commit: $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet 2>/dev/null || echo ' (with uncommitted changes)')"
  echo "xmllint: $(xmllint --version 2>&1 | head -1)"
  echo "hyperfine: $(hyperfine --version)"
} > "$out/machine.txt"

# The generated plans, regenerated when plangen changed. The targets table
# needs 1k, 10k, 100k and 1M (one size less with --quick).
if [ "$targets_only" = 1 ]; then sizes=""; fi
target_sizes="1000 10000 100000 1000000"
[ -n "$quick" ] && target_sizes="1000 10000 100000"
if [ "$no_1m" = 1 ]; then
  target_sizes=${target_sizes% 1000000}
  sizes=$(tr ' ' '\n' <<<"$sizes" | grep -vx 1000000 | tr '\n' ' ' || true)
fi
for n in $target_sizes; do
  f=$out/plans/plan-$n.xml
  if [ ! -f "$f" ] || [ "$build/tools/plangen" -nt "$f" ]; then
    "$build/tools/plangen" --goals "$n" --seed 1 -o "$f"
  fi
done
targets() {
  python3 scripts/bench_targets.py --build "$build" --out "$out" "${target_opts[@]}"
}
if [ "$targets_only" = 1 ]; then
  targets
  echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"
  cat "$out/targets.md"
  exit 0
fi
plans=()
for n in $sizes; do
  f=$out/plans/plan-$n.xml
  if [ ! -f "$f" ] || [ "$build/tools/plangen" -nt "$f" ]; then
    "$build/tools/plangen" --goals "$n" --seed 1 -o "$f"
  fi
  plans+=("$f")
done

# The deep check (BIM305) is a budgeted search of executions, separate
# from the front end and the static analyses that these numbers are about.
lint_opts=""
if "$bin" lint --help 2>/dev/null | grep -q -- '--no-deep'; then lint_opts="--no-deep"; fi

# 1. Library stages, on plans up to 100k goals (1M takes minutes per stage).
lib_plans=(plans/loch-earn.xml)
for f in "${plans[@]}"; do
  [ "$(stat -c %s "$f")" -le 50000000 ] && lib_plans+=("$f")
done
BIIMAPS_BENCH_PLANS=$(IFS=:; echo "${lib_plans[*]}") "$build/bench/pipeline_bench" \
  --benchmark_out="$out/pipeline.json" --benchmark_out_format=json \
  --benchmark_min_time=0.5 | tee "$out/pipeline.txt"

# 1b. The hostile scaling family (bench/hostile_bench.cc): each shape at
# x1, x2 and x4; a ratio well above 2 between neighbours is a regression.
"$build/bench/hostile_bench" --benchmark_out="$out/hostile.json" \
  --benchmark_out_format=json | tee "$out/hostile.txt"

# 2 and 3. Whole commands.
: > "$out/time.tsv"
gnu_time() {  # LABEL SIZE FILE_BYTES COMMAND...
  local label=$1 size=$2 bytes=$3
  shift 3
  /usr/bin/time -o "$out/time.tmp" -f '%e\t%U\t%S\t%M' "$@" >/dev/null 2>&1
  printf '%s\t%s\t%s\t%s\n' "$size" "$bytes" "$label" "$(tail -1 "$out/time.tmp")" >> "$out/time.tsv"
  rm -f "$out/time.tmp"
}
for f in "${plans[@]}"; do
  n=$(basename "$f" .xml)
  n=${n#plan-}
  bytes=$(stat -c %s "$f")
  bpl=$out/plans/plan-$n.bpl
  "$bin" compile "$f" -o "$bpl" >/dev/null
  r=$runs
  warmup=1
  if [ "$bytes" -gt 50000000 ]; then r=2; warmup=0; fi
  hyperfine --warmup "$warmup" --runs "$r" --export-json "$out/commands-$n.json" \
    --export-markdown "$out/commands-$n.md" \
    -n "biimaps lint" "$bin lint $lint_opts $f" \
    -n "xmllint --schema" "xmllint --noout --schema $xsd $f" \
    -n "biimaps compile" "$bin compile $f -o $out/plans/tmp-$n.bpl" \
    -n "biimaps decompile" "$bin decompile $bpl -o $out/plans/back-$n.xml" \
    -n "biimaps render -T dot" "$bin render $f -T dot -o $out/plans/plan-$n.dot"
  gnu_time "biimaps lint" "$n" "$bytes" "$bin" lint $lint_opts "$f"
  gnu_time "xmllint --schema" "$n" "$bytes" xmllint --noout --schema "$xsd" "$f"
  gnu_time "biimaps compile" "$n" "$bytes" "$bin" compile "$f" -o "$out/plans/tmp-$n.bpl"
  gnu_time "biimaps decompile" "$n" "$bytes" "$bin" decompile "$bpl" -o "$out/plans/back-$n.xml"
  gnu_time "biimaps render -T dot" "$n" "$bytes" "$bin" render "$f" -T dot -o "$out/plans/plan-$n.dot"
  rm -f "$out/plans/tmp-$n.bpl" "$out/plans/back-$n.xml" "$out/plans/plan-$n.dot"
done

# The dry-run: one mission, and the paper's 900-run sweep.
sim=("$bin" sim "$mcm" --system biimaps --vehicles 4 --comm 0.5 --seed 1 --format json)
sweep=("$bin" sweep "$mcm" --systems biimaps,biimaps-2x,stoplight --vehicles 2,3,4
  --comm 1.0,0.9,0.8,0.7,0.6,0.5,0.4,0.3,0.2,0.1 --trials 10 --seed 1
  -o "$out/sweep.csv" --jobs "$(nproc)")
hyperfine --warmup 1 --runs "$runs" --export-json "$out/commands-mcm.json" \
  --export-markdown "$out/commands-mcm.md" \
  -n "biimaps sim (1 run)" "${sim[*]}" \
  -n "biimaps sweep (900 runs)" "${sweep[*]}"
mcm_bytes=$(stat -c %s "$mcm")
gnu_time "biimaps sim (1 run)" mcm "$mcm_bytes" "${sim[@]}"
gnu_time "biimaps sweep (900 runs)" mcm "$mcm_bytes" "${sweep[@]}"
targets
echo "load at end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out/machine.txt"

python3 - "$out" <<'PY'
import json, os, sys

out = sys.argv[1]
rss = {}  # (size, label) -> (file bytes, peak RSS in MiB)
with open(os.path.join(out, "time.tsv")) as f:
    for line in f:
        size, size_bytes, label, wall, user, sys_, kb = line.rstrip("\n").split("\t")
        rss[(size, label)] = (int(size_bytes), int(kb) / 1024.0)
rows = []
for name in sorted(os.listdir(out)):
    if not (name.startswith("commands-") and name.endswith(".json")):
        continue
    size = name[len("commands-"):-len(".json")]
    with open(os.path.join(out, name)) as f:
        rows += [(size, r) for r in json.load(f)["results"]]
rows.sort(key=lambda row: (row[0] == "mcm", int(row[0]) if row[0].isdigit() else 0))

lines = []
with open(os.path.join(out, "machine.txt")) as f:
    lines += ["```", f.read().rstrip(), "```", ""]
with open(os.path.join(out, "targets.md")) as f:
    lines += [f.read().rstrip(), ""]
# hyperfine runs one command's runs one after the other, so these rows
# are not paired: compare commands in the targets table, not here.
lines += ["## Whole commands (hyperfine: median wall (min–max) of n runs; peak RSS from GNU time, one run)", "",
          "| goals | file | command | n | wall (s) | mean user + sys (s) | peak RSS (MiB) | RSS / file |",
          "|---:|---:|---|---:|---|---:|---:|---:|"]
for size, r in rows:
    size_bytes, mib = rss.get((size, r["command"]), (0, 0.0))
    ratio = f"{mib * 2**20 / size_bytes:.1f}×" if size.isdigit() and size_bytes else "—"
    goals = f"{int(size):,}" if size.isdigit() else size
    lines.append(f"| {goals} | {size_bytes / 1e6:.1f} MB | {r['command']} | {len(r['times'])} | "
                 f"{r['median']:.3f} ({r['min']:.3f}–{r['max']:.3f}) | "
                 f"{r['user'] + r['system']:.3f} | {mib:.0f} | {ratio} |")
pipeline = os.path.join(out, "pipeline.json")
if os.path.exists(pipeline):
    with open(pipeline) as f:
        bench = json.load(f)["benchmarks"]
    lines += ["", "## Library stages (Google Benchmark, one iteration's time)", "",
              "| stage | plan | real (ms) | CPU (ms) | goals/s |", "|---|---|---:|---:|---:|"]
    for b in bench:
        stage, _, plan = b["name"].rpartition("/")
        ips = b.get("items_per_second", 0)
        lines.append(f"| {stage} | {plan} | {b['real_time']:.2f} | {b['cpu_time']:.2f} | {ips:,.0f} |")
with open(os.path.join(out, "results.md"), "w") as f:
    f.write("# Benchmark results\n\n" + "\n".join(lines) + "\n")
PY
echo "bench: results in $out/results.md"
