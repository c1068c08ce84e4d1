#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/tidy_keys.py, on a tree of its own: a file's key changes with the
# file, with any repository header it includes (directly or not) and with
# .clang-tidy, and with nothing else; a copy of the tree elsewhere has the
# same keys (so that keys recorded in scripts/tidy-verified.txt hold in
# any clone).
#   tidy_keys_test.sh SOURCE_DIR
set -euo pipefail
src=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export CLANG_TIDY=true  # its --version output is only hashed

make_tree() {
  local root=$1
  mkdir -p "$root/lib" "$root/build"
  printf 'Checks: bugprone-*\n' >"$root/.clang-tidy"
  printf '#include "lib/mid.h"\nint a() { return 1; }\n' >"$root/lib/a.cc"
  printf '#include <vector>\nint b() { return 2; }\n' >"$root/lib/b.cc"
  printf '#include "low.h"\n' >"$root/lib/mid.h"
  printf 'int low();\n' >"$root/lib/low.h"
  cat >"$root/build/compile_commands.json" <<JSON
[{"directory": "$root/build", "file": "$root/lib/a.cc",
  "command": "clang++ -I$root -I$root/build/generated -c $root/lib/a.cc"},
 {"directory": "$root/build", "file": "$root/lib/b.cc",
  "command": "clang++ -I$root -c $root/lib/b.cc"}]
JSON
}

keys() { (cd "$1" && python3 "$src/scripts/tidy_keys.py" build lib/a.cc lib/b.cc); }
key_of() { awk -v f="$2" '$2 == f { print $1 }' <<<"$1"; }
fail() { echo "FAIL: $*"; exit 1; }

make_tree "$work/one"
base=$(keys "$work/one")
[ "$(wc -l <<<"$base")" = 2 ] || fail "two keys expected: $base"
a0=$(key_of "$base" lib/a.cc)
b0=$(key_of "$base" lib/b.cc)
[ "$a0" != "$b0" ] || fail "different files, same key"
[ "$(keys "$work/one")" = "$base" ] || fail "keys are not stable"

make_tree "$work/elsewhere/two"
[ "$(keys "$work/elsewhere/two")" = "$base" ] ||
  fail "the same tree at another path has other keys"

echo 'int low(int);' >"$work/one/lib/low.h"  # included through mid.h
now=$(keys "$work/one")
[ "$(key_of "$now" lib/a.cc)" != "$a0" ] ||
  fail "a header a.cc includes through another changed, its key did not"
[ "$(key_of "$now" lib/b.cc)" = "$b0" ] ||
  fail "b.cc includes none of it, yet its key changed"

echo 'int b() { return 3; }' >>"$work/one/lib/b.cc"
now=$(keys "$work/one")
[ "$(key_of "$now" lib/b.cc)" != "$b0" ] || fail "b.cc changed, its key did not"
b0=$(key_of "$now" lib/b.cc)

a1=$(key_of "$now" lib/a.cc)
printf 'Checks: bugprone-*,performance-*\n' >"$work/one/.clang-tidy"
now=$(keys "$work/one")
[ "$(key_of "$now" lib/a.cc)" != "$a1" ] && [ "$(key_of "$now" lib/b.cc)" != "$b0" ] ||
  fail ".clang-tidy changed, a key did not"
a2=$(key_of "$now" lib/a.cc)
printf 'InheritParentConfig: true\n' >"$work/one/lib/.clang-tidy"
[ "$(key_of "$(keys "$work/one")" lib/a.cc)" != "$a2" ] ||
  fail "a .clang-tidy in the file's directory changed nothing"
echo "tidy_keys: ok"
