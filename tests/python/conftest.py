"""Shared fixtures of the Python module's tests (tests/python/CMakeLists.txt runs them under
ctest with PYTHONPATH=build/python, QUADWALK_EXE and QUADWALK_SOURCE_DIR set)."""

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("QUADWALK_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXE = os.environ.get("QUADWALK_EXE", str(SOURCE / "build" / "quadwalk"))


def dog_file(dog: str) -> Path:
    return SOURCE / "config" / "dogs" / f"{dog}.yaml"


def bundled_trials():
    """(dog, trial folder) of every bundled sample trial."""
    out = []
    for d in sorted((SOURCE / "sample_trials").iterdir()):
        for t in sorted(d.iterdir()):
            if t.is_dir():
                out.append((d.name, t))
    return out


def cli(*args, cwd=None) -> subprocess.CompletedProcess:
    return subprocess.run([EXE, *map(str, args)], capture_output=True, text=True, cwd=cwd)


def cli_json(*args, cwd=None):
    p = cli(*args, cwd=cwd)
    assert p.stdout, p.stderr
    return json.loads(p.stdout)


def same(a, b) -> bool:
    """Equal values, NaN equal to NaN / None (an empty field)."""
    if isinstance(a, float) and math.isnan(a):
        return b is None or (isinstance(b, float) and math.isnan(b))
    return a == b


@pytest.fixture(scope="session")
def source() -> Path:
    return SOURCE
