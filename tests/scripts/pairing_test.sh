#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# scripts/pairing.py, the pairing core of the benchmark runners: commands
# run in alternating order (A B, B A, ...) after the warm-up rounds, one
# sample per command and round, ratios taken round by round; medians with
# min-max; a failing command is an error, not a sample; peak RSS comes
# from GNU time when asked for. And scripts/bench_targets.py's verdicts.
# No timing is asserted: only what the figures are made of.
set -euo pipefail
src=${1:?usage: pairing_test.sh SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
PYTHONPATH=$src/scripts python3 - "$work" <<'PY'
import os
import sys

import pairing
from bench_targets import verdict

work = sys.argv[1]
log = os.path.join(work, "order")
step = lambda name: ["sh", "-c", f"echo {name} >> {log}"]
r = pairing.paired([("a", step("a")), ("b", step("b"))], rounds=4, warmup=1)
with open(log) as f:
    order = f.read().split()
# Warm-up a b, then b a, a b, b a, a b.
assert order == list("abbaabbaab"), order
assert [len(r.samples[n]) for n in ("a", "b")] == [4, 4], r.samples
assert len(r.ratios("a", "b")) == 4 and len(r.ratios("a", "b", "cpu")) <= 4
assert all(s.wall > 0 and s.rss == 0 for s in r.samples["a"])
assert len(r.load_before) == 3 and len(r.load_after) == 3
assert r.order == ["a", "b"]

# Ratios pair round i with round i.
r.samples["a"] = [pairing.Sample(w, 0, 0, 0) for w in (2.0, 4.0, 9.0)]
r.samples["b"] = [pairing.Sample(w, 0, 0, 0) for w in (1.0, 8.0, 3.0)]
assert r.ratios("a", "b") == [2.0, 0.5, 3.0]
assert pairing.spread([3.0, 1.0, 2.0]) == (2.0, 1.0, 3.0, 3)
assert pairing.fmt([3.0, 1.0, 2.0]) == "2.00 (1.00–3.00)"
assert pairing.fmt([0.5, 0.25], 1, 1000) == "375.0 (250.0–500.0)"

# A failing command stops the benchmark.
try:
    pairing.run(["sh", "-c", "exit 3"])
    raise AssertionError("exit 3 was taken as a sample")
except RuntimeError as e:
    assert "exit 3" in str(e), e
assert pairing.run(["sh", "-c", "exit 1"], ok=(0, 1)).wall > 0

# Peak RSS through GNU time: a process that touches 64 MiB has at least that.
big = pairing.run(["python3", "-c", "b = bytearray(64 << 20); b[::4096] = b'x' * (len(b) // 4096)"],
                  rss=True)
assert big.rss >= 64 << 20, big
out = pairing.run(["sh", "-c", "echo hello"], keep_stdout=True)
assert out.stdout == b"hello\n", out

assert verdict([0.3, 0.35, 0.39], 0.40) == "met"
assert verdict([0.3, 0.35, 0.5], 0.40) == "median met"
assert verdict([0.3, 0.45, 0.5], 0.40) == "not met"
print("pairing: ok")
PY
# bench.sh refuses an unknown option before it installs or builds anything.
set +e
bash "$src/scripts/bench.sh" --no-such-option 2>"$work/err"
rc=$?
set -e
[ "$rc" = 2 ] || { echo "bench.sh --no-such-option: exit $rc"; exit 1; }
grep -q "unknown option --no-such-option" "$work/err"
