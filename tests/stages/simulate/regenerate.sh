#!/usr/bin/env bash
# Regenerates one committed sample trial with `quadwalk simulate` and checks
# it byte for byte against the committed files (the generator is deterministic
# from its seed; docs/stages/simulate.md).
set -u
bin=$1; src=$2; out=$3
rm -rf "$out"; mkdir -p "$out"
"$bin" simulate "$src/config/simulate.yaml" -o "$out" --only dog3/trial_01 > "$out/log.txt" 2>&1 \
  || { echo "FAIL: simulate exited $?"; cat "$out/log.txt"; exit 1; }
for f in grf.csv markers.csv trial.yaml; do
  cmp "$out/dog3/trial_01/$f" "$src/sample_trials/dog3/trial_01/$f" \
    || { echo "FAIL: $f differs from the committed sample trial"; exit 1; }
done
[ "$(ls "$out/dog3")" = "trial_01" ] || { echo "FAIL: --only wrote more than one trial"; exit 1; }
echo "regenerate: dog3/trial_01 identical"
