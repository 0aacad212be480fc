#!/usr/bin/env bash
# Regenerates the golden outputs in tests/golden/ (trials.csv of the bundled study, energetics
# and model scalars, the stage versions they were made with) from a built tree, then shows the
# change. Run it only after deciding a change of numbers is right, and bump the version of every
# stage whose numbers changed (tests/pipeline/test_golden.cpp says which).
# Usage: scripts/update_golden.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build}"
QUADWALK_UPDATE_GOLDEN="$PWD/tests/golden" "$build/tests/pipeline/test_pipeline" \
  --gtest_filter='Golden.*' > /dev/null || true
git --no-pager diff --stat -- tests/golden
