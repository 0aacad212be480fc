#!/usr/bin/env bash
# Regenerates one committed sample trial with `quadwalk simulate` and checks
# it byte for byte against the committed files (the generator is deterministic
# from its seed; docs/stages/simulate.md).
set -u
bin=$1; src=$2
# A fresh folder of this run's own, removed at exit (QUADWALK_KEEP_TEST_DIRS=1 keeps it).
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_regenerate_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
# Into a folder of its own: simulate writes only into a new or empty one.
"$bin" simulate "$src/config/simulate.yaml" -o "$out/trials" --only dog3/trial_01 > "$out/log.txt" 2>&1 \
  || { echo "FAIL: simulate exited $?"; cat "$out/log.txt"; exit 1; }
for f in grf.csv markers.csv trial.yaml .quadwalk-simulated; do
  cmp "$out/trials/dog3/trial_01/$f" "$src/sample_trials/dog3/trial_01/$f" \
    || { echo "FAIL: $f differs from the committed sample trial"; exit 1; }
done
[ "$(ls "$out/trials/dog3")" = "trial_01" ] || { echo "FAIL: --only wrote more than one trial"; exit 1; }
echo "regenerate: dog3/trial_01 identical"
