#!/usr/bin/env bash
# Installs the build into a scratch prefix, checks what is installed, and
# builds and runs a consumer project against find_package(biimaps).
#   install_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build" --prefix "$scratch/prefix" >/dev/null
for f in bin/biimaps bin/biimaps-lint bin/biimaps-compile share/biimaps/biimaps.xsd \
         include/biimaps/compiler/plan.h lib/cmake/biimaps/biimapsConfig.cmake; do
  [ -e "$scratch/prefix/$f" ] || { echo "not installed: $f"; exit 1; }
done
cmp "$src/schema/biimaps.xsd" "$scratch/prefix/share/biimaps/biimaps.xsd"
cmake -S "$src/tests/install/consumer" -B "$scratch/consumer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" >/dev/null
cmake --build "$scratch/consumer" >/dev/null
plan=$src/plans/figure2-waypoint.xml
out=$("$scratch/consumer/consumer" "$plan")
want="$(grep -o '<goal ' "$plan" | wc -l) goals"
[ "$out" = "$want" ] || { echo "consumer printed '$out', expected '$want'"; exit 1; }
"$scratch/prefix/bin/biimaps-lint" "$src/plans/figure2-waypoint.xml"
echo "install test: ok"
