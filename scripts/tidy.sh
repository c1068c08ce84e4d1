#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy over biimaps' own sources with the repository's .clang-tidy,
# where every warning is an error (WarningsAsErrors: '*'). Exits 1 on any
# finding, listing each once; 0 when the files it checked are clean.
#   scripts/tidy.sh [BUILD_DIR] [JOBS] [FILE...]
# FILEs (sources of the list below) check only those, for a quick look at
# the files you changed.
# BUILD_DIR (default build/tidy) is only configured, never built: clang-tidy
# reads its compile_commands.json. It is configured with clang (the flags
# clang-tidy parses are clang's) and with the unity build off: cli/ compiles
# its CLI11 files as one unity source (cli/CMakeLists.txt), and clang-tidy
# needs one entry per file. No header is generated, so nothing needs
# building first.
#
# What it checks: the libraries, the CLI, the tools and the benchmarks
# (compiler/ schema/ lint/ render/ executor/ gis/ report/ map/ lsp/ cli/
# tools/ bench/), and through HeaderFilterRegex every project header they
# include. Not the tests: they would more than double the time (each
# includes GoogleTest, and clang-analyzer runs over every test body), and
# the code a user runs is what the checks are for.
#
# Which files it runs clang-tidy on: only those whose verdict is not known.
# Each file has a content key (scripts/tidy_keys.py: clang-tidy's version,
# .clang-tidy, the compile command, and the bytes of the file and of every
# repository header it includes). A file is skipped when its key is
#   - in scripts/tidy-verified.txt, the keys recorded in the repository
#     from a run that found the file clean, or
#   - in BUILD_DIR/tidy-cache/, the keys this machine found clean before.
# Any change to a file or to a header it includes, to .clang-tidy or to
# the flags gives it a new key, so it is checked again. BIIMAPS_TIDY_RECORD=1
# rewrites scripts/tidy-verified.txt with every file now known clean (commit
# it with the change that made them clean). Why CI checks this way, and
# what it costs: docs/design.md, "Static checks".
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/tidy}
jobs=${2:-$(nproc)}
export CLANG_TIDY=${CLANG_TIDY:-clang-tidy-14}
verified=scripts/tidy-verified.txt

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_UNITY_BUILD=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DBIIMAPS_BUILD_TESTS=OFF -DBIIMAPS_BUILD_BENCHMARKS=ON \
  >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }

shift $(($# < 2 ? $# : 2))
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'compiler/*.cc' 'schema/*.cc' 'lint/*.cc' \
    'render/*.cc' 'executor/*.cc' 'gis/*.cc' 'report/*.cc' 'map/*.cc' \
    'lsp/*.cc' 'cli/*.cc' 'tools/*.cc' 'bench/*.cc')
fi
cache=$build/tidy-cache
logs=$build/tidy-logs
mkdir -p "$cache"
rm -rf "$logs" && mkdir -p "$logs"
keys=$build/tidy-keys.txt
python3 scripts/tidy_keys.py "$build" "${files[@]}" >"$keys"
todo=$build/tidy-todo.txt
: >"$todo"
while read -r key file; do
  if [ -e "$cache/$key" ] || { [ -f "$verified" ] && grep -q "^$key $file\$" "$verified"; }; then
    continue
  fi
  echo "$key $file" >>"$todo"
done <"$keys"
echo "clang-tidy: ${#files[@]} files, $(wc -l <"$todo") to check" \
     "($(( ${#files[@]} - $(wc -l <"$todo") )) known clean by content key)"

# One clang-tidy per file; a file with no finding and exit 0 is a
# candidate for the cache (below).
check_one() {
  local key=$1 file=$2 build=$3
  local log; log="$build/tidy-logs/$(echo "$file" | tr / _).log"
  local status=0 TIMEFORMAT="%U %S"
  # bash's `time`: the CPU seconds (user, system) of this file, for the
  # summary line.
  { time "$CLANG_TIDY" -p "$build" --quiet "$file" >"$log" 2>&1 || status=$?; } \
    2>"$log.cpu"
  if [ "$status" -eq 0 ] &&
     ! grep -q -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error):' "$log"; then
    echo "$key $file" >>"$build/tidy-clean.txt"
  else
    echo "exit $status: $file" >>"$log"
  fi
}
export -f check_one
status=0
: >"$build/tidy-clean.txt"
xargs -r -P "$jobs" -L 1 bash -c 'check_one "$0" "$1" "'"$build"'"' <"$todo" ||
  status=$?
# A clean verdict is cached under the key the file has now: one edited
# while clang-tidy ran (its key changed) is left to the next run.
if [ -s "$build/tidy-clean.txt" ]; then
  mapfile -t clean < <(cut -d' ' -f2 "$build/tidy-clean.txt")
  python3 scripts/tidy_keys.py "$build" "${clean[@]}" |
    sort | comm -12 - <(sort "$build/tidy-clean.txt") |
    while read -r key file; do touch "$cache/$key"; done
fi

if [ "${BIIMAPS_TIDY_RECORD:-0}" = 1 ]; then
  {
    while read -r key file; do
      if [ -e "$cache/$key" ] || { [ -f "$verified" ] && grep -q "^$key $file\$" "$verified"; }; then
        echo "$key $file"
      fi
    done <"$keys"
    # The lines of files this run did not look at (a FILE... run) stay.
    if [ -f "$verified" ]; then
      awk 'NR == FNR { run[$2] = 1; next } !($2 in run)' "$keys" "$verified"
    fi
  } | sort -k2 -u >"$verified.new"
  mv "$verified.new" "$verified"
  echo "clang-tidy: $(wc -l <"$verified") files recorded clean in $verified"
fi

# clang-tidy's progress lines ("N warnings generated.") say nothing about
# our code; a finding is a "file:line:col: warning|error:" line.
log=$build/clang-tidy.log
cat "$logs"/*.log >"$log" 2>/dev/null || : >"$log"
# No .cpu file when nothing was checked: cat's failure must not end the
# script under pipefail.
cpu=$({ cat "$logs"/*.log.cpu 2>/dev/null || true; } |
      awk '{ s += $1 + $2 } END { printf "%.0f", s / 60 }')
echo "clang-tidy: $(wc -l <"$todo") files checked in ${cpu:-0} CPU-minutes"
findings=$(grep -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error):' "$log" | sort -u || true)
failed=$(grep -c '^exit [0-9]*: ' "$log" || true)
if [ "$status" -ne 0 ] || [ "$failed" -gt 0 ] || [ -n "$findings" ]; then
  grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$' "$log" || true
  echo
  echo "clang-tidy: $(printf '%s\n' "$findings" | grep -c . || true) findings" \
       "in $failed of $(wc -l <"$todo") files checked; fix them or, for a false" \
       "positive, add NOLINT(check) with the reason"
  exit 1
fi
echo "clang-tidy: ${#files[@]} files clean ($(wc -l <"$todo") checked now)"
