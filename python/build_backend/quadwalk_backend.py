"""quadwalk's PEP 517 build backend: `pip install .` runs the project's own CMake build.

Why in the tree: the wheel is the CMake build's module and program, nothing more, and a
backend from a package index (scikit-build-core) cannot be installed where there is none
(Debian 12 does not package it). This file needs only the standard library, so pyproject.toml
asks for no build requirements and `pip install --no-index .` works. docs/python.md describes
it; tests/python/test_pip_install.py installs through it.

Config settings (`pip install . --config-settings KEY=VALUE`, `pip wheel` the same):
  build-dir=DIR     the CMake build folder, kept (a second install rebuilds incrementally);
                    a folder of its own, configured with the tests off; default: a temporary
                    folder, removed afterwards
  build-type=TYPE   CMAKE_BUILD_TYPE, default Release
  jobs=N            parallel compile jobs, default $CMAKE_BUILD_PARALLEL_LEVEL or every core
  prebuilt-dir=DIR  a build folder whose _quadwalk module and quadwalk program are already
                    built (configured with the Python module on, for this interpreter): only
                    `cmake --install` runs, nothing is configured or built. For the test.
"""

import base64
import csv
import hashlib
import io
import os
import re
import shutil
import subprocess
import sys
import sysconfig
import tarfile
import tempfile
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]  # python/build_backend/ -> the source tree


def _project():
    """pyproject.toml's [project] table, with the version read from where the project
    declares it: project(VERSION) in the top CMakeLists.txt (one version source)."""
    try:
        import tomllib
    except ImportError:  # Python < 3.11: get_requires_for_* asked pip for tomli
        import tomli as tomllib
    with open(ROOT / "pyproject.toml", "rb") as f:
        project = tomllib.load(f)["project"]
    m = re.search(r"project\(\s*quadwalk\s+VERSION\s+([0-9][0-9.]*)", (ROOT / "CMakeLists.txt").read_text())
    if not m:
        raise RuntimeError(f"{ROOT / 'CMakeLists.txt'}: no 'project(quadwalk VERSION x.y.z ...)'")
    return dict(project, version=m.group(1))


def _dist_base(project):
    # NAME-VERSION, the name in the wheel/sdist file-name form (PEP 427/625: runs of -_. become _),
    # which every file and folder name of the distributions starts with.
    return re.sub(r"[-_.]+", "_", project["name"]).lower() + "-" + project["version"]


def _metadata(project):
    """Core metadata 2.1 (METADATA in the wheel, PKG-INFO in the sdist)."""
    lines = [("Metadata-Version", "2.1"), ("Name", project["name"]), ("Version", project["version"]),
             ("Summary", project.get("description", "")),
             ("Requires-Python", project.get("requires-python", ""))]
    lines += [("Requires-Dist", r) for r in project.get("dependencies", [])]
    for extra, reqs in project.get("optional-dependencies", {}).items():
        lines.append(("Provides-Extra", extra))
        for r in reqs:
            req, _, marker = r.partition(";")  # an extra's own marker is and-ed with the extra's
            marker = f"({marker.strip()}) and " if marker.strip() else ""
            lines.append(("Requires-Dist", f'{req.strip()}; {marker}extra == "{extra}"'))
    text = "".join(f"{k}: {v}\n" for k, v in lines if v)
    readme = project.get("readme")
    if readme:  # a file name (the only form pyproject.toml uses here)
        text += "Description-Content-Type: text/markdown\n\n" + (ROOT / readme).read_text()
    return text


def _tag():
    """python-abi-platform of the running interpreter, which the extension is built for
    (CPython's headers: pybind11 through CMake's FindPython)."""
    if sys.implementation.name != "cpython":
        raise RuntimeError(f"quadwalk builds a CPython extension; this is {sys.implementation.name}")
    # SOABI "cpython-311-x86_64-linux-gnu" -> abi cp311 (a debug build's "cpython-311d-..." cp311d).
    abi = "cp" + sysconfig.get_config_var("SOABI").split("-")[1]
    py = f"cp{sys.version_info[0]}{sys.version_info[1]}"
    return f"{py}-{abi}-{re.sub(r'[-.]', '_', sysconfig.get_platform())}"


def _settings(config_settings):
    s = dict(config_settings or {})
    unknown = set(s) - {"build-dir", "build-type", "jobs", "prebuilt-dir"}
    if unknown:
        raise ValueError(f"quadwalk build backend: unknown config setting(s) {sorted(unknown)}; "
                         "expected build-dir, build-type, jobs or prebuilt-dir (docs/python.md)")
    return s


def _cmake(*args):
    print("quadwalk build backend: cmake", *args, flush=True)
    subprocess.run(["cmake", *map(str, args)], check=True)


def _build_and_stage(settings, stage):
    """The CMake build (or the prebuilt one), installed into `stage`: stage/quadwalk/ (the
    package: extension and Python files) and stage/bin/quadwalk (the program)."""
    build = settings.get("prebuilt-dir")
    if build is None:
        build = settings.get("build-dir") or os.path.join(stage, "..", "cmake-build")
        args = ["-S", ROOT, "-B", build, f"-DCMAKE_BUILD_TYPE={settings.get('build-type', 'Release')}",
                "-DQUADWALK_BUILD_PYTHON=ON", "-DQUADWALK_BUILD_TESTS=OFF",
                # The module is built for the interpreter pip runs, not /usr/bin/python3.
                f"-DPython_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja") and not os.path.exists(os.path.join(build, "CMakeCache.txt")):
            args += ["-G", "Ninja"]  # a folder configured before keeps its generator
        _cmake(*args)
        jobs = settings.get("jobs") or os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or os.cpu_count() or 1
        # The module (with its Python files) and the program: what the wheel holds, no tests.
        _cmake("--build", build, "--target", "quadwalk_python", "quadwalk", "-j", jobs)
    for component in ("python", "cli"):
        _cmake("--install", build, "--prefix", stage, "--component", component, "--strip")
    if not list(Path(stage, "quadwalk").glob("_quadwalk*")):
        raise RuntimeError(f"{build}: no _quadwalk module was built: the Python module needs "
                           "pybind11 (Debian's pybind11-dev, python3-pybind11) and python3-dev")


def _record_line(arcname, data):
    digest = base64.urlsafe_b64encode(hashlib.sha256(data).digest()).rstrip(b"=").decode()
    return [arcname, f"sha256={digest}", str(len(data))]


def _write_dist_info(directory, project):
    """The .dist-info folder's METADATA and WHEEL (RECORD is written with the zip)."""
    name = f"{_dist_base(project)}.dist-info"
    d = Path(directory, name)
    d.mkdir(parents=True, exist_ok=True)
    (d / "METADATA").write_text(_metadata(project))
    (d / "WHEEL").write_text("Wheel-Version: 1.0\nGenerator: quadwalk_backend\n"
                             f"Root-Is-Purelib: false\nTag: {_tag()}\n")
    return name


# ---- PEP 517 hooks -------------------------------------------------------------------------


def get_requires_for_build_wheel(config_settings=None):
    return [] if sys.version_info >= (3, 11) else ["tomli>=1.1"]  # tomllib came with 3.11


get_requires_for_build_sdist = get_requires_for_build_wheel


def prepare_metadata_for_build_wheel(metadata_directory, config_settings=None):
    return _write_dist_info(metadata_directory, _project())


def build_wheel(wheel_directory, config_settings=None, metadata_directory=None):
    settings, project = _settings(config_settings), _project()
    with tempfile.TemporaryDirectory(prefix="quadwalk-wheel-") as tmp:
        stage = os.path.join(tmp, "stage")
        _build_and_stage(settings, stage)
        dist_info = _write_dist_info(stage, project)
        data = f"{_dist_base(project)}.data"
        files = []  # (file in stage, name in the wheel); the dist-info last, as PEP 427 advises
        for path in sorted(Path(stage).rglob("*")):
            rel = path.relative_to(stage).as_posix()
            if path.is_file() and not rel.startswith(dist_info):
                # bin/ -> the .data/scripts/ folder: pip puts the program on the environment's
                # PATH (venv/bin), where quadwalk.run() finds it (quadwalk/__init__.py, _cli).
                files.append((path, f"{data}/scripts/{rel[4:]}" if rel.startswith("bin/") else rel))
        files += [(Path(stage, dist_info, n), f"{dist_info}/{n}") for n in ("METADATA", "WHEEL")]
        wheel = f"{_dist_base(project)}-{_tag()}.whl"
        record = io.StringIO()
        rows = csv.writer(record, lineterminator="\n")
        with zipfile.ZipFile(os.path.join(wheel_directory, wheel), "w", zipfile.ZIP_DEFLATED) as z:
            for path, arcname in files:
                z.write(path, arcname)  # keeps the mode: the program stays executable
                rows.writerow(_record_line(arcname, path.read_bytes()))
            rows.writerow([f"{dist_info}/RECORD", "", ""])
            z.writestr(f"{dist_info}/RECORD", record.getvalue())
    return wheel


def _source_files():
    """The tracked files (`git ls-files`), or, outside a checkout (an unpacked sdist), every
    file except build folders, the git folder, Python caches and study outputs."""
    try:
        out = subprocess.run(["git", "-C", ROOT, "ls-files", "-z"], capture_output=True, check=True)
        names = [n for n in out.stdout.decode().split("\0") if n and (ROOT / n).is_file()]
        if names:
            return sorted(names)
    except (OSError, subprocess.CalledProcessError):
        pass
    skip = re.compile(r"(^|/)(\.git|build|build-[^/]*|out|__pycache__)/")  # as .gitignore
    return sorted(p.relative_to(ROOT).as_posix() for p in ROOT.rglob("*")
                  if p.is_file() and not skip.search(p.relative_to(ROOT).as_posix())
                  and p.name not in ("PKG-INFO", "BUILD_COMMIT"))  # written by build_sdist


def _build_commit():
    """The commit the tree is at, as every build stamps it (cmake/QuadwalkBuildCommit.cmake,
    the one place that says how: "-dirty" for a changed tracked file, an unpacked sdist's
    recorded commit outside a checkout); None when it is unknown."""
    out = subprocess.run(["cmake", f"-DROOT={ROOT}", "-DPRINT=ON", "-P",
                          str(ROOT / "cmake" / "QuadwalkBuildCommit.cmake")],
                         capture_output=True, text=True, check=True).stdout.strip()
    return None if out in ("", "unknown") else out


def build_sdist(sdist_directory, config_settings=None):
    project = _project()
    base = _dist_base(project)

    def add_text(tar, name, text):
        data = text.encode()
        info = tarfile.TarInfo(f"{base}/{name}")
        info.size, info.mode = len(data), 0o644
        tar.addfile(info, io.BytesIO(data))

    with tarfile.open(os.path.join(sdist_directory, base + ".tar.gz"), "w:gz") as tar:
        for name in _source_files():
            tar.add(ROOT / name, f"{base}/{name}", recursive=False)
        add_text(tar, "PKG-INFO", _metadata(project))  # the sdist format asks for it
        # An sdist has no .git: the commit it was made from goes with it, so that a program
        # built from it still records the commit in its results (cmake/QuadwalkBuildCommit.cmake
        # reads BUILD_COMMIT outside a checkout, so an sdist of an unpacked sdist keeps it).
        commit = _build_commit()
        if commit:
            add_text(tar, "BUILD_COMMIT", commit + "\n")
    return base + ".tar.gz"
