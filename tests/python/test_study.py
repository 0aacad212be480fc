"""run(), load_study(), load_series() and the two examples, on the bundled study (run once)."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

import quadwalk
from conftest import SOURCE, dog_file


@pytest.fixture(scope="module")
def study_out(tmp_path_factory):
    out = tmp_path_factory.mktemp("study") / "out"
    status = quadwalk.run(SOURCE / "config" / "study.yaml", out, jobs=2, figures=False)
    assert status in (0, 1)  # 1: a bundled trial fails by design (its row says why)
    return out


def test_run_writes_the_cli_outputs(study_out):
    assert (study_out / "summary" / "trials.csv").is_file()
    assert (study_out / "summary" / "fig4_fits.csv").is_file()
    assert (study_out / "dog1" / "trial_01.h5").is_file()


def test_load_study_equals_trials_csv(study_out):
    df = quadwalk.load_study(study_out)
    with open(study_out / "summary" / "trials.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert list(df.columns) == list(rows[0].keys())
    assert len(df) == len(rows)
    text = {"dog", "trial", "status", "flags", "direction"}
    for c in df.columns:
        if c in text:
            assert df[c].dtype == object
            assert list(df[c]) == [r[c] for r in rows], c
        else:
            assert df[c].dtype == np.float64, c
            for got, r in zip(df[c], rows):
                if r[c] == "":
                    assert math.isnan(got), c
                else:
                    assert got == float(r[c]), c


def test_process_with_the_study_defaults_matches_its_row(study_out):
    df = quadwalk.load_study(study_out).set_index(["dog", "trial"])
    # config/study.yaml's defaults, as keyword arguments.
    r = quadwalk.process(SOURCE / "sample_trials" / "dog2" / "trial_01", dog_file("dog2"),
                         filter={"cutoff_hz": 25}, mass_bias_p=0.6)
    row = df.loc[("dog2", "trial_01")]
    for k in ("V_mps", "phase_pct", "ER", "CR", "froude"):
        # trials.csv holds 6 significant digits.
        assert r.summary[k] == pytest.approx(row[k], rel=1e-5), k


def test_load_series_is_long_with_times(study_out):
    s = quadwalk.load_series(study_out, "energetics")
    assert list(s.columns[:3]) == ["dog", "trial", "t_s"]
    one = quadwalk.load_trial(study_out / "dog3" / "trial_02.h5")
    part = s[(s["dog"] == "dog3") & (s["trial"] == "trial_02")]
    np.testing.assert_array_equal(part["Ep_J"].to_numpy(), one.energetics.series["Ep_J"])
    np.testing.assert_array_equal(part["t_s"].to_numpy(), one.com.series["t_s"])
    ok = quadwalk.load_study(study_out)
    assert set(zip(s["dog"], s["trial"])) == set(
        zip(ok.loc[ok.status == "ok", "dog"], ok.loc[ok.status == "ok", "trial"]))


def test_fig4_example_fits_equal_fig4_fits_csv(study_out, tmp_path):
    png = tmp_path / "fig4.png"
    p = subprocess.run([sys.executable, SOURCE / "examples" / "fig4_from_study.py", study_out, png],
                       capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    got = json.loads(p.stdout)
    fits = pd.read_csv(study_out / "summary" / "fig4_fits.csv")
    assert got, "some dog is in Fig. 4"
    for _, f in fits.iterrows():
        if f["dog"] not in got or f["quantity"] not in got[f["dog"]]:
            continue
        c = got[f["dog"]][f["quantity"]]
        # numpy's polyfit on trials.csv's 6-digit values against quadwalk's own fit.
        assert c[0] == pytest.approx(f["c0"], rel=1e-3, abs=1e-3)
        assert c[2] == pytest.approx(f["c2"], rel=1e-2, abs=1e-2)
    import matplotlib.image

    assert matplotlib.image.imread(png).shape[0] == 400


def test_c3d_example_plots_the_energies(tmp_path):
    folder = SOURCE / "sample_trials" / "dog1" / "trial_02"
    c3d = tmp_path / "trial_02.c3d"
    subprocess.run([os.environ["QUADWALK_MAKE_C3D"], folder, c3d], check=True)
    png = tmp_path / "e.png"
    p = subprocess.run([sys.executable, SOURCE / "examples" / "c3d_energies.py", c3d,
                        dog_file("dog1"), png], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    er = float(p.stdout.split()[1])
    assert er == pytest.approx(quadwalk.process(quadwalk.read_trial(c3d), dog_file("dog1")).summary["ER"],
                               rel=1e-5)
    import matplotlib.image

    assert matplotlib.image.imread(png).shape[:2] == (400, 600)
