#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to results: installs what is
# missing (apt-get, Debian's packages only), builds quadwalk, and runs the
# main job on the bundled study (sample_trials/), writing results under out/.
set -euo pipefail
cd "$(dirname "$0")/.."

# A minimal Debian 12 (debootstrap --variant=minbase) has no compiler, make or pkg-config:
# build-essential brings gcc, g++, make and libc6-dev; ca-certificates and git for a clone.
PACKAGES=(build-essential cmake make gcc g++ pkg-config ca-certificates git libeigen3-dev libsundials-dev libhdf5-dev hdf5-tools
  libyaml-cpp-dev libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev libfmt-dev
  nlohmann-json3-dev nettle-dev libyaml-dev gnuplot-nox python3-h5py python3-scipy python3-numpy
  # The Python module (python/, docs/python.md) and its tests and examples.
  pybind11-dev python3-pybind11 python3-dev python3-pandas python3-matplotlib python3-pytest
  # `pip install .` into a virtual environment (tests/python/test_pip_install.py).
  python3-pip python3-venv python3-packaging
  slurm-wlm munge
  # scripts/test.sh's sanitizer leg (scripts/sanitize.sh): clang with its sanitizer runtimes
  # and OpenMP, which SUNDIALS' CMake package asks for; lld links its test programs.
  clang-14 libclang-rt-14-dev libomp-14-dev lld-14)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${missing[@]}"
fi

if [ "${1:-}" = "--deps-only" ]; then exit 0; fi

# The user's build: Release, warnings shown but never errors (the `release` preset of
# CMakePresets.json; scripts/test.sh builds the same folder with warnings as errors).
cmake --preset release
cmake --build --preset release -j"$(nproc)" --target quadwalk
# The Python module: build/python/quadwalk (PYTHONPATH=build/python; docs/python.md).
cmake --build --preset release -j"$(nproc)" --target quadwalk_python

# The main job: the bundled study through every stage; tables and figures
# in out/summary/ (trials.csv, table1.csv, Fig. 4, Fig. 3, report.html).
build/quadwalk run config/study.yaml -o out
