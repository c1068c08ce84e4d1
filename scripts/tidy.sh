#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# clang-tidy over biimaps' own sources with the repository's .clang-tidy,
# where every warning is an error (WarningsAsErrors: '*'). Exits 1 on any
# finding, listing each once; 0 when the sources are clean.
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
# What it checks: the libraries, the CLI and the tools (compiler/ schema/
# lint/ render/ executor/ map/ cli/ tools/), and through HeaderFilterRegex every
# project header they include. Not the tests: they would more than double
# the time (each includes GoogleTest, and clang-analyzer runs over every
# test body), and the code a user runs is what the checks are for.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/tidy}
jobs=${2:-$(nproc)}
tidy=${CLANG_TIDY:-clang-tidy-14}

mkdir -p "$build"
CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_UNITY_BUILD=OFF -DCMAKE_EXPORT_COMPILE_COMMANDS=ON \
  -DBIIMAPS_BUILD_TESTS=OFF >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }

shift $(($# < 2 ? $# : 2))
if [ $# -gt 0 ]; then
  files=("$@")
else
  mapfile -t files < <(git ls-files 'compiler/*.cc' 'schema/*.cc' 'lint/*.cc' \
    'render/*.cc' 'executor/*.cc' 'map/*.cc' 'cli/*.cc' 'tools/*.cc')
fi
log=$build/clang-tidy.log
status=0
printf '%s\n' "${files[@]}" |
  xargs -P "$jobs" -n 1 "$tidy" -p "$build" --quiet >"$log" 2>&1 || status=$?
# clang-tidy's progress lines ("N warnings generated.") say nothing about
# our code; a finding is a "file:line:col: warning|error:" line.
findings=$(grep -E '^[^ ]+:[0-9]+:[0-9]+: (warning|error):' "$log" | sort -u || true)
if [ "$status" -ne 0 ] || [ -n "$findings" ]; then
  grep -v -E '^[0-9]+ warnings? (and [0-9]+ errors? )?generated\.$' "$log" || true
  echo
  echo "clang-tidy: $(printf '%s\n' "$findings" | grep -c . || true) findings" \
       "in ${#files[@]} files (exit $status); fix them or, for a false" \
       "positive, add NOLINT(check) with the reason"
  exit 1
fi
echo "clang-tidy: ${#files[@]} files clean"
