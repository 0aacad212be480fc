#!/usr/bin/env bash
# Builds quadwalk and its tests and runs every test under ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh --deps-only
# The user's build (Release), with warnings as errors: the `ci` preset of CMakePresets.json.
cmake --preset ci
cmake --build --preset ci -j"$(nproc)"
ctest --preset ci -j"$(nproc)"

# The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (clang), then a
# short smoke of every libFuzzer target from the same build (docs/robustness.md).
# QUADWALK_FUZZ_SECONDS sets the smoke per target (default 30 s, as issue 7 asks: six targets
# two at a time add ~1.5 min; 0 skips it).
scripts/sanitize.sh
if [ "${QUADWALK_FUZZ_SECONDS:-30}" != 0 ]; then
  FUZZ_PREBUILT=1 FUZZ_BUILD_DIR=build-asan FUZZ_PARALLEL="$(nproc)" \
    scripts/fuzz.sh "${QUADWALK_FUZZ_SECONDS:-30}"
fi
