#!/usr/bin/env python3
"""A re-run of an up-to-date study, figures included, against a first run (docs/batch.md).

    python3 bench/study_rerun.py [--quadwalk build/quadwalk] [--against OTHER/quadwalk]
                                 [--study config/study.yaml] [--repeat 5] [--jobs 2]

For each repetition, in a fresh temporary OUT:
  first    `quadwalk run STUDY -o OUT`: every trial and every summary and figure;
  rerun    the same command again: everything up to date;
  summary  the same after deleting OUT/summary/: trials up to date, every study stage rebuilt.
With --against (e.g. a build of the commit before the study stages), each repetition runs the
same three with that binary too, alternating, so a change of the host's load affects both.
Prints the median and minimum wall time of each, and the gnuplot calls each made (gnuplot is
reached through a logging wrapper put first on PATH). Fails (exit 1) when a re-run calls
gnuplot or rebuilds a study stage; not checked for a quadwalk older than the study stages
(`--quadwalk` pointing at a build of an earlier commit, to compare). Needs gnuplot for the
figures; without it the figure stages fail and are retried on every run, which it reports.
"""

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

ap = argparse.ArgumentParser()
ap.add_argument("--quadwalk", default=os.path.join(ROOT, "build", "quadwalk"))
ap.add_argument("--against", help="a second quadwalk binary, timed alternately")
ap.add_argument("--study", default=os.path.join(ROOT, "config", "study.yaml"))
ap.add_argument("--repeat", type=int, default=5)
ap.add_argument("--jobs", type=int, default=2)
args = ap.parse_args()

real_gnuplot = shutil.which("gnuplot")
work = tempfile.mkdtemp(prefix="quadwalk_bench_rerun_")
try:
    bindir = os.path.join(work, "bin")
    os.makedirs(bindir)
    calls = os.path.join(work, "gnuplot_calls.txt")
    with open(os.path.join(bindir, "gnuplot"), "w") as f:
        f.write("#!/bin/sh\necho \"$*\" >> '%s'\n" % calls)
        f.write("exec '%s' \"$@\"\n" % real_gnuplot if real_gnuplot else "exit 127\n")
    os.chmod(os.path.join(bindir, "gnuplot"), 0o755)
    env = dict(os.environ, PATH=bindir + os.pathsep + os.environ.get("PATH", ""))

    def timed(quadwalk, out):
        open(calls, "w").close()
        cmd = [quadwalk, "run", args.study, "-o", out, "-j", str(args.jobs), "-v"]
        t0 = time.perf_counter()
        p = subprocess.run(cmd, env=env, capture_output=True, text=True)
        dt = time.perf_counter() - t0
        if p.returncode != 0:
            sys.exit("quadwalk failed (%d):\n%s" % (p.returncode, p.stderr))
        line = next((l for l in p.stderr.splitlines() if "summaries: rebuilt" in l), "?")
        with open(calls) as f:
            n = sum(1 for _ in f)
        return dt, n, line

    binaries = [args.quadwalk] + ([args.against] if args.against else [])
    modes = ("first", "rerun", "summary")
    times = {(b, m): [] for b in binaries for m in modes}
    gp = {}
    lines = {}
    for i in range(args.repeat):
        for b in binaries:
            out = os.path.join(work, "out%d" % i)
            for mode in modes:
                if mode == "summary":
                    shutil.rmtree(os.path.join(out, "summary"))
                dt, n, line = timed(b, out)
                times[(b, mode)].append(dt)
                gp[(b, mode)] = n
                lines[(b, mode)] = line
            shutil.rmtree(out)

    print("quadwalk run %s -o OUT -j %d (%d repetitions; wall time in s)"
          % (os.path.relpath(args.study, ROOT), args.jobs, args.repeat))
    for b in binaries:
        print(b)
        for mode, what in (("first", "first run (fresh OUT)"),
                           ("rerun", "re-run, everything up to date"),
                           ("summary", "OUT/summary/ deleted, trials up to date")):
            print("  %-42s median %.3f  min %.3f  gnuplot calls %d" % (
                what, statistics.median(times[(b, mode)]), min(times[(b, mode)]),
                gp[(b, mode)]))
            if lines[(b, mode)] != "?":
                print("      %s" % lines[(b, mode)])
    # A quadwalk before the study stages (to compare with) prints no "summaries:" line.
    b = args.quadwalk
    if lines[(b, "first")] != "?" and (gp[(b, "rerun")] != 0 or
                                        "rebuilt -;" not in lines[(b, "rerun")]):
        sys.exit("the up-to-date re-run rebuilt something")
finally:
    shutil.rmtree(work, ignore_errors=True)
