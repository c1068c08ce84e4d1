#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Sim wall time per simulated hour against plan size, paired A/B.

  sim_scaling.py --plangen build/test/tools/plangen \\
      --bin new=build/test/cli/biimaps [--bin old=/tmp/biimaps-old] \\
      [--sizes 1000,10000] [--runs 5] [--hours 1] [--startup] [--out DIR]

Generates plangen plans (seed 1) of each size, then runs `biimaps sim PLAN
--max-time 3600*hours --format json` with every binary in turn, `runs`
rounds, alternating the binaries within each round so that load affects
them alike. Reports per binary and size the whole-process wall and user
time per simulated hour as median [min-max], the ratio of each size to the
smallest, the paired ratio of each binary to the first (median of the
per-round ratios), and the load average before and after. Also checks that
every binary printed the same JSON for the same plan (the runs are
deterministic). With --startup, each round also runs every binary with
--max-time 1 (loading the plan, building the boards, one step) and
reports that start-up time per binary and size as well.
"""
import argparse
import os
import statistics
import subprocess
import sys
import time


def run_once(binary, plan, seconds):
    start = time.monotonic()
    before = os.times()
    proc = subprocess.run(
        [binary, "sim", plan, "--max-time", str(seconds), "--format", "json"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, check=False)
    after = os.times()
    wall = time.monotonic() - start
    user = after.children_user - before.children_user
    if proc.returncode not in (0, 1):
        sys.exit(f"{binary} sim {plan}: exit {proc.returncode}: "
                 f"{proc.stderr.decode()}")
    return wall, user, proc.stdout


def fmt(values):
    return (f"{statistics.median(values):.3f} "
            f"[{min(values):.3f}-{max(values):.3f}]")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--plangen", required=True)
    ap.add_argument("--bin", action="append", required=True,
                    help="NAME=PATH; the first is the base of the ratios")
    ap.add_argument("--sizes", default="1000,10000")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--hours", type=float, default=1.0)
    ap.add_argument("--startup", action="store_true",
                    help="also time a 1-second run (the start-up)")
    ap.add_argument("--out", default="/tmp/sim_scaling")
    args = ap.parse_args()
    bins = [b.split("=", 1) for b in args.bin]
    sizes = [int(s) for s in args.sizes.split(",")]
    os.makedirs(args.out, exist_ok=True)
    plans = {}
    for n in sizes:
        path = os.path.join(args.out, f"plan-{n}.xml")
        subprocess.run([args.plangen, "--goals", str(n), "--seed", "1", "-o",
                        path], check=True)
        plans[n] = path
    print("load before:", open("/proc/loadavg").read().split()[:3])
    seconds = int(3600 * args.hours)
    wall = {(b, n): [] for b, _ in bins for n in sizes}
    user = {(b, n): [] for b, _ in bins for n in sizes}
    start = {(b, n): [] for b, _ in bins for n in sizes}
    outputs = {}
    starts = {}
    for r in range(args.runs):
        for n in sizes:
            order = bins if r % 2 == 0 else list(reversed(bins))
            for name, path in order:
                w, u, out = run_once(path, plans[n], seconds)
                wall[(name, n)].append(w / args.hours)
                user[(name, n)].append(u / args.hours)
                if outputs.setdefault(n, out) != out:
                    sys.exit(f"{name} printed a different result for {n}")
                if not args.startup:
                    continue
                w, _, out = run_once(path, plans[n], 1)
                start[(name, n)].append(w)
                if starts.setdefault(n, out) != out:
                    sys.exit(f"{name} printed a different result for {n}")
    print("load after:", open("/proc/loadavg").read().split()[:3])
    print(f"seconds per simulated hour ({args.runs} runs, median [min-max]):")
    base_size = sizes[0]
    for name, _ in bins:
        for n in sizes:
            ratio = (statistics.median(wall[(name, n)]) /
                     statistics.median(wall[(name, base_size)]))
            uratio = (statistics.median(user[(name, n)]) /
                      statistics.median(user[(name, base_size)]))
            print(f"  {name:6} {n:>8} goals: wall {fmt(wall[(name, n)])}  "
                  f"user {fmt(user[(name, n)])}  "
                  f"x{ratio:.2f} wall, x{uratio:.2f} user vs {base_size}")
    if args.startup:
        print("start-up (a 1-second run), seconds, median [min-max]:")
        for name, _ in bins:
            for n in sizes:
                ratio = (statistics.median(start[(name, n)]) /
                         statistics.median(start[(name, base_size)]))
                print(f"  {name:6} {n:>8} goals: wall "
                      f"{fmt(start[(name, n)])}  x{ratio:.2f} vs {base_size}")
    first = bins[0][0]
    for name, _ in bins[1:]:
        for n in sizes:
            pairs = [o / b for o, b in zip(wall[(name, n)], wall[(first, n)])]
            print(f"  paired {name}/{first} at {n}: wall "
                  f"{statistics.median(pairs):.3f} "
                  f"[{min(pairs):.3f}-{max(pairs):.3f}]")
    print("outputs identical across binaries: yes")


if __name__ == "__main__":
    main()
