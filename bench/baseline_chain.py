"""quadwalk's chain in numpy/scipy, the same algorithm with the same settings (bench/baseline.py).

filter -> events -> com -> energetics -> model, each a transcription of the C++ stage it names
(stages/<stage>/), with quadwalk's defaults (DEFAULTS below). It exists so that the speed
comparison of issue 17 compares the same work: a careful numpy programmer's version, vectorised
wherever an array operation does what the C++ loop does; the loops that stay are sequential by
nature (the golden-section refinements, the energy root find's iterations, the contact
debounce over a handful of runs, the gap fills). `bench/baseline.py --check` proves that it
computes what quadwalk computes on every bundled trial.

Only the default settings are mirrored: the second_order_twice filter reading, the events
phase_window "after", the model's increments integrator, immediate strategy and geometric phase
input. The walking-limit scan (run only when a matched model's vertical acceleration reaches -g,
which no bundled trial does) is not transcribed: such a run raises instead of guessing.
"""

import functools
import math

import numpy as np
from scipy import optimize, signal

G = 9.81  # stages/common/constants.hpp g_mps2

# quadwalk's defaults (stages/*/params.hpp), one place for the baseline.
DEFAULTS = dict(
    force_cutoff_hz=25.0, marker_cutoff_hz=10.0, pad_factor=3, max_force_gap_s=0.005,
    max_marker_gap_s=0.05,  # filter
    contact_speed_mps=0.2, contact_height_m=0.02, stance_height_percentile=10.0,
    min_stance_s=0.05, min_swing_s=0.05, max_gap_s=0.1, force_margin_s=0.1,
    min_travel_m=0.05,  # events
    mass_tolerance=0.10,  # com
    increments_per_theta=125, speed_rel_tol=1e-9, scan_points=64, mass_bias_p=0.6,  # model
)

ROLES = ("trunk", "LH", "RH", "LF", "RF")


class ChainError(ValueError):
    """A fault in the data: the trial (or the draw) fails, as quadwalk's NumericsError."""


# ---------------------------------------------------------------------------- load
def sampling(t):
    """Least-squares clock t = t0 + i h, the rate snapped to an integer within 1 ppm and the
    origin to the first sample within print rounding (csv_table.cpp check_uniform_time)."""
    i = np.arange(len(t), dtype=float)
    h, t0 = np.polyfit(i, t, 1)
    rate = 1.0 / h
    if abs(rate - round(rate)) < 1e-6 * rate:
        rate = float(round(rate))
    if abs(t0 - t[0]) < 0.01 * h:
        t0 = float(t[0])
    return t0, rate


def read_trial(trial_dir):
    """grf.csv and markers.csv of a plain-text trial folder (docs/spec/trial-format.md)."""
    import os
    grf = np.genfromtxt(os.path.join(trial_dir, "grf.csv"), delimiter=",", skip_header=1)
    path = os.path.join(trial_dir, "markers.csv")
    with open(path) as f:
        header = f.readline().strip().split(",")
    mk = np.genfromtxt(path, delimiter=",", skip_header=1)
    f_t0, f_rate = sampling(grf[:, 0])
    m_t0, m_rate = sampling(mk[:, 0])
    return dict(force=np.ascontiguousarray(grf[:, 1:4]), force_t0=f_t0, force_rate=f_rate,
                markers=np.ascontiguousarray(mk[:, 1:]),
                marker_names=[h[:-2] for h in header[1::3]],
                marker_t0=m_t0, marker_rate=m_rate)


# ---------------------------------------------------------------------------- filter
@functools.lru_cache(maxsize=None)
def filter_design(cutoff_hz, rate_hz, pad_factor=DEFAULTS["pad_factor"]):
    """The default reading: a 2nd-order Butterworth per pass, the cutoff raised by Winter's
    correction in the pre-warped domain so forward + backward is -3 dB at cutoff_hz
    (filter.cpp design_filter, butterworth.cpp cascade_design_wn). Kept across calls: quadwalk
    designs the filter per run (a few hundred nanoseconds), scipy's butter costs about 0.5 ms,
    and a numpy programmer would not redesign a fixed filter every draw."""
    if not (0.0 < cutoff_hz < rate_hz / 2.0):
        raise ChainError("filter: cutoff %g Hz must lie below Nyquist (%g Hz)"
                         % (cutoff_hz, rate_hz / 2.0))
    order, passes = 2, 2
    c = (2.0 ** (1.0 / passes) - 1.0) ** (1.0 / (2 * order))
    wn = 2.0 / math.pi * math.atan(math.tan(math.pi * cutoff_hz / rate_hz) / c)
    return dict(sos=signal.butter(order, wn, output="sos"), padlen=pad_factor * (order + 1),
                order=order, passes=passes, design_cutoff_hz=wn * rate_hz / 2.0, rate_hz=rate_hz)


def _fill_monotone_cubic(col, present, i0, i1):
    """filter.cpp fill_monotone_cubic: Hermite through col[i0], col[i1], one-sided end slopes,
    Fritsch-Carlson limiter."""
    n = len(col)
    h = float(i1 - i0)
    d = (col[i1] - col[i0]) / h
    m0 = col[i0] - col[i0 - 1] if i0 > 0 and present[i0 - 1] else d
    m1 = col[i1 + 1] - col[i1] if i1 + 1 < n and present[i1 + 1] else d
    if d == 0.0:
        m0 = m1 = 0.0
    else:
        if m0 * d <= 0.0:
            m0 = 0.0
        if m1 * d <= 0.0:
            m1 = 0.0
        a, b = m0 / d, m1 / d
        r2 = a * a + b * b
        if r2 > 9.0:
            tau = 3.0 / math.sqrt(r2)
            m0, m1 = tau * a * d, tau * b * d
    t = (np.arange(i0 + 1, i1) - i0) / h
    t2, t3 = t * t, t * t * t
    col[i0 + 1:i1] = ((2 * t3 - 3 * t2 + 1) * col[i0] + (t3 - 2 * t2 + t) * h * m0
                      + (-2 * t3 + 3 * t2) * col[i1] + (t3 - t2) * h * m1)


def fill_and_filter(x, design, max_gap, cubic):
    """filter.cpp fill_and_filter on the columns of x (in place): interior gaps up to max_gap
    samples filled (linear or monotone cubic), each finite segment zero-lag filtered on its own
    (segments shorter than padlen + 1 samples dropped); columns with the same segments are
    filtered together."""
    n = x.shape[0]
    groups = {}
    finite = np.isfinite(x)
    complete = finite.all(axis=0)
    if complete.any():
        groups[(0, n)] = list(np.flatnonzero(complete))
    for c in np.flatnonzero(~complete):
        col = x[:, c]
        present = finite[:, c]
        col[~present] = np.nan
        idx = np.flatnonzero(present)
        if len(idx) == 0:
            continue
        gap = np.diff(idx) - 1
        for j in np.flatnonzero((gap > 0) & (gap <= max_gap)):
            i0, i1 = idx[j], idx[j + 1]
            if cubic:
                _fill_monotone_cubic(col, present, i0, i1)
            else:
                t = (np.arange(i0 + 1, i1) - i0) / float(i1 - i0)
                col[i0 + 1:i1] = (1.0 - t) * col[i0] + t * col[i1]
        ok = ~np.isnan(col)
        edges = np.flatnonzero(np.diff(np.r_[False, ok, False].astype(np.int8)))
        for s, e in zip(edges[::2], edges[1::2]):
            groups.setdefault((int(s), int(e - s)), []).append(c)
    for (s, length), cols in groups.items():
        if length < design["padlen"] + 1:
            x[s:s + length, cols] = np.nan
            continue
        x[s:s + length, cols] = signal.sosfiltfilt(design["sos"], x[s:s + length, cols], axis=0,
                                                   padtype="odd", padlen=design["padlen"])
    return x


def run_filter(raw, p=DEFAULTS):
    fd = filter_design(p["force_cutoff_hz"], raw["force_rate"])
    md = filter_design(p["marker_cutoff_hz"], raw["marker_rate"])
    force = fill_and_filter(raw["force"].copy(), fd,
                            math.floor(p["max_force_gap_s"] * raw["force_rate"] + 1e-6), False)
    markers = fill_and_filter(raw["markers"].copy(), md,
                              math.floor(p["max_marker_gap_s"] * raw["marker_rate"] + 1e-6), True)
    return dict(force=force, markers=markers, force_design=fd, marker_design=md)


# ---------------------------------------------------------------------------- events
def _debounce(runs, p):
    """contacts.cpp debounce: the least convincing too-short run merges into its neighbours
    until none is left. A run is [stance, start, end, start_edge, end_edge, evidence]."""
    while len(runs) > 1:
        worst = None
        for i, r in enumerate(runs):
            min_len = p["min_stance_s"] if r[0] else p["min_swing_s"]
            if r[2] - r[1] < min_len and (worst is None or r[5] < runs[worst][5]):
                worst = i
        if worst is None:
            return runs
        if worst == 0:
            runs[1][1], runs[1][3] = runs[0][1], runs[0][3]
            del runs[0]
        elif worst == len(runs) - 1:
            runs[worst - 1][2], runs[worst - 1][4] = runs[worst][2], runs[worst][4]
            runs.pop()
        else:
            prev, nxt = runs[worst - 1], runs[worst + 1]
            prev[2], prev[4] = nxt[2], nxt[4]
            prev[5] += nxt[5]
            del runs[worst:worst + 2]
    return runs


def detect_contacts(foot, rate, t0, p):
    """contacts.cpp detect_contacts: stance while slow AND low, as one margin whose zero
    crossings are interpolated; runs debounced. Returns [(on_s, off_s)], NaN at an edge."""
    dt = 1.0 / rate
    valid = np.isfinite(foot).all(axis=1)
    if not valid.any():
        raise ChainError("events: a foot marker is never seen")
    z_stance = np.percentile(foot[valid, 2], p["stance_height_percentile"])
    # Central differences where both neighbours are valid, one-sided at the edge of a gap or of
    # the record, none for an isolated sample.
    prev = np.empty_like(valid)
    prev[0], prev[1:] = False, valid[:-1]
    nxt = np.empty_like(valid)
    nxt[-1], nxt[:-1] = False, valid[1:]
    xy = foot[:, :2]
    ahead = np.concatenate((xy[1:], xy[-1:]))
    behind = np.concatenate((xy[:1], xy[:-1]))
    both = (valid & prev & nxt)[:, None]
    v = np.where(both, (ahead - behind) / (2.0 * dt),
                 np.where(nxt[:, None], (ahead - xy) / dt, (xy - behind) / dt))
    v[~(valid & (prev | nxt))] = np.nan
    speed = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1])
    margin = np.maximum(speed / p["contact_speed_mps"],
                        (foot[:, 2] - z_stance) / p["contact_height_m"]) - 1.0
    vi = np.flatnonzero(~np.isnan(margin))
    m = margin[vi]
    t = t0 + vi * dt
    stance = m < 0.0
    brk = (vi[1:] - vi[:-1] - 1) * dt > p["max_gap_s"] + 1e-9 * dt
    change = (stance[1:] != stance[:-1]) & ~brk
    starts = np.concatenate(([0], np.flatnonzero(brk | change) + 1))
    # The crossing of a change of state, the sample time at a break (an edge).
    frac = m[:-1] / (m[:-1] - m[1:])
    t_cross = t[:-1] + frac * (t[1:] - t[:-1])
    evidence = np.add.reduceat(np.abs(m) * dt, starts)
    runs = []
    for r, j in enumerate(starts):
        if j == 0 or brk[j - 1]:
            if runs:
                runs[-1][2], runs[-1][4] = t[j - 1], True
            runs.append([bool(stance[j]), t[j], t[j], True, False, evidence[r]])
        else:
            runs[-1][2] = t_cross[j - 1]
            runs.append([bool(stance[j]), t_cross[j - 1], t_cross[j - 1], False, False,
                         evidence[r]])
    runs[-1][2], runs[-1][4] = t[-1], True
    kept, piece = [], []
    for r in runs:  # each stretch between edges on its own
        piece.append(r)
        if r[4]:
            kept += _debounce(piece, p)
            piece = []
    return [(math.nan if r[3] else r[1], math.nan if r[4] else r[2]) for r in kept if r[0]]


def _trunk_x_at(trunk, t, t0, rate, max_gap_s):
    n = trunk.shape[0]
    u = (t - t0) * rate
    if u < -1e-9 or u > n - 1 + 1e-9:
        return None
    max_missing = math.floor(max_gap_s * rate + 1e-9)
    ok = np.isfinite(trunk[:, 0])
    i0 = min(max(math.floor(u + 1e-9), 0), n - 1)
    if ok[i0] and abs(u - i0) < 1e-9:
        return trunk[i0, 0]
    lo = i0
    while lo >= 0 and not ok[lo]:
        lo -= 1
    hi = i0 + 1
    while hi < n and not ok[hi]:
        hi += 1
    if lo < 0 or hi >= n or hi - lo - 1 > max_missing:
        return None
    w = (u - lo) / (hi - lo)
    return trunk[lo, 0] + w * (trunk[hi, 0] - trunk[lo, 0])


def run_events(raw, filtered, dog, p=DEFAULTS):
    """events.cpp run_events with phase_window "after"."""
    rate, t0 = raw["marker_rate"], raw["marker_t0"]
    roles = dog.get("markers") or {r: r for r in ROLES}
    names = raw["marker_names"]
    pos = {}
    for role in ROLES:
        k = names.index(roles[role])
        pos[role] = filtered["markers"][:, 3 * k:3 * k + 3]
    f_t0 = raw["force_t0"]
    f_t1 = f_t0 + (raw["force"].shape[0] - 1) / raw["force_rate"]
    trunk = pos["trunk"]
    rows = np.flatnonzero(np.isfinite(trunk).all(axis=1))
    if len(rows) == 0:
        raise ChainError("events: trunk marker never seen")
    travel = trunk[rows[-1], 0] - trunk[rows[0], 0]
    if not abs(travel) >= p["min_travel_m"]:
        raise ChainError("events: direction of travel undetermined")
    direction = 1 if travel > 0 else -1
    feet = {}
    for f in ("LH", "RH", "LF", "RF"):
        feet[f] = detect_contacts(pos[f], rate, t0, p)
        if not feet[f]:
            raise ChainError("events: foot %s: no contact found" % f)
    # hind_steps: a hind contact, then the other hind foot's next contact before its own again.
    steps = []
    for h, o in (("LH", "RH"), ("RH", "LH")):
        own = [c[0] for c in feet[h]]
        other = [c[0] for c in feet[o] if math.isfinite(c[0])]
        for k, t1 in enumerate(own):
            if not math.isfinite(t1):
                continue
            later = [t for t in other if t > t1]
            if not later:
                continue
            t2 = later[0]
            if not any(math.isfinite(t) and t <= t2 for t in own[k + 1:]):
                steps.append((t1, h, t2))
    steps.sort(key=lambda s: s[0])
    centre = 0.5 * (f_t0 + f_t1)
    best = None
    for t1, h, t2 in steps:
        if t1 - p["force_margin_s"] < f_t0 - 1e-9 or t2 + p["force_margin_s"] > f_t1 + 1e-9:
            continue
        if best is None or abs(0.5 * (t1 + t2) - centre) < abs(0.5 * (best[0] + best[2]) - centre):
            best = (t1, h, t2)
    if best is None:
        raise ChainError("events: the force record covers no full step")
    H1, _, H2 = best
    T = 2.0 * (H2 - H1)
    F1 = None
    for f in ("LF", "RF"):
        for on, _ in feet[f]:
            if math.isfinite(on) and on >= H1 and (F1 is None or on < F1):
                F1 = on
    if F1 is None or F1 >= H2:
        raise ChainError("events: no fore-foot contact between H1 and H2")
    x1 = _trunk_x_at(trunk, H1, t0, rate, p["max_gap_s"])
    x2 = _trunk_x_at(trunk, H2, t0, rate, p["max_gap_s"])
    if x1 is None or x2 is None:
        raise ChainError("events: trunk marker missing at H1 or H2")
    dx = x2 - x1
    if dx * direction <= 0.0:
        raise ChainError("events: trunk moves against the direction of travel")
    V = abs(dx) / (H2 - H1)
    s = V * T / (4.0 * dog["hindlimb_m"])
    if not s <= 1.0:
        raise ChainError("events: V T / (4 L_hind) > 1")
    # Each foot's duty factor from its complete stride nearest the analysed one (an output of
    # the stage that no draw quantity reads; quadwalk computes it in every draw too).
    centre_s = H1 + 0.5 * T
    duty = {}
    for f, cs in feet.items():
        best_df, best_dist, best_on_on = math.nan, math.inf, False
        for (a_on, a_off), (b_on, b_off) in zip(cs, cs[1:]):
            for df, c, on_on in (((a_off - a_on) / (b_on - a_on), 0.5 * (a_on + b_on), True),
                                 ((b_off - b_on) / (b_off - a_off), 0.5 * (a_off + b_off), False)):
                if not math.isfinite(df):
                    continue
                dist = abs(c - centre_s)
                if dist < best_dist - 1e-12 or (abs(dist - best_dist) <= 1e-12 and on_on
                                                and not best_on_on):
                    best_df, best_dist, best_on_on = df, dist, on_on
        duty[f] = best_df
    return dict(H1=H1, H2=H2, T=T, phase=100.0 * (F1 - H1) / T, V=V, theta=math.asin(s), duty=duty,
                froude=V * V / (G * dog["hindlimb_m"]), direction=direction)


# ---------------------------------------------------------------------------- com, energetics
def run_com(raw, filtered, ev, mass, p=DEFAULTS):
    """com.cpp run_com: the step on a grid from H1, the drift constraints, trapezoids, doubled
    to a stride."""
    rate, f_t0 = raw["force_rate"], raw["force_t0"]
    force = filtered["force"]
    step_s = ev["H2"] - ev["H1"]
    n = int(math.floor(step_s * rate + 0.5))
    if n < 20:
        raise ChainError("com: step holds fewer than 20 force samples")
    dt = step_s / n
    last = force.shape[0] - 1
    if ev["H1"] < f_t0 or ev["H2"] - dt > f_t0 + last / rate:
        raise ChainError("com: the force record does not cover the step")
    x = (ev["H1"] + np.arange(n) * dt - f_t0) * rate
    i = np.minimum(np.floor(x), last - 1.0).astype(np.intp)
    w = x - i
    fx = ev["direction"] * ((1.0 - w) * force[i, 0] + w * force[i + 1, 0])
    fz = (1.0 - w) * force[i, 2] + w * force[i + 1, 2]
    if np.isnan(fx).any() or np.isnan(fz).any():
        raise ChainError("com: force sample missing inside the step")
    plate_mass = fz.mean() / G
    if abs(plate_mass - mass) > p["mass_tolerance"] * mass:
        raise ChainError("com: plate-derived mass %g kg differs from %g kg" % (plate_mass, mass))
    ax = fx / mass
    az = fz / mass - G
    ax -= ax.mean()
    az -= az.mean()

    def cumulative(f):
        return np.concatenate(([0.0], np.cumsum(0.5 * dt * (f[:-1] + f[1:]))))

    vx, vz = cumulative(ax), cumulative(az)
    vx += ev["V"] - vx.mean()
    vz -= vz.mean()
    z = cumulative(vz)
    z -= z.mean()
    # The stride (the step twice, left-right symmetry) with the stage's other outputs.
    return dict(dt=dt, vx=np.tile(vx, 2), vz=np.tile(vz, 2), z=np.tile(z, 2), ax=np.tile(ax, 2),
                az=np.tile(az, 2), Fx=np.tile(fx, 2), Fz=np.tile(fz, 2),
                t=np.arange(2 * n) * dt, plate_mass=plate_mass)


def run_energetics(c, mass):
    """energetics.cpp: Ep, Ek, Em over the stride, ER (Eq. 8) from the periodic positive
    increments, the amplitudes peak to peak."""
    Ep = mass * G * (c["z"] - c["z"].min())
    Ek = 0.5 * mass * (c["vx"] * c["vx"] + c["vz"] * c["vz"])
    Em = Ep + Ek

    def pos(s):
        d = np.roll(s, -1) - s
        return d[d > 0.0].sum()

    sp, sk, sm = pos(Ep), pos(Ek), pos(Em)
    if not sp + sk > 0.0:
        raise ChainError("energetics: no fluctuation in Ep or Ek")
    P = (np.roll(Em, -1) - np.roll(Em, 1)) / (2.0 * c["dt"])  # Eq. 7, periodic central
    return dict(ER=(sp + sk - sm) / (sp + sk), Ep_amp=np.ptp(Ep), Ek_amp=np.ptp(Ek),
                Em_amp=np.ptp(Em), P_com=P)


# ---------------------------------------------------------------------------- model
class _Math:
    """The scalar functions under the names the linkage uses (math for one angle: the golden
    refinements evaluate one angle at a time, where numpy's per-call overhead would dominate)."""
    sin, cos, sqrt, arctan2, arccos = math.sin, math.cos, math.sqrt, math.atan2, math.acos
    any = bool


def linkage(morph, F, th, xp=np):
    """linkage.cpp eval_linkage with the hind foot at 0 and the fore foot at F: the closure and
    its theta-derivatives, for an array of angles (xp = np) or one angle (xp = _Math). Returns
    (z, x, dcom_x, dcom_z, d2com_x, d2com_z, beta, dbeta, d2beta, phi)."""
    Lh, Lf, B, p = morph["hindlimb_m"], morph["forelimb_m"], morph["back_m"], morph["p"]
    s, c = xp.sin(th), xp.cos(th)
    Hx, Hz = Lh * s, Lh * c
    H1x, H1z = Lh * c, -Lh * s
    wx = Hx - F
    wn = xp.sqrt(wx * wx + Hz * Hz)
    cc = (Lf * Lf + wn * wn - B * B) / (2.0 * Lf * wn)
    if xp.any(abs(cc) > 1.0) or xp.any(wn <= 1e-12):
        raise ChainError("model: the 4-bar linkage cannot close")
    phi = xp.arctan2(wx, Hz) + xp.arccos(cc)
    ux, uz = xp.sin(phi), xp.cos(phi)
    dx, dz = F + Lf * ux - Hx, Lf * uz - Hz
    den = Lf * (dx * uz - dz * ux)  # uf = (uz, -ux)
    if xp.any(abs(den) <= 1e-12 * Lf * B):
        raise ChainError("model: the 4-bar linkage is at a toggle point")
    phi1 = (dx * H1x + dz * H1z) / den
    d1x, d1z = Lf * uz * phi1 - H1x, -Lf * ux * phi1 - H1z
    phi2 = (-(d1x * d1x + d1z * d1z) + Lf * phi1 * phi1 * (dx * ux + dz * uz)
            - (dx * Hx + dz * Hz)) / den
    d2x = Lf * (uz * phi2 - ux * phi1 * phi1) + Hx
    d2z = Lf * (-ux * phi2 - uz * phi1 * phi1) + Hz
    B2 = dx * dx + dz * dz
    return (Hz + p * dz, Hx + p * dx, H1x + p * d1x, H1z + p * d1z, -Hx + p * d2x,
            -Hz + p * d2z, xp.arctan2(dz, dx), (dx * d1z - dz * d1x) / B2,
            (dx * d2z - dz * d2x) / B2, phi)


def golden_min(f, a, b, xtol):
    """root_find.cpp golden_min, step for step."""
    gr = 0.5 * (math.sqrt(5.0) - 1.0)
    c, d = b - gr * (b - a), a + gr * (b - a)
    fc, fd = f(c), f(d)
    while abs(b - a) > xtol:
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - gr * (b - a)
            fc = f(c)
        else:
            a, c, fc = c, d, fd
            d = a + gr * (b - a)
            fd = f(d)
    return 0.5 * (a + b)


def step_geometry(morph, th, phase_pct):
    """linkage.cpp step_geometry: fore sweep, Eq. 3, foot gap, hind angle at fore contact."""
    Lh, Lf, B = morph["hindlimb_m"], morph["forelimb_m"], morph["back_m"]
    step = 2.0 * Lh * math.sin(th)
    sf = Lh * math.sin(th) / Lf
    if not sf < 1.0:
        raise ChainError("model: the fore leg is too short for the step")
    tf = math.asin(sf)
    ph = math.fmod(phase_pct, 50.0)
    if ph < 0:
        ph += 50.0
    if ph >= 50.0:
        ph -= 50.0
    tstar = tf * (1.0 - 4.0 * ph / 100.0)
    dz = Lf * math.cos(tstar) - Lh * math.cos(th)
    if not abs(dz) < B:
        raise ChainError("model: the back is too short")
    gap = -Lh * math.sin(th) + math.sqrt(B * B - dz * dz) - Lf * math.sin(tstar)
    if ph == 0.0:
        tc = -th
    else:
        sx, sz = gap + Lf * math.sin(tf), Lf * math.cos(tf)
        sn = math.sqrt(sx * sx + sz * sz)
        c = (Lh * Lh + sn * sn - B * B) / (2.0 * Lh * sn)
        if not abs(c) <= 1.0:
            raise ChainError("model: the linkage cannot close at fore-foot contact")
        tc = math.atan2(sx, sz) - math.acos(c)
        if not (-th - 1e-9 <= tc <= th + 1e-9):
            raise ChainError("model: fore-foot contact outside the hind stance")
        tc = min(max(tc, -th), th)
    return dict(theta_hind=th, theta_fore=tf, phase_geom=ph, step=step, gap=gap, tc=tc)


def run_model(morph, V, T, phase_pct, p=DEFAULTS, summary_only=False):
    """model.cpp run_model with step_model.cpp's StepModel (increments integrator, immediate
    strategy, geometric phase input): the matched run and what its summary reads. With
    summary_only (quadwalk's StageContext::summary_only, the uncertainty draws) the kinetic
    amplitudes are not located (NaN), as quadwalk's draws do not."""
    m = morph["mass_kg"]
    for k in ("hindlimb_m", "forelimb_m", "back_m", "mass_kg"):
        if not (morph[k] > 0.0 and math.isfinite(morph[k])):
            raise ChainError("model: %s must be positive" % k)
    s = V * T / (4.0 * morph["hindlimb_m"])
    if not 0.0 < s < 1.0:
        raise ChainError("model: V T / (4 L_hind) outside (0, 1)")
    th = math.asin(s)  # Eq. 2
    g = step_geometry(morph, th, phase_pct)
    tc, mg = g["tc"], m * G
    I = m * morph["back_m"] ** 2 * morph["p"] * (1.0 - morph["p"]) / 3.0
    feet = (g["gap"], g["gap"] + g["step"])
    lo, hi = (-th, tc), (tc, th)
    empty = (tc + th < 1e-12, th - tc < 1e-12)

    def state(k, t):
        return linkage(morph, feet[k], t, _Math)

    def Mgen(st):
        return m * (st[2] * st[2] + st[3] * st[3]) + I * st[7] * st[7]

    def w2(st, E):
        return 2.0 * (E - mg * st[0]) / Mgen(st)

    def az(st, E):
        ww = w2(st, E)
        dM = 2.0 * m * (st[2] * st[4] + st[3] * st[5]) + 2.0 * I * st[7] * st[8]
        return st[5] * ww + st[3] * (-(mg * st[3] + 0.5 * dM * ww) / Mgen(st))

    def extremes(k, theta, scan, f, refine_max=True):
        """StepModel::extremes: the scan's min and max, each refined by golden section on the
        continuous model unless it is an end point (a contact, exact already); the maximum
        left unrefined without refine_max (StepModel::minimum)."""
        v = f(scan)
        out = []
        for i, sign in ((int(np.argmin(v)), 1.0), (int(np.argmax(v)), -1.0)):
            val, at = float(v[i]), float(theta[i])
            if 0 < i < len(v) - 1 and (sign > 0 or refine_max):
                x = golden_min(lambda t: sign * f(state(k, t)), theta[i - 1], theta[i + 1], 1e-10)
                fx = f(state(k, x))
                if sign * fx < sign * val:
                    val, at = fx, x
            out += [val, at]
        return out  # min, theta at min, max, theta at max

    # Contact states either side of each contact, and the deflections (Eqs 4-6 geometry).
    st0 = linkage(morph, feet[0], np.array([-th, tc]))
    st1 = linkage(morph, feet[1], np.array([th, tc]))
    ha, fb = [a[0] for a in st0], [a[1] for a in st0]
    hb, fa = [a[0] for a in st1], [a[1] for a in st1]

    def angle_between(a, b):
        return math.atan2(abs(a[2] * b[3] - a[3] * b[2]), a[2] * b[2] + a[3] * b[3])

    gamma_h, gamma_f = angle_between(hb, ha), angle_between(fb, fa)

    # Scans of each segment, their COM height extremes; the increments' nodes, their chords
    # (m |dr|^2 + I dbeta^2) and mean heights, computed once for every energy.
    n_scan, N = p["scan_points"], p["increments_per_theta"]
    dth = th / N
    scans, zmin, zmax, inc = [], [], [], []
    j = np.arange(1, 2 * N)
    for k in (0, 1):
        if empty[k]:
            theta = np.array([lo[k]])
        else:
            theta = lo[k] + (hi[k] - lo[k]) * np.arange(n_scan + 1) / n_scan
        scan = linkage(morph, feet[k], theta)
        scans.append((theta, scan))
        ez = extremes(k, theta, scan, lambda st: st[0])
        zmin.append(ez[0])
        zmax.append(ez[2])
        inner = -th + j * dth
        inner = inner[(inner > lo[k] + 1e-9 * dth) & (inner < hi[k] - 1e-9 * dth)]
        nodes = np.array([lo[k]]) if empty[k] else np.r_[lo[k], inner, hi[k]]
        st = linkage(morph, feet[k], nodes)
        dzc, dxc, db = np.diff(st[0]), np.diff(st[1]), np.diff(st[6])
        zmid = 0.5 * (st[0][1:] + st[0][:-1])
        inc.append(dict(theta=nodes, num=m * (dxc * dxc + dzc * dzc) + I * db * db, zmid=zmid,
                        zmid_max=(mg * zmid).max() / mg if len(zmid) else -math.inf,
                        z=st[0], M=Mgen(st)))
    z_max = max(zmax)

    def seg_time(k, E, deriv=False):
        """Time of segment k at energy E by the increments (and dt/dE for the Newton step)."""
        if empty[k]:
            return (0.0, 0.0) if deriv else 0.0
        if not E > mg * inc[k]["zmid_max"]:
            return (math.inf, 0.0) if deriv else math.inf
        q = 2.0 * (E - mg * inc[k]["zmid"])
        r = np.sqrt(inc[k]["num"] / q)
        return (r.sum(), -(r / q).sum()) if deriv else r.sum()

    def feasible(E):
        return all(empty[k] or E > mg * zmax[k] for k in (0, 1)) and \
            w2(hb, E) > 0.0 and w2(fb, E) > 0.0

    # The energy match: u = log(E0 - m g z_max), f(u) = log(t_step / (T/2)) = 0 to |f| <= tol
    # (step_model.cpp solve_energy). Newton with the analytic derivative of the increments' sum
    # (scipy.optimize.newton); the bracket and Brent's method if it fails, as quadwalk falls
    # back from KINSOL.
    T_step, E_lo = 0.5 * T, mg * z_max

    def f(u):
        E = E_lo + math.exp(u)
        if not feasible(E):
            return math.inf
        return math.log((seg_time(0, E) + seg_time(1, E)) / T_step)

    def fprime(u):
        E = E_lo + math.exp(u)
        t0, d0 = seg_time(0, E, True)
        t1, d1 = seg_time(1, E, True)
        return (d0 + d1) * math.exp(u) / (t0 + t1)

    u0 = math.log(0.4 * m * V * V)
    tol = p["speed_rel_tol"]
    try:
        u = optimize.newton(f, u0, fprime=fprime, tol=1e-12, maxiter=60)
        ok = abs(f(u)) <= tol
    except (RuntimeError, OverflowError, ValueError):
        ok = False
    if not ok:
        lo_u, hi_u, step = u0, u0, 1.0
        flo = f(lo_u)
        fhi = flo
        for _ in range(60):
            if flo > 0:
                break
            hi_u, fhi = lo_u, flo
            lo_u -= step
            step *= 2
            flo = f(lo_u)
        step = 1.0
        for _ in range(60):
            if fhi < 0:
                break
            lo_u, flo = hi_u, fhi
            hi_u += step
            step *= 2
            fhi = f(hi_u)
        if not (flo > 0 and fhi < 0):
            raise ChainError("model: energy root find: no bracket found")
        u = optimize.brentq(f, lo_u, hi_u, xtol=1e-15 * (1.0 + abs(hi_u)))
    E0 = E_lo + math.exp(u)

    # Immediate strategy: both segments at E0; the losses of Eq. 6 from the speeds just before
    # each contact.
    def loss(st, gamma):
        v2 = max(w2(st, E0), 0.0) * (st[2] * st[2] + st[3] * st[3])
        return 0.5 * m * v2 * math.sin(gamma) ** 2

    dE_hind, dE_fore = loss(hb, gamma_h), loss(fb, gamma_f)

    # The velocity jump of each contact (its impulse in the model's forces).
    def velocity(st, E):
        w = math.sqrt(max(0.0, w2(st, E)))
        return st[2] * w, st[3] * w

    jumps = [np.subtract(velocity(after, E0), velocity(before, E0))
             for before, after in ((hb, ha), (fb, fa))]

    # The segment tables (theta, t, theta_dot at the nodes); the step time and Eq. 1's phase.
    tables = []
    for k in (0, 1):
        if empty[k]:
            tables.append((np.array([lo[k]]), np.zeros(1)))
            continue
        if not E0 > mg * inc[k]["zmid_max"]:
            raise ChainError("model: energy too low to pass the top of the COM path")
        dt_inc = np.sqrt(inc[k]["num"] / (2.0 * (E0 - mg * inc[k]["zmid"])))
        t_nodes = np.concatenate(([0.0], np.cumsum(dt_inc)))
        tables.append((inc[k]["theta"], t_nodes,
                       np.sqrt(np.maximum(0.0, 2.0 * (E0 - mg * inc[k]["z"]) / inc[k]["M"]))))
    tF = tables[0][1][-1]
    t_step = tF + tables[1][1][-1]

    # Amplitudes and the lowest vertical acceleration between contacts, on the continuous model.
    ek_lo = er_lo = az_min = math.inf
    ek_hi = er_hi = -math.inf
    az_t = 0.0
    for k in (0, 1):
        theta, scan = scans[k]
        if not summary_only:
            ek = extremes(k, theta, scan,
                          lambda st: 0.5 * m * (st[2] * st[2] + st[3] * st[3]) * w2(st, E0))
            er = extremes(k, theta, scan, lambda st: 0.5 * I * st[7] * st[7] * w2(st, E0))
            ek_lo, ek_hi = min(ek_lo, ek[0]), max(ek_hi, ek[2])
            er_lo, er_hi = min(er_lo, er[0]), max(er_hi, er[2])
        a = extremes(k, theta, scan, lambda st: az(st, E0), refine_max=False)
        if a[0] < az_min:
            az_min = a[0]
            theta_t, t_t = tables[k][0], tables[k][1]
            az_t = (0.0 if k == 0 else tF) + float(np.interp(a[1], theta_t, t_t))
    if az_min <= -G:
        raise NotImplementedError("the matched model runs past the walking limit: the baseline "
                                  "does not transcribe quadwalk's walking-limit scan")
    return dict(theta_hind=th, E_total=E0, V_model=g["step"] / t_step, T_model=2.0 * t_step,
                phase_time=100.0 * tF / (2.0 * t_step), Ep_amp_mod=mg * (max(zmax) - min(zmin)),
                Ek_amp=math.nan if summary_only else ek_hi - ek_lo,
                Erot_amp=math.nan if summary_only else er_hi - er_lo,
                dE_hind=dE_hind, dE_fore=dE_fore, dE_step=dE_hind + dE_fore, az_min=az_min,
                az_min_t=az_t, jumps=jumps)


# ---------------------------------------------------------------------------- the chain
def morphology(dog):
    return dict(hindlimb_m=float(dog["hindlimb_m"]), forelimb_m=float(dog["forelimb_m"]),
                back_m=float(dog["back_m"]), mass_kg=float(dog["mass_kg"]),
                p=DEFAULTS["mass_bias_p"])


def _mean_of(a, b):
    """events_stage.cpp mean_of: the mean of the two feet's values that are known."""
    known = [x for x in (a, b) if not math.isnan(x)]
    return sum(known) / len(known) if known else math.nan


def chain(raw, dog, p=DEFAULTS, summary_only=False):
    """filter -> events -> com -> energetics -> model on a record in memory; the nine
    quantities of the uncertainty draws (uncertainty.hpp kQuantities) and the stages' outputs.
    summary_only: what a draw computes (run_model's)."""
    filtered = run_filter(raw, p)
    ev = run_events(raw, filtered, dog, p)
    mass = float(dog["mass_kg"])
    c = run_com(raw, filtered, ev, mass, p)
    en = run_energetics(c, mass)
    mo = run_model(morphology(dog), ev["V"], ev["T"], ev["phase"], p, summary_only)
    if not mo["Ep_amp_mod"] > 0.0:
        raise ChainError("model: Ep amplitude must be positive for CR")
    q = dict(ER=en["ER"], CR=en["Ep_amp"] / mo["Ep_amp_mod"], phase_pct=ev["phase"],
             theta_hind_deg=math.degrees(ev["theta"]), V_mps=ev["V"], froude=ev["froude"],
             Ep_amp_obs_J=en["Ep_amp"], Ep_amp_mod_J=mo["Ep_amp_mod"],
             dE_step_mod_J=mo["dE_step"], dE_hind_mod_J=mo["dE_hind"],
             dE_fore_mod_J=mo["dE_fore"], T_s=ev["T"],
             Ek_amp_J=en["Ek_amp"], plate_mass_kg=c["plate_mass"],
             duty_factor_hind=_mean_of(ev["duty"]["LH"], ev["duty"]["RH"]),
             duty_factor_fore=_mean_of(ev["duty"]["LF"], ev["duty"]["RF"]),
             CR_biped=en["Ep_amp"] / (mass * G * float(dog["hindlimb_m"])
                                      * (1.0 - math.cos(ev["theta"]))))  # Eq. 10
    return q, dict(filtered=filtered, events=ev, com=c, energetics=en, model=mo)


# ---------------------------------------------------------------------------- the draws
def residual_variance_fraction(design):
    """uncertainty.cpp: the share of white noise's variance that the low-pass removes."""
    wc = math.tan(math.pi * design["design_cutoff_hz"] / design["rate_hz"])
    f = (np.arange(4000) + 0.5) / 4000 * design["rate_hz"] / 2.0
    h2 = 1.0 / (1.0 + (np.tan(np.pi * f / design["rate_hz"]) / wc) ** (2.0 * design["order"]))
    return float(((1.0 - h2) ** 2).mean())


def robust_sd(r):
    r = r[np.isfinite(r)]
    if len(r) == 0:
        return math.nan
    return 1.4826 * float(np.median(np.abs(r - np.median(r))))


def noise_model(raw, filtered, force_N=2.0, marker_m=0.001, plate_drift_N=0.5, mass_rel=0.01,
                length_m=0.005):
    """uncertainty.cpp estimate_noise with the defaults of UncertaintyParams: the force and
    marker noise from the residuals of the trial's own low-pass (once per trial, not per draw)."""
    force = np.full(3, force_N)
    kf = residual_variance_fraction(filtered["force_design"])
    for c in range(3):
        sd = robust_sd(raw["force"][:, c] - filtered["force"][:, c])
        if math.isfinite(sd):
            force[c] = sd / math.sqrt(kf)
    km = residual_variance_fraction(filtered["marker_design"])
    per = [robust_sd(raw["markers"][:, c] - filtered["markers"][:, c])
           for c in range(raw["markers"].shape[1])]
    per = [s for s in per if math.isfinite(s)]
    if per:
        marker_m = float(np.median(per)) / math.sqrt(km)
    return dict(force_N=force, marker_m=marker_m, plate_drift_N=plate_drift_N, mass_rel=mass_rel,
                length_m=length_m)


def deviates_needed(raw):
    """Normal deviates per draw: per force channel one for the drift and one per sample, one per
    finite marker coordinate, four for the dog (mass, hindlimb, back, forelimb)."""
    return 3 * (raw["force"].shape[0] + 1) + int(np.isfinite(raw["markers"]).sum()) + 4


def perturb(raw, dog, noise, z):
    """uncertainty.cpp perturb_raw_into + perturbed_subject with the deviates z
    (deviates_needed of them), consumed in quadwalk's order: force channel by channel (its
    drift ramp, then sample by sample), the finite marker coordinates column by column, then
    the mass and the three lengths."""
    force = raw["force"]
    n = force.shape[0]
    finite = np.isfinite(raw["markers"])
    zf = z[:3 * (n + 1)].reshape(3, n + 1)
    ramp = (np.arange(n) / (n - 1) - 0.5) if n > 1 else np.zeros(n)
    out = dict(raw)
    out["force"] = force + (noise["force_N"][:, None] * zf[:, 1:]
                            + (noise["plate_drift_N"] * zf[:, :1]) * ramp).T
    markers = raw["markers"].copy()
    by_column = markers.T  # a view: boolean indexing then walks column by column
    by_column[finite.T] += noise["marker_m"] * z[3 * (n + 1):-4]
    out["markers"] = markers
    d = dict(dog)
    d["mass_kg"] = float(dog["mass_kg"]) * (1.0 + noise["mass_rel"] * z[-4])
    d["hindlimb_m"] = float(dog["hindlimb_m"]) + noise["length_m"] * z[-3]
    d["back_m"] = float(dog["back_m"]) + noise["length_m"] * z[-2]
    d["forelimb_m"] = float(dog["forelimb_m"]) + noise["length_m"] * z[-1]
    return out, d


class QuadwalkStream:
    """uncertainty.cpp NormalStream (SplitMix64 + the 256-layer ziggurat) and draw_seed, in pure
    Python: quadwalk's own deviates, so --check can re-run quadwalk's perturbed draws exactly.
    The tables are built by the same closed form in the same order (math's exp, log and erfc
    are the C library's). (The timed draws use numpy's generator: the same kind and number of
    deviates.)"""
    MASK = (1 << 64) - 1
    R = 3.6541528853610088  # the rightmost layer edge of 256 equal-area layers
    _tables = None

    def __init__(self, seed):
        self.state = seed & self.MASK
        if QuadwalkStream._tables is None:
            QuadwalkStream._tables = self._build()

    @classmethod
    def _build(cls):
        r = cls.R
        fr = math.exp(-0.5 * r * r)
        v = r * fr + math.sqrt(math.pi / 2.0) * math.erfc(r / math.sqrt(2.0))
        x = [0.0] * 257
        f = [0.0] * 257
        x[0], x[1], f[1], f[256] = v / fr, r, fr, 1.0
        for i in range(1, 255):
            x[i + 1] = math.sqrt(-2.0 * math.log(f[i] + v / x[i]))
            f[i + 1] = math.exp(-0.5 * x[i + 1] * x[i + 1])
        w = [math.ldexp(x[i], -52) for i in range(256)]
        k = [int(math.ldexp(x[i + 1] / x[i], 52)) for i in range(256)]
        return w, k, f

    def next_u64(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & self.MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & self.MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & self.MASK
        return z ^ (z >> 31)

    def uniform(self):
        return ((self.next_u64() >> 11) + 0.5) * 2.0 ** -53

    def normal(self):
        w, k, f = self._tables
        while True:
            bits = self.next_u64()
            i, negative, m = bits & 0xFF, (bits >> 8) & 1, bits >> 12
            x = m * w[i]
            if m < k[i]:
                return -x if negative else x
            if i == 0:
                while True:
                    t = -math.log(self.uniform()) / self.R
                    y = -math.log(self.uniform())
                    if y + y > t * t:
                        return -(self.R + t) if negative else self.R + t
            if f[i] + self.uniform() * (f[i + 1] - f[i]) < math.exp(-0.5 * x * x):
                return -x if negative else x

    @classmethod
    def for_draw(cls, seed, dog, trial, draw):
        h = 0xCBF29CE484222325
        for ch in (dog + "/" + trial).encode():
            h = ((h ^ ch) * 0x100000001B3) & cls.MASK
        base = cls(h ^ ((seed * 0x9E3779B97F4A7C15) & cls.MASK)).next_u64()
        return cls(cls((base + draw * 0xD1B54A32D192ED03) & cls.MASK).next_u64())
