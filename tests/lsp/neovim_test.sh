#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The language server with a real client: neovim, headless, runs
# tests/lsp/neovim_client.lua against `biimaps lsp`. Usage:
#   neovim_test.sh BIIMAPS_EXECUTABLE SOURCE_DIR
# Skips (with a message CTest recognises) only when nvim is not installed;
# scripts/install-deps.sh installs it, so CI never skips.
set -euo pipefail
bin=$1
src=$2
if ! command -v nvim >/dev/null 2>&1; then
  echo "SKIPPED: nvim is not installed (scripts/install-deps.sh installs neovim)"
  exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# A plan from plans/ with one finding to wait for (BIM107).
sed 's|<definitions>|<definitions>\n    <number name="spare" value="1"/>|' \
  "$src/plans/harbour-inspection.xml" > "$work/plan.xml"
export BIIMAPS="$bin" PLAN="$work/plan.xml"
export HOME="$work" XDG_CONFIG_HOME="$work" XDG_DATA_HOME="$work" \
  XDG_STATE_HOME="$work" XDG_CACHE_HOME="$work"
# --clean: no user config or plugins. timeout: never hang CTest.
timeout 90 nvim --clean --headless -n -i NONE \
  -c "luafile $src/tests/lsp/neovim_client.lua" </dev/null
