#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The performance targets table of docs/performance.md, measured in one run.

scripts/bench.sh calls this after it has built the binaries and generated
the plans; it can also be run alone:

  python3 scripts/bench_targets.py --build build/bench --out out/bench \
      [--pairs K] [--quick]

How each row is measured (docs/performance.md, "How the figures are
taken"):
  - A comparison is a paired A/B ratio: one pair is one hyperfine call that
    times A and B back to back (the order alternating between pairs), so
    both sides of a ratio see the same machine state; the row gives the
    median of the K pair ratios with their min-max.
  - An absolute time is the median with its min-max over the runs.
  - Peak memory comes from GNU time (%M), a median over the runs.
  - Sizes are exact: the same input gives the same bytes.
  - The load average is read before and after each row and printed with it.
Writes OUT/targets.md and OUT/targets.json.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile


def load():
    with open("/proc/loadavg") as f:
        return float(f.read().split()[0])


def spread(values, fmt="{:.2f}"):
    """'median (min-max)' of values."""
    med = statistics.median(values)
    return (fmt.format(med) + " (" + fmt.format(min(values)) + "–" +
            fmt.format(max(values)) + ")")


def hyperfine(commands, runs, warmup):
    """Times each (label, argv) `runs` times with hyperfine; returns
    {label: {times, wall: their median, cpu: mean user+sys}}."""
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        argv = ["hyperfine", "-N", "--style", "none", "--runs", str(runs),
                "--warmup", str(warmup), "--export-json", out.name]
        for label, cmd in commands:
            argv += ["-n", label, " ".join(cmd)]
        subprocess.run(argv, check=True, stdout=subprocess.DEVNULL)
        with open(out.name) as f:
            results = json.load(f)["results"]
    return {r["command"]: dict(times=r["times"], wall=statistics.median(r["times"]),
                               cpu=r["user"] + r["system"])
            for r in results}


def paired(a, b, pairs, runs=1, warmup=0):
    """K pair ratios a/b (wall and CPU); a and b are (label, argv)."""
    wall, cpu, a_wall, b_wall = [], [], [], []
    for k in range(pairs):
        order = [a, b] if k % 2 == 0 else [b, a]
        t = hyperfine(order, runs, warmup)
        wall.append(t[a[0]]["wall"] / t[b[0]]["wall"])
        cpu.append(t[a[0]]["cpu"] / t[b[0]]["cpu"])
        a_wall.append(t[a[0]]["wall"])
        b_wall.append(t[b[0]]["wall"])
    return dict(wall=wall, cpu=cpu, a=a_wall, b=b_wall)


def peak_rss(cmd, runs):
    """Median peak RSS in bytes over runs (GNU time %M is in KiB)."""
    values = []
    for _ in range(runs):
        with tempfile.NamedTemporaryFile(mode="r", suffix=".txt") as out:
            subprocess.run(["/usr/bin/time", "-o", out.name, "-f", "%M"] + cmd,
                           check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
            values.append(int(out.read().split()[-1]) * 1024)
    return values


def compressed_size(tool, path):
    data = subprocess.run(tool + ["-c", path], check=True,
                          stdout=subprocess.PIPE).stdout
    return len(data)


class Table:
    def __init__(self):
        self.rows = []

    def add(self, measure, value, target, how, before, after, raw):
        self.rows.append(dict(measure=measure, value=value, target=target,
                              how=how, load=f"{before:.1f}–{after:.1f}",
                              raw=raw))
        print(f"bench_targets: {measure}: {value} (load {before:.1f}–{after:.1f})",
              file=sys.stderr)

    def markdown(self):
        lines = ["| measure | this run | target | how | load |",
                 "|---|---|---|---|---|"]
        for r in self.rows:
            lines.append(f"| {r['measure']} | {r['value']} | {r['target']} | "
                         f"{r['how']} | {r['load']} |")
        return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--build", default="build/bench")
    parser.add_argument("--out", default="out/bench")
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--quick", action="store_true",
                        help="10k in place of 100k and 100k in place of 1M, "
                        "3 pairs: a smoke test of the script")
    args = parser.parse_args()

    bin_ = os.path.join(args.build, "cli", "biimaps")
    xsdcheck = os.path.join(args.build, "tools", "xsdcheck")
    xsd = "schema/biimaps.xsd"
    plans = os.path.join(args.out, "plans")
    big, huge = ("10000", "100000") if args.quick else ("100000", "1000000")
    pairs = 3 if args.quick else args.pairs
    plan = {n: os.path.join(plans, f"plan-{n}.xml")
            for n in ("1000", "10000", big, huge)}
    for path in plan.values():
        if not os.path.exists(path):
            sys.exit(f"bench_targets: {path} is missing (scripts/bench.sh makes it)")
    lint = lambda f: [bin_, "lint", "--no-deep", f]
    xmllint = lambda f: ["xmllint", "--noout", "--schema", xsd, f]
    scratch = tempfile.mkdtemp(prefix="bench-targets-")
    bpl = lambda n, tag="": os.path.join(scratch, f"plan-{n}{tag}.bpl")
    table = Table()

    # 1. lint against xmllint, at 100k goals.
    before = load()
    r = paired(("lint", lint(plan[big])), ("xmllint", xmllint(plan[big])), pairs)
    table.add(f"lint {int(big):,} goals / `xmllint --noout --schema`",
              spread(r["wall"]), "≤ 0.40", f"wall, {pairs} pairs",
              before, load(), r)

    # 2. lint against xerces' validating parse alone.
    before = load()
    r = paired(("lint", lint(plan[big])),
               ("xsdcheck", [xsdcheck, xsd, plan[big]]), pairs)
    table.add(f"lint {int(big):,} / xerces validating parse alone (tools/xsdcheck)",
              spread(r["wall"]), "≤ 1.10", f"wall, {pairs} pairs", before, load(), r)

    # 3. Peak memory over file size at the largest size.
    for label, cmd in (("lint", lint(plan[huge])),
                       ("compile", [bin_, "compile", plan[huge], "-o", bpl(huge, "-rss")])):
        before = load()
        size = os.path.getsize(plan[huge])
        rss = peak_rss(cmd, 3)
        ratios = [v / size for v in rss]
        table.add(f"peak RSS / file size, {label} at {int(huge):,} goals",
                  spread(ratios), "≤ 2.5", "GNU time %M, 3 runs", before,
                  load(), ratios)

    # 4. Growth from big to huge, wall and CPU, per command.
    subprocess.run([bin_, "compile", plan[big], "-o", bpl(big)], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run([bin_, "compile", plan[huge], "-o", bpl(huge)], check=True,
                   stdout=subprocess.DEVNULL)
    growth = {
        "lint": lambda n: lint(plan[n]),
        "compile": lambda n: [bin_, "compile", plan[n], "-o", bpl(n, "-out")],
        "decompile": lambda n: [bin_, "decompile", bpl(n), "-o",
                                os.path.join(scratch, f"back-{n}.xml")],
    }
    for label, cmd in growth.items():
        before = load()
        r = paired((huge, cmd(huge)), (big, cmd(big)), max(3, pairs - 2))
        table.add(f"growth {int(big):,} → {int(huge):,} goals, {label}",
                  f"wall {spread(r['wall'], '{:.1f}')}, CPU {spread(r['cpu'], '{:.1f}')}",
                  "≤ 10.5 each", f"{len(r['wall'])} pairs", before, load(), r)

    # 5. Binary size against the general-purpose compressors, at 100k.
    before = load()
    subprocess.run([bin_, "compile", plan[big], "--strip-names", "-o",
                    bpl(big, "-stripped")], check=True, stdout=subprocess.DEVNULL)
    full = os.path.getsize(bpl(big))
    stripped = os.path.getsize(bpl(big, "-stripped"))
    xz = compressed_size(["xz", "-9"], plan[big])
    gz = compressed_size(["gzip", "-9"], plan[big])
    zst = compressed_size(["zstd", "-19", "-q"], plan[big])
    sizes = dict(full=full, stripped=stripped, xz=xz, gzip=gz, zstd=zst)
    table.add(f"stripped `.bpl` / `xz -9` of the XML, {int(big):,} goals",
              f"{stripped / xz:.2f} (full {full / xz:.2f}; vs gzip -9 "
              f"{stripped / gz:.2f} / {full / gz:.2f}; vs zstd -19 "
              f"{stripped / zst:.2f} / {full / zst:.2f})",
              "≤ 0.5 stripped, ≤ 1.0 full", "exact sizes", before, load(), sizes)

    # 6. render -T svg at 10k goals.
    before = load()
    svg = os.path.join(scratch, "plan.svg")
    render = [bin_, "render", plan["10000"], "-T", "svg", "-o", svg]
    render_runs = 1 if args.quick else 3
    times = hyperfine([("render", render)], render_runs, 0)["render"]["times"]
    rss = peak_rss(render, 1)
    table.add("`render -T svg`, 10k goals",
              f"{spread(times)} s, {rss[0] / 2**20:.0f} MiB",
              "≤ 5 s", f"{render_runs} runs; GNU time once", before, load(),
              dict(times=times, rss=rss[0]))

    # 7. Simulation: wall time per simulated hour, 10k against 1k goals.
    before = load()
    sim = lambda n: [bin_, "sim", plan[n], "--format", "json", "--seed", "1"]
    hours = {}
    for n in ("10000", "1000"):
        out = subprocess.run(sim(n), check=True, stdout=subprocess.PIPE).stdout
        hours[n] = json.loads(out)["time_s"] / 3600.0
    r = paired(("10000", sim("10000")), ("1000", sim("1000")), max(3, pairs - 2))
    per_hour = [w * hours["1000"] / hours["10000"] for w in r["wall"]]
    table.add("sim wall time per simulated hour, 10k-goal / 1k-goal plan",
              spread(per_hour, "{:.1f}"), "≤ 3", f"{len(per_hour)} pairs",
              before, load(), dict(r, hours=hours))

    # 8. A small plan: start-up dominates.
    before = load()
    small = "plans/loch-earn.xml"
    r = paired(("lint", lint(small)), ("xmllint", xmllint(small)), pairs,
               runs=10, warmup=2)
    table.add("lint of `plans/loch-earn.xml` / xmllint", spread(r["wall"]), "≤ 1.5",
              f"wall, {pairs} pairs of 10 runs", before, load(), r)

    with open(os.path.join(args.out, "targets.json"), "w") as f:
        json.dump(table.rows, f, indent=1)
    with open(os.path.join(args.out, "targets.md"), "w") as f:
        f.write("## Targets (paired ratios: median (min–max) of the pairs)\n\n")
        f.write(table.markdown() + "\n")
    print(f"bench_targets: table in {args.out}/targets.md", file=sys.stderr)


if __name__ == "__main__":
    main()
