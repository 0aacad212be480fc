#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (clang), in one
# build that also holds the libFuzzer targets of tests/fuzz/ (every object carries libFuzzer's
# coverage instrumentation too, so scripts/fuzz.sh can run them without another build).
#
#   scripts/sanitize.sh            build SANITIZE_BUILD_DIR (default build-asan), run ctest
#
# Any ASan report (out-of-bounds, use-after-free, leak, ...) or UBSan report (signed overflow,
# bad shift, misaligned or null access, float-to-int overflow, ...) aborts the test that hit
# it, so a clean run means no finding. Needs clang-14, libclang-rt-14-dev and libomp-14-dev
# (Debian): SUNDIALS' CMake package asks for OpenMP, which clang finds only in libomp; and
# lld-14, which links the sanitized test programs in about a third of GNU ld's time.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${SANITIZE_BUILD_DIR:-build-asan}
JOBS=${SANITIZE_JOBS:-$(nproc)}

need=()
for p in clang-14 libclang-rt-14-dev libomp-14-dev lld-14; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || need+=("$p")
done
if [ ${#need[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends "${need[@]}"
fi

FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
FLAGS="$FLAGS -fsanitize=fuzzer-no-link"
# -O1: the usual sanitizer trade-off (fast to build, still fast enough to run, good reports);
# line tables only: file:line in every report, without the full debug info that slowed the build.
mkdir -p "$BUILD"
CC=clang-14 CXX=clang++-14 cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Debug \
  -DCMAKE_C_FLAGS_DEBUG="-O1 -gline-tables-only" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
  -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined -fuse-ld=lld" \
  -DQUADWALK_WERROR=OFF -DQUADWALK_BUILD_FUZZ=ON -DQUADWALK_BUILD_PYTHON=OFF -DQUADWALK_CRASH_POINTS=6 \
  "-DQUADWALK_SAFETY_TEST_FILTER=-*SigtermDuringFigures*:*NamesRunNothingAndFiguresAreDrawn*:*ASafeReportWithItsFigure*:*PlantedLinksAreReplaced*" \
  >"$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
cmake --build "$BUILD" -j"$JOBS"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/robustness/lsan.supp:print_suppressions=0}
# Not the `cluster` tests (a real Slurm, tests/cluster/): they test the scheduling, not memory
# safety, and take a minute that the Release leg has already spent.
ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" --label-exclude cluster
