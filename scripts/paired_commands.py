#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Whole-process timings of commands run interleaved, round by round, so
that each round's runs share the machine's state (its load above all).

  paired_commands.py ROUNDS NAME=COMMAND ...

Three warm-up rounds are dropped. For each command: the median wall and
CPU (user + system, from wait4) time in ms with min-max, and the median of
its per-round ratio to the last command, wall and CPU, with min-max.
docs/performance.md, "Start-up", is made with it.
"""
import os
import shlex
import statistics
import subprocess
import sys
import time


def run(command):
    start = time.perf_counter()
    child = subprocess.Popen(shlex.split(command), stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
    _, _, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    return wall * 1000, (usage.ru_utime + usage.ru_stime) * 1000


def spread(values):
    return f"{statistics.median(values):.1f} ({min(values):.1f}-{max(values):.1f})"


def main():
    if len(sys.argv) < 3 or "=" not in "".join(sys.argv[2:]):
        sys.exit(__doc__)
    rounds = int(sys.argv[1])
    commands = [arg.split("=", 1) for arg in sys.argv[2:]]
    times = {name: [] for name, _ in commands}
    for round_number in range(rounds + 3):
        for name, command in commands:
            measured = run(command)
            if round_number >= 3:
                times[name].append(measured)
    base = commands[-1][0]
    for name, _ in commands:
        pairs = list(zip(times[name], times[base]))
        wall = spread([a[0] for a, _ in pairs])
        cpu = spread([a[1] for a, _ in pairs])
        wall_ratio = spread([a[0] / b[0] for a, b in pairs])
        cpu_ratio = spread([a[1] / b[1] for a, b in pairs if b[1] > 0])
        print(f"{name}: wall ms {wall}, cpu ms {cpu}; "
              f"/{base}: wall {wall_ratio}, cpu {cpu_ratio}")


if __name__ == "__main__":
    main()
