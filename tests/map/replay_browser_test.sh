#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The HTML replay (docs/executor.md, "Replays") in a real browser:
# Debian's headless chromium loads the file `biimaps sim --replay` wrote,
# its script runs without an error on the console, the page shows a
# different state at two times of the URL fragment #t=SECONDS (what the
# slider sets: marks of later events hidden, vehicles elsewhere), and a
# screenshot is a PNG. Every browser run is bounded by a timeout.
# BIIMAPS_UPDATE_DOCS=1 copies the screenshot to docs/images/.
#
# Usage: replay_browser_test.sh BIIMAPS_BINARY SOURCE_DIR. Skips (exit 77)
# only when chromium is absent.
set -euo pipefail

biimaps=$(readlink -f "$1")
source_dir=$(readlink -f "$2")
if ! command -v chromium >/dev/null 2>&1; then
  echo "SKIP: chromium is not installed (scripts/install-deps.sh installs it)"
  exit 77
fi
tmp=$(mktemp -d /tmp/biimaps-replay.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

"$biimaps" sim "$source_dir/plans/loch-earn.xml" --seed 2 --comm 0.5 \
  --replay "$tmp/replay.html" >"$tmp/sim.txt"
end=$(sed -n 's/.*id="time" min="0" max="\([0-9.]*\)".*/\1/p' "$tmp/replay.html")
[ -n "$end" ] || { echo "FAIL: no slider in the replay"; exit 1; }

# chromium as root needs --no-sandbox; a fresh profile per run.
browse() {
  local profile="$tmp/profile-$1"
  shift
  timeout --kill-after=10 90 chromium --headless --no-sandbox --disable-gpu \
    --disable-dev-shm-usage --no-first-run --enable-logging=stderr --v=0 \
    --user-data-dir="$profile" "$@"
}

page="file://$tmp/replay.html"
browse a --dump-dom "$page#t=0" >"$tmp/dom-0.html" 2>"$tmp/log-0.txt"
browse b --dump-dom "$page#t=$end" >"$tmp/dom-end.html" 2>"$tmp/log-end.txt"
browse c --screenshot="$tmp/shot.png" --window-size=560,900 \
  --hide-scrollbars "$page#t=$end" >/dev/null 2>"$tmp/log-shot.txt"

status=0
for log in "$tmp"/log-*.txt; do
  if grep -E 'CONSOLE|Uncaught' "$log"; then
    echo "FAIL: the page wrote to the console ($(basename "$log"))"
    status=1
  fi
done
# The script ran to its end at the time the fragment gave.
grep -q "data-time=\"0.00\"" "$tmp/dom-0.html" ||
  { echo "FAIL: at #t=0 the script did not show time 0"; status=1; }
grep -q "data-time=\"$end\"" "$tmp/dom-end.html" ||
  { echo "FAIL: at #t=$end the script did not show the end"; status=1; }
# grep finds none in a page that hides nothing: not a failure here.
hidden() { { grep -o 'visibility="hidden"' "$1" || true; } | wc -l; }
hidden_0=$(hidden "$tmp/dom-0.html")
hidden_end=$(hidden "$tmp/dom-end.html")
echo "marks hidden at 0: $hidden_0, at $end: $hidden_end"
if [ "$hidden_0" -le 0 ] || [ "$hidden_end" -ne 0 ]; then
  echo "FAIL: moving the time did not change which marks are shown"
  status=1
fi
vehicle() { grep -o '<circle id="vehicle-0"[^>]*>' "$1" || true; }
echo "vehicle 0 at 0: $(vehicle "$tmp/dom-0.html")"
echo "vehicle 0 at $end: $(vehicle "$tmp/dom-end.html")"
if [ -z "$(vehicle "$tmp/dom-0.html")" ] ||
  [ "$(vehicle "$tmp/dom-0.html")" = "$(vehicle "$tmp/dom-end.html")" ]; then
  echo "FAIL: vehicle 0 is in the same place at 0 and at $end"
  status=1
fi
if [ "$(head -c 8 "$tmp/shot.png" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
  echo "FAIL: the screenshot is not a PNG"
  status=1
fi
if [ "$status" -eq 0 ] && [ "${BIIMAPS_UPDATE_DOCS:-0}" = 1 ]; then
  cp "$tmp/shot.png" "$source_dir/docs/images/replay-loch-earn.png"
fi
[ "$status" -eq 0 ] && echo "replay renders in chromium"
exit "$status"
