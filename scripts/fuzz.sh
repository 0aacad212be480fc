#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz/ with clang and runs each for a
# given number of seconds, seeded from the project's test files and the
# real-data folder, when present (copied into the build folder at run time).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]     (default: 30 s, every target)
#
# Environment: FUZZ_BUILD_DIR (default build-fuzz), FUZZ_PARALLEL (targets
# run at the same time, default 1), FUZZ_BUILD_ONLY=1 (build, don't run),
# FUZZ_PREBUILT=1 (use BUILD/fuzzers/ as built by scripts/sanitize.sh, which
# builds the fuzzers inside the sanitized project build).
# QUADWALK_SHARED_DIR: the folder holding real_data/ (default: beside the checkout, as CMake's
# QUADWALK_SHARED_DIR).
# Each target's log is BUILD/logs/TARGET.log; a crash, leak, timeout or
# out-of-memory input is saved as BUILD/artifacts/TARGET/crash-* (etc.) and
# the script exits 1. A one-line result per target is printed at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
SECONDS_EACH=${1:-30}
shift || true
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
PARALLEL=${FUZZ_PARALLEL:-1}
ALL=(fuzz_plain_csv fuzz_trial_yaml fuzz_dog_yaml fuzz_c3d fuzz_qtm_tsv fuzz_opensim)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL[@]}")

if [ "${FUZZ_PREBUILT:-0}" != 1 ]; then
  mkdir -p "$BUILD"
  CC=${FUZZ_CC:-clang-14} CXX=${FUZZ_CXX:-clang++-14} \
    cmake -S tests/fuzz -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo >"$BUILD/configure.log" 2>&1 ||
    { cat "$BUILD/configure.log"; exit 1; }
  cmake --build "$BUILD" -j"$(nproc)" --target "${TARGETS[@]}"
fi
[ "${FUZZ_BUILD_ONLY:-0}" = 1 ] && exit 0

SHARED=${QUADWALK_SHARED_DIR:-$ROOT/../shared}/real_data  # the real-data folder
# Seeds: every file of the target's formats under the given folders.
seed() {  # seed TARGET NAME-PATTERN...
  local t=$1; shift
  local dir=$BUILD/corpus/$t
  mkdir -p "$dir"
  local expr=()
  for p in "$@"; do expr+=(-o -iname "$p"); done
  # The real-data folder only where it exists (a user's clone has none): find would fail on it,
  # and with pipefail that ended the script.
  local roots=(tests sample_trials config)
  [ -d "$SHARED" ] && roots+=("$SHARED")
  find "${roots[@]}" -type f \( -false "${expr[@]}" \) 2>/dev/null |
    while read -r f; do cp -f "$f" "$dir/seed-$(echo "$f" | tr '/' '_')"; done
}
seed fuzz_plain_csv '*.csv'
seed fuzz_trial_yaml 'trial.yaml' '*trial*.yaml'
seed fuzz_dog_yaml 'dog*.yaml' 'study*.yaml'
seed fuzz_c3d '*.c3d'
seed fuzz_qtm_tsv '*.tsv'
seed fuzz_opensim '*.trc' '*.mot'

maxlen() {
  case $1 in
    fuzz_c3d) echo 131072 ;;
    *) echo 16384 ;;
  esac
}

run_one() {
  local t=$1
  local art=$BUILD/artifacts/$t
  # Only this run's findings count (an earlier run's, once fixed, live in tests/fuzz/regressions).
  rm -rf "$art"
  mkdir -p "$art" "$BUILD/logs"
  # -timeout: one input taking > 10 s is a hang; -rss_limit_mb: > 2 GB is an
  # out-of-memory finding (huge declared sizes must be refused, not allocated).
  "$BUILD/fuzzers/$t" "$BUILD/corpus/$t" -max_total_time="$SECONDS_EACH" -timeout=10 \
    -rss_limit_mb=2048 -max_len="$(maxlen "$t")" -print_final_stats=1 \
    -artifact_prefix="$art/" >"$BUILD/logs/$t.log" 2>&1
}

fail=0
pids=()
names=()
for t in "${TARGETS[@]}"; do
  run_one "$t" &
  pids+=($!)
  names+=("$t")
  if [ ${#pids[@]} -ge "$PARALLEL" ]; then
    wait "${pids[0]}" || true
    pids=("${pids[@]:1}")
  fi
done
wait || true

for t in "${TARGETS[@]}"; do
  log=$BUILD/logs/$t.log
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo "?")
  corpus=$(ls "$BUILD/corpus/$t" | wc -l)
  found=$(ls "$BUILD/artifacts/$t" 2>/dev/null | wc -l)
  if [ "$found" -gt 0 ] || grep -qE 'ERROR: (libFuzzer|AddressSanitizer|LeakSanitizer)|runtime error:|==ERROR' "$log"; then
    echo "fuzz: $t FAILED after $runs runs ($found artifact(s) in $BUILD/artifacts/$t; log $log)"
    grep -m3 -E 'ERROR|runtime error|what\(\)' "$log" || true
    fail=1
  else
    echo "fuzz: $t ok: ${SECONDS_EACH} s, $runs runs, coverage $cov edges, corpus $corpus inputs"
  fi
done
exit $fail
