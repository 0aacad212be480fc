#!/usr/bin/env python3
"""The bad-input corpus as one batch (ctest `bad_inputs_batch`).

    check_batch.py QUADWALK SOURCE_DIR

Makes the corpus (make_cases.py) in a fresh temporary folder (removed when the script ends),
runs `quadwalk run study.yaml -j 2` over the good
and bad trials together, and checks:
  1. the run exits 1 (some trials failed) and writes its summaries;
  2. every bad trial's row is `failed: ...`, has no numbers, names where (the file, or the
     stage, or the configuration key) and matches the case's expected message;
  3. every good trial is `ok` with the same row as a run of the good trials alone;
  4. every trial has a whole HDF5 file whose root `status` matches its row, and no temporary
     (half-written) file is left anywhere under the output folder;
  5. each bad dog file stops the run with exit 2 (or fails every trial with exit 1) and a
     message naming the file, line and key.
Needs h5py (/usr/bin/python3 on Debian).
"""

import csv
import json
import os
import re
import subprocess
import sys
import tempfile

QW, SRC = sys.argv[1], os.path.abspath(sys.argv[2])
# This run's own folder; the object removes it when the script ends, however it ends.
WORK_DIR = tempfile.TemporaryDirectory(prefix="quadwalk_bad_inputs_")
WORK = WORK_DIR.name
HERE = os.path.dirname(os.path.abspath(__file__))
failures = []


def fail(msg):
    failures.append(msg)
    print("FAIL: " + msg)


def run(args):
    p = subprocess.run([QW] + args, cwd=WORK, capture_output=True, text=True, timeout=600)
    return p.returncode, p.stderr


def rows(path):
    with open(path, newline="") as f:
        return {r["trial"]: r for r in csv.DictReader(f)}


subprocess.run([sys.executable, os.path.join(HERE, "make_cases.py"), SRC, WORK], check=True)
spec = json.load(open(os.path.join(WORK, "cases.json")))
cases = spec["trials"]

rc, err = run(["run", "study.yaml", "-o", "out", "-j", "2", "-q", "--no-figures"])
if rc != 1:
    fail("batch exit status %d, expected 1 (some trials failed)\n%s" % (rc, err))
rc_good, err_good = run(["run", "study_good.yaml", "-o", "out_good", "-j", "1", "-q",
                         "--no-figures"])
if rc_good != 0:
    fail("good-only run exit status %d\n%s" % (rc_good, err_good))

got = rows(os.path.join(WORK, "out", "summary", "trials.csv"))
good = rows(os.path.join(WORK, "out_good", "summary", "trials.csv"))
numbers = ["V_mps", "T_s", "phase_pct", "theta_hind_deg", "froude", "ER", "CR", "Ep_amp_obs_J"]

n_bad = 0
for name, case in sorted(cases.items()):
    row = got.get(name)
    if row is None:
        fail("%s: no row in trials.csv" % name)
        continue
    status = row["status"]
    if case["good"]:
        if status != "ok":
            fail("%s: a good trial failed in the batch: %s" % (name, status))
        elif row != good.get(name):
            fail("%s: row differs from the good-only run:\n  %s\n  %s" % (name, row, good.get(name)))
        continue
    n_bad += 1
    if not status.startswith("failed: "):
        fail("%s (%s): expected a failure, got %s" % (name, case["why"], status))
        continue
    if any(row[k] for k in numbers):
        fail("%s: a failed row carries numbers: %s" % (name, row))
    where = (re.search(r"trials/%s/[^:\s]+" % re.escape(name), status) or
             re.match(r"failed: (events|com|filter|energetics|model): ", status) or
             re.search(r"configuration: \S+\.yaml: key '", status))
    if not where:
        fail("%s: the message names no file, stage or key: %s" % (name, status))
    for pattern in case["expect"]:
        if not re.search(pattern, status):
            fail("%s (%s): message does not match /%s/: %s" % (name, case["why"], pattern, status))
    print("ok   %-28s %s" % (name, status[:150]))

# Whole files only: every trial has its .h5 (failed ones too, with the stages that completed),
# readable, with the row's status; no temporaries anywhere.
import h5py  # noqa: E402

for out in ("out", "out_good"):
    for dirpath, _, files in os.walk(os.path.join(WORK, out)):
        for f in files:
            if ".tmp" in f:
                fail("half-written file left: %s" % os.path.join(dirpath, f))
for name in cases:
    h5 = os.path.join(WORK, "out", "dog3", name + ".h5")
    try:
        with h5py.File(h5, "r") as f:
            status = f.attrs["status"]
            status = status.decode() if isinstance(status, bytes) else str(status)
            if name in got and status != got[name]["status"]:
                fail("%s: HDF5 status '%s' != row '%s'" % (name, status, got[name]["status"]))
    except OSError as e:
        fail("%s: HDF5 file not whole/readable: %s" % (name, e))

# Bad dog files.
for name, case in sorted(spec["dogs"].items()):
    rc, err = run(["run", os.path.join("dog_cases", name + ".yaml"), "-o", "out_dog_" + name, "-q",
                   "--no-figures"])
    if rc not in (1, 2):
        fail("%s: exit status %d, expected 2 (or 1: every trial failed)" % (name, rc))
    for pattern in case["expect"]:
        if not re.search(pattern, err):
            fail("%s (%s): stderr does not match /%s/: %s" % (name, case["why"], pattern, err))
    print("ok   %-28s exit %d: %s" % (name, rc, err.strip().splitlines()[0][:150] if err else ""))

n_good = sum(c["good"] for c in cases.values())
print("bad_inputs: %d bad trial cases, %d good trials, %d bad dog files" %
      (n_bad, n_good, len(spec["dogs"])))
if failures:
    print("bad_inputs: %d problem(s)" % len(failures))
    sys.exit(1)
print("bad_inputs: every bad case failed clearly, every good trial kept its results")
