#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Whole-process timings of commands run in the same rounds, the order
reversed every other round (scripts/pairing.py), so that each round's runs
share the machine's state (its load above all).

  paired_commands.py ROUNDS NAME=COMMAND ...

Three warm-up rounds are dropped. For each command: the median wall and
CPU (user + system) time in ms with min-max, and the median
of its per-round ratio to the last command, wall and CPU, with min-max;
the load average before and after. docs/performance.md, "Start-up", is
made with it (through scripts/render_startup_bench.sh).
"""
import shlex
import sys

from pairing import fmt, paired


def main():
    if len(sys.argv) < 3 or "=" not in "".join(sys.argv[2:]):
        sys.exit(__doc__)
    rounds = int(sys.argv[1])
    commands = [(name, shlex.split(cmd))
                for name, cmd in (arg.split("=", 1) for arg in sys.argv[2:])]
    r = paired(commands, rounds, warmup=3)
    base = commands[-1][0]
    print(f"{rounds} rounds, load {r.load()}")
    for name, _ in commands:
        print(f"{name}: wall ms {fmt(r.values(name), 1, 1000)}, "
              f"cpu ms {fmt(r.values(name, 'cpu'), 1, 1000)}; "
              f"/{base}: wall {fmt(r.ratios(name, base))}, "
              f"cpu {fmt(r.ratios(name, base, 'cpu'))}")


if __name__ == "__main__":
    main()
