#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Markdown tables for docs/experiment.md from a `biimaps sweep` CSV.

  experiment_tables.py efficiency RESULTS.csv    mean efficiency per cell
  experiment_tables.py composition RESULTS.csv   time, t, r, m, x at 100/50/10 %
  experiment_tables.py totals RESULTS.csv        runs with a redundant or missed
                                                 goal, timed-out runs

Reads the columns by name, so it does not depend on their order. Cells with
no defined efficiency (every run's expected time undefined) print as "n/a".
"""
import csv
import sys
from collections import defaultdict

SYSTEMS = ["biimaps", "biimaps-2x", "stoplight", "biimaps-opt"]


def rows(path):
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row.get("system") == "system":
                continue  # a repeated header from concatenated shards
            yield row


def number(text):
    try:
        value = float(text)
    except (TypeError, ValueError):
        return None
    return value if value == value else None  # NaN -> None


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def cells(path):
    out = defaultdict(list)
    for row in rows(path):
        out[(int(row["vehicles"]), row["system"], row["comm"])].append(row)
    return out


def ordered_systems(table):
    present = {s for (_, s, _) in table}
    return [s for s in SYSTEMS if s in present] + sorted(present - set(SYSTEMS))


def efficiency(path):
    table = cells(path)
    comms = sorted({c for (_, _, c) in table}, key=float, reverse=True)
    print("| AUVs | system | " + " | ".join(f"{round(float(c) * 100)}%" for c in comms) + " |")
    print("|---|---|" + "---|" * len(comms))
    for v in sorted({v for (v, _, _) in table}):
        for s in ordered_systems(table):
            line = []
            for c in comms:
                m = mean(number(r["efficiency"]) for r in table.get((v, s, c), []))
                line.append("n/a" if m is None else f"{m:.1f}")
            print(f"| {v} | {s} | " + " | ".join(line) + " |")


def composition(path, levels=("1.00", "0.50", "0.10")):
    table = cells(path)
    print("| AUVs | system | " + " | ".join(f"{round(float(c) * 100)} %" for c in levels) + " |")
    print("|---|---|" + "---|" * len(levels))
    for v in sorted({v for (v, _, _) in table}):
        for s in ordered_systems(table):
            parts = []
            for c in levels:
                runs = table.get((v, s, c), [])
                if not runs:
                    parts.append("-")
                    continue
                f = {k: mean(number(r.get(k)) for r in runs) for k in ("time_s", "t", "r", "m", "x")}
                fmt = lambda k, spec: "n/a" if f[k] is None else format(f[k], spec)
                parts.append(f"{fmt('time_s', '.0f')} s, t {fmt('t', '.3f')}, r {fmt('r', '.3f')}, "
                             f"m {fmt('m', '.3f')}, x {fmt('x', '.3f')}")
            print(f"| {v} | {s} | " + " | ".join(parts) + " |")


def totals(path):
    per = defaultdict(lambda: [0, 0, 0, 0])
    for row in rows(path):
        t = per[row["system"]]
        t[0] += 1
        if (number(row["r"]) or 0) < 1:
            t[1] += 1
        if (number(row["m"]) or 0) < 1:
            t[2] += 1
        if row.get("timed_out", "0") not in ("0", "", "false"):
            t[3] += 1
    print("| system | runs | some goal achieved twice | some goal missed | timed out |")
    print("|---|---|---|---|---|")
    for s in [s for s in SYSTEMS if s in per] + sorted(set(per) - set(SYSTEMS)):
        runs, red, miss, out = per[s]
        print(f"| {s} | {runs} | {red} | {miss} | {out} |")


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("efficiency", "composition", "totals"):
        sys.exit(__doc__)
    globals()[sys.argv[1]](sys.argv[2])
