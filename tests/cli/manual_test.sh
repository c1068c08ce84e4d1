#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The generated man pages and completions against the real binary and the
# real tools: every option `biimaps <command> --help` lists is on the
# command's man page; groff formats every page without a warning; bash
# completes commands, options and enumerated values; zsh and fish accept
# their scripts (and fish completes with them).
#   manual_test.sh BUILD_DIR
set -euo pipefail
build=$1
bin=$build/cli/biimaps
share=$build/share
fail() { echo "manual test: $*" >&2; exit 1; }

pages=$(ls "$share"/man/man1/*.1 | wc -l)
commands=$("$bin" --help | awk '/^Subcommands:/{on=1; next} on && NF {print $1}')
[ "$pages" -eq $(( $(echo "$commands" | wc -l) + 1 )) ] ||
  fail "$pages man pages for $(echo "$commands" | wc -w) commands (+ biimaps.1)"

# Option names as --help prints them, against the page's escaped names.
# The option column of CLI11's help: lines that start with an option, up
# to the first run of two spaces (the description after it may mention
# other commands' options).
options_of() { "$@" --help | grep -E '^ +-' | sed -E 's/^ +//; s/  .*//' |
               grep -oE '(^|,)--?[A-Za-z][A-Za-z0-9-]*' | tr -d , | sort -u; }
check_page() {
  local page=$1; shift
  local file=$share/man/man1/$page.1
  [ -f "$file" ] || fail "no man page $page.1"
  local n=0
  for option in $(options_of "$@"); do
    grep -qF -- "\\fB${option//-/\\-}\\fR" "$file" || fail "$page.1 lacks $option"
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || fail "found no options in '$* --help'"
  local warnings
  warnings=$(groff -man -Tutf8 -ww -z "$file" 2>&1) || fail "groff failed on $page.1"
  [ -z "$warnings" ] || fail "groff warns on $page.1: $warnings"
  local shown  # captured: with pipefail an early `grep -q` would SIGPIPE man
  shown=$(MANWIDTH=80 man -l "$file" 2>/dev/null)
  grep -q "^NAME" <<<"$shown" || fail "man -l $page.1"
}
check_page biimaps "$bin"
for command in $commands; do check_page "biimaps-$command" "$bin" "$command"; done

# bash: the words a completion offers for a command line ending in `cur`.
complete_bash() {
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1));
           func=_biimaps; [ "$1" = biimaps-lint ] && func=_biimaps_lint
           $func; printf "%s\n" "${COMPREPLY[@]}"' _ "$share/completions/bash/biimaps" "$@"
}
grep -qx lint <<<"$(complete_bash biimaps li)" || fail "bash: 'biimaps li' does not complete to lint"
grep -qx -- --format <<<"$(complete_bash biimaps lint --for)" || fail "bash: no --format for lint"
[ "$(complete_bash biimaps lint --format '' | sort | tr '\n' ' ')" = "json sarif text " ] ||
  fail "bash: lint --format values: $(complete_bash biimaps lint --format '')"
grep -qx -- --deep-budget <<<"$(complete_bash biimaps-lint --de)" || fail "bash: biimaps-lint options"
for program in biimaps-lint biimaps-compile; do
  cmp -s "$share/completions/bash/biimaps" "$share/completions/bash/$program" ||
    fail "bash: $program's script differs"
done

if command -v zsh >/dev/null; then
  zsh -n "$share/completions/zsh/_biimaps" || fail "zsh rejects _biimaps"
else
  echo "manual test: zsh is not installed (scripts/install-deps.sh installs it); zsh check skipped"
fi
if command -v fish >/dev/null; then
  for f in "$share"/completions/fish/*.fish; do fish -n "$f" || fail "fish rejects $f"; done
  got=$(HOME=$(mktemp -d) fish -c "source $share/completions/fish/biimaps.fish; complete -C 'biimaps lint --form'")
  grep -q -- '^--format' <<<"$got" || fail "fish: 'biimaps lint --form' gave: $got"
else
  echo "manual test: fish is not installed (scripts/install-deps.sh installs it); fish check skipped"
fi
echo "manual test: $pages pages, bash/zsh/fish completions: ok"
