#!/usr/bin/env python3
"""quadwalk against the numpy/scipy baseline (bench/baseline.py), side by side in one run.

    /usr/bin/python3 bench/compare.py [--build build-bench] [--study config/study.yaml]
                                       [--repeat 5]

Prints, for each of: the zero-lag filter on 3 x 10^6 samples, one trial's full stage chain
(in process, HDF5 file written), and the whole study end to end (every stage, HDF5 files,
summaries; figures timed apart), the baseline's time, quadwalk's time and their ratio
(baseline / quadwalk). Best-of-N for the kernels, median of N for whole runs (the two sides'
runs alternate, so a change of the host's load affects both); both sides run on the same
trials, on the same machine, in the same invocation. Needs the bench build:
  cmake -S . -B build-bench -DQUADWALK_BUILD_BENCH=ON && cmake --build build-bench -j2 \\
      --target quadwalk bench_kernels

    /usr/bin/python3 bench/compare.py --old OLD/quadwalk --new NEW/quadwalk [--repeat 10]

compares two quadwalk binaries instead (e.g. the last release's build and the current one,
both built the same way): the whole study with -j N and with -j 1 (fresh output folders,
figures off), the whole study with -j N and every figure drawn (the README's main job), a
re-run with every trial up to date (-j N, then -j 1), and, when each binary has a
bench/bench_kernels beside it, one trial's chain in process (BM_TrialChain). The two binaries'
runs alternate (old, new, old, new, ...) so that the shared host's load hits both alike; prints
each side's median, the ratio new / old of the medians with the range of the per-pair ratios,
and whether the two wrote byte-identical summaries. Wall and CPU time (user + system of the
run and its workers) are both given: on a loaded host the CPU time moves less. It counts the
workers a run reaps (wait4), so a binary that leaves its workers unreaped shows less.
"""

import argparse
import json
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

ap = argparse.ArgumentParser()
ap.add_argument("--build", default=os.path.join(ROOT, "build-bench"))
ap.add_argument("--study", default=os.path.join(ROOT, "config", "study.yaml"))
ap.add_argument("--repeat", type=int, default=5)
ap.add_argument("--jobs", type=int, default=2)
ap.add_argument("--old", help="a quadwalk binary to compare --new against (no baseline then)")
ap.add_argument("--new", help="the quadwalk binary measured against --old")
args = ap.parse_args()


def run_quiet(cmd):
    return subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def trial_chain_seconds(bench, repeat):
    """BM_TrialChain's best repetition, in seconds (real time)."""
    out = subprocess.run([bench, "--benchmark_filter=^BM_TrialChain$", "--benchmark_format=json",
                          "--benchmark_repetitions=%d" % repeat,
                          "--benchmark_report_aggregates_only=false"],
                         capture_output=True, text=True, check=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[runs[0]["time_unit"]]
    return min(b["real_time"] for b in runs) * unit


def same_bytes(a, b):
    if not (os.path.isfile(a) and os.path.isfile(b)):
        return None
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def old_vs_new():
    old, new = os.path.abspath(args.old), os.path.abspath(args.new)
    for q in (old, new):
        if not os.access(q, os.X_OK):
            sys.exit("compare.py: %s is not an executable" % q)
    tmp = tempfile.mkdtemp(prefix="quadwalk_compare_")
    print("compare: old %s, new %s; %s, %d alternating pairs, %d cores, load %s" %
          (old, new, os.path.relpath(args.study, ROOT), args.repeat, os.cpu_count(),
           " ".join("%.2f" % x for x in os.getloadavg())), flush=True)
    verdicts = []

    def line(what, t_old, t_new, note="", verdict=True):
        r = statistics.median(t_new) / statistics.median(t_old)
        pairs = sorted(n / o for o, n in zip(t_old, t_new))
        if verdict:
            verdicts.append((what, r))
        print("%-44s old %8.4f s   new %8.4f s   new/old %5.3f (pairs %.3f-%.3f)  %s" %
              (what, statistics.median(t_old), statistics.median(t_new), r, pairs[0], pairs[-1],
               note), flush=True)

    def children_cpu():
        ru = resource.getrusage(resource.RUSAGE_CHILDREN)
        return ru.ru_utime + ru.ru_stime

    def alternate(make_cmd, fresh, pairs=None):
        """make_cmd(binary, out) -> argv; alternating old/new runs (args.repeat pairs unless
        given). Wall seconds and CPU seconds (user + system, the process and its workers) of
        each run."""
        wall = {old: [], new: []}
        cpu = {old: [], new: []}
        outs = {old: os.path.join(tmp, "old"), new: os.path.join(tmp, "new")}
        for _ in range(pairs or args.repeat):
            for q in (old, new):
                if fresh:
                    shutil.rmtree(outs[q], ignore_errors=True)
                c0 = children_cpu()
                t0 = time.perf_counter()
                run_quiet(make_cmd(q, outs[q]))
                wall[q].append(time.perf_counter() - t0)
                cpu[q].append(children_cpu() - c0)
        return wall[old], wall[new], cpu[old], cpu[new], outs

    def both(what, measured):
        w_old, w_new, c_old, c_new, outs = measured
        line(what + ", wall", w_old, w_new)
        # Not in the verdict: a binary that leaves its workers unreaped shows only part of its CPU.
        line(what + ", CPU", c_old, c_new, "(user + system of the run and the workers it reaped)",
             verdict=False)
        return outs

    def study(j, figures=False):
        return lambda q, out: [q, "run", args.study, "-o", out, "-j", str(j), "-q"] + (
            [] if figures else ["--no-figures"])

    outs = both("study -j %d, empty output folder" % args.jobs, alternate(study(args.jobs), True))
    identical = {name: same_bytes(os.path.join(outs[old], "summary", name),
                                  os.path.join(outs[new], "summary", name))
                 for name in ("trials.csv", "table1.csv")}
    both("study -j 1, empty output folder", alternate(study(1), True))
    # The README's main job: the same with every figure drawn (gnuplot's own time included, the
    # same on both sides). Fewer pairs: a run takes most of a second.
    full = alternate(study(args.jobs, figures=True), True, max(3, args.repeat // 4))
    both("study -j %d, empty, figures drawn" % args.jobs, full)
    # The outputs of the last -j 1 runs stay: every trial is up to date for these.
    both("study -j %d, every trial up to date" % args.jobs, alternate(study(args.jobs), False))
    # The same in one process: without the workers' start-up (their first-touch page faults).
    both("study -j 1, every trial up to date", alternate(study(1), False))
    benches = [os.path.join(os.path.dirname(q), "bench", "bench_kernels") for q in (old, new)]
    if all(os.access(b, os.X_OK) for b in benches):
        t_old, t_new = [], []
        for _ in range(args.repeat):
            t_old.append(trial_chain_seconds(benches[0], 3))
            t_new.append(trial_chain_seconds(benches[1], 3))
        line("one trial in process (BM_TrialChain)", t_old, t_new, "(best of 3 per side and pair)")
    else:
        print("one trial in process: no bench/bench_kernels beside both binaries, skipped")
    for name, same in identical.items():
        print("summary/%s: %s" % (name, {True: "byte-identical", False: "DIFFERENT",
                                          None: "missing"}[same]))
    what, worst = max(verdicts, key=lambda v: v[1])
    print("slowest wall ratio new/old: %.3f, %s (%s)" %
          (worst, what, "within 15%" if worst <= 1.15 else "MORE than 15% slower"))
    shutil.rmtree(tmp, ignore_errors=True)


if args.old or args.new:
    if not (args.old and args.new):
        sys.exit("compare.py: --old and --new go together")
    old_vs_new()
    sys.exit(0)

import numpy as np  # noqa: E402
from scipy import signal  # noqa: E402

sys.path.insert(0, HERE)
import baseline  # noqa: E402

QW = os.path.join(args.build, "quadwalk")
BENCH = os.path.join(args.build, "bench", "bench_kernels")
tmp = tempfile.mkdtemp(prefix="quadwalk_compare_")
rows = []


def report(what, base_s, qw_s, note=""):
    rows.append((what, base_s, qw_s, note))
    print("%-44s baseline %9.4f s   quadwalk %9.4f s   ratio %7.1fx  %s" %
          (what, base_s, qw_s, base_s / qw_s, note), flush=True)


def best(fn, n):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()
        ts.append(time.perf_counter() - t0)
    return min(ts)


def gbench(name):
    out = subprocess.run([BENCH, "--benchmark_filter=^%s$" % name, "--benchmark_format=json",
                          "--benchmark_repetitions=%d" % args.repeat,
                          "--benchmark_report_aggregates_only=false"],
                         capture_output=True, text=True, check=True).stdout
    runs = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[runs[0]["time_unit"]]
    return min(b["real_time"] for b in runs) * unit, runs


print("compare: %s, %d repeats, quadwalk -j %d, %d cores, load %s" %
      (os.path.relpath(args.study, ROOT), args.repeat, args.jobs, os.cpu_count(),
       " ".join("%.2f" % x for x in os.getloadavg())), flush=True)

# 1. The zero-lag filter, 3 channels x 1e6 samples at 1 kHz, 25 Hz, the default reading.
rng = np.random.default_rng(7)
x = 210.0 + 5.0 * rng.standard_normal((1_000_000, 3))
b, a = baseline.butter_zero_lag(25.0, 1000.0)
t_scipy = best(lambda: signal.filtfilt(b, a, x, axis=0), args.repeat)
t_qw, runs = gbench("BM_ZeroLagFilter/0/real_time")
report("filter: 3 x 1e6 samples (filtfilt vs ZeroLagFilter)", t_scipy, t_qw,
       "(%.0f M samples/s vs %.0f M samples/s)" % (3e6 / t_scipy / 1e6, 3e6 / t_qw / 1e6))

# 2. One trial's whole chain, in process, HDF5 file written.
jobs = baseline.study_trials(args.study)
dog, trial = jobs[0]
t_base1 = best(lambda: baseline.process_trial(dog, trial, os.path.join(tmp, "one")), args.repeat)
t_qw1, _ = gbench("BM_TrialChain")
report("one trial, all stages + HDF5 (in process)", t_base1, t_qw1,
       "(%s)" % os.path.basename(trial))


# 3. The whole study end to end. The two commands alternate (baseline, quadwalk, baseline, ...)
# so that a change of the shared host's load hits both sides alike; each side's median is
# reported, and the range of the per-pair ratios shows how much the host moved them.
def alternating_walls(commands, n):
    ts = [[] for _ in commands]
    for _ in range(n):
        for k, (cmd, out) in enumerate(commands):
            shutil.rmtree(out, ignore_errors=True)
            t0 = time.perf_counter()
            subprocess.run(cmd, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            ts[k].append(time.perf_counter() - t0)
    return ts


py = sys.executable
base_out, qw_out = os.path.join(tmp, "base"), os.path.join(tmp, "qw")
ts_base, ts_qw = alternating_walls(
    [([py, os.path.join(HERE, "baseline.py"), args.study, base_out], base_out),
     ([QW, "run", args.study, "-o", qw_out, "-j", str(args.jobs), "-q", "--no-figures"], qw_out)],
    args.repeat)
t_base_study, t_qw_study = statistics.median(ts_base), statistics.median(ts_qw)
pair_ratios = sorted(b / q for b, q in zip(ts_base, ts_qw))
report("study end to end (%d trials, no figures)" % len(jobs), t_base_study, t_qw_study,
       "(fresh processes, empty output folder; medians of %d alternating pairs, pair ratios "
       "%.1f-%.1fx)" % (args.repeat, pair_ratios[0], pair_ratios[-1]))
t_base_inproc = best(lambda: baseline.run_study(args.study, os.path.join(tmp, "base_in")), 1)
report("study, baseline in process (no interpreter start)", t_base_inproc, t_qw_study, "")

# Figures apart: a re-run with every trial up to date, with and without figures.
ts_fig, ts_nofig = [], []
for _ in range(max(1, args.repeat // 2)):
    for flags, acc in (([], ts_fig), (["--no-figures"], ts_nofig)):
        t0 = time.perf_counter()
        subprocess.run([QW, "run", args.study, "-o", os.path.join(tmp, "qw"), "-q"] + flags,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        acc.append(time.perf_counter() - t0)
print("figures (gnuplot, PNG + SVG of Fig. 3 and Fig. 4): %.3f s on top of the run" %
      (statistics.median(ts_fig) - statistics.median(ts_nofig)))

shutil.rmtree(tmp, ignore_errors=True)
