"""Exceptions: types, the CLI's messages and their attributes."""

import pytest

import quadwalk
from conftest import SOURCE, cli, dog_file


def test_input_error_names_file_line_and_column(tmp_path):
    trial = tmp_path / "bad"
    trial.mkdir()
    src = SOURCE / "sample_trials" / "dog1" / "trial_01"
    lines = (src / "grf.csv").read_text().splitlines()
    fields = lines[3].split(",")
    fields[2] = "abc"  # line 4, third field: not a number
    lines[3] = ",".join(fields)
    (trial / "grf.csv").write_text("\n".join(lines) + "\n")
    (trial / "markers.csv").write_text((src / "markers.csv").read_text())
    with pytest.raises(quadwalk.InputError) as e:
        quadwalk.read_trial(trial)
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(trial / "grf.csv")
    assert e.value.line == 4
    assert e.value.column == 3
    # The CLI's message, word for word.
    p = cli("trial", trial, "--dog", dog_file("dog1"), "-o", tmp_path / "out")
    assert p.returncode == 1
    assert str(e.value) in p.stderr


def test_config_error_for_a_bad_override_names_the_key():
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_01", dog_file("dog1"),
                         filter={"cutoff_hz": -3})
    assert isinstance(e.value, ValueError)
    assert e.value.key == "filter.cutoff_hz"
    assert "cutoff_hz" in str(e.value)


def test_unknown_override_is_refused_with_a_suggestion():
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_01", dog_file("dog1"),
                         filtr={"cutoff_hz": 20})
    assert e.value.key == "filtr"
    assert "'filter'" in str(e.value)


def test_dog_dict_errors_are_the_dog_file_errors():
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_01",
                         {"id": "d", "mass_kg": -1, "hindlimb_m": 0.5, "back_m": 0.6,
                          "forelimb_m": 0.5})
    assert e.value.key == "mass_kg"


def test_dog_file_error_carries_the_line(tmp_path):
    dog = tmp_path / "dog.yaml"
    dog.write_text("id: d\nmass_kg: 30\nhindlimb_m: 0.5\nback_m: 0.6\nforelimb_m: 0.5\n"
                   "filter: {cutof_hz: 3}\n")
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.process(SOURCE / "sample_trials" / "dog1" / "trial_01", dog)
    assert e.value.file == str(dog)
    assert e.value.line == 6
    p = cli("trial", SOURCE / "sample_trials" / "dog1" / "trial_01", "--dog", dog, "-o",
            tmp_path / "out")
    assert p.returncode == 2 and str(e.value) in p.stderr


def test_model_option_errors_name_the_keyword():
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.model(hind_m=-0.5, fore_m=0.5, back_m=0.6, mass_kg=30, speed_mps=1.0,
                       period_s=0.8, phase_pct=20)
    assert e.value.key == "hind_m"
    assert "must be a positive number" in str(e.value)
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.model(hind_m=0.5, fore_m=0.5, back_m=0.6, mass_kg=30, speed_mps=1.0,
                       period_s=0.8, phase_pct=20, strategy="sideways")
    assert e.value.key == "strategy"
    with pytest.raises(quadwalk.ConfigError) as e:
        quadwalk.model(hind_m=0.5)
    assert "is required" in str(e.value)


def test_missing_trial_file_raises_input_error(tmp_path):
    with pytest.raises(quadwalk.InputError) as e:
        quadwalk.read_trial(tmp_path / "nothing.c3d")
    assert "nothing.c3d" in str(e.value)
