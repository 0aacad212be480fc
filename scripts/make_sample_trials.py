#!/usr/bin/env python3
"""Writes the example trial folders under sample_trials/ (plain-text format,
../shared/spec/trial-format.md) from a known, physically consistent COM
motion, so the main job has real input and the truth is known.

This is the first-day sample set: the plate sees the whole body (the sum of
every foot's force, F = m (a + g)), the COM moves on a smooth periodic path
over each step, feet stand still in stance and swing in smooth arcs. The
limb-by-limb force generator of a later issue replaces it.

Run with Debian's python (numpy):  /usr/bin/python3 scripts/make_sample_trials.py
Deterministic: the same bytes on every run.
"""
import math
import os
import sys

import numpy as np

G = 9.81
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")

# Dog 3 of the paper's Table 1 (Australian shepherd, female).
DOG = dict(id="dog3", mass_kg=21.7, hindlimb_m=0.46, back_m=0.52, forelimb_m=0.47)

# name, V (m/s), stride T (s), phase (%), duty factor, COM height amplitude
# (m, half peak-to-peak), speed fluctuation (m/s, half p-p), direction, seed
TRIALS = [
    ("trial_01", 0.80, 0.90, 12.0, 0.68, 0.0100, 0.030, +1, 1),
    ("trial_02", 1.05, 0.78, 11.0, 0.64, 0.0085, 0.045, -1, 2),
    ("trial_03", 1.30, 0.70, 13.5, 0.60, 0.0070, 0.055, +1, 3),
]

FORCE_HZ = 1000.0
MARKER_HZ = 240.0


def com_motion(t, V, step, Az, Av):
    """COM x, z, vx, vz, ax, az at times t (relative to the first hind
    contact). One cycle per step: height lowest just after hind contact,
    speed highest there (Ek and Ep out of phase, as in vaulting)."""
    w = 2 * math.pi / step
    ph = w * t
    z = -Az * np.cos(ph)
    vz = Az * w * np.sin(ph)
    az = Az * w * w * np.cos(ph)
    vx = V + Av * np.cos(ph)
    x = V * t + Av / w * np.sin(ph)
    ax = -Av * w * np.sin(ph)
    return x, z, vx, vz, ax, az


def foot_track(t, t_on0, T, duty, x_mid_fn, offset, y):
    """A foot that lands at t_on0 + k T, stands still for duty*T at
    x_com(mid-stance) + offset, and swings in a smooth arc in between."""
    stance = duty * T
    pos = np.zeros((t.size, 3))
    pos[:, 1] = y
    k_first = math.floor((t[0] - t_on0) / T) - 1
    k_last = math.ceil((t[-1] - t_on0) / T) + 1
    foot_z = 0.012  # marker height above the ground in stance
    for k in range(k_first, k_last + 1):
        on = t_on0 + k * T
        off = on + stance
        x_here = x_mid_fn(on + stance / 2) + offset
        x_next = x_mid_fn(on + T + stance / 2) + offset
        st = (t >= on) & (t < off)
        pos[st, 0] = x_here
        pos[st, 2] = foot_z
        sw = (t >= off) & (t < on + T)
        s = (t[sw] - off) / (T - stance)
        blend = 0.5 - 0.5 * np.cos(math.pi * s)  # smooth start and stop
        pos[sw, 0] = x_here + (x_next - x_here) * blend
        pos[sw, 2] = foot_z + 0.06 * np.sin(math.pi * s) ** 2
    return pos


def fmt_rows(columns):
    return "\n".join(",".join(f"{v:.6f}" for v in row) for row in zip(*columns)) + "\n"


def write_trial(name, V, T, phase_pct, duty, Az, Av, direction, seed):
    rng = np.random.default_rng(seed)
    step = T / 2
    t_h1 = 0.35  # first analysed hind contact (LH), on the shared clock
    duration = t_h1 + T + 0.45
    tf = np.arange(0.0, duration, 1 / FORCE_HZ)
    tm = np.arange(0.0, duration, 1 / MARKER_HZ)
    m = DOG["mass_kg"]

    _, _, _, _, ax, az = com_motion(tf - t_h1, V, step, Az, Av)
    Fx = m * ax * direction + rng.normal(0, 2.0, tf.size) + 1.0  # noise, small plate offset
    Fy = rng.normal(0, 1.5, tf.size)
    Fz = m * (az + G) + rng.normal(0, 2.0, tf.size)

    def x_com(t):
        return com_motion(np.asarray(t) - t_h1, V, step, Az, Av)[0]

    x, z, *_ = com_motion(tm - t_h1, V, step, Az, Av)
    x0 = 0.4  # lab position of the COM at H1
    phase_s = phase_pct / 100 * T
    half_w = 0.09
    feet = {
        "LH": (t_h1, -DOG["back_m"] * 0.4 - 0.05, +half_w),
        "RH": (t_h1 + step, -DOG["back_m"] * 0.4 - 0.05, -half_w),
        "LF": (t_h1 + phase_s, DOG["back_m"] * 0.6 + 0.02, +half_w),
        "RF": (t_h1 + phase_s + step, DOG["back_m"] * 0.6 + 0.02, -half_w),
    }
    cols = [tm]
    header = ["time"]
    trunk = np.column_stack([x0 + x + 0.05, np.full(tm.size, 0.02), 0.55 + z])
    tracks = {"trunk": trunk}
    for foot, (t_on0, off, y) in feet.items():
        tracks[foot] = foot_track(tm, t_on0, T, duty, lambda t: x0 + x_com(t), off, y)
    for mk, pos in tracks.items():
        pos = pos.copy()
        pos[:, 0] *= direction
        pos += rng.normal(0, 0.001, pos.shape)  # 1 mm marker noise
        for a, axis in enumerate("xyz"):
            header.append(f"{mk}_{axis}")
            cols.append(pos[:, a])
    # A short occlusion of the trunk marker outside the analysed step.
    gap = (tm > 0.10) & (tm < 0.12)

    d = os.path.join(ROOT, "sample_trials", DOG["id"], name)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, "grf.csv"), "w") as f:
        f.write("time,Fx,Fy,Fz\n")
        f.write("\n".join(f"{a:.3f},{b:.3f},{c:.3f},{e:.3f}" for a, b, c, e in zip(tf, Fx, Fy, Fz)))
        f.write("\n")
    with open(os.path.join(d, "markers.csv"), "w") as f:
        f.write(",".join(header) + "\n")
        lines = []
        for i in range(tm.size):
            fields = [f"{tm[i]:.5f}"]
            for c in range(1, len(cols)):
                missing = gap[i] and header[c].startswith("trunk")
                fields.append("" if missing else f"{cols[c][i]:.5f}")
            lines.append(",".join(fields))
        f.write("\n".join(lines) + "\n")

    theta = math.degrees(math.asin(V * T / (4 * DOG["hindlimb_m"])))
    with open(os.path.join(d, "trial.yaml"), "w") as f:
        f.write(f"dog: {DOG['id']}\n")
        f.write(f"notes: first-day sample trial, made by scripts/make_sample_trials.py\n")
        f.write("truth:\n")
        f.write(f"  direction: {'+x' if direction > 0 else '-x'}\n")
        f.write(f"  V_mps: {V}\n  T_s: {T}\n  phase_pct: {phase_pct}\n  duty_factor: {duty}\n")
        f.write(f"  H1_s: {t_h1}\n  theta_hind_deg: {theta:.4f}\n")
        f.write(f"  froude: {V * V / (G * DOG['hindlimb_m']):.5f}\n")
        # Noise-free Ep and Ek over a stride, on a fine grid.
        ts = np.linspace(0, T, 4000, endpoint=False)
        _, zs, vxs, vzs, _, _ = com_motion(ts, V, step, Az, Av)
        ep = m * G * zs
        ek = 0.5 * m * (vxs**2 + vzs**2)
        em = ep + ek

        def pos_inc(s):
            d = np.diff(np.append(s, s[0]))
            return d[d > 0].sum()

        er = (pos_inc(ep) + pos_inc(ek) - pos_inc(em)) / (pos_inc(ep) + pos_inc(ek))
        f.write(f"  Ep_amp_J: {ep.max() - ep.min():.5f}\n  ER: {er:.5f}\n")


def main():
    for args in TRIALS:
        write_trial(*args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
