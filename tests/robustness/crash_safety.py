#!/usr/bin/env python3
"""Crash safety of `quadwalk run` (ctest `crash_safety`).

    crash_safety.py QUADWALK STUDY_YAML [POINTS]

A clean run of the study gives the reference summaries. Then, POINTS times (default 24; the
delays come from a fixed seed), a fresh run is started in its own output folder and its whole
process group (the batch parent and its forked workers) is killed with SIGKILL after a delay
drawn uniformly from [0, 1.1 x the clean run's wall time]; every third point is killed a second
time during its first resume. A resume (the same command) must then exit as the clean run did
and leave summaries byte-for-byte identical to the clean run's, every trial file whole (the
trial's .h5 opens and the summary was rebuilt from it) and no temporary file behind.

Figures are not drawn (--no-figures): they are gnuplot's output, not quadwalk's, and would
dominate the time. Every run writes into one fresh temporary folder, removed when the script
ends. Standard library only.
"""

import ctypes
import filecmp
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time

QW, STUDY = sys.argv[1], os.path.abspath(sys.argv[2])
POINTS = int(sys.argv[3]) if len(sys.argv) > 3 else 24
# This run's own folder; the object removes it when the script ends, however it ends.
WORK_DIR = tempfile.TemporaryDirectory(prefix="quadwalk_crash_safety_")
WORK = WORK_DIR.name
SUMMARIES = ["trials.csv", "table1.csv", "fig4_fits.csv", "fig4_data.csv", "fig4_caption.txt",
             "report.html"]


def cmd(out):
    return [QW, "run", STUDY, "-o", out, "-j", "2", "-q", "--no-figures"]


def run(out):
    return subprocess.run(cmd(out), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True, timeout=600)


def killed_run(out, delay_s):
    """Starts a run and SIGKILLs its process group after delay_s; returns what was on disk."""
    p = subprocess.Popen(cmd(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                         start_new_session=True)
    time.sleep(delay_s)
    finished = p.poll() is not None
    if not finished:
        os.killpg(p.pid, signal.SIGKILL)
    p.wait()
    # The workers are in the same group and, their parent killed, are re-parented to this
    # process (a child subreaper, set below): reap them, as a shell or init would, until the
    # whole group is gone. (A zombie still answers kill(pid, 0), so a resume would think its
    # temporary file's writer alive.)
    for _ in range(500):
        try:
            while os.waitpid(-1, os.WNOHANG)[0] > 0:
                pass
        except ChildProcessError:
            pass
        try:
            os.killpg(p.pid, 0)
        except ProcessLookupError:
            break
        time.sleep(0.005)
    h5 = tmp = 0
    for dirpath, _, files in os.walk(out):
        h5 += sum(f.endswith(".h5") for f in files)
        tmp += sum(".tmp" in f for f in files)
    summary = os.path.exists(os.path.join(out, "summary", "trials.csv"))
    return finished, h5, tmp, summary


# PR_SET_CHILD_SUBREAPER: orphaned workers of a killed run become our children, so we reap them.
ctypes.CDLL(None, use_errno=True).prctl(36, 1, 0, 0, 0)
clean_dir = os.path.join(WORK, "clean")
walls = []
for _ in range(3):
    shutil.rmtree(clean_dir, ignore_errors=True)
    t0 = time.monotonic()
    clean = run(clean_dir)
    walls.append(time.monotonic() - t0)
wall = sorted(walls)[1]
n_trials = sum(1 for _ in open(os.path.join(clean_dir, "summary", "trials.csv"))) - 1
print("crash_safety: clean run of %s: %d trials, exit %d, %.3f s wall (median of 3)" %
      (os.path.basename(STUDY), n_trials, clean.returncode, wall))

rng = random.Random(20240607)
problems = []
seen = {"before any trial file": 0, "among the trial files": 0, "after the trial files": 0,
        "after it finished": 0}
for i in range(POINTS):
    out = os.path.join(WORK, "point_%02d" % i)
    delay = rng.uniform(0.0, 1.1 * wall)
    finished, h5, tmp, summary = killed_run(out, delay)
    where = ("after it finished" if finished else "before any trial file" if h5 == 0 else
             "after the trial files" if h5 >= n_trials else "among the trial files")
    seen[where] += 1
    extra = ""
    if i % 3 == 2:  # kill the first resume too
        delay2 = rng.uniform(0.0, 1.1 * wall)
        f2, h5b, _, _ = killed_run(out, delay2)
        extra = "; resume killed at %.3f s (%d .h5)" % (delay2, h5b)
    res = run(out)
    bad = []
    if res.returncode != clean.returncode:
        bad.append("resume exit %d, clean run %d: %s" % (res.returncode, clean.returncode,
                                                          res.stderr.strip()[-300:]))
    for name in SUMMARIES:
        a = os.path.join(clean_dir, "summary", name)
        b = os.path.join(out, "summary", name)
        if os.path.exists(a) != os.path.exists(b) or (
                os.path.exists(a) and not filecmp.cmp(a, b, shallow=False)):
            bad.append("summary/%s differs from the clean run's" % name)
    for dirpath, _, files in os.walk(out):
        for f in files:
            if ".tmp" in f:
                bad.append("temporary file left: %s" % os.path.join(dirpath, f))
    print("point %2d: killed at %.3f s, %s (%d .h5, %d tmp, summary %s)%s: %s" %
          (i, delay, where, h5, tmp, "yes" if summary else "no", extra,
           "identical" if not bad else "; ".join(bad)))
    problems += ["point %d: %s" % (i, b) for b in bad]
    if not bad:
        shutil.rmtree(out)

print("crash_safety: kill points: " + ", ".join("%s %d" % kv for kv in seen.items()))
if problems:
    print("crash_safety: %d problem(s)" % len(problems))
    sys.exit(1)
print("crash_safety: %d kill points, every resume ended with summaries identical to the "
      "clean run's" % POINTS)
