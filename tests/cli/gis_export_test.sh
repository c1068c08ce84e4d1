#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# biimaps export and sim --track against a real GIS client: GDAL's ogrinfo
# (gdal-bin) opens every exported file (GeoJSON and KML) and reports the
# expected feature counts and geometry types; the same input gives the same
# bytes; a plan without <geo-origin> is refused (or placed with --origin),
# and a failed export leaves no file behind.
#   gis_export_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
bin=$1/cli/biimaps
src=$2
fail() { echo "gis export test: $*" >&2; exit 1; }
command -v ogrinfo >/dev/null ||
  { echo "SKIPPED: ogrinfo (gdal-bin) is not installed"; exit 0; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$src"

# "POINT 3 LINESTRING 4 POLYGON 2": the geometry types of every feature
# ogrinfo reads from $1 (all layers), counted.
types() {
  local out
  out=$(ogrinfo -ro -al -geom=SUMMARY "$1" 2>&1) || fail "ogrinfo cannot open $1: $out"
  local t summary=""
  for t in POINT LINESTRING POLYGON; do
    summary+="$t $(grep -cE "^  $t " <<<"$out" || true) "
  done
  echo "${summary% }"
}
# The total of ogrinfo's "Feature Count:" lines for $1.
count() {
  local out
  out=$(ogrinfo -ro -al -so "$1" 2>&1) || fail "ogrinfo cannot open $1: $out"
  awk '/^Feature Count:/ {n += $3} END {print n + 0}' <<<"$out"
}
expect() {  # what, got, want
  [ "$2" = "$3" ] || fail "$1: got '$2', want '$3'"
}

# The Loch Earn plan on the chart: 2 vehicle starts, the battery handler's
# waypoint, 4 one-leg lawnmower tracks (a single leg has no area), the
# survey area and the target template's area.
plan=plans/loch-earn-geo.xml
for format in geojson kml; do
  "$bin" export "$plan" --format $format -o "$work/loch.$format"
  expect "$format feature count" "$(count "$work/loch.$format")" 9
  expect "$format geometry types" "$(types "$work/loch.$format")" \
    "POINT 3 LINESTRING 4 POLYGON 2"
  "$bin" export "$plan" --format $format -o "$work/again.$format"
  cmp -s "$work/loch.$format" "$work/again.$format" ||
    fail "$format export is not deterministic"
done
out=$(ogrinfo -ro -al "$work/loch.geojson")
grep -q "kind (String) = survey-area" <<<"$out" || fail "no survey-area property"
grep -q "name (String) = Leg 3" <<<"$out" || fail "no goal name property"

# A loiter circle (64 segments), an inspection point and a lawnmower with
# an area, on a plan without an origin placed with --origin.
cat > "$work/shapes.xml" <<'XML'
<plan name="Shapes" format="1">
  <fleet><vehicle name="V" id="1" speed="1" capabilities="camera hover"/></fleet>
  <goal name="Mission">
    <goal name="Hold"><operation><loiter duration="5" radius="30"><coordinate x="100" y="0"/></loiter></operation></goal>
    <goal name="Look"><operation><inspect><coordinate x="0" y="100"/></inspect></operation></goal>
    <goal name="Mow"><operation><lawnmower legs="3" leg-length="50" spacing="10"><origin x="0" y="0"/></lawnmower></operation></goal>
  </goal>
</plan>
XML
if "$bin" export "$work/shapes.xml" -o "$work/none.geojson" 2>"$work/err"; then
  fail "a plan without <geo-origin> was exported"
fi
grep -q "has no <geo-origin>" "$work/err" || fail "unclear error: $(cat "$work/err")"
[ ! -e "$work/none.geojson" ] || fail "a refused export left a file"
"$bin" export "$work/shapes.xml" --origin 56.384,-4.2 -o "$work/shapes.geojson"
# vehicle start, loiter centre, inspect; lawnmower track; circle, mow area,
# survey area (no targets: no target area)
expect "shapes types" "$(types "$work/shapes.geojson")" \
  "POINT 3 LINESTRING 1 POLYGON 3"
ring=$(ogrinfo -ro -al -geom=SUMMARY -where "kind = 'loiter-circle'" "$work/shapes.geojson")
grep -q "POLYGON : 65 points" <<<"$ring" || fail "loiter circle: $ring"
if "$bin" export "$plan" --origin 1,2 -o "$work/both.geojson" 2>/dev/null; then
  fail "--origin on a plan with its own origin was accepted"
fi

# sim --track: one LineString per vehicle, with times.
"$bin" sim "$plan" --seed 3 --track "$work/track.geojson" >/dev/null
expect "track types" "$(types "$work/track.geojson")" \
  "POINT 0 LINESTRING 2 POLYGON 0"
out=$(ogrinfo -ro -al "$work/track.geojson")
grep -qE "times \(RealList\) = \([0-9]+:0,10," <<<"$out" || fail "no times: $out"
"$bin" sim "$plan" --seed 3 --track "$work/track2.geojson" >/dev/null
cmp -s "$work/track.geojson" "$work/track2.geojson" || fail "track not deterministic"
if "$bin" sim plans/loch-earn.xml --track "$work/t.geojson" >/dev/null 2>&1; then
  fail "sim --track without an origin succeeded"
fi
[ ! -e "$work/t.geojson" ] || fail "a refused track left a file"
echo "gis export test: ok"
