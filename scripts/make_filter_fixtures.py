#!/usr/bin/python3
"""Write the scipy reference fixtures of the filter stage into tests/fixtures/filter/.

Run with Debian's interpreter, which has numpy and scipy (the `python3` on PATH does not):

    /usr/bin/python3 scripts/make_filter_fixtures.py

Outputs (all numbers written with %.17g so they round-trip exactly):

  cases.csv        one row per signal: rate, requested cutoff, and scipy's normalised cutoff
                   Wn (Nyquist = 1) for each reading of "zero-lag fourth-order Butterworth"
  <case>.csv       columns: x (input), then scipy's zero-lag output for each reading
                     second_order_twice        filtfilt(*butter(2, Wn_corrected), x)
                     fourth_order_design       filtfilt(*butter(4, Wn), x)
                     second_order_twice_pad10  as second_order_twice with padlen = 10 * 3
  butter_sos.csv   scipy.signal.butter(N, Wn, output='sos') for a grid of (N, Wn)
  butter_tf.csv    scipy.signal.butter(N, Wn) (b, a) for the same grid, one coefficient a row

The signals are deterministic (fixed seed), so re-running reproduces the files bit for bit on the
same numpy/scipy versions (the header of cases.csv records them).
"""

import os
import sys

import numpy as np
import scipy
import scipy.signal as signal

OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests", "fixtures", "filter")


def corrected_wn(cutoff_hz, rate_hz, order=2, passes=2):
    """Wn of one pass so that `passes` passes have their -3 dB point at cutoff_hz (Winter).

    |H_pass|^2 = 1 / (1 + (tan(pi f/fs) / tan(pi fd/fs))^(2 order)); the cascade's power gain is
    |H_pass|^(2 passes); setting it to 1/2 at f = cutoff gives
    tan(pi fd/fs) = tan(pi fc/fs) / C with C = (2^(1/passes) - 1)^(1/(2 order)).
    """
    c = (2.0 ** (1.0 / passes) - 1.0) ** (1.0 / (2.0 * order))
    return 2.0 / np.pi * np.arctan(np.tan(np.pi * cutoff_hz / rate_hz) / c)


def signals():
    rng = np.random.default_rng(20240607)
    cases = []

    # Force-like signals: 2000 samples at 1000 Hz, filtered at the paper's 25 Hz.
    fs = 1000.0
    n = 2000
    t = np.arange(n) / fs

    # Two steps, the second 50 samples before the end, from a non-zero level, so both edges and
    # the steady-state initial conditions matter.
    step = np.where(t < 0.5, 50.0, 550.0)
    step[t >= 1.95] = 250.0
    cases.append(("step", fs, 25.0, step))

    # A large DC offset (like body weight on the plate) with small white noise.
    dc = 2000.0 + 5.0 * rng.standard_normal(n)
    cases.append(("dc_offset", fs, 25.0, dc))

    # GRF-like vertical force: the tail of one contact at the start (non-zero first sample), then a
    # double-humped stance, ending at rest, plus 1 N of noise.
    def hump(t0, t1, peak):
        s = np.clip((t - t0) / (t1 - t0), 0.0, 1.0)
        return peak * (np.sin(np.pi * s) + 0.25 * np.sin(3.0 * np.pi * s)) * ((s > 0) & (s < 1))

    grf = hump(-0.4, 0.35, 140.0) + hump(0.3, 1.55, 180.0) + hump(1.2, 1.9, 60.0)
    grf = grf + 1.0 * rng.standard_normal(n)
    cases.append(("grf", fs, 25.0, grf))

    # Marker-like trajectories: 480 frames at 240 Hz, filtered at 10 Hz, 1 mm noise.
    fm = 240.0
    m = 480
    tm = np.arange(m) / fm
    mx = 0.3 + 1.1 * tm + 0.02 * np.sin(2 * np.pi * 1.6 * tm) + 0.001 * rng.standard_normal(m)
    my = 0.05 + 0.01 * np.sin(2 * np.pi * 0.8 * tm + 0.4) + 0.001 * rng.standard_normal(m)
    mz = 0.6 + 0.015 * np.cos(2 * np.pi * 3.2 * tm) + 0.001 * rng.standard_normal(m)
    cases.append(("marker_x", fm, 10.0, mx))
    cases.append(("marker_y", fm, 10.0, my))
    cases.append(("marker_z", fm, 10.0, mz))
    return cases


def write_cases(cases):
    with open(os.path.join(OUT, "cases.csv"), "w") as f:
        f.write("# made by scripts/make_filter_fixtures.py with numpy %s, scipy %s\n"
                % (np.__version__, scipy.__version__))
        f.write("case,rate_hz,cutoff_hz,wn_second_order_twice,wn_fourth_order_design\n")
        for name, fs, fc, x in cases:
            wn2 = corrected_wn(fc, fs)
            wn4 = fc / (fs / 2.0)
            f.write("%s,%.17g,%.17g,%.17g,%.17g\n" % (name, fs, fc, wn2, wn4))

            b2, a2 = signal.butter(2, wn2)
            b4, a4 = signal.butter(4, wn4)
            y2 = signal.filtfilt(b2, a2, x)  # scipy defaults: padtype='odd', padlen=3*max(len)
            y4 = signal.filtfilt(b4, a4, x)
            y2p = signal.filtfilt(b2, a2, x, padlen=10 * 3)
            with open(os.path.join(OUT, name + ".csv"), "w") as g:
                g.write("x,second_order_twice,fourth_order_design,second_order_twice_pad10\n")
                for row in zip(x, y2, y4, y2p):
                    g.write(",".join("%.17g" % v for v in row) + "\n")


def write_coefficients():
    orders = [1, 2, 3, 4, 5, 6, 8]
    wns = [0.05, corrected_wn(25.0, 1000.0), 0.2, 0.5, 0.9]
    with open(os.path.join(OUT, "butter_sos.csv"), "w") as f, \
            open(os.path.join(OUT, "butter_tf.csv"), "w") as g:
        f.write("order,wn,section,b0,b1,b2,a0,a1,a2\n")
        g.write("order,wn,poly,index,value\n")
        for order in orders:
            for wn in wns:
                sos = signal.butter(order, wn, output="sos")
                for i, row in enumerate(sos):
                    f.write("%d,%.17g,%d," % (order, wn, i) + ",".join("%.17g" % v for v in row)
                            + "\n")
                b, a = signal.butter(order, wn)
                for name, poly in (("b", b), ("a", a)):
                    for i, v in enumerate(poly):
                        g.write("%d,%.17g,%s,%d,%.17g\n" % (order, wn, name, i, v))


def main():
    os.makedirs(OUT, exist_ok=True)
    write_cases(signals())
    write_coefficients()
    total = sum(os.path.getsize(os.path.join(OUT, f)) for f in os.listdir(OUT))
    print("wrote %s (%d bytes)" % (os.path.normpath(OUT), total), file=sys.stderr)


if __name__ == "__main__":
    main()
