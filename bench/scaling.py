#!/usr/bin/env python3
"""Scaling of `quadwalk run` with the number of trials and of workers (issue 7), by
`/usr/bin/time -v`, for docs/performance.md.

    /usr/bin/python3 bench/scaling.py [--build build-bench] [--study config/study.yaml]
                                      [--sizes 35,350,3500] [--pairs 3] [--work /tmp/qw_scaling]

For each size N (the study's own size included) the study is replicated to N trials
(scripts/replicate_study.py: folders of symbolic links, so every trial is read, hashed and parsed
as usual), then `-j 1` and `-j 2`
runs alternate --pairs times, each into an empty output folder with figures off, so that a
change of the shared host's load hits both of a pair. Prints every run's wall time and peak
memory (maximum resident set size of the batch and its workers, the largest of one process),
each pair's ratio -j 1 / -j 2, the medians, and the wall time per trial against the first
size's.
"""

import argparse
import hashlib
import os
import re
import shutil
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

ap = argparse.ArgumentParser()
ap.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
ap.add_argument("--study", default=os.path.join(ROOT, "config", "study.yaml"))
ap.add_argument("--sizes", default="35,350,3500")
ap.add_argument("--pairs", type=int, default=3)
ap.add_argument("--work", default="/tmp/qw_scaling")
args = ap.parse_args()
QW = os.path.join(args.build, "quadwalk")


def timed_run(study, jobs, out):
    shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run(["/usr/bin/time", "-v", QW, "run", study, "-o", out, "-j", str(jobs), "-q",
                        "--no-figures"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("quadwalk run failed (%d):\n%s" % (r.returncode, r.stderr[-2000:]))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (?:(\d+):)?(\d+):([\d.]+)",
                     r.stderr)
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr)
    h, m, s = wall.groups()
    return (int(h or 0) * 3600 + int(m) * 60 + float(s)), int(rss.group(1)) / 1024.0


with open("/proc/loadavg") as f:
    load = " ".join(f.read().split()[:3])
print("scaling: %s, sizes %s, %d alternating -j 1 / -j 2 pairs, load %s" %
      (args.study, args.sizes, args.pairs, load))
first_per_trial = None
for n in [int(x) for x in args.sizes.split(",")]:
    # Every size, the study's own included, is a replica: the same kind of input folders for
    # all sizes, whatever study is given (one replica per study and size, kept for re-runs).
    key = hashlib.sha1(os.path.abspath(args.study).encode()).hexdigest()[:8]
    rep = os.path.join(args.work, "rep%d_%s" % (n, key))
    if not os.path.exists(os.path.join(rep, "study.yaml")):
        subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "replicate_study.py"),
                        args.study, str(n), rep], check=True, stdout=subprocess.DEVNULL)
    study = os.path.join(rep, "study.yaml")
    out = os.path.join(args.work, "out")
    runs = {1: [], 2: []}
    for _ in range(args.pairs):
        for j in (1, 2):
            runs[j].append(timed_run(study, j, out))
    ratios = [a[0] / b[0] for a, b in zip(runs[1], runs[2])]
    w1 = statistics.median(w for w, _ in runs[1])
    w2 = statistics.median(w for w, _ in runs[2])
    per_trial = w2 / n
    if first_per_trial is None:
        first_per_trial = per_trial
    print("%5d trials  -j 1 %s s  -j 2 %s s  pairs %s  median %.2fx  per trial (-j 2) %.2f ms "
          "(%.2f of the first size)  max RSS -j 1 %.1f MB, -j 2 %.1f MB" %
          (n, "/".join("%.2f" % w for w, _ in runs[1]), "/".join("%.2f" % w for w, _ in runs[2]),
           "/".join("%.2f" % r for r in ratios), statistics.median(ratios), 1e3 * per_trial,
           per_trial / first_per_trial, max(m for _, m in runs[1]), max(m for _, m in runs[2])),
          flush=True)
shutil.rmtree(os.path.join(args.work, "out"), ignore_errors=True)
