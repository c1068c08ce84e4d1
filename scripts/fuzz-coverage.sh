#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Line coverage of each fuzz target on its corpus (tests/fuzz/corpus/TARGET/),
# measured with clang's source-based coverage: a clang-14 build with
# -fprofile-instr-generate -fcoverage-mapping of the replay executables
# (tests/fuzz/replay_main.cc), each run over its corpus, then
# llvm-profdata-14 and llvm-cov-14. Prints, per target, the lines of
# biimaps' own code (not tests/, not system headers) that the binary
# holds and that the corpus ran, and the same for the files the target is
# about (docs/security.md, "Fuzzing that accumulates", quotes the result).
#   scripts/fuzz-coverage.sh [BUILD_DIR]     (default build/coverage)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/coverage}
flags="-O1 -fprofile-instr-generate -fcoverage-mapping"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS_RELEASE="$flags -DNDEBUG" \
  -DCMAKE_EXE_LINKER_FLAGS="-fprofile-instr-generate" \
  -DBIIMAPS_BUILD_TESTS=ON ${CMAKE_CXX_COMPILER_LAUNCHER:+-DCMAKE_CXX_COMPILER_LAUNCHER=$CMAKE_CXX_COMPILER_LAUNCHER} >/dev/null
targets=(frontend_fuzz binary_plan_fuzz status_frame_fuzz blackboard_fuzz)
cmake --build "$build" --target "${targets[@]/%/_replay}"

# The files each target is about.
declare -A focus=(
  [frontend_fuzz]='compiler/(input_screen|xerces_reader|xml_scan|plan_builder|plan_resolve|attribute_values|xml_frontend)\.cc'
  [binary_plan_fuzz]='compiler/(binary_reader|binary_writer|bit_stream)\.cc'
  [status_frame_fuzz]='compiler/(status_frame|frame_auth)\.cc'
  [blackboard_fuzz]='executor/(blackboard|blackboard_remote|goal_state|goal_graph|selection)\.cc|executor/sim/invariants\.cc'
)
printf '%-18s %7s %22s %26s\n' target inputs "lines (all linked)" "lines (its files)"
for t in "${targets[@]}"; do
  dir=$build/fuzz-coverage/$t
  rm -rf "$dir" && mkdir -p "$dir"
  inputs=$(find "tests/fuzz/corpus/$t" -type f | wc -l)
  LLVM_PROFILE_FILE="$dir/%p.profraw" "$build/tests/fuzz/${t}_replay" \
    "tests/fuzz/corpus/$t" >/dev/null
  llvm-profdata-14 merge -sparse "$dir"/*.profraw -o "$dir/merged.profdata"
  llvm-cov-14 export -summary-only "$build/tests/fuzz/${t}_replay" \
    -instr-profile="$dir/merged.profdata" >"$dir/summary.json"
  read -r all mine < <(python3 - "$dir/summary.json" "${focus[$t]}" <<'PY'
import json, os, re, sys
files = json.load(open(sys.argv[1]))["data"][0]["files"]
for f in files:  # build-relative when ccache rewrote the paths
    f["filename"] = os.path.normpath(f["filename"])
focus = re.compile("(^|/)(" + sys.argv[2] + ")$")
def cover(chosen):
    n = sum(f["summary"]["lines"]["count"] for f in chosen)
    c = sum(f["summary"]["lines"]["covered"] for f in chosen)
    return f"{c}/{n}({100 * c / max(n, 1):.1f}%)"
own = [f for f in files if "/tests/" not in f["filename"]
       and not f["filename"].startswith("/usr/") and "/build" not in f["filename"]]
print(cover(own), cover([f for f in own if focus.search(f["filename"])]))
PY
  )
  printf '%-18s %7s %22s %26s\n' "$t" "$inputs" "$all" "$mine"
done
