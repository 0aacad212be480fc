#!/usr/bin/env python3
"""The numpy/scipy baseline: the pipeline as a gait lab would write it in Python.

    /usr/bin/python3 bench/baseline.py STUDY_YAML OUT_DIR        # whole study, prints timings
    /usr/bin/python3 bench/baseline.py --draws N STUDY_YAML [BENCH_KERNELS]
        # N Monte Carlo draws of the study's first trial (issue 17: noise added to the raw
        # record, the whole chain re-run in memory), median per draw; with the path of
        # build/bench/bench_kernels also quadwalk's BM_UncertaintyDraw and the ratio
    (imported by bench/compare.py for the per-kernel timings)

Same stages as quadwalk, same trials, same settings: read grf.csv/markers.csv (numpy), fill
gaps and low-pass with scipy.signal.butter + filtfilt (the default reading: 2nd-order
Butterworth, Winter's double-pass cutoff correction, forward + backward = 4th order, 25 Hz
force, 10 Hz markers), foot contacts from marker speed and height, the step H1..H2, T, phase,
V, theta_hind, Froude; COM by single-step integration with the drift constraints
(scipy.integrate.cumulative_trapezoid), Ep/Ek/Em, P_com, ER (Eq. 8); the 4-bar linkage model
in numpy (vectorised linkage closure over theta, energy conservation, scipy.optimize.brentq
for the energy that gives the observed step time) and CR (Eq. 9); one HDF5 file per trial
(h5py) and trials.csv + table1.csv. Written to be straightforward, idiomatic and vectorised,
not deliberately slow; it is a baseline for speed, not a second implementation to trust.
"""

import csv
import math
import os
import sys
import time

import h5py
import numpy as np
from scipy import integrate, optimize, signal

G = 9.81


# ---------------------------------------------------------------------------- configuration
def load_yaml_light(path):
    """The few keys the baseline needs from quadwalk's dog/study files (PyYAML is not a
    dependency of the project, so a lab script without it reads them like this)."""
    out = {}
    for line in open(path):
        line = line.split("#", 1)[0].rstrip()
        if ":" in line and not line.startswith(" "):
            k, v = line.split(":", 1)
            out[k.strip()] = v.strip()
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
        pattern = os.path.join(dog_dir, dog["trials"])
        for t in sorted(glob.glob(pattern)):
            if os.path.isdir(t):
                jobs.append((dog, t))
    return jobs


# ---------------------------------------------------------------------------- stages
def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.genfromtxt(path, delimiter=",", skip_header=1, dtype=float)
    return header, data


def butter_zero_lag(cutoff_hz, rate_hz, order=2, passes=2):
    # Winter's correction so the double pass is -3 dB at cutoff_hz.
    c = (2.0 ** (1.0 / passes) - 1.0) ** (-1.0 / (2 * order))
    wn = cutoff_hz * c / (rate_hz / 2.0)
    return signal.butter(order, wn)


def fill_gaps(x):
    x = np.array(x, dtype=float)
    for j in range(x.shape[1]):
        col = x[:, j]
        bad = np.isnan(col)
        if bad.any() and (~bad).sum() >= 2:
            idx = np.arange(len(col))
            col[bad] = np.interp(idx[bad], idx[~bad], col[~bad])
    return x


def filt(x, cutoff_hz, rate_hz):
    b, a = butter_zero_lag(cutoff_hz, rate_hz)
    return signal.filtfilt(b, a, fill_gaps(x), axis=0)


def contacts(z, v, rate, t0, speed=0.2, height=0.02, min_stance=0.05):
    """Onsets of stance: foot low (within `height` of its stance level) and slow."""
    stance_z = np.nanpercentile(z, 10.0)
    on = (z < stance_z + height) & (v < speed)
    d = np.diff(on.astype(int))
    starts = np.flatnonzero(d == 1) + 1
    ends = np.flatnonzero(d == -1) + 1
    if on[0]:
        starts = np.r_[0, starts]
    if on[-1]:
        ends = np.r_[ends, len(on)]
    keep = (ends - starts) / rate >= min_stance
    return t0 + starts[keep] / rate, t0 + ends[keep] / rate


def events(markers, names, mrate, mt0, f_t0, f_t1, L_hind):
    pos = {}
    for role in ("trunk", "LH", "RH", "LF", "RF"):
        k = names.index(role)
        pos[role] = markers[:, 3 * k:3 * k + 3]
    feet = {}
    for foot in ("LH", "RH", "LF", "RF"):
        p = pos[foot]
        v = np.linalg.norm(np.gradient(p, 1.0 / mrate, axis=0)[:, :2], axis=1)
        feet[foot] = contacts(p[:, 2], v, mrate, mt0)
    hind = sorted([(t, "LH") for t in feet["LH"][0]] + [(t, "RH") for t in feet["RH"][0]])
    for (t1, f1), (t2, f2) in zip(hind, hind[1:]):
        if f1 != f2 and t1 - 0.1 >= f_t0 and t2 + 0.1 <= f_t1:
            break
    else:
        raise ValueError("no step covered by the force record")
    H1, H2, first = t1, t2, f1
    T = 2.0 * (H2 - H1)
    fore = "LF" if first == "LH" else "RF"
    later = [t for t in feet[fore][0] if t >= H1]
    phase = 100.0 * (later[0] - H1) / T if later else math.nan
    tr = pos["trunk"]
    i1, i2 = int(round((H1 - mt0) * mrate)), int(round((H2 - mt0) * mrate))
    V = abs(tr[i2, 0] - tr[i1, 0]) / (H2 - H1)
    theta = math.asin(min(1.0, V * T / (4 * L_hind)))
    return dict(H1=H1, H2=H2, T=T, phase=phase % 50.0, V=V, theta=theta,
                froude=V * V / (G * L_hind), direction=1.0 if tr[i2, 0] > tr[i1, 0] else -1.0)


def com(force, frate, ft0, ev, mass):
    t = np.arange(ev["H1"], ev["H2"], 1.0 / frate)
    i = (t - ft0) * frate
    fx = np.interp(i, np.arange(len(force)), force[:, 0]) * ev["direction"]
    fz = np.interp(i, np.arange(len(force)), force[:, 2])
    plate_mass = fz.mean() / G
    ax = fx / mass
    az = fz / mass - G
    ax -= ax.mean()  # drift constraints: periodic velocities over the step
    az -= az.mean()
    dt = 1.0 / frate
    vx = integrate.cumulative_trapezoid(ax, dx=dt, initial=0.0)
    vz = integrate.cumulative_trapezoid(az, dx=dt, initial=0.0)
    vx += ev["V"] - vx.mean()
    vz -= vz.mean()
    z = integrate.cumulative_trapezoid(vz, dx=dt, initial=0.0)
    z -= z.mean()
    return dict(t=t, vx=vx, vz=vz, z=z, dt=dt, plate_mass=plate_mass,
                dvx=(fx.mean() / mass) * (ev["H2"] - ev["H1"]))


def energetics(c, mass):
    Ep = mass * G * (c["z"] - c["z"].min())
    Ek = 0.5 * mass * (c["vx"] ** 2 + c["vz"] ** 2)
    Em = Ep + Ek
    P = np.gradient(Em, c["dt"])

    def pos(x):
        d = np.diff(np.r_[x, x[0]])
        return d[d > 0].sum()

    sp, sk, sm = pos(Ep), pos(Ek), pos(Em)
    return dict(Ep=Ep, Ek=Ek, Em=Em, P=P, ER=(sp + sk - sm) / (sp + sk),
                Ep_amp=np.ptp(Ep), Ek_amp=np.ptp(Ek))


def model(Lh, Lf, B, mass, p, V, T, phase, n=1000):
    """The 4-bar linkage: COM height over the hind sweep, energy conservation, and the energy
    whose step time matches T/2 (brentq)."""
    th = math.asin(min(0.999, V * T / (4 * Lh)))
    S = 2 * Lh * math.sin(th)
    tf = math.asin(Lh * math.sin(th) / Lf)
    tfs = tf * (1 - 4 * phase / 100.0)
    H0 = np.array([-Lh * math.sin(th), Lh * math.cos(th)])
    dz = Lf * math.cos(tfs) - H0[1]
    Sx = H0[0] + math.sqrt(B * B - dz * dz)
    F0 = Sx - Lf * math.sin(tfs)
    I = mass * B * B * p * (1 - p) / 3.0
    theta = np.linspace(-th, th, n)

    def linkage(F):
        H = np.stack([Lh * np.sin(theta), Lh * np.cos(theta)], axis=1)
        w = H - np.array([F, 0.0])
        wn = np.linalg.norm(w, axis=1)
        c = np.clip((Lf * Lf + wn * wn - B * B) / (2 * Lf * wn), -1, 1)
        phi = np.arctan2(w[:, 0], w[:, 1]) + np.arccos(c)
        Sh = np.stack([F + Lf * np.sin(phi), Lf * np.cos(phi)], axis=1)
        comp = H + p * (Sh - H)
        beta = np.arctan2(Sh[:, 1] - H[:, 1], Sh[:, 0] - H[:, 0])
        return phi, comp, beta

    phi0, c0, b0 = linkage(F0)
    phi1, c1, b1 = linkage(F0 + S)
    after = phi0 > tf  # the next fore foot has landed
    comp = np.where(after[:, None], c1, c0)
    beta = np.where(after, b1, b0)
    dcom = np.gradient(comp, theta, axis=0)
    dbeta = np.gradient(beta, theta)
    inertia = mass * (dcom ** 2).sum(axis=1) + I * dbeta ** 2
    zc = comp[:, 1]
    Emin = mass * G * zc.max()

    def step_time(E):
        thd = np.sqrt(2.0 * np.maximum(E - mass * G * zc, 1e-12) / inertia)
        return np.trapz(1.0 / thd, theta)

    E = optimize.brentq(lambda e: step_time(e) - T / 2, Emin + 1e-9, Emin + 50 * mass * G * Lh)
    Ep = mass * G * (zc - zc.min())
    return dict(E=E, Ep_amp_mod=np.ptp(Ep), theta=th)


def chain(grf, mh, mk, mass, Lh, Lf, B, cutoff_hz=25.0, marker_cutoff_hz=10.0):
    """filter -> events -> com -> energetics -> model on records in memory."""
    frate = 1.0 / np.median(np.diff(grf[:, 0]))
    mrate = 1.0 / np.median(np.diff(mk[:, 0]))
    force = filt(grf[:, 1:4], cutoff_hz, frate)
    markers = filt(mk[:, 1:], marker_cutoff_hz, mrate)
    names = [h[:-2] for h in mh[1::3]]
    ev = events(markers, names, mrate, mk[0, 0], grf[0, 0], grf[-1, 0], Lh)
    c = com(force, frate, grf[0, 0], ev, mass)
    en = energetics(c, mass)
    mo = model(Lh, Lf, B, mass, 0.6, ev["V"], ev["T"], ev["phase"])
    return force, markers, ev, c, en, mo


def process_trial(dog, trial_dir, out_dir, cutoff_hz=25.0, marker_cutoff_hz=10.0):
    name = os.path.basename(trial_dir.rstrip("/"))
    mass = float(dog["mass_kg"])
    Lh, Lf, B = float(dog["hindlimb_m"]), float(dog["forelimb_m"]), float(dog["back_m"])
    _, grf = read_csv(os.path.join(trial_dir, "grf.csv"))
    mh, mk = read_csv(os.path.join(trial_dir, "markers.csv"))
    force, markers, ev, c, en, mo = chain(grf, mh, mk, mass, Lh, Lf, B, cutoff_hz,
                                          marker_cutoff_hz)
    row = dict(dog=dog["id"], trial=name, status="ok", V_mps=ev["V"], T_s=ev["T"],
               phase_pct=ev["phase"], theta_hind_deg=math.degrees(ev["theta"]),
               froude=ev["froude"], ER=en["ER"], CR=en["Ep_amp"] / mo["Ep_amp_mod"],
               Ep_amp_obs_J=en["Ep_amp"], Ep_amp_mod_J=mo["Ep_amp_mod"])
    os.makedirs(out_dir, exist_ok=True)
    tmp = os.path.join(out_dir, name + ".h5.tmp")
    with h5py.File(tmp, "w") as f:
        g = f.create_group("raw")
        g["force_N"] = grf[:, 1:4]
        g["markers_m"] = mk[:, 1:]
        g = f.create_group("filter")
        g["force_N"] = force
        g["markers_m"] = markers
        g = f.create_group("events")
        for k, v in ev.items():
            g.attrs[k] = v
        g = f.create_group("com")
        for k in ("t", "vx", "vz", "z"):
            g[k] = c[k]
        g = f.create_group("energetics")
        for k in ("Ep", "Ek", "Em", "P"):
            g[k] = en[k]
        g.attrs["ER"] = en["ER"]
        g = f.create_group("model")
        g.attrs["Ep_amp_mod_J"] = mo["Ep_amp_mod"]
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
            f.write("%s,%d,%g,%g,%g,%g\n" % (d, len(rs), th.mean(), th.std(ddof=1) if len(rs) > 1
                                            else 0, ph.mean(), ph.std(ddof=1) if len(rs) > 1 else 0))
    return rows


def draws(study_yaml, n, bench_kernels=None):
    """n draws of the first trial as the uncertainty stage makes them: white noise (2 N per
    force channel, 1 mm per marker coordinate, the bundled trials' own), 1 % mass, 5 mm
    lengths, then the whole chain in memory. Prints the median CPU time per draw; with
    bench_kernels, quadwalk's BM_UncertaintyDraw (the same draw in C++) and the ratio."""
    dog, trial_dir = study_trials(study_yaml)[0]
    mass = float(dog["mass_kg"])
    Lh, Lf, B = float(dog["hindlimb_m"]), float(dog["forelimb_m"]), float(dog["back_m"])
    _, grf = read_csv(os.path.join(trial_dir, "grf.csv"))
    mh, mk = read_csv(os.path.join(trial_dir, "markers.csv"))
    rng = np.random.default_rng(1)
    # CPU time of this process per draw, as Google Benchmark reports quadwalk's: on a shared
    # machine wall time counts the other processes' share too, and differently on each side.
    times = []
    for _ in range(n):
        t0 = time.process_time()
        g = grf.copy()
        g[:, 1:4] += 2.0 * rng.standard_normal(g[:, 1:4].shape)
        m = mk.copy()
        m[:, 1:] += 0.001 * rng.standard_normal(m[:, 1:].shape)  # NaN stays NaN
        dl = 0.005 * rng.standard_normal(3)
        chain(g, mh, m, mass * (1 + 0.01 * rng.standard_normal()), Lh + dl[0], Lf + dl[1],
              B + dl[2])
        times.append(time.process_time() - t0)
    py_us = 1e6 * float(np.median(times))
    print("baseline: %d draws of %s, median %.0f us per draw (CPU)" % (n, trial_dir, py_us))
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


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--draws":
        draws(sys.argv[3], int(sys.argv[2]), sys.argv[4] if len(sys.argv) > 4 else None)
        sys.exit(0)
    t0 = time.perf_counter()
    rows = run_study(sys.argv[1], sys.argv[2])
    dt = time.perf_counter() - t0
    ok = sum(r["status"] == "ok" for r in rows)
    print("baseline: %d of %d trials ok in %.3f s" % (ok, len(rows), dt))
    for r in rows:
        print("  %s/%s %s ER=%s CR=%s" % (r["dog"], r["trial"], r["status"], r.get("ER"),
                                        r.get("CR")))
