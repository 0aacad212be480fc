"""process(), read_trial(), the Result and to_hdf5 against the CLI (`quadwalk trial --json`,
the trial file it writes)."""

import os
import subprocess

import h5py
import numpy as np
import pytest

import quadwalk
from conftest import SOURCE, bundled_trials, cli_json, dog_file, same


def test_process_equals_cli_trial_json_on_every_bundled_trial(tmp_path):
    trials = bundled_trials()
    assert len(trials) >= 30  # sample_trials/: five dogs (README)
    for dog, folder in trials:
        expected = cli_json("trial", folder, "--dog", dog_file(dog), "--json", "-o", tmp_path / dog)
        assert expected["status"] == "ok", (folder, expected["status"])  # README: 35 of 35
        got = quadwalk.process(folder, dog_file(dog)).summary
        assert list(got) == list(expected), folder  # exactly trials.csv's columns, in order
        for k in expected:
            assert same(got[k], expected[k]), (folder, k, got[k], expected[k])


def test_in_memory_trial_gives_the_same_numbers_as_its_folder():
    folder = SOURCE / "sample_trials" / "dog2" / "trial_03"
    trial = quadwalk.read_trial(folder)
    a = quadwalk.process(trial, dog_file("dog2"))
    b = quadwalk.process(folder, dog_file("dog2"))
    for k, v in b.summary.items():
        assert same(a.summary[k], v), k
    np.testing.assert_array_equal(a.com.series["vx_mps"], b.com.series["vx_mps"])


def test_read_trial_shapes_and_rates_match_the_files():
    folder = SOURCE / "sample_trials" / "dog1" / "trial_01"
    t = quadwalk.read_trial(folder)
    grf = np.genfromtxt(folder / "grf.csv", delimiter=",", skip_header=1)  # empty = missing
    with open(folder / "markers.csv") as f:
        header = f.readline().strip().split(",")
    markers = np.genfromtxt(folder / "markers.csv", delimiter=",", skip_header=1)
    assert t.force_N.shape == (grf.shape[0], 3)
    # The force file's rate from its time column.
    assert t.force_rate_hz == pytest.approx(1.0 / (grf[1, 0] - grf[0, 0]), rel=1e-9)
    assert t.markers_m.shape[0] == markers.shape[0]
    assert t.markers_m.shape[2] == 3
    assert len(t.marker_names) == t.markers_m.shape[1]
    for name in t.marker_names:
        assert any(h.startswith(name) for h in header), name
    assert t.name == "trial_01"


def test_stage_arrays_are_read_only_views_without_copy():
    r = quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_02", dog_file("dog1"))
    vx = r.com.series["vx_mps"]
    assert not vx.flags.writeable
    assert not vx.flags.owndata  # a view of the C++ output
    with pytest.raises(ValueError):
        vx[0] = 1.0
    f = r.filter.force_N
    assert f.shape[1] == 3 and not f.flags.owndata
    # Fx, Fy, Fz columns: the mean vertical force of a walking dog is about its weight.
    assert np.nanmean(f[:, 2]) > 0


def test_energetics_series_has_com_time_base():
    r = quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_02", dog_file("dog1"))
    s = r.series("energetics")
    assert list(s.columns[:2]) == ["t_s", "Ep_J"]
    np.testing.assert_array_equal(s["t_s"].to_numpy(), r.com.series["t_s"])
    # Em = Ep + Ek (docs/stages/energetics.md).
    np.testing.assert_allclose(s["Em_J"], s["Ep_J"] + s["Ek_J"], rtol=1e-12, atol=1e-9)


def test_overrides_act_like_yaml_sections(tmp_path):
    folder = SOURCE / "sample_trials" / "dog3" / "trial_02"
    dog = tmp_path / "dog3.yaml"
    text = dog_file("dog3").read_text().replace("../../sample_trials", str(SOURCE / "sample_trials"))
    dog.write_text(text + "\nfilter: {cutoff_hz: 18}\n")
    expected = cli_json("trial", folder, "--dog", dog, "--json", "-o", tmp_path / "out")
    got = quadwalk.process(folder, dog_file("dog3"), filter={"cutoff_hz": 18}).summary
    default = quadwalk.process(folder, dog_file("dog3")).summary
    assert got["V_mps"] == expected["V_mps"] and got["ER"] == expected["ER"]
    assert got["ER"] != default["ER"]  # the override changed the filter


def test_dog_as_dict_equals_dog_file():
    folder = SOURCE / "sample_trials" / "dog1" / "trial_03"
    d = {"id": "dog1", "mass_kg": 33.8, "hindlimb_m": 0.46, "back_m": 0.59, "forelimb_m": 0.48,
         "markers": {"trunk": "trunk", "LH": "LH", "RH": "RH", "LF": "LF", "RF": "RF"}}
    a = quadwalk.process(folder, d).summary
    b = quadwalk.process(folder, dog_file("dog1")).summary
    for k, v in b.items():
        assert same(a[k], v), k


def assert_same_files(path_a, path_b):
    """Every group, dataset and attribute of two trial files equal (run_hash and summary_json
    included)."""
    with h5py.File(path_a) as a, h5py.File(path_b) as b:

        def walk(g, h, path):
            assert sorted(g.keys()) == sorted(h.keys()), path
            assert sorted(g.attrs.keys()) == sorted(h.attrs.keys()), path
            for k in g.attrs:
                np.testing.assert_array_equal(g.attrs[k], h.attrs[k], err_msg=f"{path}@{k}")
            for k in g:
                if isinstance(g[k], h5py.Group):
                    walk(g[k], h[k], f"{path}/{k}")
                else:
                    np.testing.assert_array_equal(g[k][()], h[k][()], err_msg=f"{path}/{k}")

        walk(a, b, "")


def test_to_hdf5_writes_the_file_the_cli_writes(tmp_path):
    folder = SOURCE / "sample_trials" / "dog4" / "trial_02"
    cli_json("trial", folder, "--dog", dog_file("dog4"), "--json", "-o", tmp_path / "cli")
    r = quadwalk.process(folder, dog_file("dog4"))
    r.to_hdf5(tmp_path / "py.h5")
    assert_same_files(tmp_path / "cli" / "trial_02.h5", tmp_path / "py.h5")
    # From a Trial read beforehand: the same provenance (the files as they were read).
    quadwalk.process(quadwalk.read_trial(folder), dog_file("dog4")).to_hdf5(tmp_path / "t.h5")
    with h5py.File(tmp_path / "cli" / "trial_02.h5") as a, h5py.File(tmp_path / "t.h5") as b:
        assert a.attrs["run_hash"] == b.attrs["run_hash"]
        assert a.attrs["summary_json"] == b.attrs["summary_json"]
    # Read back: the same result object.
    back = quadwalk.load_trial(tmp_path / "py.h5")
    for k, v in r.summary.items():
        assert same(back.summary[k], v), k
    np.testing.assert_array_equal(back.energetics.series["Ep_J"], r.energetics.series["Ep_J"])
    assert back.stages == r.stages


def make_c3d(folder, path):
    subprocess.run([os.environ["QUADWALK_MAKE_C3D"], str(folder), str(path)], check=True)


def test_c3d_file_gives_the_numbers_of_its_plain_text_trial(tmp_path):
    folder = SOURCE / "sample_trials" / "dog1" / "trial_04"
    make_c3d(folder, tmp_path / "trial_04.c3d")
    t = quadwalk.read_trial(tmp_path / "trial_04.c3d")
    plain = quadwalk.read_trial(folder)
    assert t.name == "trial_04"
    assert t.marker_names == plain.marker_names
    # The C3D keeps the markers (mm in the file) and the force (one plate) of the folder.
    n = t.markers_m.shape[0]
    np.testing.assert_allclose(t.markers_m, plain.markers_m[:n], atol=1e-6)
    a = quadwalk.process(t, dog_file("dog1")).summary
    b = quadwalk.process(folder, dog_file("dog1")).summary
    assert a["V_mps"] == pytest.approx(b["V_mps"], rel=1e-3)
    assert a["phase_pct"] == pytest.approx(b["phase_pct"], abs=0.5)


def test_a_failed_trial_file_loads_and_writes_back_the_same(tmp_path):
    folder = SOURCE / "sample_trials" / "dog1" / "trial_05"
    dog = tmp_path / "dog1.yaml"
    # A marker name the trial does not have: the events stage fails, raw and filter complete.
    dog.write_text(dog_file("dog1").read_text().replace("LH: LH", "LH: left_hind"))
    row = cli_json("trial", folder, "--dog", dog, "--json", "-o", tmp_path / "cli")
    assert row["status"].startswith("failed: ")
    with pytest.raises((quadwalk.InputError, quadwalk.ConfigError, quadwalk.NumericsError)) as e:
        quadwalk.process(folder, dog)
    assert row["status"].endswith(str(e.value))  # the CLI's message
    r = quadwalk.load_trial(tmp_path / "cli" / "trial_05.h5")
    assert r.summary["status"] == row["status"]
    assert r.stages == ["raw", "filter"]
    r.to_hdf5(tmp_path / "back.h5")
    assert_same_files(tmp_path / "cli" / "trial_05.h5", tmp_path / "back.h5")
