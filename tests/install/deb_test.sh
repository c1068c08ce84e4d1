#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# Builds the Debian package from a build tree, checks its control fields
# and contents, installs it with dpkg into a throwaway root, and uses the
# installed files: biimaps lint on a plan, the man page, and a program
# compiled against the package's pkg-config file.
#   deb_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src=$(cd "$1" && pwd)
build=$(cd "$2" && pwd)
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "deb test: $*" >&2; exit 1; }

version=$(sed -n 's/^#define BIIMAPS_VERSION "\(.*\)"/\1/p' "$build/generated/biimaps/version.h")
arch=$(dpkg --print-architecture)
(cd "$scratch" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch/out" >cpack.log 2>&1) ||
  { cat "$scratch/cpack.log"; fail "cpack failed"; }
deb=$scratch/out/biimaps_${version}_${arch}.deb
[ -f "$deb" ] || fail "no $deb (cpack wrote: $(ls "$scratch/out"))"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = biimaps ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version), want $version"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture: $(field Architecture)"
# Every Debian package that owns a library the executable links directly
# (its NEEDED entries) is a dependency: dpkg-shlibdeps computed them, this
# checks it independently. What those libraries need in turn, their own
# packages depend on.
depends=$(field Depends)
# The executable, and the drawing module that `render` loads (Graphviz,
# librsvg, cairo: cli/draw_module.h).
module=$(find "$build" -name biimaps_draw.so -path '*/biimaps/modules/*' | head -1)
[ -n "$module" ] || fail "no biimaps_draw.so in $build"
for elf in "$build/cli/biimaps" "$module"; do
  needed=$(objdump -p "$elf" | awk '$1 == "NEEDED" {print $2}')
  for name in $needed; do
    lib=$(ldd "$elf" | awk -v n="$name" '$1 == n {print $3}')
    case "$name" in ld-linux*) continue ;; esac  # the dynamic loader, part of libc6
    [ -n "$lib" ] || fail "ldd does not resolve $name"
    owner=$(dpkg -S "$(readlink -f "$lib")" 2>/dev/null | head -1 | cut -d: -f1) || true
    [ -n "$owner" ] || owner=$(dpkg -S "$lib" 2>/dev/null | head -1 | cut -d: -f1) || true
    [ -n "$owner" ] || continue
    case "$owner" in libc6|libgcc-s1|libstdc++6) continue ;; esac  # named with versions below
    grep -qE "(^|, )$owner( |,|$)" <<<"$depends" || fail "Depends lacks $owner (for $lib): $depends"
  done
done
grep -q "libc6" <<<"$depends" || fail "Depends lacks libc6: $depends"

contents=$(dpkg-deb -c "$deb" | awk '{print $6}')
for f in ./usr/bin/biimaps ./usr/bin/biimaps-lint ./usr/bin/biimaps-compile \
         ./usr/share/man/man1/biimaps.1 ./usr/share/man/man1/biimaps-lint.1 \
         ./usr/share/bash-completion/completions/biimaps \
         ./usr/share/zsh/vendor-completions/_biimaps \
         ./usr/share/fish/vendor_completions.d/biimaps.fish \
         ./usr/share/biimaps/biimaps.xsd ./usr/include/biimaps/version.h \
         ./usr/include/biimaps/compiler/plan.h \
         ./usr/lib/cmake/biimaps/biimapsConfig.cmake ./usr/lib/pkgconfig/biimaps.pc \
         ./usr/share/doc/biimaps/copyright ./usr/share/doc/biimaps/diagnostics.md \
         ./usr/lib/biimaps/modules/biimaps_draw.so; do
  grep -qx "$f" <<<"$contents" || fail "the package lacks $f"
done

# A real install, into a root of its own: dpkg keeps its database there.
root=$scratch/root
mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" "$root/var/lib/dpkg/triggers"
touch "$root/var/lib/dpkg/status"
# The dependencies are installed on this machine, not in the new root.
dpkg --root="$root" --force-depends --force-not-root -i "$deb" >"$scratch/dpkg.log" 2>&1 ||
  { cat "$scratch/dpkg.log"; fail "dpkg -i failed"; }
# Captured first: with pipefail, `grep -q` leaving early would fail the
# writer with SIGPIPE.
listed=$(dpkg --root="$root" -L biimaps)
grep -qx /usr/bin/biimaps-lint <<<"$listed" || fail "dpkg -L lacks biimaps-lint"

"$root/usr/bin/biimaps-lint" "$src/plans/figure2-waypoint.xml" || fail "installed biimaps-lint failed"
[ "$("$root/usr/bin/biimaps" --version)" = "biimaps $version" ] || fail "installed --version"
env -u BIIMAPS_DRAW_MODULE "$root/usr/bin/biimaps" render "$src/plans/figure2-waypoint.xml" -T svg \
  -o "$scratch/plan.svg" || fail "installed biimaps render -T svg failed"
grep -q '<svg' "$scratch/plan.svg" || fail "installed render -T svg wrote no SVG"
if "$root/usr/bin/biimaps" lint "$src/tests/data/lint/bim201-deadlock-cycle.xml" >/dev/null; then
  fail "installed biimaps lint passed a plan with a cycle"
fi
page=$(MANWIDTH=80 man -l "$root/usr/share/man/man1/biimaps-lint.1" 2>/dev/null)
grep -q -- "--werror" <<<"$page" || fail "installed man page"

# pkg-config: a program built only from what the package's .pc says.
cat >"$scratch/consumer.cc" <<'CC'
#include <biimaps/version.h>
#include <iostream>
#include "compiler/diagnostic.h"
#include "schema/plan_schema.h"
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  biimaps::DiagnosticList list;
  biimaps::LoadResult result = biimaps::schema::LoadPlan(argv[1], list);
  if (!result.status.ok() || !result.plan || list.HasErrors()) return 1;
  std::cout << BIIMAPS_VERSION << ' ' << result.plan->goals.size() << " goals\n";
  return 0;
}
CC
export PKG_CONFIG_PATH=$root/usr/lib/pkgconfig
[ "$(pkg-config --modversion biimaps)" = "$version" ] || fail "pkg-config --modversion"
# shellcheck disable=SC2046
g++ -std=c++20 -o "$scratch/consumer" "$scratch/consumer.cc" $(pkg-config --cflags --libs biimaps) ||
  fail "building against pkg-config biimaps failed"
out=$("$scratch/consumer" "$src/plans/figure2-waypoint.xml")
want="$version $(grep -o '<goal ' "$src/plans/figure2-waypoint.xml" | wc -l) goals"
[ "$out" = "$want" ] || fail "pkg-config consumer printed '$out', expected '$want'"
echo "deb test: $(basename "$deb") ok"
