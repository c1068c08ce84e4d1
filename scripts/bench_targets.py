#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The performance targets table of docs/performance.md, measured in one run.

scripts/bench.sh calls this after it has built the binaries and generated
the plans; it can also be run alone:

  python3 scripts/bench_targets.py --build build/bench --out out/bench \\
      [--rounds K] [--big-rounds K] [--startup-rounds K] [--no-1m] [--quick]

Every row is measured with scripts/pairing.py (docs/performance.md, "How
the figures are taken"):
  - Commands that are compared run in the same rounds, the order reversed
    every other round; a ratio row is the median of the per-round ratios
    with their min-max and n, the number of rounds.
  - An absolute time is the median with its min-max over the runs.
  - Peak RSS is GNU time's %M of the same runs.
  - Sizes are exact: the same input gives the same bytes (n = 1).
  - The load average is read before and after each group of rounds.
Writes OUT/targets.md (the table, then every command's own figures) and
OUT/targets.json (every sample).
"""
import argparse
import dataclasses
import json
import os
import subprocess
import sys
import tempfile

from pairing import loadavg, paired, run, spread
from sim_scaling import sim_commands


def verdict(values, target):
    """'met' when every value is within target, 'median met' when the
    median is and the worst is not, else 'not met'."""
    med, _, hi, _ = spread(values)
    if hi <= target:
        return "met"
    return "median met" if med <= target else "not met"


class Table:
    def __init__(self):
        self.rows = []
        self.rounds = {}  # group -> pairing.Rounds

    def add(self, measure, values, target, limit, notes, load, digits=2):
        med, lo, hi, n = spread(values)
        value = (f"{med:.{digits}f}" if n == 1 else
                 f"{med:.{digits}f} ({lo:.{digits}f}–{hi:.{digits}f})")
        row = dict(measure=measure, value=value, n=n, target=target,
                   met=verdict(values, limit) if limit is not None else "—",
                   notes=notes, load=load, values=values)
        self.rows.append(row)
        print(f"bench_targets: {measure}: {value}, n {n}, {row['met']} "
              f"(load {load})", file=sys.stderr, flush=True)

    def skip(self, measure, target, why):
        self.rows.append(dict(measure=measure, value="not run", n=0,
                              target=target, met="—", notes=why, load="",
                              values=[]))

    def markdown(self):
        lines = ["| measure | median (min–max) | n | target | met | notes | load |",
                 "|---|---|---:|---|---|---|---|"]
        for r in self.rows:
            lines.append(f"| {r['measure']} | {r['value']} | {r['n']} | "
                         f"{r['target']} | {r['met']} | {r['notes']} | {r['load']} |")
        return "\n".join(lines)

    def commands_markdown(self):
        """Every command's own wall, CPU and peak RSS, per group of rounds."""
        lines = ["| rounds | command | n | wall (s) | CPU (s) | peak RSS (MiB) | load |",
                 "|---|---|---:|---|---|---|---|"]
        for group, r in self.rounds.items():
            for name in r.order:
                rss = r.values(name, "rss")
                rss_text = fmt_s(rss, 1, 2**-20) if min(rss) > 0 else "—"
                lines.append(f"| {group} | {name} | {len(rss)} | "
                             f"{fmt_s(r.values(name), 3)} | "
                             f"{fmt_s(r.values(name, 'cpu'), 3)} | {rss_text} | "
                             f"{r.load()} |")
        return "\n".join(lines)

    def json(self):
        return dict(rows=self.rows, rounds={
            g: dict(load_before=r.load_before, load_after=r.load_after,
                    samples={n: [dict(dataclasses.asdict(s), stdout=None)
                                 for s in v] for n, v in r.samples.items()})
            for g, r in self.rounds.items()})


def fmt_s(values, digits, scale=1.0):
    med, lo, hi, _ = spread([v * scale for v in values])
    return f"{med:.{digits}f} ({lo:.{digits}f}–{hi:.{digits}f})"


def goals(n):
    return f"{int(n) // 1000}k" if int(n) < 1000000 else f"{int(n) // 1000000}M"


class Bench:
    """The binaries, the plans and the scratch directory of one run."""

    def __init__(self, args):
        self.bin = os.path.join(args.build, "cli", "biimaps")
        self.xsdcheck = os.path.join(args.build, "tools", "xsdcheck")
        self.xsd = "schema/biimaps.xsd"
        self.big, self.huge = ("10000", "100000") if args.quick else ("100000", "1000000")
        self.plan = {n: os.path.join(args.out, "plans", f"plan-{n}.xml")
                     for n in ("1000", "10000", self.big, self.huge)}
        self.scratch = tempfile.mkdtemp(prefix="bench-targets-")

    def lint(self, f):
        return [self.bin, "lint", f]

    def xmllint(self, f):
        return ["xmllint", "--noout", "--schema", self.xsd, f]

    def bpl(self, n, tag=""):
        return os.path.join(self.scratch, f"plan-{n}{tag}.bpl")

    def compile(self, n, tag="", extra=()):
        return [self.bin, "compile", self.plan[n], *extra, "-o", self.bpl(n, tag)]

    def decompile(self, n):
        return [self.bin, "decompile", self.bpl(n), "-o",
                os.path.join(self.scratch, f"back-{n}.xml")]


def quietly(argv):
    """Runs a preparation step; its output is not what is measured."""
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)


def against_yardsticks(b, t, rounds):
    """lint at 100k against xmllint and against xerces' validating parse
    alone, all three in the same rounds."""
    f = b.plan[b.big]
    r = paired([("lint", b.lint(f)), ("xmllint", b.xmllint(f)),
                ("xsdcheck", [b.xsdcheck, "--no-content-handler", b.xsd, f])],
               rounds, warmup=1)
    t.rounds[f"{goals(b.big)}: lint, xmllint, xsdcheck"] = r
    t.add(f"lint {goals(b.big)} / `xmllint --noout --schema`, wall",
          r.ratios("lint", "xmllint"), "≤ 0.40", 0.40,
          f"CPU {fmt_s(r.ratios('lint', 'xmllint', 'cpu'), 2)}", r.load())
    t.add(f"lint {goals(b.big)} / xerces validating parse alone "
          "(`xsdcheck --no-content-handler`), wall",
          r.ratios("lint", "xsdcheck"), "≤ 1.10", 1.10,
          f"CPU {fmt_s(r.ratios('lint', 'xsdcheck', 'cpu'), 2)}", r.load())


def growth(b, t, rounds):
    """Peak RSS at 1M and growth 100k -> 1M, from the same rounds: each
    command at both sizes, GNU time around every run."""
    quietly(b.compile(b.big))
    quietly(b.compile(b.huge))
    commands = []
    for n in (b.huge, b.big):
        commands += [(f"lint {goals(n)}", b.lint(b.plan[n])),
                     (f"compile {goals(n)}", b.compile(n, "-out")),
                     (f"decompile {goals(n)}", b.decompile(n))]
    r = paired(commands, rounds, rss=True)
    t.rounds[f"{goals(b.big)} and {goals(b.huge)}: lint, compile, decompile"] = r
    size = os.path.getsize(b.plan[b.huge])
    for cmd in ("lint", "compile"):
        t.add(f"peak RSS / file size, {cmd} {goals(b.huge)}",
              [v / size for v in r.values(f"{cmd} {goals(b.huge)}", "rss")],
              "≤ 2.5", 2.5, f"file {size / 2**20:.0f} MiB", r.load())
    for cmd in ("lint", "compile", "decompile"):
        for what, label in (("wall", "wall"), ("cpu", "CPU")):
            t.add(f"growth {goals(b.big)} → {goals(b.huge)}, {cmd}, {label}",
                  r.ratios(f"{cmd} {goals(b.huge)}", f"{cmd} {goals(b.big)}", what),
                  "≤ 10.5", 10.5, "", r.load(), digits=1)


def compressed_size(tool, path):
    return len(subprocess.run(tool + ["-c", path], check=True,
                              stdout=subprocess.PIPE).stdout)


def sizes(b, t):
    before = loadavg()[0]
    quietly(b.compile(b.big))
    quietly(b.compile(b.big, "-stripped", ["--strip-names"]))
    full = os.path.getsize(b.bpl(b.big))
    stripped = os.path.getsize(b.bpl(b.big, "-stripped"))
    f = b.plan[b.big]
    xz = compressed_size(["xz", "-9"], f)
    gz = compressed_size(["gzip", "-9"], f)
    zst = compressed_size(["zstd", "-19", "-q"], f)
    load = f"{before:.1f}–{loadavg()[0]:.1f}"
    t.add(f"stripped `.bpl` / `xz -9` of the XML, {goals(b.big)}", [stripped / xz],
          "≤ 0.5", 0.5, f"{stripped:,} / {xz:,} bytes; / gzip -9 {stripped / gz:.2f}, "
          f"/ zstd -19 {stripped / zst:.2f}", load)
    t.add(f"full `.bpl` / `xz -9` of the XML, {goals(b.big)}", [full / xz],
          "≤ 1.0", 1.0, f"{full:,} / {xz:,} bytes; / gzip -9 {full / gz:.2f}, "
          f"/ zstd -19 {full / zst:.2f}", load)


def render(b, t, runs):
    svg = os.path.join(b.scratch, "plan.svg")
    r = paired([("render -T svg 10k", [b.bin, "render", b.plan["10000"], "-T",
                                       "svg", "-o", svg])], runs, rss=True)
    t.rounds["10k: render -T svg"] = r
    t.add("`render -T svg`, 10k goals, wall (s)", r.values("render -T svg 10k"),
          "≤ 5 s", 5.0,
          f"CPU {fmt_s(r.values('render -T svg 10k', 'cpu'), 2)} s, peak RSS "
          f"{fmt_s(r.values('render -T svg 10k', 'rss'), 0, 2**-20)} MiB", r.load())


def simulated_hours(sample):
    return json.loads(sample.stdout)["time_s"] / 3600.0


def sim(b, t, rounds, hours):
    """Wall per simulated hour of the 10k-goal plan over the 1k-goal plan
    (scripts/sim_scaling.py's runs), paired round by round: each run as a
    whole process (load and start-up included), and the marginal hour
    between the shortest and the longest run, which leaves out what a run
    costs before its first step. All runs of one round are in one pairing,
    so the difference is taken within a round."""
    plans = {n: b.plan[n] for n in ("1000", "10000")}
    commands = []
    for h in hours:
        commands += [(f"{name}/{h:g}h", argv) for name, argv in
                     sim_commands([("sim", b.bin)], plans, int(3600 * h))]
    r = paired(commands, rounds, warmup=1, keep_stdout=True, ok=(0, 1))
    t.rounds["1k and 10k: sim " + ", ".join(f"{h:g} h" for h in hours)] = r
    for h in hours:
        big, small = r.samples[f"sim@10000/{h:g}h"], r.samples[f"sim@1000/{h:g}h"]
        ratios = [(x.wall / simulated_hours(x)) / (y.wall / simulated_hours(y))
                  for x, y in zip(big, small)]
        cpu = [(x.cpu / simulated_hours(x)) / (y.cpu / simulated_hours(y))
               for x, y in zip(big, small)]
        t.add(f"sim wall per simulated hour, 10k / 1k goals, `--max-time` {h:g} h, "
              "whole process", ratios, "≤ 3", 3.0,
              f"CPU {fmt_s(cpu, 2)}; 10k simulated {simulated_hours(big[0]):.2f} h, "
              f"1k {simulated_hours(small[0]):.2f} h", r.load())
    if len(hours) < 2:
        return
    lo, hi = f"{min(hours):g}h", f"{max(hours):g}h"

    def marginal(size, what):
        # Seconds per simulated hour between the two runs of one round.
        return [(getattr(x, what) - getattr(y, what)) /
                (simulated_hours(x) - simulated_hours(y))
                for x, y in zip(r.samples[f"sim@{size}/{hi}"],
                                r.samples[f"sim@{size}/{lo}"])]
    wall = [x / y for x, y in zip(marginal("10000", "wall"), marginal("1000", "wall"))]
    cpu = [x / y for x, y in zip(marginal("10000", "cpu"), marginal("1000", "cpu"))]
    t.add(f"sim wall per simulated hour, 10k / 1k goals, marginal hour "
          f"({min(hours):g} h → {max(hours):g} h)", wall, "≤ 3", 3.0,
          f"CPU {fmt_s(cpu, 2)}; 10k {fmt_s(marginal('10000', 'wall'), 3)} s/h, "
          f"1k {fmt_s(marginal('1000', 'wall'), 3)} s/h", r.load())


def startup(b, t, rounds):
    small = "plans/loch-earn.xml"
    r = paired([("lint loch-earn", b.lint(small)),
                ("lint --no-deep loch-earn", [b.bin, "lint", "--no-deep", small]),
                ("xmllint loch-earn", b.xmllint(small))], rounds, warmup=3)
    t.rounds["loch-earn: lint, xmllint"] = r
    t.add("lint of `plans/loch-earn.xml` / xmllint (start-up), wall",
          r.ratios("lint loch-earn", "xmllint loch-earn"), "≤ 1.5", 1.5,
          f"CPU {fmt_s(r.ratios('lint loch-earn', 'xmllint loch-earn', 'cpu'), 2)}; "
          "`--no-deep`: wall "
          f"{fmt_s(r.ratios('lint --no-deep loch-earn', 'xmllint loch-earn'), 2)}",
          r.load())


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build/bench")
    parser.add_argument("--out", default="out/bench")
    parser.add_argument("--rounds", type=int, default=5,
                        help="paired rounds at 100k and below")
    parser.add_argument("--big-rounds", type=int, default=3,
                        help="paired rounds of the 1M rows")
    parser.add_argument("--startup-rounds", type=int, default=30)
    parser.add_argument("--sim-hours", default="1,6",
                        help="simulated hours of the sim rows")
    parser.add_argument("--no-1m", action="store_true",
                        help="leave out the peak RSS and growth rows (1M goals)")
    parser.add_argument("--quick", action="store_true",
                        help="10k in place of 100k and 100k in place of 1M, "
                        "3 rounds: a smoke test of the script")
    args = parser.parse_args()
    if args.quick:
        args.rounds = args.big_rounds = 3
        args.startup_rounds = 5
    b = Bench(args)
    for n, path in b.plan.items():
        if not os.path.exists(path) and not (args.no_1m and n == b.huge):
            sys.exit(f"bench_targets: {path} is missing (scripts/bench.sh makes it)")
    t = Table()
    against_yardsticks(b, t, args.rounds)
    if args.no_1m:
        t.skip(f"peak RSS / file size and growth {goals(b.big)} → {goals(b.huge)}",
               "≤ 2.5; ≤ 10.5", "--no-1m")
    else:
        growth(b, t, args.big_rounds)
    sizes(b, t)
    render(b, t, 1 if args.quick else 3)
    sim(b, t, args.rounds, [float(h) for h in args.sim_hours.split(",")])
    startup(b, t, args.startup_rounds)
    with open(os.path.join(args.out, "targets.json"), "w") as f:
        json.dump(t.json(), f, indent=1)
    with open(os.path.join(args.out, "targets.md"), "w") as f:
        f.write("## Targets (ratios: median (min–max) of the per-round ratios)\n\n")
        f.write(t.markdown() + "\n\n")
        f.write("## The runs behind it (each command's own figures)\n\n")
        f.write(t.commands_markdown() + "\n")
    print(f"bench_targets: table in {args.out}/targets.md", file=sys.stderr)


if __name__ == "__main__":
    main()
