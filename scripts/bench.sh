#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Runs every benchmark and writes out/bench/ (docs/performance.md explains
# the numbers). One command:
#
#   bash scripts/bench.sh [--sizes "1000 10000 100000 1000000"] [--runs N]
#                         [--pairs K] [--quick] [--targets] [--no-build]
#
#   --sizes   goal counts of the generated plans (tools/plangen, seed 1)
#   --runs    hyperfine runs per command (default 5; 2 for files > 50 MB)
#   --pairs   A/B pairs per ratio of the targets table (default 5)
#   --quick   sizes 1000 10000, 3 runs and 3 pairs, the targets
#             table one size down: a smoke test of the script
#   --targets only the targets table (docs/performance.md, "Against the
#             targets"): scripts/bench_targets.py on plans of 1k-1M goals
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
#     plans/mcm-4auv.xml;
#  3. wall, user and system time and peak memory of each command once more
#     with GNU time (/usr/bin/time);
#  4. the targets table: each comparison as paired A/B ratios from one run
#     (scripts/bench_targets.py says how), with the load before and after.
# out/bench/results.md collects them in tables (the targets table first);
# the raw JSON sits beside it.
set -euo pipefail
cd "$(dirname "$0")/.."

sizes="1000 10000 100000 1000000"
runs=5
pairs=5
quick=""
targets_only=0
build_it=1
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --pairs) pairs="$2"; shift 2 ;;
    --quick) sizes="1000 10000"; runs=3; quick="--quick"; shift ;;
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
  cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBIIMAPS_BUILD_TESTS=OFF \
    -DBIIMAPS_BUILD_BENCHMARKS=ON >/dev/null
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
for n in $target_sizes; do
  f=$out/plans/plan-$n.xml
  if [ ! -f "$f" ] || [ "$build/tools/plangen" -nt "$f" ]; then
    "$build/tools/plangen" --goals "$n" --seed 1 -o "$f"
  fi
done
targets() {
  python3 scripts/bench_targets.py --build "$build" --out "$out" --pairs "$pairs" $quick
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
rows = {}  # (size, label) -> dict
with open(os.path.join(out, "time.tsv")) as f:
    for line in f:
        size, size_bytes, label, wall, user, sys_, kb = line.rstrip("\n").split("\t")
        rows[(size, label)] = dict(bytes=int(size_bytes), rss_mb=int(kb) / 1024.0)
order = []
for name in sorted(os.listdir(out)):
    if not (name.startswith("commands-") and name.endswith(".json")):
        continue
    size = name[len("commands-"):-len(".json")]
    with open(os.path.join(out, name)) as f:
        for r in json.load(f)["results"]:
            row = rows.setdefault((size, r["command"]), {})
            row.update(mean=r["mean"], sd=r["stddev"] or 0.0, user=r["user"], sys=r["system"])
            order.append((size, r["command"]))

def key(k):
    size, _ = k
    return (size == "mcm", int(size) if size.isdigit() else 0)

lines = []
with open(os.path.join(out, "machine.txt")) as f:
    lines += ["```", f.read().rstrip(), "```", ""]
with open(os.path.join(out, "targets.md")) as f:
    lines += [f.read().rstrip(), ""]
lines += ["## Whole commands (hyperfine mean of the runs; peak memory from GNU time)", "",
          "| goals | file | command | wall (s) | user (s) | sys (s) | peak RSS (MB) | RSS / file |",
          "|---:|---:|---|---:|---:|---:|---:|---:|"]
for k in sorted(set(order), key=lambda k: (key(k), order.index(k))):
    r = rows[k]
    size, label = k
    mb = r.get("bytes", 0) / 1e6
    ratio = r.get("rss_mb", 0) * 1024 * 1024 / r["bytes"] if r.get("bytes") else 0
    goals = f"{int(size):,}" if size.isdigit() else size
    lines.append(f"| {goals} | {mb:.1f} MB | {label} | {r['mean']:.3f} ± {r['sd']:.3f} | "
                 f"{r['user']:.3f} | {r['sys']:.3f} | {r.get('rss_mb', 0):.0f} | {ratio:.1f}× |")
sizes = sorted({s for s, _ in rows if s.isdigit()}, key=int)
lines += ["", "## biimaps lint against xmllint --schema (same file, same run)", "",
          "| goals | lint wall (s) | xmllint wall (s) | wall ratio | lint CPU (s) | xmllint CPU (s) | CPU ratio |",
          "|---:|---:|---:|---:|---:|---:|---:|"]
for s in sizes:
    a, b = rows.get((s, "biimaps lint")), rows.get((s, "xmllint --schema"))
    if a and b and "mean" in a and "mean" in b:
        ca, cb = a["user"] + a["sys"], b["user"] + b["sys"]
        lines.append(f"| {int(s):,} | {a['mean']:.3f} | {b['mean']:.3f} | {a['mean'] / b['mean']:.2f} | "
                     f"{ca:.3f} | {cb:.3f} | {ca / cb:.2f} |")
lines += ["", "## Scaling: time of the next size over this size (target ≤ 12× per 10×)", "",
          "| command | from | to | wall | CPU |", "|---|---:|---:|---:|---:|"]
labels = ["biimaps lint", "xmllint --schema", "biimaps compile", "biimaps decompile", "biimaps render -T dot"]
for label in labels:
    for lo, hi in zip(sizes, sizes[1:]):
        a, b = rows.get((lo, label)), rows.get((hi, label))
        if a and b and "mean" in a and "mean" in b:
            lines.append(f"| {label} | {int(lo):,} | {int(hi):,} | {b['mean'] / a['mean']:.1f}× | "
                         f"{(b['user'] + b['sys']) / (a['user'] + a['sys']):.1f}× |")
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
