#!/usr/bin/env python3
"""The numpy/scipy baseline: quadwalk's pipeline as a careful numpy programmer would write it.

    /usr/bin/python3 bench/baseline.py STUDY_YAML OUT_DIR        # whole study, prints timings
    /usr/bin/python3 bench/baseline.py --draws N STUDY_YAML [BENCH_KERNELS]
        # N Monte Carlo draws of the study's first trial (issue 17), median CPU time per draw;
        # with the path of build-bench/bench/bench_kernels also quadwalk's BM_UncertaintyDraw
        # and the ratio
    /usr/bin/python3 bench/baseline.py --draw-stages N STUDY_YAML
        # the same draws, with the median CPU time of each of the baseline's stages
        # (perturbation with its deviates, filter, events, com, energetics, model)
    /usr/bin/python3 bench/baseline.py --check QUADWALK STUDY_YAML [TOLERANCE]
        # the baseline against the quadwalk binary on every trial of the study (default
        # tolerance 1e-8 relative); exits 1 when a trial differs by more
    (imported by bench/compare.py for the per-kernel timings)

The chain itself is bench/baseline_chain.py: the same algorithm as quadwalk's stages with the
same default settings (filter with its gap fills and the pre-warped Winter correction, contact
detection with its margin, crossings and debounce, COM with the drift constraints, energetics,
the 4-bar model with 125 increments per theta_hind, 64-point scans with golden-section
refinement of the extrema a run reads, the energy match to |V_model / V - 1| <= 1e-9, the collisions),
vectorised wherever numpy can; --check proves that it computes what quadwalk computes. One HDF5
file per trial (h5py) and trials.csv + table1.csv. A baseline for speed: quadwalk is the
implementation to trust.
"""

import csv
import math
import os
import sys
import time

import h5py
import numpy as np
from scipy import signal

import baseline_chain as bc


# ---------------------------------------------------------------------------- configuration
def load_yaml_light(path):
    """The few keys the baseline needs from quadwalk's dog/study files (PyYAML is not a
    dependency of the project, so a lab script without it reads them like this)."""
    out = {}
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        if ":" in line and not line.startswith(" "):
            k, v = line.split(":", 1)
            v = v.strip()
            if v.startswith("{"):  # a flow mapping: the markers' role -> name table
                v = dict((x.strip() for x in kv.split(":", 1)) for kv in v.strip("{}").split(","))
            out[k.strip()] = v
    return out


def study_trials(study_path):
    import glob
    base = os.path.dirname(os.path.abspath(study_path))
    try:
        import yaml
        study = yaml.safe_load(open(study_path))
        dogs = study["dogs"]
        load = lambda p: yaml.safe_load(open(p))  # noqa: E731
    except ImportError:
        study = load_yaml_light(study_path)
        dogs = [d.strip() for d in study["dogs"].strip("[]").split(",")]
        load = load_yaml_light
    jobs = []
    for d in dogs:
        if isinstance(d, dict):  # a dog given inline in the study file
            dog, dog_dir = d, base
        else:
            dog_path = os.path.join(base, d)
            dog, dog_dir = load(dog_path), os.path.dirname(dog_path)
            dog["_file"] = dog_path  # for --check's quadwalk trial --dog
        for k in ("mass_kg", "hindlimb_m", "forelimb_m", "back_m"):
            dog[k] = float(dog[k])
        pattern = os.path.join(dog_dir, dog["trials"])
        for t in sorted(glob.glob(pattern)):
            if os.path.isdir(t):
                jobs.append((dog, t))
    return jobs


# ---------------------------------------------------------------------------- stages
def butter_zero_lag(cutoff_hz, rate_hz):
    """(b, a) of one pass of the default reading (bench/compare.py times filtfilt with it)."""
    return signal.sos2tf(bc.filter_design(cutoff_hz, rate_hz)["sos"])


def process_trial(dog, trial_dir, out_dir):
    name = os.path.basename(trial_dir.rstrip("/"))
    raw = bc.read_trial(trial_dir)
    q, st = bc.chain(raw, dog)
    ev, c, en = st["events"], st["com"], st["energetics"]
    row = dict(dog=dog["id"], trial=name, status="ok", V_mps=q["V_mps"], T_s=q["T_s"],
               phase_pct=q["phase_pct"], theta_hind_deg=q["theta_hind_deg"], froude=q["froude"],
               ER=q["ER"], CR=q["CR"], Ep_amp_obs_J=q["Ep_amp_obs_J"],
               Ep_amp_mod_J=q["Ep_amp_mod_J"], dE_hind_mod_J=q["dE_hind_mod_J"],
               dE_fore_mod_J=q["dE_fore_mod_J"])
    os.makedirs(out_dir, exist_ok=True)
    tmp = os.path.join(out_dir, name + ".h5.tmp")
    with h5py.File(tmp, "w") as f:
        g = f.create_group("raw")
        g["force_N"] = raw["force"]
        g["markers_m"] = raw["markers"]
        g = f.create_group("filter")
        g["force_N"] = st["filtered"]["force"]
        g["markers_m"] = st["filtered"]["markers"]
        g = f.create_group("events")
        for k, v in ev.items():
            g.attrs[k] = v
        g = f.create_group("com")
        for k in ("vx", "vz", "z"):
            g[k] = c[k]
        g = f.create_group("energetics")
        for k, v in en.items():
            g.attrs[k] = v
        g = f.create_group("model")
        for k, v in st["model"].items():
            g.attrs[k] = v
    os.replace(tmp, os.path.join(out_dir, name + ".h5"))
    return row


def run_study(study_yaml, out_dir):
    rows = []
    for dog, t in study_trials(study_yaml):
        try:
            rows.append(process_trial(dog, t, os.path.join(out_dir, dog["id"])))
        except Exception as e:  # a failed trial is reported, not fatal
            rows.append(dict(dog=dog["id"], trial=os.path.basename(t), status="failed: %s" % e))
    os.makedirs(os.path.join(out_dir, "summary"), exist_ok=True)
    cols = ["dog", "trial", "status", "V_mps", "T_s", "phase_pct", "theta_hind_deg", "froude",
            "ER", "CR", "Ep_amp_obs_J", "Ep_amp_mod_J"]
    with open(os.path.join(out_dir, "summary", "trials.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, cols)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in cols})
    by_dog = {}
    for r in rows:
        if r["status"] == "ok":
            by_dog.setdefault(r["dog"], []).append(r)
    with open(os.path.join(out_dir, "summary", "table1.csv"), "w") as f:
        f.write("dog,n_trials,theta_hind_mean_deg,theta_hind_sd_deg,phase_mean_pct,phase_sd_pct\n")
        for d, rs in by_dog.items():
            th = np.array([r["theta_hind_deg"] for r in rs])
            ph = np.array([r["phase_pct"] for r in rs])
            sd = (lambda x: x.std(ddof=1) if len(x) > 1 else 0)  # noqa: E731
            f.write("%s,%d,%g,%g,%g,%g\n" % (d, len(rs), th.mean(), sd(th), ph.mean(), sd(ph)))
    return rows


def draw_setup(study_yaml):
    """What every draw of the study's first trial shares, as quadwalk's stage has it: the dog,
    the trial, its record, the noise model estimated once from the trial's own residuals, the
    seeded generator and the number of deviates a draw takes."""
    dog, trial_dir = study_trials(study_yaml)[0]
    raw = bc.read_trial(trial_dir)
    noise = bc.noise_model(raw, bc.run_filter(raw))
    return dog, trial_dir, raw, noise, np.random.default_rng(1), bc.deviates_needed(raw)


def draws(study_yaml, n, bench_kernels=None):
    """n draws of the study's first trial as quadwalk's uncertainty stage makes them
    (bench_kernels.cpp BM_UncertaintyDraw): the noise model estimated once from the trial's own
    residuals, then per draw the record and the dog perturbed (baseline_chain.perturb) and
    filter, events, com, energetics and the model with its energy match re-run in memory.
    Prints the median CPU time per draw; with bench_kernels, quadwalk's BM_UncertaintyDraw and
    the ratio."""
    dog, trial_dir, raw, noise, rng, count = draw_setup(study_yaml)
    # CPU time of this process per draw, as Google Benchmark reports quadwalk's: on a shared
    # machine wall time counts the other processes' share too, and differently on each side.
    times, failed = [], 0
    for _ in range(n):
        t0 = time.process_time()
        try:
            bc.chain(*bc.perturb(raw, dog, noise, rng.standard_normal(count)), summary_only=True)
        except bc.ChainError:  # the draw's trial fails: NaN in quadwalk, counted here
            failed += 1
        times.append(time.process_time() - t0)
    py_us = 1e6 * float(np.median(times))
    print("baseline: %d draws of %s (%d failed), median %.0f us per draw (CPU)"
          % (n, trial_dir, failed, py_us))
    if bench_kernels:
        import json
        import subprocess
        out = subprocess.run([bench_kernels, "--benchmark_filter=BM_UncertaintyDraw",
                              "--benchmark_repetitions=5", "--benchmark_format=json"],
                             check=True, capture_output=True, text=True).stdout
        runs = [b for b in json.loads(out)["benchmarks"] if b.get("aggregate_name") == "median"]
        cpp_us = runs[0]["cpu_time"]  # microseconds (the benchmark's unit)
        print("quadwalk: BM_UncertaintyDraw median %.0f us per draw (CPU)" % cpp_us)
        print("ratio: %.1fx (goal: at least 30x)" % (py_us / cpp_us))


def draw_stages(study_yaml, n):
    """n draws as draws() makes them, each stage of the chain timed apart (CPU time, median
    over the draws): where the baseline's time goes, for comparison with quadwalk's
    (docs/performance.md)."""
    dog, trial_dir, raw, noise, rng, count = draw_setup(study_yaml)
    spent = {}
    stages = ("run_filter", "run_events", "run_com", "run_energetics", "run_model")
    originals = {name: getattr(bc, name) for name in stages}

    def timed(name):
        f = originals[name]

        def wrapper(*a, **k):
            t0 = time.process_time()
            try:
                return f(*a, **k)
            finally:
                spent.setdefault(name, []).append(time.process_time() - t0)
        return wrapper

    for name in stages:  # the chain calls its stages through the module
        setattr(bc, name, timed(name))
    try:
        for _ in range(n):
            t0 = time.process_time()
            perturbed = bc.perturb(raw, dog, noise, rng.standard_normal(count))
            spent.setdefault("perturbation", []).append(time.process_time() - t0)
            t0 = time.process_time()
            try:
                bc.chain(*perturbed, summary_only=True)
            except bc.ChainError:
                pass
            spent.setdefault("whole draw", []).append(time.process_time() - t0 +
                                                      spent["perturbation"][-1])
    finally:
        for name, f in originals.items():
            setattr(bc, name, f)
    print("baseline: %d draws of %s, median CPU time per draw" % (n, trial_dir))
    for name in ("perturbation",) + stages + ("whole draw",):
        print("  %-14s %6.0f us" % (name.replace("run_", ""), 1e6 * float(np.median(spent[name]))))


# The quantities --check compares, and how (relative difference, except where a value can be
# near zero).
CHECKED = ("V_mps", "T_s", "phase_pct", "theta_hind_deg", "froude", "ER", "Ep_amp_obs_J",
           "Ep_amp_mod_J", "CR", "dE_hind_mod_J", "dE_fore_mod_J", "CR_biped", "Ek_amp_J",
           "plate_mass_kg", "duty_factor_hind", "duty_factor_fore")


CHECK_DRAWS = 2  # quadwalk's perturbed draws per trial that --check re-runs


def check(quadwalk, study_yaml, tol):
    """The baseline's unperturbed chain against quadwalk on every trial of the study: per trial
    the largest relative difference over the chain's outputs (CHECKED, from `quadwalk trial
    --json`), of the model alone given quadwalk's own V, T and phase (Ep_amp_mod_J,
    dE_step_mod_J, and CR from quadwalk's observed Ep amplitude), of the draws' noise model
    estimated from the trial, and of the nine quantities of quadwalk's own perturbed draws
    (its deviates reproduced by baseline_chain.QuadwalkStream) against the /uncertainty group
    of a `quadwalk run --uncertainty CHECK_DRAWS`. Returns the number of trials beyond tol."""
    import json
    import subprocess
    import tempfile

    def rel(a, b):
        return abs(a - b) / max(abs(b), 1e-300)

    def worst(d):
        k = max(d, key=d.get)
        return k, d[k]

    noise_keys = ("force_noise_Fx_N", "force_noise_Fy_N", "force_noise_Fz_N", "marker_noise_m")
    bad = 0
    top = dict(chain=0.0, model=0.0, noise=0.0, draws=0.0)
    print("%-14s %-13s %7s  %-13s %7s  %-16s %7s  %-14s %7s"
          % ("trial", "chain: worst", "rel", "model: worst", "rel", "noise: worst", "rel",
             "draws: worst", "rel"))
    with tempfile.TemporaryDirectory() as tmp:
        run_out = os.path.join(tmp, "run")
        subprocess.run([quadwalk, "run", study_yaml, "--uncertainty", str(CHECK_DRAWS), "-j1",
                        "--no-figures", "-o", run_out], check=True, capture_output=True)
        for dog, trial_dir in study_trials(study_yaml):
            ref = json.loads(subprocess.run(
                [quadwalk, "trial", trial_dir, "--dog", dog["_file"], "-o", tmp, "--json"],
                check=True, capture_output=True, text=True).stdout)
            trial = os.path.basename(trial_dir.rstrip("/"))
            name = "%s/%s" % (dog["id"], trial)
            if ref["status"] != "ok":
                print("%-14s quadwalk status %s" % (name, ref["status"]))
                bad += 1
                continue
            raw = bc.read_trial(trial_dir)
            q, st = bc.chain(raw, dog)
            d_chain = {k: rel(q[k], ref[k]) for k in CHECKED}
            mo = bc.run_model(bc.morphology(dog), ref["V_mps"], ref["T_s"], ref["phase_pct"])
            d_model = dict(Ep_amp_mod_J=rel(mo["Ep_amp_mod"], ref["Ep_amp_mod_J"]),
                           dE_step_mod_J=rel(mo["dE_step"],
                                             ref["dE_hind_mod_J"] + ref["dE_fore_mod_J"]),
                           CR=rel(ref["Ep_amp_obs_J"] / mo["Ep_amp_mod"], ref["CR"]))
            nm = bc.noise_model(raw, st["filtered"])
            with h5py.File(os.path.join(run_out, dog["id"], trial + ".h5"), "r") as f:
                a = f["uncertainty"].attrs
                d_noise = {k: rel(v, float(a[k]))
                           for k, v in zip(noise_keys, list(nm["force_N"]) + [nm["marker_m"]])}
                seed, drawn = int(a["seed"]), f["uncertainty/measurement"][()]
            d_draws = {}
            for d, ref_q in enumerate(drawn):
                s = bc.QuadwalkStream.for_draw(seed, dog["id"], trial, d)
                z = np.array([s.normal() for _ in range(bc.deviates_needed(raw))])
                try:
                    qd, _ = bc.chain(*bc.perturb(raw, dog, nm, z), summary_only=True)
                except bc.ChainError:  # quadwalk's failed draws are NaN
                    qd = {k: math.nan for k in drawn.dtype.names}
                for k in drawn.dtype.names:
                    both_nan = math.isnan(qd[k]) and math.isnan(ref_q[k])
                    diff = 0.0 if both_nan else rel(qd[k], ref_q[k])
                    d_draws[k] = max(d_draws.get(k, 0.0), math.inf if math.isnan(diff) else diff)
            row = []
            for what, d in (("chain", d_chain), ("model", d_model), ("noise", d_noise),
                            ("draws", d_draws)):
                k, v = worst(d)
                top[what] = max(top[what], v)
                row += [k, v]
            over = max(row[1::2]) > tol
            bad += over
            print("%-14s %-13s %7.1e  %-13s %7.1e  %-16s %7.1e  %-14s %7.1e%s"
                  % ((name,) + tuple(row) + ("  BEYOND %g" % tol if over else "",)))
    print("worst relative difference: chain %.1e, model given quadwalk's inputs %.1e, noise "
          "model %.1e, quadwalk's draws %.1e (tolerance %g); %d trial(s) beyond"
          % (top["chain"], top["model"], top["noise"], top["draws"], tol, bad))
    return bad


USAGE = __doc__.split("\n\n")[0]

if __name__ == "__main__":
    args = sys.argv[1:]
    if args and args[0] == "--draws" and len(args) in (3, 4):
        draws(args[2], int(args[1]), args[3] if len(args) > 3 else None)
        sys.exit(0)
    if args and args[0] == "--draw-stages" and len(args) == 3:
        draw_stages(args[2], int(args[1]))
        sys.exit(0)
    if args and args[0] == "--check" and len(args) in (3, 4):
        sys.exit(1 if check(args[1], args[2], float(args[3]) if len(args) > 3 else 1e-8) else 0)
    if len(args) != 2 or args[0].startswith("--"):
        sys.exit(USAGE)
    t0 = time.perf_counter()
    rows = run_study(args[0], args[1])
    dt = time.perf_counter() - t0
    ok = sum(r["status"] == "ok" for r in rows)
    print("baseline: %d of %d trials ok in %.3f s" % (ok, len(rows), dt))
    for r in rows:
        print("  %s/%s %s ER=%s CR=%s" % (r["dog"], r["trial"], r["status"], r.get("ER"),
                                        r.get("CR")))
