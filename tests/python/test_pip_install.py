"""`pip install --no-index` of the project through pyproject.toml's in-tree backend
(python/build_backend/quadwalk_backend.py) into a fresh virtual environment, the installed
package used from another folder, and the wheel and sdist the backend makes.

A from-scratch build inside the test would cost minutes of CI, so the backend is pointed at
this build's module and program (config setting prebuilt-dir: `cmake --install` only, nothing
configured or built); docs/python.md has the from-scratch path, run by hand, and its time."""

import base64
import csv
import hashlib
import io
import json
import os
import re
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest
from packaging.tags import sys_tags

from conftest import EXE, SOURCE, cli, cli_json, dog_file, same

BUILD = Path(EXE).parent  # build/quadwalk: the build folder
sys.path.insert(0, str(SOURCE / "python" / "build_backend"))
import quadwalk_backend  # noqa: E402

VERSION = re.search(r"quadwalk (\S+)", cli("--version").stdout).group(1)  # project(VERSION)


def clean_env():
    """The environment without this build's module on the path or its program named, so the
    venv's own installation is what runs."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "QUADWALK_EXE")}
    return dict(env, PIP_DISABLE_PIP_VERSION_CHECK="1")


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    root = tmp_path_factory.mktemp("pip")
    # --system-site-packages: numpy and pandas (the dependencies) and pip itself are Debian's;
    # there is no package index. --without-pip saves copying pip into the venv (seconds).
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", "--without-pip",
                    root / "venv"], check=True)
    py = root / "venv" / "bin" / "python"
    p = subprocess.run([py, "-m", "pip", "install", "--no-index", "--no-cache-dir",
                        "--config-settings", f"prebuilt-dir={BUILD}", SOURCE],
                       capture_output=True, text=True, env=clean_env())
    assert p.returncode == 0, p.stdout + p.stderr
    return root


def test_installed_package_processes_and_runs_from_another_folder(venv):
    here = venv / "elsewhere"
    here.mkdir()
    script = f"""
import json, quadwalk
r = quadwalk.process({str(SOURCE / "sample_trials/dog1/trial_01")!r}, {str(dog_file("dog1"))!r})
status = quadwalk.run({str(SOURCE / "config/study.yaml")!r}, "out", jobs=2, figures=False)
print(json.dumps(dict(file=quadwalk.__file__, cli=quadwalk._cli(), summary=r.summary,
                      status=status)))
"""
    p = subprocess.run([venv / "venv" / "bin" / "python", "-c", script], capture_output=True,
                       text=True, cwd=here, env=clean_env())
    assert p.returncode == 0, p.stderr
    got = json.loads(p.stdout)
    site = venv / "venv" / "lib" / f"python{sys.version_info[0]}.{sys.version_info[1]}"
    assert Path(got["file"]).is_relative_to(site / "site-packages" / "quadwalk")
    # run() found the program pip put on the venv's PATH (the wheel's script).
    assert got["cli"] == str(venv / "venv" / "bin" / "quadwalk")
    expected = cli_json("trial", SOURCE / "sample_trials/dog1/trial_01", "--dog", dog_file("dog1"),
                        "--json", "-o", venv / "cli_trial")
    assert list(got["summary"]) == list(expected)
    for k in expected:
        assert same(got["summary"][k], expected[k]), k
    # The installed program's study: the same trials.csv as this build's program.
    assert got["status"] in (0, 1)  # 1: a bundled trial fails by design
    ref = cli("run", SOURCE / "config/study.yaml", "-o", venv / "ref", "-j", "2", "-q", "--no-figures")
    assert ref.returncode == got["status"], ref.stderr
    assert (here / "out/summary/trials.csv").read_text() == (venv / "ref/summary/trials.csv").read_text()
    assert subprocess.run([venv / "venv" / "bin" / "quadwalk", "--version"], capture_output=True,
                          text=True).stdout.startswith(f"quadwalk {VERSION} ")


def test_wheel_name_tags_metadata_and_record(tmp_path):
    name = quadwalk_backend.build_wheel(str(tmp_path), {"prebuilt-dir": str(BUILD)})
    tag = name.removeprefix(f"quadwalk-{VERSION}-").removesuffix(".whl")
    assert name == f"quadwalk-{VERSION}-{tag}.whl"
    interp, abi, plat = tag.split("-")
    assert any((t.interpreter, t.abi, t.platform) == (interp, abi, plat) for t in sys_tags())
    with zipfile.ZipFile(tmp_path / name) as z:
        names = set(z.namelist())
        info = f"quadwalk-{VERSION}.dist-info"
        rows = list(csv.reader(io.StringIO(z.read(f"{info}/RECORD").decode())))
        assert {r[0] for r in rows} == names  # every file listed, nothing else
        for path, digest, size in rows:
            if path == f"{info}/RECORD":
                assert digest == size == ""
                continue
            data = z.read(path)
            assert size == str(len(data)), path
            assert digest == "sha256=" + base64.urlsafe_b64encode(
                hashlib.sha256(data).digest()).rstrip(b"=").decode(), path
        assert f"quadwalk-{VERSION}.data/scripts/quadwalk" in names
        assert z.getinfo(f"quadwalk-{VERSION}.data/scripts/quadwalk").external_attr >> 16 & 0o111
        assert any(n.startswith("quadwalk/_quadwalk.") and n.endswith(".so") for n in names)
        assert {"quadwalk/__init__.py", "quadwalk/__init__.pyi", "quadwalk/py.typed"} <= names
        wheel = z.read(f"{info}/WHEEL").decode().splitlines()
        assert "Root-Is-Purelib: false" in wheel and f"Tag: {tag}" in wheel
        meta = z.read(f"{info}/METADATA").decode().split("\n\n", 1)[0].splitlines()
    assert {"Metadata-Version: 2.1", "Name: quadwalk", f"Version: {VERSION}",
            "Requires-Python: >=3.9", "Requires-Dist: numpy", "Requires-Dist: pandas",
            "Provides-Extra: examples", 'Requires-Dist: matplotlib; extra == "examples"',
            "Provides-Extra: test", 'Requires-Dist: h5py; extra == "test"'} <= set(meta)


def test_sdist_holds_the_sources_and_pkg_info(tmp_path):
    name = quadwalk_backend.build_sdist(str(tmp_path))
    assert name == f"quadwalk-{VERSION}.tar.gz"
    with tarfile.open(tmp_path / name) as tar:
        got = {m.name.removeprefix(f"quadwalk-{VERSION}/") for m in tar.getmembers()}
        pkg_info = tar.extractfile(f"quadwalk-{VERSION}/PKG-INFO").read().decode()
    assert f"Version: {VERSION}\n" in pkg_info
    assert {"PKG-INFO", "pyproject.toml", "CMakeLists.txt", "python/build_backend/quadwalk_backend.py",
            "python/src/module.cpp", "sample_trials/dog1/trial_01/grf.csv"} <= got
    assert not any(n.startswith(("build/", ".git/")) or "__pycache__" in n for n in got)
    tracked = subprocess.run(["git", "-C", SOURCE, "ls-files"], capture_output=True, text=True)
    if tracked.returncode == 0:  # a checkout: exactly its tracked files, and its commit
        assert got == ({n for n in tracked.stdout.splitlines() if (SOURCE / n).is_file()}
                       | {"PKG-INFO", "BUILD_COMMIT"})
        head = subprocess.run(["git", "-C", SOURCE, "rev-parse", "HEAD"], capture_output=True,
                              text=True, check=True).stdout.strip()
        with tarfile.open(tmp_path / name) as tar:
            commit = tar.extractfile(f"quadwalk-{VERSION}/BUILD_COMMIT").read().decode()
        assert commit in (head + "\n", head + "-dirty\n")
