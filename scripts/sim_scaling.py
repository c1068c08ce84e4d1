#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Sim wall time per simulated hour against plan size, paired A/B.

  sim_scaling.py --plangen build/test/tools/plangen \\
      --bin new=build/test/cli/biimaps [--bin old=/tmp/biimaps-old] \\
      [--sizes 1000,10000] [--runs 5] [--hours 1] [--startup] [--out DIR]

Generates plangen plans (seed 1) of each size, then runs `biimaps sim PLAN
--max-time 3600*hours --format json` with every binary on every plan in
the same rounds, `runs` rounds, the order reversed every other round
(scripts/pairing.py) so that load affects them alike. Reports per binary
and size the whole-process wall and user time per simulated hour as
median [min-max], the paired ratio of each size to the smallest and of
each binary to the first (medians of the per-round ratios, with
min-max), and the load average before and after. Also checks that every
binary printed the same JSON for the same plan (the runs are
deterministic). With --startup, each round also runs every binary with
--max-time 1 (loading the plan, building the boards, one step) and
reports that start-up time per binary and size as well.
scripts/bench_targets.py takes its sim row from sim_commands().
"""
import argparse
import os
import subprocess
import sys

from pairing import paired, spread


def sim_argv(binary, plan, seconds):
    return [binary, "sim", plan, "--max-time", str(seconds), "--format", "json"]


def sim_commands(bins, plans, seconds, startup=False):
    """(name, argv) of every binary on every plan: name 'BIN@SIZE', and
    'BIN@SIZE/start' for the 1-second run."""
    commands = []
    for n, plan in plans.items():
        for name, binary in bins:
            commands.append((f"{name}@{n}", sim_argv(binary, plan, seconds)))
            if startup:
                commands.append((f"{name}@{n}/start", sim_argv(binary, plan, 1)))
    return commands


def check_outputs(rounds, bins, sizes, suffix=""):
    """Every binary printed the same JSON for a plan in every round."""
    for n in sizes:
        outs = {s.stdout for name, _ in bins
                for s in rounds.samples[f"{name}@{n}{suffix}"]}
        if len(outs) != 1:
            sys.exit(f"sim_scaling: different results for the {n}-goal plan")


def fmt(values):
    med, lo, hi, _ = spread(values)
    return f"{med:.3f} [{lo:.3f}-{hi:.3f}]"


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
    seconds = int(3600 * args.hours)
    r = paired(sim_commands(bins, plans, seconds, args.startup), args.runs,
               keep_stdout=True, ok=(0, 1))
    check_outputs(r, bins, sizes)
    if args.startup:
        check_outputs(r, bins, sizes, "/start")
    print(f"load before: {r.load_before}, after: {r.load_after}")
    print(f"seconds per simulated hour ({args.runs} rounds, median [min-max]):")
    per_hour = lambda v: [x / args.hours for x in v]
    base = sizes[0]
    for name, _ in bins:
        for n in sizes:
            key = f"{name}@{n}"
            print(f"  {name:6} {n:>8} goals: wall "
                  f"{fmt(per_hour(r.values(key)))}  user "
                  f"{fmt(per_hour(r.values(key, 'user')))}  paired vs {base}: "
                  f"wall x{fmt(r.ratios(key, f'{name}@{base}'))}, user "
                  f"x{fmt(r.ratios(key, f'{name}@{base}', 'user'))}")
    if args.startup:
        print("start-up (a 1-second run), seconds, median [min-max]:")
        for name, _ in bins:
            for n in sizes:
                key = f"{name}@{n}/start"
                print(f"  {name:6} {n:>8} goals: wall {fmt(r.values(key))}  "
                      f"paired vs {base}: x{fmt(r.ratios(key, f'{name}@{base}/start'))}")
    first = bins[0][0]
    for name, _ in bins[1:]:
        for n in sizes:
            print(f"  paired {name}/{first} at {n}: wall "
                  f"{fmt(r.ratios(f'{name}@{n}', f'{first}@{n}'))}")
    print("outputs identical across binaries: yes")


if __name__ == "__main__":
    main()
