#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The executables start without Graphviz, librsvg and cairo: those are in
# the drawing module, loaded only when `render` writes SVG or PNG
# (cli/draw_module.h, docs/performance.md "Start-up").
#   startup_libs_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$1
build=$2
fail() { echo "startup test: $*" >&2; exit 1; }
drawing='^lib(gvc|cgraph|cdt|pathplan|rsvg-2|cairo|pango|gdk_pixbuf|gobject|glib)'

for exe in biimaps biimaps-lint biimaps-compile; do
  needed=$(objdump -p "$build/cli/$exe" | awk '$1 == "NEEDED" {print $2}')
  if grep -E "$drawing" <<<"$needed"; then fail "$exe links a drawing library"; fi
done
module=$(find "$build" -name biimaps_draw.so -path '*/biimaps/modules/*' | head -1)
[ -n "$module" ] || fail "no biimaps_draw.so in $build"
module_needed=$(objdump -p "$module" | awk '$1 == "NEEDED" {print $2}')
grep -q '^libgvc' <<<"$module_needed" || fail "the module does not link Graphviz"
grep -q '^librsvg' <<<"$module_needed" || fail "the module does not link librsvg"
# One exported symbol: the static libraries stay inside.
exported=$(nm -D --defined-only "$module" | awk '$2 == "T" {print $3}')
[ "$exported" = biimaps_draw_api ] || fail "the module exports: $exported"

bin=$build/cli/biimaps
plan=$src/plans/loch-earn.xml
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# lint and compile never load the module, even when it is missing.
BIIMAPS_DRAW_MODULE=/nonexistent/biimaps_draw.so "$bin" lint "$plan" >/dev/null ||
  fail "lint needed the drawing module"
loaded=$(LD_DEBUG=files "$bin" compile "$plan" -o "$scratch/p.bpl" 2>&1 >/dev/null)
if grep -E "file=($drawing)" <<<"$loaded"; then fail "compile loaded a drawing library"; fi
# render finds the module beside the executable, with no variable set.
env -u BIIMAPS_DRAW_MODULE "$bin" render "$plan" -T svg -o "$scratch/p.svg"
grep -q '<svg' "$scratch/p.svg" || fail "render -T svg wrote no SVG"
env -u BIIMAPS_DRAW_MODULE "$bin" render "$plan" --view map -T png -o "$scratch/m.png"
[ "$(head -c 4 "$scratch/m.png" | tail -c 3)" = PNG ] || fail "render --view map -T png wrote no PNG"
# Without it: exit 2, the path named, no file.
set +e
err=$(BIIMAPS_DRAW_MODULE="$scratch/gone.so" "$bin" render "$plan" -T svg -o "$scratch/q.svg" 2>&1)
rc=$?
set -e
[ "$rc" = 2 ] || fail "render without the module exited $rc"
grep -q "cannot load the drawing module $scratch/gone.so" <<<"$err" || fail "message: $err"
[ ! -e "$scratch/q.svg" ] || fail "render without the module wrote a file"
echo "startup test: ok"
