#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Paired mission-time comparison of two systems from a `biimaps study` runs CSV.

  paired_time.py RUNS.csv [BASE [OTHER]]     (default biimaps, biimaps-opt)

For each fleet size and comm level: per plan, the mean time of each system
over its trials (the same trial seeds for both, so the worlds match); the
plan's reduction is 1 - other / base; the table gives the mean reduction
over the plans and its 95 % confidence interval (t distribution with
plans - 1 degrees of freedom over the plan reductions, the plans being the
independent units as in docs/experiment.md, "The statistics").
"""
import csv
import math
import sys
from collections import defaultdict

T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
        2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101,
        2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052,
        2.048, 2.045, 2.042]


def t975(df):
    if df <= len(T975):
        return T975[df - 1]
    z = 1.959964
    return z + (z ** 3 + z) / (4 * df) + (5 * z ** 5 + 16 * z ** 3 + 3 * z) / (96 * df * df)


def main(argv):
    path = argv[1]
    base = argv[2] if len(argv) > 2 else "biimaps"
    other = argv[3] if len(argv) > 3 else "biimaps-opt"
    times = defaultdict(list)  # (system, vehicles, comm, plan) -> times
    cells = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["system"] not in (base, other):
                continue
            cell = (int(row["vehicles"]), float(row["comm"]))
            if cell not in cells:
                cells.append(cell)
            times[(row["system"],) + cell + (row["plan"],)].append(float(row["time_s"]))
    cells.sort(key=lambda c: (c[0], -c[1]))
    print(f"| AUVs | comm | plans | {base} time | {other} time | reduction [95 % CI] |")
    print("|---|---|---|---|---|---|")
    for vehicles, comm in cells:
        plans = sorted({k[3] for k in times if k[1:3] == (vehicles, comm)})
        b, o, red = [], [], []
        for p in plans:
            tb = times.get((base, vehicles, comm, p))
            to = times.get((other, vehicles, comm, p))
            if not tb or not to:
                continue
            mb, mo = sum(tb) / len(tb), sum(to) / len(to)
            b.append(mb)
            o.append(mo)
            red.append(1 - mo / mb)
        n = len(red)
        if n == 0:
            continue
        m = sum(red) / n
        ci = "n/a (1 plan)"
        if n > 1:
            sd = math.sqrt(sum((r - m) ** 2 for r in red) / (n - 1))
            h = t975(n - 1) * sd / math.sqrt(n)
            ci = f"[{100 * (m - h):.1f}, {100 * (m + h):.1f}] %"
        print(f"| {vehicles} | {100 * comm:.0f} % | {n} | {sum(b) / n:.0f} s | "
              f"{sum(o) / n:.0f} s | {100 * m:.1f} % {ci} |")


if __name__ == "__main__":
    main(sys.argv)
