#!/usr/bin/env python3
"""Calibration of the uncertainty stage's measurement intervals (docs/validation.md).

    /usr/bin/python3 scripts/calibrate_uncertainty.py [--quadwalk build/quadwalk] [--draws 200]
        [--trials-per-dog 6] [--keep DIR]

Generates trials with known truth with `quadwalk simulate`: four measurement sets (each its own
generator seed and its own force-plate and marker noise), the five bundled dogs, trials_per_dog
speeds spread over Froude 0.10-0.45 each: 4 x 5 x 6 = 120 trials by default. Runs them with
`quadwalk run --uncertainty DRAWS` and counts, per quantity, the trials whose 95 % interval
[lo95, hi95] of OUT/summary/uncertainty.csv holds the generator's truth (trial.yaml `truth:`),
for the measurement interval (the one the issue's 90-99 % applies to) and for the total one
(measurement and processing). Two truths: the generator's own (the noise-free, unfiltered
mechanics it put in) and the noise-free measurement (the pipeline's result on the same trial
generated with every measurement imperfection off: same seed, same gait, no noise, offsets, hum
or gaps), which is what a measurement-noise interval is about; the difference between the two
is the method's own bias (filtering, the contact threshold), common to every draw. Prints both coverage tables as Markdown; exits 1 when a required
quantity's measurement coverage is outside 90-99 %. Deterministic: fixed seeds throughout.
"""

import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (set name, generator seed, force noise N RMS, marker noise m RMS)
SETS = [
    ("low", 101, 1.0, 0.0005),
    ("paper", 202, 2.0, 0.001),
    ("mid", 303, 3.0, 0.0015),
    ("high", 404, 4.0, 0.002),
]

# The quantity in uncertainty.csv -> its key in trial.yaml's truth block.
TRUTH_KEY = {
    "ER": "ER",
    "Ep_amp_obs_J": "Ep_amp_J",
    "phase_pct": "phase_pct",
    "V_mps": "V_mps",
    "theta_hind_deg": "theta_hind_deg",
    "froude": "froude",
    "CR": "CR",
    "Ep_amp_mod_J": "Ep_amp_mod_J",
}
REQUIRED = ["ER", "Ep_amp_obs_J", "phase_pct", "V_mps"]


CLEAN = {"force_noise_N": 0, "plate_offset_Fx_max_N": 0, "plate_offset_Fz_max_N": 0,
         "mains_hum_N": 0, "marker_noise_m": 0, "gaps_per_trial": 0}


def generator_yaml(seed, force_noise, marker_noise, n_trials, clean=False):
    """config/simulate.yaml with this set's seed, noise and trial count, Froude 0.10-0.45;
    clean: every measurement imperfection off (the gait is drawn from the same seed)."""
    text = open(os.path.join(ROOT, "config/simulate.yaml")).read()
    if clean:
        for k, v in CLEAN.items():
            text = re.sub(rf"(?m)^(  {k}:) *[0-9.]+", rf"\g<1> {v}", text)
    text = re.sub(r"(?m)^seed: .*$", f"seed: {seed}", text)
    if not clean:
        text = re.sub(r"(?m)^(  force_noise_N:) *[0-9.]+", rf"\g<1> {force_noise}", text)
        text = re.sub(r"(?m)^(  marker_noise_m:) *[0-9.]+", rf"\g<1> {marker_noise}", text)
    text = re.sub(r"(?m)^(    n_trials:) *\d+", rf"\g<1> {n_trials}", text)
    text = re.sub(r"(?m)^(    froude:) *\[[^]]*\]", r"\g<1> [0.10, 0.45]", text)
    return text


def truth_of(trial_dir):
    out = {}
    in_truth = False
    for line in open(os.path.join(trial_dir, "trial.yaml")):
        if line.startswith("truth:"):
            in_truth = True
            continue
        if in_truth:
            m = re.match(r"^  ([A-Za-z_]+): ([-+]?[0-9][-0-9.eE+]*)\s*(#.*)?$", line)
            if m:
                out[m.group(1)] = float(m.group(2))
            elif not line.startswith(" "):
                break
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quadwalk", default=os.path.join(ROOT, "build/quadwalk"))
    ap.add_argument("--draws", type=int, default=200)
    ap.add_argument("--trials-per-dog", type=int, default=6)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--keep", help="work in this folder and keep it (default: a temporary one)")
    ap.add_argument("--csv", help="write every trial's interval and truth to this CSV")
    a = ap.parse_args()

    work = a.keep or tempfile.mkdtemp(prefix="quadwalk-calibrate-")
    os.makedirs(work, exist_ok=True)
    rows = []  # (set, dog, trial, quantity, estimate, lo, hi, truth, source, noise-free)
    try:
        for name, seed, force_noise, marker_noise in SETS:
            base = os.path.join(work, name)
            shutil.rmtree(base, ignore_errors=True)
            os.makedirs(os.path.join(base, "dogs"))
            dogs = []
            for d in range(1, 6):
                src = open(os.path.join(ROOT, f"config/dogs/dog{d}.yaml")).read()
                src = re.sub(r"(?m)^trials: .*$", f"trials: ../trials/dog{d}/*", src)
                open(os.path.join(base, f"dogs/dog{d}.yaml"), "w").write(src)
                dogs.append(f"dogs/dog{d}.yaml")
            gen = os.path.join(base, "generator.yaml")
            open(gen, "w").write(generator_yaml(seed, force_noise, marker_noise, a.trials_per_dog))
            subprocess.run([a.quadwalk, "simulate", gen, "-o", os.path.join(base, "trials")],
                           check=True, stdout=subprocess.DEVNULL)
            study = os.path.join(base, "study.yaml")
            open(study, "w").write(
                f"study: calibrate-{name}\ndogs: [{', '.join(dogs)}]\n"
                "defaults:\n  mass_bias_p: 0.6\n  uncertainty: {}\n")
            out = os.path.join(base, "out")
            subprocess.run([a.quadwalk, "run", study, "-o", out, "-j", str(a.jobs), "-q",
                            "--no-figures", "--uncertainty", str(a.draws)], check=True)
            # The twin without measurement imperfections, through the same processing.
            clean = os.path.join(base, "clean")
            os.makedirs(os.path.join(clean, "dogs"))
            for d in range(1, 6):
                shutil.copy(os.path.join(base, f"dogs/dog{d}.yaml"), os.path.join(clean, "dogs"))
            open(os.path.join(clean, "generator.yaml"), "w").write(
                generator_yaml(seed, force_noise, marker_noise, a.trials_per_dog, clean=True))
            subprocess.run([a.quadwalk, "simulate", os.path.join(clean, "generator.yaml"), "-o",
                            os.path.join(clean, "trials")], check=True, stdout=subprocess.DEVNULL)
            shutil.copy(study, os.path.join(clean, "study.yaml"))
            subprocess.run([a.quadwalk, "run", os.path.join(clean, "study.yaml"), "-o",
                            os.path.join(clean, "out"), "-j", str(a.jobs), "-q", "--no-figures",
                            "--uncertainty", "0"], check=True)
            noise_free = {}
            with open(os.path.join(clean, "out/summary/trials.csv")) as f:
                for r in csv.DictReader(f):
                    noise_free[(r["dog"], r["trial"])] = r
            with open(os.path.join(out, "summary/uncertainty.csv")) as f:
                for r in csv.DictReader(f):
                    if r["source"] == "processing" or r["quantity"] not in TRUTH_KEY:
                        continue
                    truth = truth_of(os.path.join(base, "trials", r["dog"], r["trial"]))
                    t = truth.get(TRUTH_KEY[r["quantity"]], math.nan)
                    nf = noise_free.get((r["dog"], r["trial"]), {}).get(r["quantity"], "")
                    num = lambda k: float(r[k]) if r[k] else math.nan  # noqa: E731
                    rows.append((name, r["dog"], r["trial"], r["quantity"], num("estimate"),
                                 num("lo95"), num("hi95"), t, r["source"],
                                 float(nf) if nf else math.nan))
    finally:
        if not a.keep:
            shutil.rmtree(work, ignore_errors=True)

    if a.csv:
        with open(a.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["set", "dog", "trial", "quantity", "estimate", "lo95", "hi95", "truth",
                        "source", "noise_free"])
            w.writerows(rows)

    print(f"{len({(r[0], r[1], r[2]) for r in rows})} trials, {a.draws} draws each")
    failed = []
    # (source, which truth, its index in a row)
    for source, target, ti in (("measurement", "the noise-free measurement", 9),
                               ("measurement", "the generator's truth", 7),
                               ("total", "the generator's truth", 7)):
        print(f"\n{source} interval against {target}:\n")
        print("| quantity | trials | covered | coverage | median half-width | median |error| |"
              " truth below / above |")
        print("|---|---|---|---|---|---|---|")
        for q in TRUTH_KEY:
            sel = [r for r in rows if r[3] == q and r[8] == source and math.isfinite(r[ti]) and
                   math.isfinite(r[5])]
            if not sel:
                continue
            cov = [r for r in sel if r[5] <= r[ti] <= r[6]]
            below = sum(1 for r in sel if r[ti] < r[5])
            above = sum(1 for r in sel if r[ti] > r[6])
            hw = sorted((r[6] - r[5]) / 2 for r in sel)
            err = sorted(abs(r[4] - r[ti]) for r in sel)
            frac = len(cov) / len(sel)
            print(f"| {q} | {len(sel)} | {len(cov)} | {100 * frac:.1f} % | {hw[len(hw) // 2]:.4g} |"
                  f" {err[len(err) // 2]:.4g} | {below} / {above} |")
            if ti == 9 and q in REQUIRED and not 0.90 <= frac <= 0.99:
                failed.append(q)
    if failed:
        print(f"\noutside 90-99 % against the noise-free measurement: {', '.join(failed)}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
