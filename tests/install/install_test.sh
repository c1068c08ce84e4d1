#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Installs the build into a scratch prefix, checks what is installed, and
# builds and runs a consumer project against find_package(biimaps).
#   install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
libdir=$(sed -n 's/^CMAKE_INSTALL_LIBDIR:PATH=//p' "$build/CMakeCache.txt")
for f in bin/biimaps bin/biimaps-lint bin/biimaps-compile share/biimaps/biimaps.xsd \
         include/biimaps/compiler/plan.h lib/cmake/biimaps/biimapsConfig.cmake \
         "${libdir:-lib}/biimaps/modules/biimaps_draw.so"; do
  [ -e "$scratch/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
cmp "$src/schema/biimaps.xsd" "$scratch/prefix/share/biimaps/biimaps.xsd"
cmake -S "$src/tests/install/consumer" -B "$scratch/consumer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
# Only public headers are installed, and each compiles on its own against
# the installed tree (so none includes a header that was left out).
for f in compiler/xml_scan.h compiler/memory_hint.h compiler/bit_stream.h \
         render/dot_style.h lint/checks.h executor/sim/controller.h; do
  [ ! -e "$scratch/prefix/include/biimaps/$f" ] || { echo "private header installed: $f"; exit 1; }
done
headers=$(cd "$scratch/prefix/include/biimaps" && find . -name '*.h' | sed 's|^\./||' | sort)
[ "$(echo "$headers" | wc -l)" -ge 40 ] || { echo "too few headers installed: $headers"; exit 1; }
echo "$headers" | xargs -P"$(nproc)" -I{} sh -c \
  'echo "#include \"{}\"" | g++ -std=c++20 -fsyntax-only -x c++ -I"$1/include/biimaps" -I"$1/include" - ||
   { echo "installed header {} does not compile on its own"; exit 255; }' _ "$scratch/prefix"
# The consumer lints, compiles, writes SARIF and simulates; each figure
# must agree with the biimaps executables on the same plan.
plan=$src/plans/mcm-4auv.xml
bin=$scratch/prefix/bin/biimaps
out=$("$scratch/consumer/consumer" "$plan" "$scratch/consumer.sarif")
goals=$(grep -c '<goal ' "$plan")
bytes=$("$bin" compile "$plan" -o "$scratch/plan.bpl" | sed -n 's/.*: \([0-9]*\) bytes.*/\1/p')
results=$("$bin" lint --format sarif "$plan" | grep -c '"ruleId"' || true)
time=$("$bin" sim "$plan" --vehicles 2 --seed 1 | awk '$1 == "time_s" {print $2}')
want="$goals goals, $results findings, $bytes bytes, sarif $results, sim $time s"
[ "$out" = "$want" ] || { echo "consumer printed '$out', expected '$want'"; exit 1; }
/usr/bin/python3 "$src/tests/cli/validate_sarif.py" "$src/tests/data/sarif/sarif-schema-2.1.0.json" \
  "$scratch/consumer.sarif" || { echo "the consumer's SARIF is not valid"; exit 1; }
"$scratch/prefix/bin/biimaps-lint" "$src/plans/figure2-waypoint.xml"
# The installed executable finds the installed drawing module by itself.
env -u BIIMAPS_DRAW_MODULE "$bin" render "$src/plans/figure2-waypoint.xml" -T svg -o "$scratch/plan.svg"
grep -q '<svg' "$scratch/plan.svg" || { echo "installed render -T svg wrote no SVG"; exit 1; }
echo "install test: ok"
