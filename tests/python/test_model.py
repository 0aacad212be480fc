"""model(), limit(), sweep() and params() against the CLI's output."""

import json

import numpy as np
import pandas as pd
import pytest

import quadwalk
from conftest import cli, cli_json

MORPH = dict(hind_m=0.46, fore_m=0.48, back_m=0.59, mass_kg=33.8)


@pytest.mark.parametrize("strategy", ["immediate", "after_fore", "after_hind"])
def test_model_equals_cli_model_json(strategy):
    kw = dict(MORPH, p=0.6, speed_mps=1.1, period_s=0.75, phase_pct=25.0, strategy=strategy)
    expected = cli_json("model", "--hind-m", 0.46, "--fore-m", 0.48, "--back-m", 0.59,
                        "--mass-kg", 33.8, "--p", 0.6, "--speed-mps", 1.1, "--period-s", 0.75,
                        "--phase-pct", 25.0, "--strategy", strategy, "--json")
    got = quadwalk.model(**kw)
    assert set(got) == set(expected) | {"series"}
    for k, v in expected.items():
        assert got[k] == v, k
    s = got["series"]
    # Ep = m g z + const: the potential energy's range is m g times the height's (Eq. 7).
    assert np.ptp(s["Ep_J"]) == pytest.approx(33.8 * 9.81 * np.ptp(s["z_m"]), rel=1e-9)
    assert s["t_s"][-1] == pytest.approx(0.75, rel=0.02)


def test_model_series_equal_the_cli_hdf5(tmp_path):
    import h5py

    cli("model", "--hind-m", 0.46, "--fore-m", 0.48, "--back-m", 0.59, "--mass-kg", 33.8,
        "--speed-mps", 1.1, "--period-s", 0.75, "--phase-pct", 25.0, "-o", tmp_path / "m.h5")
    got = quadwalk.model(**MORPH, speed_mps=1.1, period_s=0.75, phase_pct=25.0)["series"]
    with h5py.File(tmp_path / "m.h5") as f:
        table = f["model/series"][()]
        for name in table.dtype.names:
            np.testing.assert_array_equal(got[name], table[name], err_msg=name)


def test_limit_equals_cli_limit_json():
    expected = cli_json("limit", "--hind-m", 0.46, "--fore-m", 0.48, "--back-m", 0.59,
                        "--mass-kg", 33.8, "--theta-hind-deg", 24.8, "--phase-pct", 25, "--json")
    got = quadwalk.limit(**MORPH, theta_hind_deg=24.8, phase_pct=25)
    assert got == expected


def test_sweep_equals_cli_sweep_csv(tmp_path):
    # cwd: gnuplot also leaves empty fig5.png/.svg in the working folder (a known CLI fault).
    p = cli("sweep", "--panel", "B", "--step-pct", 10, "-o", tmp_path, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    expected = pd.read_csv(tmp_path / "sweep.csv", dtype={"panel": str, "strategy": str})
    got = quadwalk.sweep(panel="B", step_pct=10)
    pd.testing.assert_frame_equal(got, expected)
    settings = json.loads((tmp_path / "sweep_settings.json").read_text())
    assert got.attrs["settings"] == settings
    # -50 .. +50 % in steps of 10: 11 phases for each of three strategies.
    assert len(got) == 33 and set(got["strategy"]) == {"immediate", "after_fore", "after_hind"}


def test_params_equals_cli_params_json():
    expected = pd.DataFrame(cli_json("params", "--json"))
    got = quadwalk.params()
    pd.testing.assert_frame_equal(got, expected)
    assert ("filter", "cutoff_hz") in set(zip(got["section"], got["key"]))
