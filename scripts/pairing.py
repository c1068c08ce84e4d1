# SPDX-License-Identifier: Apache-2.0
"""The one pairing core of the benchmark runners (docs/performance.md,
"How the figures are taken").

The machine is shared and its speed moves from one minute to the next, so
commands that are compared are run in the same rounds, their order
alternating (A B, B A, A B, ...), and compared round by round.

  run(argv, rss)      one whole process: wall time (perf_counter around
                      fork and wait), user and system CPU (the child's
                      rusage from wait4, what GNU time prints as %U and
                      %S, to the microsecond); with rss, its peak RSS
                      from GNU time (/usr/bin/time -f %M)
  paired(commands, rounds, warmup)
                      every command once per round, the order reversed
                      every other round; /proc/loadavg before and after
  Rounds.ratios(a, b) the per-round ratios a / b (wall or CPU)
  spread(values)      median, min, max, n; fmt() prints "m (lo–hi)"

Used by scripts/bench_targets.py, scripts/paired_commands.py and
scripts/sim_scaling.py.
"""
import os
import statistics
import subprocess
import tempfile
import time
from dataclasses import dataclass, field


def loadavg():
    """The 1-, 5- and 15-minute load averages."""
    with open("/proc/loadavg") as f:
        return tuple(float(v) for v in f.read().split()[:3])


@dataclass
class Sample:
    """One whole process: seconds of wall, user and system time, peak RSS
    in bytes (0 when not measured), and its stdout when it was kept."""
    wall: float
    user: float
    sys: float
    rss: int
    stdout: bytes = b""

    @property
    def cpu(self):
        return self.user + self.sys


def run(argv, keep_stdout=False, ok=(0,), rss=False):
    """Runs argv to its end; its stderr is dropped. An exit status outside
    `ok` is an error: a benchmark of a failing command measures nothing.

    Peak RSS is taken by GNU time because wait4's ru_maxrss of a child
    forked from this process keeps the interpreter's resident size from
    before the exec (15 MiB here); GNU time's own child starts small. The
    wrapper adds about a millisecond of wall and CPU to every run, which
    matters only for start-up comparisons: those run with rss=False."""
    out = subprocess.PIPE if keep_stdout else subprocess.DEVNULL
    rss_file = None
    if rss:
        rss_file = tempfile.NamedTemporaryFile(mode="r", suffix=".rss")
        argv = ["/usr/bin/time", "-f", "%M", "-o", rss_file.name] + list(argv)
    start = time.perf_counter()
    child = subprocess.Popen(argv, stdout=out, stderr=subprocess.DEVNULL)
    stdout = child.stdout.read() if keep_stdout else b""
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - start
    child.returncode = os.waitstatus_to_exitcode(status)
    if keep_stdout:
        child.stdout.close()
    if child.returncode not in ok:
        raise RuntimeError(f"{' '.join(argv)}: exit {child.returncode}")
    peak = 0
    if rss_file is not None:
        peak = int(rss_file.read().split()[-1]) * 1024  # %M is in KiB
        rss_file.close()
    return Sample(wall, usage.ru_utime, usage.ru_stime, peak, stdout)


@dataclass
class Rounds:
    """The samples of paired(): samples[name][i] is round i's run of name."""
    samples: dict
    load_before: tuple
    load_after: tuple
    order: list = field(default_factory=list)

    def values(self, name, what="wall"):
        return [getattr(s, what) for s in self.samples[name]]

    def ratios(self, a, b, what="wall"):
        """Round i's a over round i's b."""
        return [getattr(x, what) / getattr(y, what)
                for x, y in zip(self.samples[a], self.samples[b])
                if getattr(y, what) > 0]

    def load(self):
        """'before–after' of the 1-minute load average."""
        return f"{self.load_before[0]:.1f}–{self.load_after[0]:.1f}"


def paired(commands, rounds, warmup=0, keep_stdout=False, ok=(0,),
           rss=False):
    """Runs every (name, argv) of commands once per round for warmup +
    rounds rounds, in the given order in even rounds and reversed in odd
    ones, so that each side of a comparison runs first as often as
    second; the warm-up rounds are dropped."""
    before = loadavg()
    samples = {name: [] for name, _ in commands}
    for r in range(warmup + rounds):
        order = commands if r % 2 == 0 else list(reversed(commands))
        for name, argv in order:
            sample = run(argv, keep_stdout, ok, rss)
            if r >= warmup:
                samples[name].append(sample)
    return Rounds(samples, before, loadavg(), [name for name, _ in commands])


def spread(values):
    """(median, min, max, n) of values."""
    return statistics.median(values), min(values), max(values), len(values)


def fmt(values, digits=2, scale=1.0):
    """'median (min–max)' of values, each times scale."""
    med, lo, hi, _ = spread([v * scale for v in values])
    return f"{med:.{digits}f} ({lo:.{digits}f}–{hi:.{digits}f})"
